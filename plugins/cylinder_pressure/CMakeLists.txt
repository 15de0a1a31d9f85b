# ftb.cylinder_pressure — the paper's four-stroke pressure model (see ftb_add_plugin in ../).
ftb_add_plugin(cylinder_pressure cylinder_pressure.c)
