locomod_add_plugin(obstacle obstacle.c)
