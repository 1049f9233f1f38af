/*
 * Lookup1D: a one-dimensional table, linearly interpolated.
 *
 *   y[k] = f(u[k]),   f through the points (x[i], y[i]), linear between them
 *
 * Outside [x first, x last] the table is held at its end value
 * (extrapolate "clip") or continued along its end segment ("linear").
 * Every element of u is looked up in the same table. Lookup is its n-D
 * form (up to 4 axes, several tables over one grid).
 *
 * Ports
 *   input  u   width any
 *   output y   width of u
 *
 * Parameters
 *   x             vector of at least 2 breakpoints, strictly increasing   [unit of u]
 *   y             vector of table values, one per breakpoint   [unit of y]
 *   extrapolate   "clip" (default) or "linear"
 */
#include <string.h>

#include "fdc/block.h"
#include "interval.h"

enum { P_X, P_Y, P_EXTRAPOLATE };

enum { IN_U };

static const fdc_port_spec inputs[] = {
    [IN_U] = {.name = "u",
              .width = FDC_WIDTH_ANY,
              .direct = 1,
              .doc = "the values to look up"},
};

enum { OUT_Y };

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y",
               .width = FDC_SAME_AS_INPUT(0),
               .doc = "the interpolated table values"},
};

static const fdc_param_spec params[] = {
    [P_X] = {.name = "x",
             .kind = FDC_NUMBER,
             .rows = 1,
             .cols = FDC_ANY_SIZE,
             .unit = "",
             .doc = "breakpoints, strictly increasing"},
    [P_Y] = {.name = "y",
             .kind = FDC_NUMBER,
             .rows = 1,
             .cols = FDC_ANY_SIZE,
             .unit = "",
             .doc = "table values at the breakpoints"},
    [P_EXTRAPOLATE] = {.name = "extrapolate",
                       .kind = FDC_TEXT,
                       .rows = 1,
                       .cols = 1,
                       .default_value = "clip",
                       .unit = "",
                       .doc = "\"clip\" or \"linear\" outside the table"},
};

static int setup(fdc_block *b) {
  const fdc_value *x = &b->p[P_X], *y = &b->p[P_Y];
  const char *mode = b->p[P_EXTRAPOLATE].text;
  if (x->count < 2)
    return fdc_block_fail(b, "x has %d breakpoint; a table needs at least 2", x->count);
  if (y->count != x->count)
    return fdc_block_fail(b, "x has %d breakpoints but y has %d values; they must match",
                          x->count, y->count);
  for (int i = 1; i < x->count; i++)
    if (!(x->v[i] > x->v[i - 1]))
      return fdc_block_fail(
          b, "x must be strictly increasing: x[%d] = %g follows x[%d] = %g", i + 1,
          x->v[i], i, x->v[i - 1]);
  if (strcmp(mode, "clip") != 0 && strcmp(mode, "linear") != 0)
    return fdc_block_fail(b, "extrapolate is \"%s\"; use \"clip\" or \"linear\"", mode);
  return 0;
}

static double lookup(const double *x, const double *y, int n, int linear, double u) {
  if (!linear) {
    if (u <= x[0]) return y[0];
    if (u >= x[n - 1]) return y[n - 1];
  }
  /* The end intervals extend outward, which is the "linear" extrapolation. */
  int lo = interval_find(x, 1, n, u), hi = lo + 1;
  return y[lo] + (y[hi] - y[lo]) * (u - x[lo]) / (x[hi] - x[lo]);
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const fdc_value *x = &b->p[P_X], *y = &b->p[P_Y];
  int linear = b->p[P_EXTRAPOLATE].text[0] == 'l';
  for (int k = 0; k < b->out_width[OUT_Y]; k++)
    b->y[OUT_Y][k] = lookup(x->v, y->v, x->count, linear, b->u[IN_U][k]);
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Lookup1D = {
    .name = "Lookup1D",
    .summary = "1-D table lookup with linear interpolation",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
};
