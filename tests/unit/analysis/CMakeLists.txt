# tests for unit/analysis: the command sequences and documents
tpjb_test(test_documents SOURCES test_documents.c LABELS unit)
target_link_libraries(test_documents PRIVATE PkgConfig::JANSSON)
