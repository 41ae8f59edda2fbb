/* tpjb io: the writers' declarations, now src/output/output_impl.h (kept
 * for the drivers of this folder until they move). Not public. */
#include "output/output_impl.h"
