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
  {                                                                                      \
    .name = "gamma", .kind = FDC_NUMBER, .rows = 1, .cols = 1, .default_value = "1.4",   \
    .unit = "", .doc = "ratio of specific heats of air"                                  \
  }
#define ISA_R_PARAM_SPEC                                                                 \
  {                                                                                      \
    .name = "R", .kind = FDC_NUMBER, .rows = 1, .cols = 1, .default_value = "287.053",   \
    .unit = "J/(kg K)", .doc = "gas constant of air"                                     \
  }
#define ISA_P0_PARAM_SPEC                                                                \
  {                                                                                      \
    .name = "p0", .kind = FDC_NUMBER, .rows = 1, .cols = 1, .default_value = "101325",   \
    .unit = "Pa", .doc = "sea-level pressure"                                            \
  }
#define ISA_RHO0_PARAM_SPEC                                                              \
  {                                                                                      \
    .name = "rho0", .kind = FDC_NUMBER, .rows = 1, .cols = 1, .default_value = "1.225",  \
    .unit = "kg/m^3", .doc = "sea-level air density"                                     \
  }
/* g0 means something different in each block that takes it (gravity at
   sea level, the unit of an acceleration), so each gives its own doc. */
#define ISA_G0_PARAM_SPEC(text)                                                          \
  {                                                                                      \
    .name = "g0", .kind = FDC_NUMBER, .rows = 1, .cols = 1, .default_value = "9.80665",  \
    .unit = "m/s^2", .doc = text                                                         \
  }

#endif
