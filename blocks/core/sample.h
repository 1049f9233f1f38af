/*
 * sample.h: the sample time of a sampled block, its parameters Ts and
 * offset (hits at offset + k Ts, k = 0, 1, ...).
 */
#ifndef FDC_BLOCKS_SAMPLE_H
#define FDC_BLOCKS_SAMPLE_H

#include <math.h>

#include "fdc/block.h"

/* The parameters' entries in a block's fdc_param_spec table. */
#define SAMPLE_TS_PARAM_SPEC                                                             \
  {                                                                                      \
    .name = "Ts", .kind = FDC_NUMBER, .rows = 1, .cols = 1, .unit = "s",                 \
    .doc = "sample period, > 0"                                                          \
  }
#define SAMPLE_OFFSET_PARAM_SPEC                                                         \
  {                                                                                      \
    .name = "offset", .kind = FDC_NUMBER, .rows = 1, .cols = 1, .default_value = "0",    \
    .unit = "s", .doc = "time of the first hit, >= 0"                                    \
  }

/* Sets the block's sample period and offset from its parameters ts and
   offset: 0, or -1 with the message set. */
static inline int sample_time_read(fdc_block *b, int ts, int offset) {
  const fdc_value *pv = &b->p[ts], *ov = &b->p[offset];
  double period = pv->v[0];
  double first = ov->v[0];
  if (!(period > 0) || !isfinite(period))
    return fdc_block_fail(b, "parameter 'Ts' is %g; the sample period must be positive",
                          period);
  if (!(first >= 0) || !isfinite(first))
    return fdc_block_fail(b, "parameter 'offset' is %g; the offset must be 0 or more",
                          first);
  b->sample_period = period;
  b->sample_offset = first;
  return 0;
}

#endif
