/*
 * UnitDelay: the input of the previous sample hit.
 *
 *   y_k = z_k,   z_(k+1) = u_k,   z_0 = x0,   at t_k = offset + k Ts
 *
 * so y_k = u_(k-1) (and x0 at the first hit), held between hits. The
 * output depends on the state only: the input has no direct feedthrough,
 * and a UnitDelay breaks an algebraic loop.
 *
 * Ports
 *   input  u   width any
 *   output y   width of u
 *
 * Parameters
 *   Ts       sample period, > 0                                  [s]
 *   offset   time of the first hit, >= 0 (default 0)             [s]
 *   x0       initial output: one value for every element, or as
 *            many values as u has elements (default 0)
 */
#include <stddef.h>

#include "fdc/block.h"
#include "sample.h"

enum { IN_U };
enum { OUT_Y };
enum { P_TS, P_OFFSET, P_X0 };

static const fdc_port_spec inputs[] = {
    [IN_U] = {.name = "u",
              .width = FDC_WIDTH_ANY,
              .direct = 0,
              .doc = "the signal delayed"},
};

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y",
               .width = FDC_SAME_AS_INPUT(IN_U),
               .doc = "u at the previous hit"},
};

static const fdc_param_spec params[] = {
    [P_TS] = SAMPLE_TS_PARAM_SPEC,
    [P_OFFSET] = SAMPLE_OFFSET_PARAM_SPEC,
    [P_X0] = {.name = "x0",
              .kind = FDC_NUMBER,
              .rows = 1,
              .cols = FDC_ANY_SIZE,
              .default_value = "0",
              .unit = "",
              .doc = "initial output, one value or one per element of u"},
};

static int setup(fdc_block *b) {
  /* One sampled state per element of u, however wide it turns out. */
  b->nz = FDC_SAME_AS_INPUT(IN_U);
  return sample_time_read(b, P_TS, P_OFFSET);
}

static int init(fdc_block *b, double *x0) {
  (void)x0;
  const fdc_value *v = &b->p[P_X0];
  if (v->count != 1 && v->count != b->nz)
    return fdc_block_fail(b, "x0 has %d values but u has %d elements; give 1 or %d",
                          v->count, b->nz, b->nz);
  for (int i = 0; i < b->nz; i++)
    b->z[i] = v->v[v->count == 1 ? 0 : i];
  return 0;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  double *y = b->y[OUT_Y];
  for (int i = 0; i < b->nz; i++)
    y[i] = b->z[i];
  return FDC_BLOCK_OK;
}

static fdc_block_status update(fdc_block *b, double t) {
  (void)t;
  const double *u = b->u[IN_U];
  for (int i = 0; i < b->nz; i++)
    b->z[i] = u[i];
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_UnitDelay = {
    .name = "UnitDelay",
    .summary = "y_k = u_(k-1): the input one sample period ago",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .flags = FDC_MAY_SAMPLE,
    .setup = setup,
    .init = init,
    .output = output,
    .update = update,
};
