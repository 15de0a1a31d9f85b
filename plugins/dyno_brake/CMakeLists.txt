# ftb.dyno_brake — dynamometer brake on the crank: damper or PID speed/profile tracking (see ftb_add_plugin in ../).
ftb_add_plugin(dyno_brake dyno_brake.c)
