tpjb_module(supply SOURCES supply.c DEPS tpjb_core)
