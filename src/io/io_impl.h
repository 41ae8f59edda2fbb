/* tpjb io: the reader's declarations, now src/input/input_impl.h (kept
 * for the drivers of this folder until they move). Not public. */
#include "input/input_impl.h"
