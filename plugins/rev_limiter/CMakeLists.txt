# ftb.rev_limiter — ignition-cut rev limiter with hysteresis (see ftb_add_plugin in ../).
ftb_add_plugin(rev_limiter rev_limiter.c)
