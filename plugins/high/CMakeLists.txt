locomod_add_plugin(high high.c)
