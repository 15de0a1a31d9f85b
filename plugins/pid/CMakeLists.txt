# ftb.pid — generic PID control block (see ftb_add_plugin in ../).
ftb_add_plugin(pid pid.c)
