/*
 * trim_solve.c: the trim's numerics (trim_problem.h): the residual of the
 * square system F(z) = 0 with the flight kinematics that turn the trim
 * variables z into states, KINSOL's Newton method, and the bounded
 * Levenberg-Marquardt minimisation of FDC's trim cost.
 */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <kinsol/kinsol.h>
#include <lapacke.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "fdc/status.h"
#include "trim_problem.h"

/* ---- the residual ------------------------------------------------------------ */

/* Builds the state vector (and sets the free inputs) for z. 0, or 1 when z
   lies where the kinematic relations have no solution. */
int trim_kinematics(problem *P, const double *z) {
  fdc_model *m = P->m;
  const fdc_trim_spec *s = P->spec;
  double *x = P->x;
  memcpy(x, P->base, (size_t)m->nx * sizeof(double));
  double alpha = 0, beta = 0, gamma = P->gamma;
  for (int k = 0; k < P->nz; k++) {
    const unknown *u = &P->u[k];
    switch (u->what) {
    case U_ALPHA:
      alpha = z[k];
      break;
    case U_BETA:
      beta = z[k];
      break;
    case U_GAMMA:
      gamma = z[k];
      break;
    case U_INPUT:
      *u->slot = z[k];
      break;
    default:
      x[u->state] = z[k];
      break;
    }
  }
  if (!P->flight) return 0;
  const int *ix = P->fl.idx;
  double V = P->V;
  double psidot = 0, thetadot = 0, phidot = 0, phi = s->has_phi ? s->phi : 0.0;
  if (P->kind == FDC_TRIM_TURN) psidot = s->rate;
  if (P->kind == FDC_TRIM_PULLUP) thetadot = s->rate;
  if (P->kind == FDC_TRIM_ROLL) phidot = s->rate;
  double sa = sin(alpha), ca = cos(alpha), sb = sin(beta), cb = cos(beta);
  double sg = sin(gamma);
  if (P->kind == FDC_TRIM_TURN && !s->has_phi) {
    /* The coordination constraint (Stevens and Lewis): no lateral
       acceleration in the body frame. */
    double G = psidot * V / P->g0, ta = tan(alpha);
    double a = 1 - G * ta * sb, b = sg / cb, c = 1 + G * G * cb * cb;
    double root = c * (1 - b * b) + G * G * sb * sb;
    double den = ca * (a * a - b * b * (1 + c * ta * ta));
    if (root < 0 || den == 0) return 1;
    phi = atan(G * cb * ((a - b * b) + b * ta * sqrt(root)) / den);
  }
  /* The rate-of-climb relation gives theta for the flight-path angle. */
  double sp = sin(phi), cp = cos(phi);
  double a = ca * cb, b = sp * sb + cp * sa * cb;
  double d = a * a - sg * sg;
  if (d <= 0) return 1;
  double theta = atan((a * b + sg * sqrt(a * a - sg * sg + b * b)) / d);
  double st = sin(theta), ct = cos(theta);
  /* Body rates from the Euler rates; a body-axis roll takes alpha = 0. */
  double ra = s->body_axis_roll ? 0.0 : sa, rc = s->body_axis_roll ? 1.0 : ca;
  x[ix[FDC_FL_V]] = V;
  x[ix[FDC_FL_ALPHA]] = alpha;
  x[ix[FDC_FL_BETA]] = beta;
  x[ix[FDC_FL_P]] = phidot * rc - st * psidot;
  x[ix[FDC_FL_Q]] = cp * thetadot + sp * ct * psidot;
  x[ix[FDC_FL_R]] = -sp * thetadot + cp * ct * psidot + ra * phidot;
  x[ix[FDC_FL_PSI]] = P->psi;
  x[ix[FDC_FL_THETA]] = theta;
  x[ix[FDC_FL_PHI]] = phi;
  if (ix[FDC_FL_H] >= 0) x[ix[FDC_FL_H]] = P->H;
  P->k_gamma = gamma;
  P->k_theta = theta;
  P->k_phi = phi;
  P->k_psidot = psidot;
  P->k_thetadot = thetadot;
  P->k_phidot = phidot;
  return 0;
}

/* F(z); 0, or 1 where the model cannot be evaluated (non-finite). */
int trim_residual(problem *P, const double *z, double *F) {
  P->nfev++;
  for (int k = 0; k < P->nz; k++)
    if (!isfinite(z[k])) return 1;
  if (trim_kinematics(P, z) != 0) return 1;
  P->m->t_segment = P->t;
  fdc_model_derivatives(P->m, P->t, P->x, P->dx);
  double worst = 0;
  for (int i = 0; i < P->neq; i++) {
    F[i] = P->dx[P->eq_state[i]];
    if (!isfinite(F[i])) return 1;
    worst = fmax(worst, fabs(F[i]));
  }
  if (P->spec->on_evaluation)
    P->spec->on_evaluation(P->spec->on_evaluation_ctx, P->nfev, worst);
  return 0;
}

