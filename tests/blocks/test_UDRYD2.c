/* UDRYD2: the Dryden filter against its transfer function (dryden_support.h):
   the staircase, the variance and spectrum, the refusals. */
#include "dryden_support.h"

DRYDEN_TEST_PROGRAM(UDRYD2, 1, 1)
