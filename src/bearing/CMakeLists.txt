tpjb_module(bearing SOURCES case.c layout.c equilibrium.c thd.c warnings.c solver_params.c DEPS tpjb_system tpjb_pad tpjb_solid tpjb_lapacke)
