/*
 * DiscreteStateSpace: a linear time-invariant system in discrete time.
 *
 *   x_(k+1) = A x_k + B u_k,   y_k = C x_k + D u_k,   x_0 = x0
 *
 * at the hits t_k = offset + k Ts, the output held between hits. n
 * states, m inputs, p outputs. u feeds y directly only when some element
 * of D is nonzero; with D = 0 the block breaks algebraic loops.
 *
 * Ports
 *   input  u   width m
 *   output y   width p
 *
 * Parameters
 *   A        n x n matrix (rows separated by ';')
 *   B        n x m matrix
 *   C        p x n matrix
 *   D        p x m matrix, or 0 for all zeros (default 0)
 *   Ts       sample period, > 0                                  [s]
 *   offset   time of the first hit, >= 0 (default 0)             [s]
 *   x0       vector of n initial states, or 0 for all zeros (default 0)
 */
#include <stdlib.h>

#include "fdc/block.h"
#include "lti.h"
#include "sample.h"

enum { IN_U };
enum { OUT_Y };
enum { P_A, P_B, P_C, P_D, P_TS, P_OFFSET, P_X0 };

static const fdc_port_spec inputs[] = {
    [IN_U] = {.name = "u", .width = 0, .direct = 1, .doc = "the system input"},
};

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y", .width = 0, .doc = "the system output"},
};

static const fdc_param_spec params[] = {
    [P_A] = LTI_MATRIX_PARAM_SPEC("A", "state matrix, n x n"),
    [P_B] = LTI_MATRIX_PARAM_SPEC("B", "input matrix, n x m"),
    [P_C] = LTI_MATRIX_PARAM_SPEC("C", "output matrix, p x n"),
    [P_D] = LTI_D_PARAM_SPEC,
    [P_TS] = SAMPLE_TS_PARAM_SPEC,
    [P_OFFSET] = SAMPLE_OFFSET_PARAM_SPEC,
    [P_X0] = LTI_X0_PARAM_SPEC,
};

static const lti_params matrices = {P_A, P_B, P_C, P_D, P_X0};

static int setup(fdc_block *b) {
  if (lti_setup(b, matrices, &b->nz) != 0) return -1;
  return sample_time_read(b, P_TS, P_OFFSET);
}

/* The next state is made from the present one: the product goes to work
   memory first (n values, made here, not in the hot path). */
static int init(fdc_block *b, double *x0) {
  (void)x0;
  b->work = malloc((size_t)b->nz * sizeof(double) + 1);
  if (!b->work) return fdc_block_fail(b, "out of memory");
  lti_initial(&b->p[P_X0], b->z, b->nz);
  return 0;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  /* Without feedthrough u is not read. */
  const double *D = b->direct[IN_U] ? b->p[P_D].v : NULL;
  lti_mul_add(b->y[OUT_Y], b->out_width[OUT_Y], b->p[P_C].v, b->z, b->nz, D, b->u[IN_U],
              b->in_width[IN_U]);
  return FDC_BLOCK_OK;
}

static fdc_block_status update(fdc_block *b, double t) {
  (void)t;
  double *next = b->work;
  lti_mul_add(next, b->nz, b->p[P_A].v, b->z, b->nz, b->p[P_B].v, b->u[IN_U],
              b->in_width[IN_U]);
  for (int i = 0; i < b->nz; i++)
    b->z[i] = next[i];
  return FDC_BLOCK_OK;
}

static void release(fdc_block *b) {
  free(b->work);
  b->work = NULL;
}

const fdc_block_type fdc_block_DiscreteStateSpace = {
    .name = "DiscreteStateSpace",
    .summary = "x(k+1) = A x(k) + B u(k), y(k) = C x(k) + D u(k) every Ts seconds",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .flags = FDC_MAY_SAMPLE,
    .setup = setup,
    .init = init,
    .output = output,
    .update = update,
    .release = release,
};
