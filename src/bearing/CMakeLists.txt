tpjb_module(bearing SOURCES case.c layout.c equilibrium.c solve.c thd.c thd_tehd.c thd_relax.c warnings.c solver_params.c DEPS tpjb_system tpjb_pad tpjb_solid tpjb_supply tpjb_lapacke tpjb_sundials)
