# tpjb_cli_test(NAME SCRIPT LABELS l... [TIMEOUT s] [ARGS a...] [IN_TESTS_DIR]):
# the script (bash for .sh, python3 for .py) of this directory run on the
# program, then ARGS; in the project's root (IN_TESTS_DIR: this directory)
function(tpjb_cli_test name script)
  cmake_parse_arguments(T "IN_TESTS_DIR" "TIMEOUT" "LABELS;ARGS" ${ARGN})
  if(script MATCHES "\\.py$")
    set(interpreter python3)
  else()
    set(interpreter bash)
  endif()
  add_test(NAME ${name} COMMAND ${interpreter} ${CMAKE_CURRENT_SOURCE_DIR}/${script}
                                $<TARGET_FILE:tpjb_cli> ${T_ARGS})
  set(dir ${PROJECT_SOURCE_DIR})
  if(T_IN_TESTS_DIR)
    set(dir ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" WORKING_DIRECTORY ${dir})
  if(T_TIMEOUT)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT})
  endif()
endfunction()

tpjb_cli_test(cli test_cli.sh LABELS unit)
tpjb_cli_test(cli_post test_post_cli.sh LABELS unit TIMEOUT 900)
tpjb_cli_test(cli_post_more test_post_more_cli.sh LABELS unit TIMEOUT 900)
tpjb_cli_test(cli_equilibrium test_equilibrium_cli.sh LABELS verify)
tpjb_cli_test(cli_warnings test_warnings_cli.sh LABELS unit TIMEOUT 600)
tpjb_cli_test(cli_files test_files_cli.sh LABELS unit TIMEOUT 600)
tpjb_cli_test(cli_input test_input_cli.sh LABELS unit)
tpjb_cli_test(cli_jfo test_jfo_cli.sh LABELS verify TIMEOUT 600)
tpjb_cli_test(cli_jfo_warn test_jfo_warn_cli.sh LABELS verify TIMEOUT 600)
# issue 14: tpjb transient (SIGKILL/SIGINT and resume, h5 against the
# summary, the orbit's DFT, the free decay against tpjb stability)
if(HDF5_FOUND)
  add_executable(transient_h5_dump transient_h5_dump.c)
  target_link_libraries(transient_h5_dump PRIVATE PkgConfig::HDF5)
  target_compile_options(transient_h5_dump PRIVATE ${TPJB_WARNINGS})
  set(h5 $<TARGET_FILE:transient_h5_dump>)
  tpjb_cli_test(cli_transient test_transient_cli.py LABELS verify TIMEOUT 600 ARGS ${h5})
  tpjb_cli_test(cli_transient_jfo test_transient_jfo_cli.py LABELS verify TIMEOUT 600 ARGS ${h5})
  # a rotor case: the orbits against tpjb rotor's unbalance response, resume
  tpjb_cli_test(cli_transient_rotor test_transient_rotor_cli.py LABELS verify TIMEOUT 600
                ARGS ${h5})
  # operating.supply.plant in tpjb transient (docs/theory/supply.md §6)
  tpjb_cli_test(cli_transient_plant test_transient_plant_cli.py LABELS verify TIMEOUT 600
                ARGS ${h5} IN_TESTS_DIR)
  # transient.pad_elasticity: the TEHD pads' deformation (transient.md T18)
  tpjb_cli_test(cli_transient_pads test_transient_pads_cli.py LABELS verify long TIMEOUT 600
                ARGS ${h5} IN_TESTS_DIR)
  # transient.thermal: a THD bearing from cold to its static solution
  tpjb_cli_test(cli_transient_thermal test_transient_thermal_cli.py LABELS verify TIMEOUT 600
                ARGS ${h5})
  # transient.thermal on a rotor case: rotor-paper000-w1-tehd, 3 s
  tpjb_cli_test(cli_transient_thermal_rotor test_transient_thermal_rotor_cli.py LABELS verify long
                TIMEOUT 600 ARGS ${h5})
  # transient.thermal on a rotor case: a speed profile, segments, --resume, --plots
  tpjb_cli_test(cli_transient_thermal_rotor_profile test_transient_thermal_rotor_profile_cli.py
                LABELS verify TIMEOUT 900 ARGS ${h5} IN_TESTS_DIR)
  # transient.thermal: speed profiles, segments, checkpoint and --resume
  tpjb_cli_test(cli_transient_thermal_run test_transient_thermal_run_cli.py LABELS verify long
                TIMEOUT 900 ARGS ${h5} IN_TESTS_DIR)
  tpjb_cli_test(cli_transient_thermal_tehd_profile test_transient_thermal_run_cli.py
                LABELS verify slow TIMEOUT 900 ARGS ${h5} tehd-profile IN_TESTS_DIR)
  # transient.thermal.sump: the oil tank as the supply temperature
  tpjb_cli_test(cli_transient_sump test_transient_sump_cli.py LABELS verify TIMEOUT 600
                ARGS ${h5} IN_TESTS_DIR)
  # transient.thermal.rotating_journal: the journal's hot spot
  tpjb_cli_test(cli_transient_morton test_transient_morton_cli.py LABELS verify TIMEOUT 600
                ARGS ${h5})
  # the rotor case's Morton loop in time: segments, checkpoint and --resume
  tpjb_cli_test(cli_transient_morton_resume test_transient_morton_resume_cli.py LABELS verify
                TIMEOUT 900 ARGS ${h5})
  # a bearing case's rotating journal in segments: each segment's first window
  # from the last one's state (the checkpoint's morton record), --resume
  tpjb_cli_test(cli_transient_morton_bearing_resume test_transient_morton_bearing_resume_cli.py
                LABELS verify TIMEOUT 600 ARGS ${h5})
  # the rotating journal along a speed profile: a constant profile bit for
  # bit, 6000 -> 8000 rpm held against the frequency domain and 8000 rpm
  tpjb_cli_test(cli_transient_morton_profile test_transient_morton_profile_cli.py
                LABELS verify slow TIMEOUT 900 ARGS ${h5})
  # the same on rotor-paper000-w1-tehd: the loop along a profile, the verdict
  # over the last plateau
  tpjb_cli_test(cli_transient_morton_profile_rotor test_transient_morton_profile_cli.py
                LABELS verify slow TIMEOUT 1200 ARGS ${h5} rotor)
endif()
tpjb_cli_test(cli_level1 test_level1_cli.sh LABELS unit)
tpjb_cli_test(cli_envelope test_envelope_cli.sh LABELS unit TIMEOUT 600)
# plugins: HDF5, PLplot, MPI loaded only when needed; a missing one is a
# clear error (docs/dev/plugins.md)
if(HDF5_FOUND AND PLPLOT_FOUND AND MPI_C_FOUND)
  tpjb_cli_test(cli_plugins test_plugins_cli.sh LABELS unit TIMEOUT 600
                ARGS ${TPJB_PLUGIN_BUILD_DIR})
endif()
# LAPACKE, CHOLMOD, SUNDIALS, UDUNITS-2 and libgomp opened on first use; a
# missing one is exit 1 naming it (docs/dev/plugins.md)
tpjb_cli_test(cli_lazy test_lazy_cli.sh LABELS unit TIMEOUT 600)
tpjb_cli_test(cli_morton test_morton_cli.sh LABELS unit TIMEOUT 600)
