/*
 * f16_fused.h: the F-16's right-hand side (diagrams/f16.xml) as one C
 * function, the arithmetic of its blocks with nothing between them: the
 * same tables and breakpoints (read from the model, not copied), the same
 * interpolation (bisection per axis, multilinear), the same formulas as
 * lib/f16.xml's expressions and the FDC blocks. Only for the benchmark:
 * the F-16 itself is XML.
 */
#ifndef FDC_BENCH_F16_FUSED_H
#define FDC_BENCH_F16_FUSED_H

typedef struct f16_table {
  const double *bp1, *bp2; /* bp2 NULL: one axis */
  int n1, n2;
  const double *v;
} f16_table;

typedef struct f16_fused {
  f16_table damp, cx, cz, cm, cl, cn, dlda, dldr, dnda, dndr, tidle, tmil, tmax;
  double gm1[10];   /* cbar b S Ix Iy Iz Jxy Jxz Jyz m */
  double gm2[3][9]; /* pqrdot's coefficients, rows P Q R: l m n pp pq pr qq qr rr */
  double g0, xcg, xcgr, he;
} f16_fused;

/*
 * x in the model's state order: POW, then V alpha beta p q r psi theta phi
 * xe ye H; u = thtl el ail rdr. dx in the same order.
 */
void f16_fused_xdot(const f16_fused *f, const double *x, const double *u, double *dx);

#endif
