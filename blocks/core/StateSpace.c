/*
 * StateSpace: a linear time-invariant system.
 *
 *   dx/dt = A x + B u,   y = C x + D u,   x(0) = x0
 *
 * n states, m inputs, p outputs. u feeds y directly only when some element
 * of D is nonzero; with D = 0 the block breaks algebraic loops.
 *
 * Ports
 *   input  u   width m
 *   output y   width p
 *
 * Parameters
 *   A    n x n matrix (rows separated by ';')
 *   B    n x m matrix
 *   C    p x n matrix
 *   D    p x m matrix, or 0 for all zeros (default 0)
 *   x0   vector of n initial states, or 0 for all zeros (default 0)
 */
#include "fdc/block.h"
#include "lti.h"

enum { P_A, P_B, P_C, P_D, P_X0 };

enum { IN_U };

static const fdc_port_spec inputs[] = {
    [IN_U] = {.name = "u", .width = 0, .direct = 1, .doc = "the system input"},
};

enum { OUT_Y };

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y", .width = 0, .doc = "the system output"},
};

static const fdc_param_spec params[] = {
    [P_A] = LTI_MATRIX_PARAM_SPEC("A", "state matrix, n x n"),
    [P_B] = LTI_MATRIX_PARAM_SPEC("B", "input matrix, n x m"),
    [P_C] = LTI_MATRIX_PARAM_SPEC("C", "output matrix, p x n"),
    [P_D] = LTI_D_PARAM_SPEC,
    [P_X0] = LTI_X0_PARAM_SPEC,
};

static const lti_params matrices = {P_A, P_B, P_C, P_D, P_X0};

static int setup(fdc_block *b) { return lti_setup(b, matrices, &b->nx); }

static int init(fdc_block *b, double *x0) {
  lti_initial(&b->p[P_X0], x0, b->nx);
  return 0;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  /* Without feedthrough u is not read at all: the runtime may evaluate
     this output before u has a value. */
  const double *D = b->direct[IN_U] ? b->p[P_D].v : NULL;
  lti_mul_add(b->y[OUT_Y], b->out_width[OUT_Y], b->p[P_C].v, b->x, b->nx, D, b->u[IN_U],
              b->in_width[IN_U]);
  return FDC_BLOCK_OK;
}

static fdc_block_status derivative(fdc_block *b, double t) {
  (void)t;
  lti_mul_add(b->dx, b->nx, b->p[P_A].v, b->x, b->nx, b->p[P_B].v, b->u[IN_U],
              b->in_width[IN_U]);
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_StateSpace = {
    .name = "StateSpace",
    .summary = "linear system dx/dt = A x + B u, y = C x + D u",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .flags = FDC_MAY_HAVE_STATES,
    .setup = setup,
    .init = init,
    .output = output,
    .derivative = derivative,
};
