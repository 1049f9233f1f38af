/*
 * xfix: holds chosen states fixed by zeroing their time derivatives (FDC's
 * FIXSTATE, used to fly the model with, say, the altitude or the heading
 * frozen).
 *
 *   xdot_new(i) = xdot(i) * xfix(i)
 *
 * written as a choice: xdot(i) where xfix(i) = 1 and exactly 0 where
 * xfix(i) = 0 (not -0 for a negative rate, nor NaN for a rate that is not
 * finite).
 *
 * xfix(i) = 1 lets state i move, xfix(i) = 0 freezes it at its initial value.
 * Generic: any width, the length of xfix must match it. With every state
 * free the output is the input, and the runtime passes it on without
 * calling the block.
 *
 * Ports
 *   input  xdot  any   state derivative
 *   output xdot  same  state derivative with the fixed states' rates zeroed
 *
 * Parameters
 *   xfix   vector of 0s and 1s, one per element of xdot [-], required
 *          (no default: its length is the state count, which only the
 *          diagram knows; lib/beaver_level2.xml gives the Beaver's 12)
 */
#include <stddef.h>

#include "fdc/block.h"

enum { P_XFIX };

enum { IN_XDOT };

static const fdc_port_spec inputs[] = {
    [IN_XDOT] = {.name = "xdot",
                 .width = FDC_WIDTH_ANY,
                 .direct = 1,
                 .doc = "state derivative"},
};

enum { OUT_XDOT };

static const fdc_port_spec outputs[] = {
    [OUT_XDOT] = {.name = "xdot",
                  .width = FDC_SAME_AS_INPUT(0),
                  .doc = "state derivative, fixed states zeroed"},
};

static const fdc_param_spec params[] = {
    [P_XFIX] = {.name = "xfix",
                .kind = FDC_NUMBER,
                .rows = 1,
                .cols = FDC_ANY_SIZE,
                .unit = "-",
                .doc = "1 = state free, 0 = state fixed, one per element of xdot"},
};

static int setup(fdc_block *b) {
  const fdc_value *f = &b->p[P_XFIX];
  for (int i = 0; i < f->count; i++)
    if (f->v[i] != 0.0 && f->v[i] != 1.0)
      return fdc_block_fail(b, "xfix: element %d must be 0 (fixed) or 1 (free), got %g",
                            i + 1, f->v[i]);
  return 0;
}

static int init(fdc_block *b, double *x0) {
  (void)x0;
  if (b->p[P_XFIX].count != b->in_width[IN_XDOT])
    return fdc_block_fail(b, "xfix has %d elements but input 'xdot' has width %d",
                          b->p[P_XFIX].count, b->in_width[IN_XDOT]);
  int fixed = 0;
  for (int i = 0; i < b->p[P_XFIX].count; i++)
    fixed += b->p[P_XFIX].v[i] == 0.0;
  b->output_is_input = fixed == 0;
  return 0;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double *f = b->p[P_XFIX].v, *xdot = b->u[IN_XDOT];
  double *y = b->y[OUT_XDOT];
  for (int i = 0, n = b->in_width[IN_XDOT]; i < n; i++)
    y[i] = f[i] != 0.0 ? xdot[i] : 0.0;
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_xfix = {
    .name = "xfix",
    .summary = "zeroes the derivatives of fixed states: xdot .* xfix (FDC's FIXSTATE)",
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
