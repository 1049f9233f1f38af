/*
 * ZeroOrderHold: samples its input every Ts seconds and holds it.
 *
 *   y(t) = u(t_k)   for t_k <= t < t_(k+1),   t_k = offset + k Ts
 *
 * At a hit t_k the output is already the new sample (an output row at t_k
 * shows u(t_k)). Before the first hit (offset > start) the output is the
 * input at the start. The input feeds the output directly.
 *
 * Ports
 *   input  u   width any
 *   output y   width of u
 *
 * Parameters
 *   Ts       sample period, > 0                      [s]
 *   offset   time of the first hit, >= 0 (default 0) [s]
 */
#include <stddef.h>

#include "fdc/block.h"
#include "sample.h"

enum { IN_U };
enum { OUT_Y };
enum { P_TS, P_OFFSET };

static const fdc_port_spec inputs[] = {
    [IN_U] = {.name = "u",
              .width = FDC_WIDTH_ANY,
              .direct = 1,
              .doc = "the signal sampled"},
};

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y", .width = FDC_SAME_AS_INPUT(IN_U), .doc = "the last sample"},
};

static const fdc_param_spec params[] = {
    [P_TS] = SAMPLE_TS_PARAM_SPEC,
    [P_OFFSET] = SAMPLE_OFFSET_PARAM_SPEC,
};

static int setup(fdc_block *b) { return sample_time_read(b, P_TS, P_OFFSET); }

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double *u = b->u[IN_U];
  double *y = b->y[OUT_Y];
  for (int i = 0; i < b->out_width[OUT_Y]; i++)
    y[i] = u[i];
  return FDC_BLOCK_OK;
}

/* The sample is the output itself: nothing to keep. */
static fdc_block_status update(fdc_block *b, double t) {
  (void)b, (void)t;
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_ZeroOrderHold = {
    .name = "ZeroOrderHold",
    .summary = "samples u every Ts seconds and holds it",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .flags = FDC_MAY_SAMPLE,
    .setup = setup,
    .output = output,
    .update = update,
};
