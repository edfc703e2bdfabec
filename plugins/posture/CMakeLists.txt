locomod_add_plugin(posture posture.c)
