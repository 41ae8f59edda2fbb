tpjb_module(reynolds SOURCES reynolds.c reynolds_mg.c reynolds_jfo.c DEPS tpjb_core tpjb_suitesparse)
