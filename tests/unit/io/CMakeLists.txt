# tests for unit/io: units, case reader, layouts, built-in cases
tpjb_test(test_units SOURCES test_units.c LABELS unit)
tpjb_test(test_case_read SOURCES test_case_read.c LABELS unit)
tpjb_test(test_layout SOURCES test_layout.c LABELS unit)
tpjb_test(test_builtin SOURCES test_builtin.c LABELS unit)
tpjb_test(test_post SOURCES test_post.c LABELS unit)
if(HDF5_FOUND)
  target_compile_definitions(test_post PRIVATE TPJB_HAVE_HDF5=1)
endif()
