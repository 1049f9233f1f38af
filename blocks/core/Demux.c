/*
 * Demux: splits a vector into consecutive parts.
 *
 *   [y1; y2; ...; yN] = u
 *
 * Ports
 *   input  u           width = sum of widths
 *   outputs y1 .. yN   widths from the widths parameter
 *
 * Parameters
 *   widths   vector of N integers >= 1, the width of each output (default "1 1")
 */
#include <string.h>

#include "fdc/block.h"
#include "widths.h"

enum { P_WIDTHS };

enum { IN_U };

static const fdc_port_spec inputs[] = {
    [IN_U] = {.name = "u", .width = 0, .direct = 1, .doc = "the vector to split"},
};

enum { OUT_Y };

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y", .width = 0, .doc = "a part of the input, in order"},
};

static const fdc_param_spec params[] = {
    [P_WIDTHS] = {.name = "widths",
                  .kind = FDC_NUMBER,
                  .rows = 1,
                  .cols = FDC_ANY_SIZE,
                  .default_value = "1 1",
                  .unit = "",
                  .doc = "width of each output"},
};

static int setup(fdc_block *b) {
  const fdc_value *w = &b->p[P_WIDTHS];
  int total = widths_read(b, w, b->out_width, "outputs");
  if (total < 0) return -1;
  b->nout = w->count;
  b->in_width[IN_U] = total;
  return 0;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double *u = b->u[IN_U];
  for (int i = 0; i < b->nout; i++) {
    memcpy(b->y[i], u, (size_t)b->out_width[i] * sizeof *u);
    u += b->out_width[i];
  }
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Demux = {
    .name = "Demux",
    .summary = "splits a vector into outputs of given widths",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .flags = FDC_VARIADIC_OUTPUTS,
    .setup = setup,
    .output = output,
};
