/*
 * VDRYD2: Dryden filter for the lateral gust vg, airspeed as an input (FDC's
 * VDRYD2; MIL-F-8785C's Dryden form). The block is made by DRYDEN_BLOCK
 * (dryden.h) from this axis's names, with its help: fdcrun help VDRYD2.
 */
#include "dryden.h"

DRYDEN_BLOCK(VDRYD2, VW, 2, "lateral", "vg", "y", "L_v", "sigma_v");
