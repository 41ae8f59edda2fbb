tpjb_module(energy SOURCES energy_props.c energy_assemble.c energy_solve.c energy.c DEPS tpjb_lubricant tpjb_film tpjb_suitesparse)
