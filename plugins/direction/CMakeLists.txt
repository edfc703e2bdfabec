locomod_add_plugin(direction direction.c)
