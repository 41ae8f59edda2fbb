# Tests: ctest labels unit / verify / regress / fail / slow / long (docs/dev/code.md rule 14).
# slow and long run in the release stage of scripts/test only, not under the
# sanitizers. long marks numerical runs of minutes under ASan whose code the
# shorter tests take there too: verify_morton_loop (the loop's steps:
# verify_morton_state, cli_transient_morton_resume), cli_transient_pads (the
# elastic pads: verify_transient_pad_elastic, _dynamic, _pad_plant),
# cli_transient_thermal_rotor (the rotor's thermal run with its plots:
# cli_transient_thermal_rotor_profile, cli_transient_morton_resume),
# cli_transient_thermal_run (a bearing's segments and --resume:
# cli_transient_thermal, cli_transient_morton_bearing_resume,
# test_thermal_checkpoint).
# tpjb_test(NAME SOURCES a.c b.c LABELS unit [ARGS ...])
function(tpjb_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LABELS;ARGS;DEPS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests
                             ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE ${TPJB_WARNINGS})
  if(T_DEPS)
    target_link_libraries(${name} PRIVATE ${T_DEPS})
  else()
    target_link_libraries(${name} PRIVATE tpjb)
  endif()
  add_test(NAME ${name} COMMAND ${name} ${T_ARGS})
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT 600
                       WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endfunction()

foreach(m core lubricant film reynolds energy supply solid pivot pad system bearing dyncoef io analysis sweep)
  add_subdirectory(unit/${m})
endforeach()
add_subdirectory(unit/rotor)
add_subdirectory(unit/transient)
add_subdirectory(verify)
add_subdirectory(regress)
add_subdirectory(fail)
add_subdirectory(fuzz)
add_subdirectory(cli)
add_test(NAME cli_coeffs COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/test_coeffs_cli.sh $<TARGET_FILE:tpjb_cli>)
set_tests_properties(cli_coeffs PROPERTIES LABELS unit WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME cli_rotor COMMAND bash ${PROJECT_SOURCE_DIR}/tests/cli/test_rotor_cli.sh $<TARGET_FILE:tpjb_cli>)
set_tests_properties(cli_rotor PROPERTIES LABELS unit WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
add_test(NAME docs_standalone COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/docs/check_docs.py ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_standalone PROPERTIES LABELS unit)
# no two library files call each other (docs/dev/code.md): nm on the
# objects of this build, known cycles in tests/tools/file_cycles.allow
add_test(NAME file_cycles COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/tools/file_cycles.py
         ${PROJECT_BINARY_DIR} --quiet --allow ${PROJECT_SOURCE_DIR}/tests/tools/file_cycles.allow)
add_test(NAME file_cycles_selftest COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/tools/file_cycles.py --self-test)
set_tests_properties(file_cycles file_cycles_selftest PROPERTIES LABELS unit)
# issue 17: the Python module (run, coefficients, rotor against the CLI's
# --json; errors; ROSS arrays) and tpjb coeffs --export
if(TPJB_PYTHON)
  add_test(NAME python_module COMMAND ${Python3_EXECUTABLE}
           ${PROJECT_SOURCE_DIR}/tests/python/test_python.py $<TARGET_FILE:tpjb_cli>
           ${PROJECT_BINARY_DIR}/python ${PROJECT_SOURCE_DIR})
  set_tests_properties(python_module PROPERTIES LABELS unit WORKING_DIRECTORY
                       ${PROJECT_SOURCE_DIR} TIMEOUT 600)
endif()
# issue 17: the installed library: cmake --install into a temporary prefix,
# examples/simple_tpjb.c built with pkg-config and with find_package(tpjb)
add_test(NAME install_example COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install/test_install.sh
         ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_C_COMPILER})
set_tests_properties(install_example PROPERTIES LABELS unit TIMEOUT 600)

# Under the sanitizers, libtpjb.so carries ASan: a program not built with it
# (python3, the example built against the installed copy, the tools the
# test runs) needs the runtime first in its library list; leak checking is
# off there (CPython and the build tools keep memory to their exit).
if(TPJB_SANITIZE)
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE TPJB_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
  foreach(t install_example python_module)
    if(TEST ${t})
      set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT
                   "LD_PRELOAD=${TPJB_ASAN_RUNTIME}" "ASAN_OPTIONS=detect_leaks=0")
    endif()
  endforeach()
endif()
