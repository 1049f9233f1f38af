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
#include <string.h>

#include "fdc/block.h"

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
    [P_A] = {.name = "A",
             .kind = FDC_NUMBER,
             .rows = FDC_ANY_SIZE,
             .cols = FDC_ANY_SIZE,
             .unit = "",
             .doc = "state matrix, n x n"},
    [P_B] = {.name = "B",
             .kind = FDC_NUMBER,
             .rows = FDC_ANY_SIZE,
             .cols = FDC_ANY_SIZE,
             .unit = "",
             .doc = "input matrix, n x m"},
    [P_C] = {.name = "C",
             .kind = FDC_NUMBER,
             .rows = FDC_ANY_SIZE,
             .cols = FDC_ANY_SIZE,
             .unit = "",
             .doc = "output matrix, p x n"},
    [P_D] = {.name = "D",
             .kind = FDC_NUMBER,
             .rows = FDC_ANY_SIZE,
             .cols = FDC_ANY_SIZE,
             .default_value = "0",
             .unit = "",
             .doc = "feedthrough matrix, p x m"},
    [P_X0] = {.name = "x0",
              .kind = FDC_NUMBER,
              .rows = 1,
              .cols = FDC_ANY_SIZE,
              .default_value = "0",
              .unit = "",
              .doc = "initial state, n values"},
};

/* A 1x1 zero stands for a zero matrix of any shape. */
static int is_zero_shorthand(const fdc_value *v) {
  return v->count == 1 && v->v[0] == 0.0;
}

static int setup(fdc_block *b) {
  const fdc_value *A = &b->p[P_A], *B = &b->p[P_B], *C = &b->p[P_C], *D = &b->p[P_D],
                  *x0 = &b->p[P_X0];
  int n = A->rows, m = B->cols, p = C->rows;
  if (A->cols != n)
    return fdc_block_fail(b, "A must be square, got %dx%d", A->rows, A->cols);
  if (B->rows != n)
    return fdc_block_fail(b, "B has %d rows but A is %dx%d; B must be %d x m", B->rows, n,
                          n, n);
  if (C->cols != n)
    return fdc_block_fail(b, "C has %d columns but A is %dx%d; C must be p x %d", C->cols,
                          n, n, n);
  int d_given = !(is_zero_shorthand(D) && p * m != 1);
  if (d_given && (D->rows != p || D->cols != m))
    return fdc_block_fail(b, "D must be %dx%d (C rows x B columns) or 0, got %dx%d", p, m,
                          D->rows, D->cols);
  if (x0->count != n && !is_zero_shorthand(x0))
    return fdc_block_fail(b, "x0 has %d values but A has %d states; give %d values or 0",
                          x0->count, n, n);
  b->nx = n;
  b->in_width[IN_U] = m;
  b->out_width[OUT_Y] = p;
  b->direct[0] = 0;
  for (int k = 0; d_given && k < D->count; k++)
    if (D->v[k] != 0.0) b->direct[0] = 1;
  return 0;
}

static int init(fdc_block *b, double *x0) {
  const fdc_value *v = &b->p[P_X0];
  if (v->count == b->nx)
    memcpy(x0, v->v, (size_t)b->nx * sizeof *x0);
  else
    memset(x0, 0, (size_t)b->nx * sizeof *x0);
  return 0;
}

/* out = M1 a + M2 c, M1 r x n1 and M2 r x n2, both row by row; M2 may be NULL. */
static void mul_add(double *out, int r, const double *M1, const double *a, int n1,
                    const double *M2, const double *c, int n2) {
  for (int i = 0; i < r; i++) {
    double s = 0.0;
    for (int j = 0; j < n1; j++)
      s += M1[i * n1 + j] * a[j];
    for (int j = 0; M2 && j < n2; j++)
      s += M2[i * n2 + j] * c[j];
    out[i] = s;
  }
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  /* Without feedthrough u is not read at all: the runtime may evaluate
     this output before u has a value. */
  const double *D = b->direct[0] ? b->p[P_D].v : NULL;
  mul_add(b->y[OUT_Y], b->out_width[OUT_Y], b->p[P_C].v, b->x, b->nx, D, b->u[IN_U],
          b->in_width[IN_U]);
  return FDC_BLOCK_OK;
}

static fdc_block_status derivative(fdc_block *b, double t) {
  (void)t;
  mul_add(b->dx, b->nx, b->p[P_A].v, b->x, b->nx, b->p[P_B].v, b->u[IN_U],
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
    .setup = setup,
    .init = init,
    .output = output,
    .derivative = derivative,
};
