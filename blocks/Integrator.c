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

static const fdc_port_spec inputs[] = {
    {"u", 0, NULL, 0, "the rate of change of the states"},
};

static const fdc_port_spec outputs[] = {
    {"y", 0, NULL, 0, "the states"},
};

static const fdc_param_spec params[] = {
    {"x0", FDC_NUMBER, 1, FDC_ANY_SIZE, "0", "", "initial state"},
};

static int setup(fdc_block *b) {
  int n = b->p[P_X0].count;
  b->nx = b->in_width[0] = b->out_width[0] = n;
  return 0;
}

static int init(fdc_block *b, double *x0) {
  memcpy(x0, b->p[P_X0].v, (size_t)b->nx * sizeof *x0);
  return 0;
}

static void output(fdc_block *b, double t) {
  (void)t;
  memcpy(b->y[0], b->x, (size_t)b->nx * sizeof *b->x);
}

static void derivative(fdc_block *b, double t) {
  (void)t;
  memcpy(b->dx, b->u[0], (size_t)b->nx * sizeof *b->dx);
}

const fdc_block_type fdc_block_Integrator = {
    .name = "Integrator",
    .summary = "integrator: dx/dt = u, y = x",
    .inputs = inputs,
    .ninputs = 1,
    .outputs = outputs,
    .noutputs = 1,
    .params = params,
    .nparams = 1,
    .flags = FDC_STATES_ARE_OUTPUT | FDC_DERIVATIVE_IS_INPUT,
    .setup = setup,
    .init = init,
    .output = output,
    .derivative = derivative,
};
