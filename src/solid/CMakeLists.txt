tpjb_module(solid SOURCES solid.c DEPS tpjb_core tpjb_suitesparse tpjb_cholmod tpjb_lapacke)
