tpjb_module(transient SOURCES engine.c residual.c plant_transient.c speed.c rigid.c rotor_model.c reduction.c thermal_steps.c thermal_set.c sump.c journal_thermal.c journal_thermal_orbit.c expansion.c expansion_sample.c expansion_speed.c pad_elastic.c
            DEPS tpjb_rotor tpjb_dyncoef tpjb_sundials tpjb_lapacke)
