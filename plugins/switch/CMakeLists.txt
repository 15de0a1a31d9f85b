# ftb.switch — comparisons with hysteresis, logic and select (see ftb_add_plugin in ../).
ftb_add_plugin(switch switch.c)
