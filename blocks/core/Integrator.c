/*
 * Integrator: integrates its input; the states are its output.
 *
 *   dx/dt = u,   y = x,   x(0) = x0
 *
 * The output depends on the state only, so u has no direct feedthrough
 * (an integrator breaks algebraic loops).
 *
 * Ports
 *   input  u   width n (the number of elements of x0)
 *   output y   width n, the states
 *
 * Parameters
 *   x0   scalar or vector, the initial state; its length sets n (default 0)
 *        [unit of u times s]
 */
#include <string.h>

#include "fdc/block.h"

enum { P_X0 };

enum { IN_U };

static const fdc_port_spec inputs[] = {
    [IN_U] = {.name = "u", .width = 0, .doc = "the rate of change of the states"},
};

enum { OUT_Y };

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y", .width = 0, .doc = "the states"},
};

static const fdc_param_spec params[] = {
    [P_X0] = {.name = "x0",
              .kind = FDC_NUMBER,
              .rows = 1,
              .cols = FDC_ANY_SIZE,
              .default_value = "0",
              .unit = "",
              .doc = "initial state"},
};

static int setup(fdc_block *b) {
  int n = b->p[P_X0].count;
  b->nx = b->in_width[IN_U] = b->out_width[OUT_Y] = n;
  return 0;
}

static int init(fdc_block *b, double *x0) {
  memcpy(x0, b->p[P_X0].v, (size_t)b->nx * sizeof *x0);
  return 0;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  memcpy(b->y[OUT_Y], b->x, (size_t)b->nx * sizeof *b->x);
  return FDC_BLOCK_OK;
}

static fdc_block_status derivative(fdc_block *b, double t) {
  (void)t;
  memcpy(b->dx, b->u[IN_U], (size_t)b->nx * sizeof *b->dx);
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Integrator = {
    .name = "Integrator",
    .summary = "integrator: dx/dt = u, y = x",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .flags = FDC_STATES_ARE_OUTPUT | FDC_DERIVATIVE_IS_INPUT | FDC_MAY_HAVE_STATES,
    .setup = setup,
    .init = init,
    .output = output,
    .derivative = derivative,
};
