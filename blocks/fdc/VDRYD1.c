/*
 * VDRYD1: Dryden filter for the lateral gust vg, constant airspeed (FDC's
 * VDRYD1; MIL-F-8785C's Dryden form). The block is made by DRYDEN_BLOCK
 * (dryden.h) from this axis's names, with its help: fdcrun help VDRYD1.
 */
#include "dryden.h"

DRYDEN_BLOCK(VDRYD1, VW, 1, "lateral", "vg", "y", "L_v", "sigma_v");
