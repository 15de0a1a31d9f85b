# ftb.transfer_function — a rational function of s, Tustin (see ftb_add_plugin in ../).
ftb_add_plugin(transfer_function transfer_function.c)
