/*
 * Product: elementwise product of two signals.
 *
 *   y[k] = u1[k] * u2[k]     (u1, u2 of equal width)
 *   y[k] = u1[k] * u2[0]     (u2 of width 1: scales every element of u1)
 *
 * The output takes the width of u1, so a scalar factor that scales a
 * vector goes on u2.
 *
 * Ports
 *   input  u1   width any
 *   input  u2   width of u1, or 1
 *   output y    width of u1
 *
 * Parameters
 *   none
 */
#include <stddef.h>

#include "fdc/block.h"

enum { IN_U1, IN_U2 };

static const fdc_port_spec inputs[] = {
    [IN_U1] = {.name = "u1", .width = FDC_WIDTH_ANY, .direct = 1, .doc = "first factor"},
    [IN_U2] = {.name = "u2",
               .width = FDC_WIDTH_ANY,
               .direct = 1,
               .doc = "second factor, same width as u1 or scalar"},
};

enum { OUT_Y };

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y",
               .width = FDC_SAME_AS_INPUT(0),
               .doc = "u1 times u2, element by element"},
};

static int init(fdc_block *b, double *x0) {
  (void)x0;
  int w1 = b->in_width[IN_U1], w2 = b->in_width[IN_U2];
  if (w2 == w1 || w2 == 1) return 0;
  if (w1 == 1)
    return fdc_block_fail(b,
                          "u1 is a scalar but u2 has width %d; put the scalar factor "
                          "on u2 (the output takes the width of u1)",
                          w2);
  return fdc_block_fail(b,
                        "u1 has width %d but u2 has width %d; they must match, or u2 "
                        "must be a scalar",
                        w1, w2);
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double *u1 = b->u[IN_U1], *u2 = b->u[IN_U2];
  int scalar = b->in_width[IN_U2] == 1;
  for (int k = 0; k < b->out_width[OUT_Y]; k++)
    b->y[OUT_Y][k] = u1[k] * u2[scalar ? 0 : k];
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Product = {
    .name = "Product",
    .summary = "elementwise product of two signals (u2 may be a scalar)",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .init = init,
    .output = output,
};
