# tests for unit/sweep: the runner against tpjb sweep
tpjb_test(test_sweep_run SOURCES test_sweep_run.c LABELS unit
          ARGS $<TARGET_FILE:tpjb_cli>)
