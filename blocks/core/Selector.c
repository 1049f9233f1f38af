/*
 * Selector: picks elements of a vector, in any order, repeats allowed.
 *
 *   y[k] = u[indices[k]]     (indices count from 1, as in FDC and MATLAB)
 *
 * Ports
 *   input  u   width any (at least the largest index)
 *   output y   width = number of indices
 *
 * Parameters
 *   indices   vector of integers >= 1   [-]
 */
#include <stddef.h>

#include "fdc/block.h"

enum { P_INDICES };

enum { IN_U };

static const fdc_port_spec inputs[] = {
    [IN_U] = {.name = "u",
              .width = FDC_WIDTH_ANY,
              .direct = 1,
              .doc = "the vector to pick from"},
};

enum { OUT_Y };

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y", .width = 0, .doc = "the picked elements"},
};

static const fdc_param_spec params[] = {
    [P_INDICES] = {.name = "indices",
                   .kind = FDC_NUMBER,
                   .rows = 1,
                   .cols = FDC_ANY_SIZE,
                   .unit = "",
                   .doc = "1-based element numbers"},
};

static int setup(fdc_block *b) {
  const fdc_value *ix = &b->p[P_INDICES];
  for (int k = 0; k < ix->count; k++)
    if (ix->v[k] < 1 || ix->v[k] > 1e9 || ix->v[k] != (int)ix->v[k])
      return fdc_block_fail(b, "indices[%d] is %g; an index is an integer from 1 up",
                            k + 1, ix->v[k]);
  b->out_width[OUT_Y] = ix->count;
  return 0;
}

static int init(fdc_block *b, double *x0) {
  (void)x0;
  const fdc_value *ix = &b->p[P_INDICES];
  for (int k = 0; k < ix->count; k++)
    if ((int)ix->v[k] > b->in_width[IN_U])
      return fdc_block_fail(b, "indices[%d] is %d but input u has only %d elements",
                            k + 1, (int)ix->v[k], b->in_width[IN_U]);
  return 0;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const fdc_value *ix = &b->p[P_INDICES];
  for (int k = 0; k < ix->count; k++)
    b->y[OUT_Y][k] = b->u[IN_U][(int)ix->v[k] - 1];
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Selector = {
    .name = "Selector",
    .summary = "picks elements of a vector by 1-based index",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .init = init,
    .output = output,
};
