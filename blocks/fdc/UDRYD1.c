/*
 * UDRYD1: Dryden filter for the longitudinal gust ug, constant airspeed (FDC's
 * UDRYD1; MIL-F-8785C's Dryden form). The block is made by DRYDEN_BLOCK
 * (dryden.h) from this axis's names, with its help: fdcrun help UDRYD1.
 */
#include "dryden.h"

DRYDEN_BLOCK(UDRYD1, U, 1, "longitudinal", "ug", "x", "L_u", "sigma_u");
