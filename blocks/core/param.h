/*
 * param.h: the check of a scalar parameter's lower bound, one wording for
 * every block that refuses a nonpositive width, g0, gas constant, ...
 */
#ifndef FDC_BLOCKS_PARAM_H
#define FDC_BLOCKS_PARAM_H

#include "fdc/block.h"

/*
 * Refuses the block unless its scalar parameter k is greater than lo (NaN
 * is not): 0, or -1 with the message set, naming the parameter as its
 * spec does, e.g. "parameter 'g0' is 0; g0 must be positive" (lo = 0) or
 * "parameter 'gamma' is 1; gamma must be greater than 1".
 */
static inline int param_require_above(fdc_block *b, int k, double lo) {
  const char *name = b->type->params[k].name;
  double v = b->p[k].v[0];
  if (v > lo) return 0;
  if (lo == 0)
    return fdc_block_fail(b, "parameter '%s' is %g; %s must be positive", name, v, name);
  return fdc_block_fail(b, "parameter '%s' is %g; %s must be greater than %g", name, v,
                        name, lo);
}

#endif
