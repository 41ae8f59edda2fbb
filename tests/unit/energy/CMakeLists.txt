tpjb_test(test_energy SOURCES test_energy.c LABELS unit DEPS tpjb_energy)
# the solver's tolerances as parameters (docs/dev/code.md rule 11)
tpjb_test(test_energy_params SOURCES test_energy_params.c LABELS unit
          DEPS tpjb_energy)
