tpjb_module(lubricant SOURCES lubricant.c viscosity.c density.c poly.c DEPS tpjb_core)
