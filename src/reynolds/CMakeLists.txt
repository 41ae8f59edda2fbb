tpjb_module(reynolds SOURCES reynolds_assemble.c reynolds_linear.c reynolds.c reynolds_mg.c reynolds_jfo.c DEPS tpjb_core tpjb_suitesparse)