double trim_max_abs(const double *v, int n) {
  double r = 0;
  for (int i = 0; i < n; i++)
    if (fabs(v[i]) > r) r = fabs(v[i]);
  return r;
}

static double cost(const problem *P, const double *F) {
  double c = 0;
  for (int i = 0; i < P->neq; i++)
    c += P->w[i] * P->w[i] * F[i] * F[i];
  return 0.5 * c;
}

int trim_in_range(const problem *P, const double *z) {
  for (int k = 0; k < P->nz; k++)
    if (!(z[k] >= P->u[k].lo && z[k] <= P->u[k].hi)) return 0;
  return 1;
}

/* ---- KINSOL ---------------------------------------------------------------- */

static int kin_f(N_Vector u, N_Vector f, void *data) {
  problem *P = data;
  return trim_residual(P, N_VGetArrayPointer(u), N_VGetArrayPointer(f)) == 0 ? 0 : 1;
}

static void kin_quiet(int code, const char *module, const char *function, char *msg,
                      void *data) {
  (void)code, (void)module, (void)function, (void)msg, (void)data;
}

/* Newton from z (updated in place). Returns the KINSOL flag, or -100 when
   KINSOL could not be set up. */
int trim_newton(problem *P, double *z) {
  int n = P->nz;
  SUNContext ctx = NULL;
  if (SUNContext_Create(NULL, &ctx) != 0) return -100;
  N_Vector u = N_VNew_Serial(n, ctx), us = N_VNew_Serial(n, ctx),
           fs = N_VNew_Serial(n, ctx);
  SUNMatrix J = u ? SUNDenseMatrix(n, n, ctx) : NULL;
  SUNLinearSolver LS = J ? SUNLinSol_Dense(u, J, ctx) : NULL;
  void *mem = KINCreate(ctx);
  int flag = -100;
  if (u && us && fs && J && LS && mem) {
    memcpy(N_VGetArrayPointer(u), z, (size_t)n * sizeof(double));
    /* Angles in radians as they are, other variables relative to their size. */
    double *usc = N_VGetArrayPointer(us);
    for (int k = 0; k < n; k++) {
      int w = P->u[k].what;
      usc[k] =
          w == U_ALPHA || w == U_BETA || w == U_GAMMA ? 1.0 : 1.0 / fmax(fabs(z[k]), 1.0);
    }
    N_VConst(1.0, fs);
    if (KINInit(mem, kin_f, u) == KIN_SUCCESS) {
      KINSetUserData(mem, P);
      KINSetErrHandlerFn(mem, kin_quiet, NULL);
      KINSetLinearSolver(mem, LS, J);
      KINSetFuncNormTol(mem, P->spec->tol);
      KINSetScaledStepTol(mem, 1e-15);
      KINSetNumMaxIters(mem, P->spec->max_iter);
      /* A fresh Jacobian every iteration: exact Newton, quadratic at the end. */
      KINSetMaxSetupCalls(mem, 1);
      /* In flight, a step of a radian or of the whole size of an input is
         already far outside any model's validity. */
      if (P->flight) KINSetMaxNewtonStep(mem, 2.0);
      flag = KINSol(mem, u, KIN_LINESEARCH, us, fs);
      long it = 0;
      KINGetNumNonlinSolvIters(mem, &it);
      P->iters += it;
      double *uu = N_VGetArrayPointer(u);
      int finite = 1;
      for (int k = 0; k < n; k++)
        finite &= isfinite(uu[k]) != 0;
      if (finite) memcpy(z, uu, (size_t)n * sizeof(double));
    }
  }
  KINFree(&mem);
  if (LS) SUNLinSolFree(LS);
  if (J) SUNMatDestroy(J);
  if (u) N_VDestroy(u);
  if (us) N_VDestroy(us);
  if (fs) N_VDestroy(fs);
  SUNContext_Free(&ctx);
  return flag;
}

/* ---- bounded Levenberg-Marquardt --------------------------------------------- */

/* Central-difference Jacobian of F at z (J row-major neq x nz), one-sided at
   a bound. 0, or 1 when a perturbed point cannot be evaluated. */
int trim_jacobian(problem *P, const double *z, double *J, double *zt, double *Fa,
                  double *Fb) {
  int n = P->nz, m = P->neq;
  memcpy(zt, z, (size_t)n * sizeof(double));
  for (int j = 0; j < n; j++) {
    double h = cbrt(DBL_EPSILON) * fmax(fabs(z[j]), 1.0);
    double up = fmin(z[j] + h, P->u[j].hi), dn = fmax(z[j] - h, P->u[j].lo);
    if (up - dn <= 0) up = z[j] + h, dn = z[j] - h;
    zt[j] = up;
    if (trim_residual(P, zt, Fa) != 0) return 1;
    zt[j] = dn;
    if (trim_residual(P, zt, Fb) != 0) return 1;
    zt[j] = z[j];
    for (int i = 0; i < m; i++)
      J[i * n + j] = (Fa[i] - Fb[i]) / (up - dn);
  }
  return 0;
}

