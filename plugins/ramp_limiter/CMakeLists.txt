# ftb.ramp_limiter — rate limiter of a signal (see ftb_add_plugin in ../).
ftb_add_plugin(ramp_limiter ramp_limiter.c)
