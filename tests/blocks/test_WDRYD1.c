/* WDRYD1: the Dryden filter against its transfer function (dryden_support.h):
   the staircase, the variance and spectrum, the refusals. */
#include "dryden_support.h"

DRYDEN_TEST_PROGRAM(WDRYD1, 2, 0)
