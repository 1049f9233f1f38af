/*
 * UDRYD2: Dryden filter for the longitudinal gust ug, airspeed as an input (FDC's
 * UDRYD2; MIL-F-8785C's Dryden form). The block is made by DRYDEN_BLOCK
 * (dryden.h) from this axis's names, with its help: fdcrun help UDRYD2.
 */
#include "dryden.h"

DRYDEN_BLOCK(UDRYD2, U, 2, "longitudinal", "ug", "x", "L_u", "sigma_u");
