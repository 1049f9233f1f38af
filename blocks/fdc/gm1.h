/*
 * gm1.h: FDC's GM1, the aircraft's geometry and mass, as every block that
 * needs it declares and checks it.
 *
 *   GM1 = [cbar b S Ix Iy Iz Jxy Jxz Jyz m]
 *          m  m  m^2 ---- kg m^2 ----  kg
 */
#ifndef FDC_BLOCKS_GM1_H
#define FDC_BLOCKS_GM1_H

#include "fdc/block.h"

enum {
  GM1_CBAR,
  GM1_B,
  GM1_S,
  GM1_IX,
  GM1_IY,
  GM1_IZ,
  GM1_JXY,
  GM1_JXZ,
  GM1_JYZ,
  GM1_M,
  GM1_SIZE
};

/* The parameter's entry in a block's fdc_param_spec table. */
#define GM1_PARAM_SPEC                                                                   \
  {                                                                                      \
    .name = "GM1", .kind = FDC_NUMBER, .rows = 1, .cols = GM1_SIZE,                      \
    .unit = "m, m, m^2, kg m^2 (x6), kg",                                                \
    .doc = "geometry and mass: cbar b S Ix Iy Iz Jxy Jxz Jyz m"                          \
  }

/* Refuses the block unless element k of its GM1 (parameter `param`) is
   positive: 0, or -1 with the message set. */
static inline int gm1_require_positive(fdc_block *b, int param, int k) {
  static const char *const what[GM1_SIZE] = {"the mean chord cbar",
                                             "the wing span b",
                                             "the wing area S",
                                             "Ix",
                                             "Iy",
                                             "Iz",
                                             "Jxy",
                                             "Jxz",
                                             "Jyz",
                                             "the mass m"};
  double v = b->p[param].v[k];
  if (v > 0) return 0;
  return fdc_block_fail(b, "GM1: %s (element %d) must be positive, got %g", what[k],
                        k + 1, v);
}

#endif
