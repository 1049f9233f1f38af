/*
 * Saturation: limits a signal to a range.
 *
 *   y = min(max(u, lower), upper)      element by element
 *
 * The limits are continuous (no events): the output just has a kink.
 *
 * Ports
 *   input  u   width any
 *   output y   width of u
 *
 * Parameters
 *   lower   scalar, or vector of the width of u: lower limit   [unit of u]
 *   upper   scalar, or vector of the width of u: upper limit, >= lower   [unit of u]
 */
#include <stddef.h>

#include "fdc/block.h"

enum { P_LOWER, P_UPPER };

enum { IN_U };

static const fdc_port_spec inputs[] = {
    [IN_U] = {.name = "u",
              .width = FDC_WIDTH_ANY,
              .direct = 1,
              .doc = "the signal to limit"},
};

enum { OUT_Y };

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y",
               .width = FDC_SAME_AS_INPUT(0),
               .doc = "u clipped to [lower, upper]"},
};

static const fdc_param_spec params[] = {
    [P_LOWER] = {.name = "lower",
                 .kind = FDC_NUMBER,
                 .rows = 1,
                 .cols = FDC_ANY_SIZE,
                 .unit = "",
                 .doc = "lower limit"},
    [P_UPPER] = {.name = "upper",
                 .kind = FDC_NUMBER,
                 .rows = 1,
                 .cols = FDC_ANY_SIZE,
                 .unit = "",
                 .doc = "upper limit"},
};

/* Element k of a limit that is a scalar or a vector of the input width. */
static double limit(const fdc_value *v, int k) { return v->v[v->count == 1 ? 0 : k]; }

static int init(fdc_block *b, double *x0) {
  (void)x0;
  const fdc_value *lo = &b->p[P_LOWER], *hi = &b->p[P_UPPER];
  int n = b->in_width[IN_U];
  if (lo->count != 1 && lo->count != n)
    return fdc_block_fail(b,
                          "lower has %d values but input u has width %d; give a scalar "
                          "or one per element",
                          lo->count, n);
  if (hi->count != 1 && hi->count != n)
    return fdc_block_fail(b,
                          "upper has %d values but input u has width %d; give a scalar "
                          "or one per element",
                          hi->count, n);
  for (int k = 0; k < n; k++)
    if (limit(lo, k) > limit(hi, k))
      return fdc_block_fail(b, "element %d: lower %g is above upper %g", k + 1,
                            limit(lo, k), limit(hi, k));
  return 0;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const fdc_value *lo = &b->p[P_LOWER], *hi = &b->p[P_UPPER];
  for (int k = 0; k < b->out_width[OUT_Y]; k++) {
    double u = b->u[IN_U][k];
    double l = limit(lo, k), h = limit(hi, k);
    b->y[OUT_Y][k] = u < l ? l : u > h ? h : u;
  }
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Saturation = {
    .name = "Saturation",
    .summary = "limits a signal to [lower, upper]",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .init = init,
    .output = output,
};
