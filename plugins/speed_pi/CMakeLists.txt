# ftb.speed_pi — PI speed controller for an electric starter (see ftb_add_plugin in ../).
ftb_add_plugin(speed_pi speed_pi.c)
