# ftb.starter — electric starter: PID speed control through a DC-motor model (see ftb_add_plugin in ../).
ftb_add_plugin(starter starter.c)
