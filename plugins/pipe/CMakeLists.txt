locomod_add_plugin(pipe pipe.c)
