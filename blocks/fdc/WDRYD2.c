/*
 * WDRYD2: Dryden filter for the vertical gust wg, airspeed as an input (FDC's
 * WDRYD2; MIL-F-8785C's Dryden form). The block is made by DRYDEN_BLOCK
 * (dryden.h) from this axis's names, with its help: fdcrun help WDRYD2.
 */
#include "dryden.h"

DRYDEN_BLOCK(WDRYD2, VW, 2, "vertical", "wg", "z", "L_w", "sigma_w");
