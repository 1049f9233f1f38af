/*
 * trim_problem.h: what the trim's files share (not part of trim.h's
 * contract): the problem, its unknowns and equations, and the steps that
 * make it (trim_setup.c) and solve it (trim_solve.c); trim.c runs them.
 */
#ifndef FDC_TRIM_PROBLEM_H
#define FDC_TRIM_PROBLEM_H

#include <stddef.h>

#include "trim.h"

#define DEG (3.14159265358979323846 / 180.0)

enum { U_ALPHA, U_BETA, U_GAMMA, U_INPUT, U_STATE };

typedef struct unknown {
  int what;
  int state;    /* U_STATE: its index */
  double *slot; /* U_INPUT: the Constant element */
  double lo, hi;
  char name[256];
} unknown;

typedef struct problem {
  fdc_model *m;
  const fdc_trim_spec *spec;
  int kind;
  fdc_flight fl;
  int flight;
  double t;
  double V, H, psi, gamma; /* given values (gamma unless free) */
  double g0;               /* of the turn coordination */
  double *base;            /* states before the trim: fixed ones keep these */
  double *x, *dx;
  int nz, neq;
  unknown *u;
  int *eq_state;
  double *w; /* equation weights of the least-squares cost */
  long nfev;
  long iters;
  /* kinematics of the last evaluation */
  double k_gamma, k_theta, k_phi, k_psidot, k_thetadot, k_phidot;
} problem;

/* ---- trim_setup.c ---- */

/* The problem for spec s on model m: FDC_OK, or the status with
   res->message set (P partly filled: trim_problem_free it either way). */
int trim_setup(problem *P, fdc_model *m, const fdc_trim_spec *s, fdc_trim_result *res);
void trim_problem_free(problem *P);
/* The kind of trim in words ("steady turn"). */
const char *trim_kind_text(int kind);
/* Sets res's message (printf-style, sanitized) and status; returns status. */
#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
int trim_fail(fdc_trim_result *res, int status, const char *fmt, ...);

/* ---- trim_solve.c ---- */

/* Builds the state vector (and sets the free inputs) for z. 0, or 1 when z
   lies where the kinematic relations have no solution. */
int trim_kinematics(problem *P, const double *z);
/* F(z), weighted. 0, or nonzero when z cannot be evaluated. */
int trim_residual(problem *P, const double *z, double *F);
double trim_max_abs(const double *v, int n);
/* 1 when every trim variable of z is inside its range. */
int trim_in_range(const problem *P, const double *z);
/* KINSOL's Newton method from z (updated). */
int trim_newton(problem *P, double *z);
/* The Jacobian of F at z by forward differences into J (work: zt, Fa, Fb). */
int trim_jacobian(problem *P, const double *z, double *J, double *zt, double *Fa,
                  double *Fb);
/* Minimises the weighted cost over the ranges from z (updated). Returns
   the cost reached, or INFINITY when z itself cannot be evaluated. */
double trim_levenberg_marquardt(problem *P, double *z);

#endif
