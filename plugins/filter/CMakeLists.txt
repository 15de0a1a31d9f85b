# ftb.filter — first- and second-order low/high-pass filters, Tustin (see ftb_add_plugin in ../).
ftb_add_plugin(filter filter.c)
