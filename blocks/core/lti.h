/*
 * lti.h: what StateSpace and DiscreteStateSpace share, the matrices
 * A (n x n), B (n x m), C (p x n), D (p x m, or 0) and the initial state
 * x0 (n values, or 0): their shape check and the products.
 */
#ifndef FDC_BLOCKS_LTI_H
#define FDC_BLOCKS_LTI_H

#include <string.h>

#include "fdc/block.h"

/* The matrices' entries in a block's fdc_param_spec table. */
#define LTI_MATRIX_PARAM_SPEC(id, what)                                                  \
  {                                                                                      \
    .name = id, .kind = FDC_NUMBER, .rows = FDC_ANY_SIZE, .cols = FDC_ANY_SIZE,          \
    .unit = "", .doc = what                                                              \
  }
#define LTI_D_PARAM_SPEC                                                                 \
  {                                                                                      \
    .name = "D", .kind = FDC_NUMBER, .rows = FDC_ANY_SIZE, .cols = FDC_ANY_SIZE,         \
    .default_value = "0", .unit = "", .doc = "feedthrough matrix, p x m"                 \
  }
#define LTI_X0_PARAM_SPEC                                                                \
  {                                                                                      \
    .name = "x0", .kind = FDC_NUMBER, .rows = 1, .cols = FDC_ANY_SIZE,                   \
    .default_value = "0", .unit = "", .doc = "initial state, n values"                   \
  }

/* The parameter indices of the five matrices in a block's table. */
typedef struct lti_params {
  int A, B, C, D, x0;
} lti_params;

/* A 1x1 zero stands for a zero matrix of any shape. */
static inline int lti_is_zero_shorthand(const fdc_value *v) {
  return v->count == 1 && v->v[0] == 0.0;
}

/*
 * Checks the shapes; sets the input and output widths (input 0, output 0),
 * *n to the number of states and input 0's feedthrough (direct only when D
 * has a nonzero element). 0, or -1 with the message set.
 */
static inline int lti_setup(fdc_block *b, lti_params ix, int *states) {
  const fdc_value *A = &b->p[ix.A], *B = &b->p[ix.B], *C = &b->p[ix.C], *D = &b->p[ix.D],
                  *x0 = &b->p[ix.x0];
  int n = A->rows, m = B->cols, p = C->rows;
  if (A->cols != n)
    return fdc_block_fail(b, "A must be square, got %dx%d", A->rows, A->cols);
  if (B->rows != n)
    return fdc_block_fail(b, "B has %d rows but A is %dx%d; B must be %d x m", B->rows, n,
                          n, n);
  if (C->cols != n)
    return fdc_block_fail(b, "C has %d columns but A is %dx%d; C must be p x %d", C->cols,
                          n, n, n);
  int d_given = !(lti_is_zero_shorthand(D) && p * m != 1);
  if (d_given && (D->rows != p || D->cols != m))
    return fdc_block_fail(b, "D must be %dx%d (C rows x B columns) or 0, got %dx%d", p, m,
                          D->rows, D->cols);
  if (x0->count != n && !lti_is_zero_shorthand(x0))
    return fdc_block_fail(b, "x0 has %d values but A has %d states; give %d values or 0",
                          x0->count, n, n);
  *states = n;
  b->in_width[0] = m;
  b->out_width[0] = p;
  b->direct[0] = 0;
  for (int k = 0; d_given && k < D->count; k++)
    if (D->v[k] != 0.0) b->direct[0] = 1;
  return 0;
}

/* The n initial states from x0 (n values, or 0 for all zeros). */
static inline void lti_initial(const fdc_value *x0, double *out, int n) {
  if (x0->count == n)
    memcpy(out, x0->v, (size_t)n * sizeof *out);
  else
    memset(out, 0, (size_t)n * sizeof *out);
}

/* out = M1 a + M2 c, M1 r x n1 and M2 r x n2, both row by row; M2 may be
   NULL. out must not overlap a or c. */
static inline void lti_mul_add(double *out, int r, const double *M1, const double *a,
                               int n1, const double *M2, const double *c, int n2) {
  for (int i = 0; i < r; i++) {
    double s = 0.0;
    for (int j = 0; j < n1; j++)
      s += M1[i * n1 + j] * a[j];
    for (int j = 0; M2 && j < n2; j++)
      s += M2[i * n2 + j] * c[j];
    out[i] = s;
  }
}

#endif