/* Solves the n x n system M d = r in place: d holds r on entry, M (row
   major) is destroyed, ipiv has room for n. 0, or 1 when M is singular or
   holds a NaN (LAPACKE's check of its arguments).

   LAPACK is column major, where M's storage is M transposed: that is
   factored in place and the transposed system solved, since LAPACKE's row
   major interface would copy both M and r on every call. */
static int solve_dense(int n, double *M, double *d, lapack_int *ipiv) {
  if (n == 0) return 0;
  if (LAPACKE_dgetrf(LAPACK_COL_MAJOR, n, n, M, n, ipiv) != 0) return 1;
  return LAPACKE_dgetrs(LAPACK_COL_MAJOR, 'T', n, 1, M, n, ipiv, d, n) != 0;
}

/* Minimises the weighted cost over the ranges from z (updated). Returns
   the cost reached, or INFINITY when z itself cannot be evaluated. */
double trim_levenberg_marquardt(problem *P, double *z) {
  int n = P->nz, m = P->neq;
  size_t sz = (size_t)(n > m ? n : m) + 1;
  double *F = calloc(sz, sizeof(double)), *Fn = calloc(sz, sizeof(double));
  double *J = calloc(sz * sz, sizeof(double)), *H = calloc(sz * sz, sizeof(double));
  double *g = calloc(sz, sizeof(double)), *d = calloc(sz, sizeof(double));
  double *zn = calloc(sz, sizeof(double)), *zt = calloc(sz, sizeof(double));
  double *Fa = calloc(sz, sizeof(double)), *Fb = calloc(sz, sizeof(double));
  double *M = calloc(sz * sz, sizeof(double));
  lapack_int *ipiv = calloc(sz, sizeof *ipiv);
  double c = INFINITY;
  if (!F || !Fn || !J || !H || !g || !d || !zn || !zt || !Fa || !Fb || !M || !ipiv)
    goto done;
  for (int k = 0; k < n; k++)
    z[k] = fmin(fmax(z[k], P->u[k].lo), P->u[k].hi);
  if (trim_residual(P, z, F) != 0) goto done;
  c = cost(P, F);
  double lambda = 1e-3;
  int stalled = 0;
  for (int it = 0; it < 500 && trim_max_abs(F, m) > P->spec->tol; it++) {
    P->iters++;
    if (trim_jacobian(P, z, J, zt, Fa, Fb) != 0) break;
    /* Gauss-Newton normal equations of the weighted residual. */
    for (int j = 0; j < n; j++) {
      g[j] = 0;
      for (int i = 0; i < m; i++)
        g[j] += J[i * n + j] * P->w[i] * P->w[i] * F[i];
      for (int k = 0; k < n; k++) {
        double s = 0;
        for (int i = 0; i < m; i++)
          s += J[i * n + j] * P->w[i] * P->w[i] * J[i * n + k];
        H[j * n + k] = s;
      }
    }
    double hmax = 0;
    for (int j = 0; j < n; j++)
      hmax = fmax(hmax, H[j * n + j]);
    int improved = 0;
    while (lambda < 1e16) {
      memcpy(M, H, (size_t)n * n * sizeof(double));
      for (int j = 0; j < n; j++) {
        M[j * n + j] += lambda * fmax(H[j * n + j], 1e-12 * hmax + 1e-300);
        d[j] = -g[j];
      }
      if (solve_dense(n, M, d, ipiv) != 0) {
        lambda *= 10;
        continue;
      }
      for (int k = 0; k < n; k++)
        zn[k] = fmin(fmax(z[k] + d[k], P->u[k].lo), P->u[k].hi);
      if (trim_residual(P, zn, Fn) == 0 && cost(P, Fn) < c) {
        improved = 1;
        break;
      }
      lambda *= 4;
    }
    if (!improved) break;
    double cn = cost(P, Fn);
    stalled = c - cn <= 1e-15 * c ? stalled + 1 : 0;
    memcpy(z, zn, (size_t)n * sizeof(double));
    memcpy(F, Fn, (size_t)m * sizeof(double));
    c = cn;
    lambda = fmax(lambda / 3, 1e-12);
    if (stalled >= 5) break;
  }
done:
  free(F), free(Fn), free(J), free(H), free(g), free(d), free(zn), free(zt), free(Fa);
  free(Fb), free(M), free(ipiv);
  return c;
}
