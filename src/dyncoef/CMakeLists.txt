tpjb_module(dyncoef SOURCES coefficients.c stability.c
            DEPS tpjb_bearing tpjb_lapacke)
