/*
 * Mux: joins signals into one vector.
 *
 *   y = [u1; u2; ...; uN]
 *
 * Ports
 *   inputs u1 .. uN   widths from the widths parameter
 *   output y          width = sum of widths
 *
 * Parameters
 *   widths   vector of N integers >= 1, the width of each input (default "1 1")
 */
#include <string.h>

#include "fdc/block.h"
#include "widths.h"

enum { P_WIDTHS };

enum { IN_U };

static const fdc_port_spec inputs[] = {
    [IN_U] = {.name = "u",
              .width = FDC_WIDTH_ANY,
              .direct = 1,
              .doc = "a part of the output, in order"},
};

enum { OUT_Y };

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y", .width = 0, .doc = "the inputs one after the other"},
};

static const fdc_param_spec params[] = {
    [P_WIDTHS] = {.name = "widths",
                  .kind = FDC_NUMBER,
                  .rows = 1,
                  .cols = FDC_ANY_SIZE,
                  .default_value = "1 1",
                  .unit = "",
                  .doc = "width of each input"},
};

static int setup(fdc_block *b) {
  const fdc_value *w = &b->p[P_WIDTHS];
  int total = widths_read(b, w, b->in_width, "inputs");
  if (total < 0) return -1;
  b->nin = w->count;
  b->out_width[OUT_Y] = total;
  return 0;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  double *y = b->y[OUT_Y];
  for (int i = 0; i < b->nin; i++) {
    /* In a diagram the runtime usually has the drivers write in place. */
    if (y != b->u[i]) memcpy(y, b->u[i], (size_t)b->in_width[i] * sizeof *y);
    y += b->in_width[i];
  }
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Mux = {
    .name = "Mux",
    .summary = "joins inputs of given widths into one vector",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .flags = FDC_VARIADIC_INPUTS | FDC_OUTPUT_IS_INPUTS,
    .setup = setup,
    .output = output,
};
