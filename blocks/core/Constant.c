/*
 * Constant: a constant signal.
 *
 *   y = value
 *
 * Ports
 *   output y   width = number of elements of value
 *
 * Parameters
 *   value   scalar, vector or matrix (taken row by row)   [any unit]
 *
 * A Constant has no inputs and never changes; the trim command (fdcrun
 * trim) may free its elements as trim variables.
 */
#include <string.h>

#include "fdc/block.h"

enum { P_VALUE };

enum { OUT_Y };

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y", .width = 0, .doc = "the value"},
};

static const fdc_param_spec params[] = {
    [P_VALUE] = {.name = "value",
                 .kind = FDC_NUMBER,
                 .rows = FDC_ANY_SIZE,
                 .cols = FDC_ANY_SIZE,
                 .unit = "",
                 .doc = "the constant"},
};

static int setup(fdc_block *b) {
  b->out_width[OUT_Y] = b->p[P_VALUE].count;
  return 0;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  /* In a diagram the runtime usually points y at the value itself. */
  if (b->y[OUT_Y] != b->p[P_VALUE].v)
    memcpy(b->y[OUT_Y], b->p[P_VALUE].v, (size_t)b->out_width[OUT_Y] * sizeof(double));
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Constant = {
    .name = "Constant",
    .summary = "constant signal y = value",
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .flags = FDC_OUTPUT_IS_PARAMETER,
    .setup = setup,
    .output = output,
};
