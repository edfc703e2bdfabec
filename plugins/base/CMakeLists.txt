locomod_add_plugin(base base.c)
