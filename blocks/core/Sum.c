/*
 * Sum: adds and subtracts signals of equal width.
 *
 *   y = s1 u1 + s2 u2 + ... + sN uN,   sk = +1 or -1 from signs
 *
 * Ports
 *   inputs u1 .. uN   one per character of signs, all of the same width (any)
 *   output y          width of the inputs
 *
 * Parameters
 *   signs   text of '+' and '-' characters, one per input (default "++")
 */
#include <string.h>

#include "fdc/block.h"

enum { P_SIGNS };

enum { IN_U };

static const fdc_port_spec inputs[] = {
    [IN_U] = {.name = "u",
              .width = FDC_WIDTH_ANY,
              .direct = 1,
              .doc = "a term of the sum"},
};

enum { OUT_Y };

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y", .width = FDC_SAME_AS_INPUT(0), .doc = "the signed sum"},
};

static const fdc_param_spec params[] = {
    [P_SIGNS] = {.name = "signs",
                 .kind = FDC_TEXT,
                 .rows = 1,
                 .cols = 1,
                 .default_value = "++",
                 .unit = "",
                 .doc = "one '+' or '-' per input"},
};

static int setup(fdc_block *b) {
  const char *signs = b->p[P_SIGNS].text;
  size_t n = strlen(signs);
  if (n == 0) return fdc_block_fail(b, "signs is empty; give one '+' or '-' per input");
  if (n > FDC_MAX_PORTS)
    return fdc_block_fail(b, "signs asks for %zu inputs; at most %d allowed", n,
                          FDC_MAX_PORTS);
  for (size_t i = 0; i < n; i++)
    if (signs[i] != '+' && signs[i] != '-')
      return fdc_block_fail(
          b, "signs \"%s\": character %zu is '%c'; only '+' and '-' allowed", signs,
          i + 1, signs[i]);
  b->nin = (int)n;
  return 0;
}

static int init(fdc_block *b, double *x0) {
  (void)x0;
  for (int i = 1; i < b->nin; i++)
    if (b->in_width[i] != b->in_width[0])
      return fdc_block_fail(b,
                            "input u%d has width %d but u1 has width %d; all must match",
                            i + 1, b->in_width[i], b->in_width[0]);
  return 0;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const char *signs = b->p[P_SIGNS].text;
  double *y = b->y[OUT_Y];
  for (int k = 0; k < b->out_width[OUT_Y]; k++)
    y[k] = 0.0;
  for (int i = 0; i < b->nin; i++) {
    const double *u = b->u[i];
    if (signs[i] == '+')
      for (int k = 0; k < b->out_width[OUT_Y]; k++)
        y[k] += u[k];
    else
      for (int k = 0; k < b->out_width[OUT_Y]; k++)
        y[k] -= u[k];
  }
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Sum = {
    .name = "Sum",
    .summary = "signed sum of inputs of equal width",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .flags = FDC_VARIADIC_INPUTS,
    .setup = setup,
    .init = init,
    .output = output,
};
