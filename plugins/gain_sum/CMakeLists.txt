# ftb.gain_sum — weighted sum of signals (see ftb_add_plugin in ../).
ftb_add_plugin(gain_sum gain_sum.c)
