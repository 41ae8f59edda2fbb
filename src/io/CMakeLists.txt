# io: the drivers above the writers and plots: the documents of the
# bindings, the rotor analyses (issue 17) and the sweep runner (issue 6).
tpjb_module(io SOURCES documents.c rotor_analyse.c sweep.c
            DEPS tpjb_plot tpjb_output tpjb_input tpjb_rotor)
