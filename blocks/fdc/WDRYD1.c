/*
 * WDRYD1: Dryden filter for the vertical gust wg, constant airspeed (FDC's
 * WDRYD1; MIL-F-8785C's Dryden form). The block is made by DRYDEN_BLOCK
 * (dryden.h) from this axis's names, with its help: fdcrun help WDRYD1.
 */
#include "dryden.h"

DRYDEN_BLOCK(WDRYD1, VW, 1, "vertical", "wg", "z", "L_w", "sigma_w");
