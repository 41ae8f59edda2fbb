tpjb_module(system SOURCES system.c inertia.c DEPS tpjb_pad)
