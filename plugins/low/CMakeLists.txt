locomod_add_plugin(low low.c)
