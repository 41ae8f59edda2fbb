tpjb_module(transient SOURCES transient.c
            DEPS tpjb_dyncoef tpjb_sundials)
