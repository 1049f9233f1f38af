/*
 * isa.h: the ISA and Earth constants that more than one block takes as a
 * parameter, declared once with their defaults, units and docs, so that
 * Atmosph, the air-data blocks, Power, Accel and Flpath cannot come to
 * disagree about the same air or the same g.
 *
 *   gamma  1.4       ratio of specific heats of air   [-]
 *   R      287.053   gas constant of air              [J/(kg K)]
 *   p0     101325    ISA sea-level pressure           [Pa]
 *   rho0   1.225     ISA sea-level air density        [kg/m^3]
 *   g0     9.80665   standard gravity                 [m/s^2]
 *
 * A block's leading comment (its `fdcrun help` text) repeats the default
 * it shows; change one here and change those with it.
 */
#ifndef FDC_BLOCKS_ISA_H
#define FDC_BLOCKS_ISA_H

#include "fdc/block.h"

/* The parameters' entries in a block's fdc_param_spec table. */
#define ISA_GAMMA_PARAM_SPEC                                                             \
  { "gamma", FDC_NUMBER, 1, 1, "1.4", "", "ratio of specific heats of air" }
#define ISA_R_PARAM_SPEC                                                                 \
  { "R", FDC_NUMBER, 1, 1, "287.053", "J/(kg K)", "gas constant of air" }
#define ISA_P0_PARAM_SPEC                                                                \
  { "p0", FDC_NUMBER, 1, 1, "101325", "Pa", "sea-level pressure" }
#define ISA_RHO0_PARAM_SPEC                                                              \
  { "rho0", FDC_NUMBER, 1, 1, "1.225", "kg/m^3", "sea-level air density" }
/* g0 means something different in each block that takes it (gravity at
   sea level, the unit of an acceleration), so each gives its own doc. */
#define ISA_G0_PARAM_SPEC(doc)                                                           \
  { "g0", FDC_NUMBER, 1, 1, "9.80665", "m/s^2", doc }

#endif
