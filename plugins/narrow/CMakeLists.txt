locomod_add_plugin(narrow narrow.c)
