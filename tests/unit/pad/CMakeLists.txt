tpjb_test(test_pad SOURCES test_pad.c LABELS unit DEPS tpjb_pad)
tpjb_test(test_alloc SOURCES test_alloc.c LABELS unit DEPS tpjb_pad)
tpjb_test(test_pad_flow_response SOURCES test_pad_flow_response.c LABELS unit DEPS tpjb_pad)
