# tests for unit/analysis: the command sequences and documents
tpjb_test(test_documents SOURCES test_documents.c LABELS unit)
target_link_libraries(test_documents PRIVATE PkgConfig::JANSSON)
# the stability driver: defaults, eigenvalues = tpjb stability --json
tpjb_test(test_stability_driver SOURCES test_stability_driver.c LABELS unit
          ARGS $<TARGET_FILE:tpjb_cli>)
target_link_libraries(test_stability_driver PRIVATE PkgConfig::JANSSON)
# the rotor on tabulated bearing coefficients (unbalance sweep)
tpjb_test(test_rotor_tabulated SOURCES test_rotor_tabulated.c LABELS unit)
# what run writes, in order; the exit code map
tpjb_test(test_pipeline SOURCES test_pipeline.c LABELS unit)
# report units (peak-to-peak um and mil) and the API 684 unbalance amount
tpjb_test(test_api684 SOURCES test_api684.c LABELS unit)
target_link_libraries(test_api684 PRIVATE PkgConfig::JANSSON)
# tpjb stability in one call: steps in order, the folder hook, the files
tpjb_test(test_stability_run SOURCES test_stability_run.c LABELS unit)
# the Morton verdict along a speed profile (morton.md M12): the last third
# at one speed, else the last plateau, else undecided
tpjb_test(test_morton_verdict_profile SOURCES test_morton_verdict_profile.c LABELS unit)
