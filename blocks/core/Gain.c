/*
 * Gain: multiplication by a constant scalar, vector or matrix.
 *
 *   K scalar:            y = K u        (elementwise, any width)
 *   K a row of n:        y[i] = K[i] u[i]   (u and y of width n)
 *   K m x n, m > 1:      y = K u        (matrix product: u width n, y width m)
 *
 * A column (n x 1, n > 1) is a matrix: it maps a scalar u to n outputs.
 *
 * Ports
 *   input  u   width any (K scalar), n (K a row of n), n (K m x n)
 *   output y   width of u, n, or m
 *
 * Parameters
 *   K   scalar, row vector or matrix (rows separated by ';')   [unit of y / unit of u]
 */
#include <stddef.h>

#include "fdc/block.h"

enum { P_K };

enum { IN_U };

static const fdc_port_spec inputs[] = {
    [IN_U] = {.name = "u",
              .width = FDC_WIDTH_ANY,
              .direct = 1,
              .doc = "the signal to scale"},
};

enum { OUT_Y };

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y", .width = FDC_SAME_AS_INPUT(0), .doc = "K times u"},
};

static const fdc_param_spec params[] = {
    [P_K] = {.name = "K",
             .kind = FDC_NUMBER,
             .rows = FDC_ANY_SIZE,
             .cols = FDC_ANY_SIZE,
             .unit = "",
             .doc = "the gain"},
};

static int setup(fdc_block *b) {
  const fdc_value *K = &b->p[P_K];
  if (K->count == 1) return 0; /* scalar: widths follow the input */
  if (K->rows == 1) {
    b->in_width[IN_U] = b->out_width[OUT_Y] = K->cols;
  } else {
    b->in_width[IN_U] = K->cols;
    b->out_width[OUT_Y] = K->rows;
  }
  return 0;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const fdc_value *K = &b->p[P_K];
  const double *u = b->u[IN_U];
  double *y = b->y[OUT_Y];
  if (K->rows == 1) {
    for (int i = 0; i < b->out_width[OUT_Y]; i++)
      y[i] = K->v[K->count == 1 ? 0 : i] * u[i];
    return FDC_BLOCK_OK;
  }
  for (int i = 0; i < K->rows; i++) {
    double s = 0.0;
    for (int j = 0; j < K->cols; j++)
      s += K->v[i * K->cols + j] * u[j];
    y[i] = s;
  }
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Gain = {
    .name = "Gain",
    .summary = "y = K u for scalar, vector (elementwise) or matrix K",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
};
