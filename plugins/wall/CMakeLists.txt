locomod_add_plugin(wall wall.c)
