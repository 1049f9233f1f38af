/*
 * trim.c: steady states (see trim.h and docs/trim-lin.md).
 *
 * The square system F(z) = 0 is solved by KINSOL's Newton method with a
 * line search and a difference-quotient Jacobian (dense). Newton from a
 * poor start can leave the accepted ranges or stop on a singular Jacobian,
 * so when it does not end inside the ranges at the tolerance, a bounded
 * Levenberg-Marquardt minimisation of FDC's trim cost takes over and its
 * result is polished by KINSOL again. When that minimum is not a root,
 * there is no steady state within the ranges, and it is the closest point.
 */
#include "trim.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <kinsol/kinsol.h>
#include <lapacke.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "diag.h"
#include "fdc/status.h"
#include "oppoint.h"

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

void fdc_trim_spec_init(fdc_trim_spec *spec) {
  memset(spec, 0, sizeof *spec);
  spec->kind = FDC_TRIM_DEFAULT;
  spec->g0 = 9.80665;
  spec->tol = 1e-12;
  spec->max_iter = 200;
}

/* ---- the residual ------------------------------------------------------------ */

/* Builds the state vector (and sets the free inputs) for z. 0, or 1 when z
   lies where the kinematic relations have no solution. */
static int kinematics(problem *P, const double *z) {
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
static int residual(problem *P, const double *z, double *F) {
  P->nfev++;
  for (int k = 0; k < P->nz; k++)
    if (!isfinite(z[k])) return 1;
  if (kinematics(P, z) != 0) return 1;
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

static double max_abs(const double *v, int n) {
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

static int in_range(const problem *P, const double *z) {
  for (int k = 0; k < P->nz; k++)
    if (!(z[k] >= P->u[k].lo && z[k] <= P->u[k].hi)) return 0;
  return 1;
}

/* ---- KINSOL ---------------------------------------------------------------- */

static int kin_f(N_Vector u, N_Vector f, void *data) {
  problem *P = data;
  return residual(P, N_VGetArrayPointer(u), N_VGetArrayPointer(f)) == 0 ? 0 : 1;
}

static void kin_quiet(int code, const char *module, const char *function, char *msg,
                      void *data) {
  (void)code, (void)module, (void)function, (void)msg, (void)data;
}

/* Newton from z (updated in place). Returns the KINSOL flag, or -100 when
   KINSOL could not be set up. */
static int newton(problem *P, double *z) {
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
static int jacobian(problem *P, const double *z, double *J, double *zt, double *Fa,
                    double *Fb) {
  int n = P->nz, m = P->neq;
  memcpy(zt, z, (size_t)n * sizeof(double));
  for (int j = 0; j < n; j++) {
    double h = cbrt(DBL_EPSILON) * fmax(fabs(z[j]), 1.0);
    double up = fmin(z[j] + h, P->u[j].hi), dn = fmax(z[j] - h, P->u[j].lo);
    if (up - dn <= 0) up = z[j] + h, dn = z[j] - h;
    zt[j] = up;
    if (residual(P, zt, Fa) != 0) return 1;
    zt[j] = dn;
    if (residual(P, zt, Fb) != 0) return 1;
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
static double levenberg_marquardt(problem *P, double *z) {
  int n = P->nz, m = P->neq;
  size_t sz = (size_t)(n > m ? n : m) + 1;
  double *F = calloc(sz, sizeof(double)), *Fn = calloc(sz, sizeof(double));
  double *J = calloc(sz * sz, sizeof(double)), *H = calloc(sz * sz, sizeof(double));
  double *g = calloc(sz, sizeof(double)), *d = calloc(sz, sizeof(double));
  double *zn = calloc(sz, sizeof(double)), *zt = calloc(sz, sizeof(double));
  double *Fa = calloc(sz, sizeof(double)), *Fb = calloc(sz, sizeof(double));
  double *M = calloc(sz * sz, sizeof(double));
  lapack_int *ipiv = calloc(sz, sizeof *ipiv);
  unsigned char *held = calloc(sz, 1);
  double c = INFINITY;
  if (!F || !Fn || !J || !H || !g || !d || !zn || !zt || !Fa || !Fb || !M || !ipiv ||
      !held)
    goto done;
  for (int k = 0; k < n; k++)
    z[k] = fmin(fmax(z[k], P->u[k].lo), P->u[k].hi);
  if (residual(P, z, F) != 0) goto done;
  c = cost(P, F);
  double lambda = 1e-3;
  int stalled = 0;
  for (int it = 0; it < 500 && max_abs(F, m) > P->spec->tol; it++) {
    P->iters++;
    if (jacobian(P, z, J, zt, Fa, Fb) != 0) break;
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
    /* A variable at a bound that the cost would push further out is held
       there, and the step is solved for the others: a step solved for all
       and then cut at the bound is not the best step of the others, and
       from such steps the minimum on a bound is reached only in tiny
       gradient-like steps, if at all. */
    for (int j = 0; j < n; j++)
      held[j] = (z[j] <= P->u[j].lo && g[j] > 0) || (z[j] >= P->u[j].hi && g[j] < 0);
    int improved = 0;
    while (lambda < 1e16) {
      memcpy(M, H, (size_t)n * n * sizeof(double));
      for (int j = 0; j < n; j++) {
        M[j * n + j] += lambda * fmax(H[j * n + j], 1e-12 * hmax + 1e-300);
        d[j] = -g[j];
      }
      for (int j = 0; j < n; j++) {
        if (!held[j]) continue;
        for (int k = 0; k < n; k++)
          M[j * n + k] = M[k * n + j] = 0;
        M[j * n + j] = 1;
        d[j] = 0;
      }
      if (solve_dense(n, M, d, ipiv) != 0) {
        lambda *= 10;
        continue;
      }
      for (int k = 0; k < n; k++)
        zn[k] = fmin(fmax(z[k] + d[k], P->u[k].lo), P->u[k].hi);
      if (residual(P, zn, Fn) == 0 && cost(P, Fn) < c) {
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
  free(Fb), free(M), free(ipiv), free(held);
  return c;
}

/* ---- setting the problem up -------------------------------------------------- */

static const char *kind_text(int kind) {
  switch (kind) {
  case FDC_TRIM_STEADY:
    return "steady state";
  case FDC_TRIM_LEVEL:
    return "steady wings-level flight";
  case FDC_TRIM_TURN:
    return "steady turn";
  case FDC_TRIM_PULLUP:
    return "steady pull-up";
  case FDC_TRIM_ROLL:
    return "steady roll";
  default:
    return "trim";
  }
}

#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static int
fail(fdc_trim_result *res, int status, const char *fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(res->message, sizeof res->message, fmt, ap);
  va_end(ap);
  fdc_diag_sanitize(res->message);
  res->status = status;
  return status;
}

static int add_unknown(problem *P, int what, int state, double *slot, const char *name,
                       double lo, double hi) {
  unknown *u = realloc(P->u, (size_t)(P->nz + 1) * sizeof *u);
  if (!u) return -1;
  P->u = u;
  unknown *k = &P->u[P->nz++];
  memset(k, 0, sizeof *k);
  k->what = what;
  k->state = state;
  k->slot = slot;
  k->lo = lo;
  k->hi = hi;
  snprintf(k->name, sizeof k->name, "%.*s", (int)sizeof k->name - 1, name);
  return 0;
}

static int add_equation(problem *P, int state, double weight) {
  int *e = realloc(P->eq_state, (size_t)(P->neq + 1) * sizeof *e);
  if (!e) return -1;
  P->eq_state = e;
  double *w = realloc(P->w, (size_t)(P->neq + 1) * sizeof *w);
  if (!w) return -1;
  P->w = w;
  P->eq_state[P->neq] = state;
  P->w[P->neq] = weight;
  P->neq++;
  return 0;
}

/* Describes the free-input candidates for a message about the count. */
static void candidates(fdc_model *m, const problem *P, char *buf, size_t len) {
  fdc_input_list all = {0};
  buf[0] = '\0';
  if (fdc_top_inputs(m, &all) != 0) return;
  size_t used = 0;
  for (int i = 0; i < all.n && used + 2 < len; i++) {
    int taken = 0;
    for (int k = 0; k < P->nz; k++)
      taken |= P->u[k].slot == all.slot[i];
    if (taken) continue;
    int w = snprintf(buf + used, len - used, "%s%s", used ? ", " : "", all.name[i]);
    if (w < 0 || (size_t)w >= len - used) break;
    used += (size_t)w;
  }
  fdc_input_list_free(&all);
}

/*
 * The gravity an aircraft in its own units declares: the signal g0 next to
 * its state (f16.g0 for states f16.x.*), e.g. a Constant from its data.
 * 1 with *g0 set, 0 when there is none, -1 when it is not positive.
 */
static int aircraft_g0(fdc_model *m, const char *prefix, double *g0) {
  char ref[300];
  const char *dot = strrchr(prefix, '.');
  int len = dot ? (int)(dot - prefix) : 0;
  snprintf(ref, sizeof ref, "%.*s%sg0", len, prefix, len ? "." : "");
  int s, e;
  char err[600];
  if (fdc_model_find_signal(m, ref, &s, &e, err, sizeof err) != 0) return 0;
  fdc_model_outputs(m, m->run.start, m->x0);
  double v = m->signals[s].data[e < 0 ? 0 : e];
  if (!(v > 0) || !isfinite(v)) return -1;
  *g0 = v;
  return 1;
}

static int setup(problem *P, fdc_model *m, const fdc_trim_spec *s, fdc_trim_result *res) {
  char err[700];
  P->m = m;
  P->spec = s;
  P->t = m->run.start;
  if (fdc_flight_find(m, s->states_prefix, &P->fl, err, sizeof err) != 0)
    return fail(res, FDC_ERR_USAGE, "%s", err);
  P->kind = s->kind == FDC_TRIM_DEFAULT ? (P->fl.found ? FDC_TRIM_LEVEL : FDC_TRIM_STEADY)
                                        : (int)s->kind;
  P->g0 = s->g0;
  if (!s->has_g0 && P->fl.found && aircraft_g0(m, P->fl.prefix, &P->g0) < 0)
    return fail(res, FDC_ERR_USAGE, "the aircraft's g0 signal is not a positive number");
  res->kind = P->kind;
  P->flight = P->kind != FDC_TRIM_STEADY;
  res->flight = P->flight;
  if (P->flight && !P->fl.found)
    return fail(
        res, FDC_ERR_USAGE,
        "a %s needs the flight states V alpha beta p q r psi theta phi (and H), found "
        "by element name; this diagram has none (use --kind steady, or --states "
        "PREFIX if they are named differently)",
        kind_text(P->kind));
  if (!P->flight && (s->has_V || s->has_H || s->has_psi || s->has_gamma ||
                     s->has_climb_rate || s->has_phi || s->rate != 0))
    return fail(
        res, FDC_ERR_USAGE,
        "%s: the flight condition (--V, --H, --psi, --gamma, --climb-rate, --phi, "
        "the rates) needs flight states (V alpha beta p q r psi theta phi, found by "
        "element name)%s",
        P->fl.found ? "a steady-state trim has no flight condition"
                    : "this diagram has no flight states",
        P->fl.found ? "; leave --kind steady out for a flight trim" : "");
  P->base = malloc(((size_t)m->nx + 1) * sizeof(double));
  P->x = malloc(((size_t)m->nx + 1) * sizeof(double));
  P->dx = malloc(((size_t)m->nx + 1) * sizeof(double));
  if (!P->base || !P->x || !P->dx) return fail(res, FDC_ERR_MEMORY, "out of memory");
  memcpy(P->base, m->x0, (size_t)m->nx * sizeof(double));

  /* Fixed states (1) keep their values and must still be at rest; drifting
     ones (2) keep their values and may move. */
  unsigned char *fixed = calloc((size_t)m->nx + 1, 1);
  if (!fixed) return fail(res, FDC_ERR_MEMORY, "out of memory");
  for (int pass = 1; pass <= 2; pass++) {
    char **names = pass == 1 ? s->fix_names : s->drift_names;
    int count = pass == 1 ? s->nfix : s->ndrift;
    const char *opt = pass == 1 ? "--fix" : "--drift";
    for (int i = 0; i < count; i++) {
      int k = fdc_resolve_state(m, &P->fl, names[i], err, sizeof err);
      if (k < 0) {
        free(fixed);
        return fail(res, FDC_ERR_USAGE, "%s: %s", opt, err);
      }
      int role = P->flight ? fdc_flight_role(&P->fl, k) : -1;
      /* Position drifts in flight anyway. */
      if (pass == 2 && (role == FDC_FL_XE || role == FDC_FL_YE)) continue;
      if (role >= 0) {
        free(fixed);
        return fail(res, FDC_ERR_USAGE,
                    "%s %s: a flight state is set by the kind of trim (--V, --H, --psi, "
                    "--gamma, the rates) or solved for; it cannot be fixed",
                    opt, m->state_names[k]);
      }
      if (fixed[k] && fixed[k] != pass) {
        free(fixed);
        return fail(res, FDC_ERR_USAGE, "%s is given both to --fix and to --drift",
                    m->state_names[k]);
      }
      fixed[k] = (unsigned char)pass;
    }
  }

  if (P->flight) {
    const int *ix = P->fl.idx;
    P->V = s->has_V ? s->V : m->x0[ix[FDC_FL_V]];
    P->H = s->has_H ? s->H : (ix[FDC_FL_H] >= 0 ? m->x0[ix[FDC_FL_H]] : 0.0);
    P->psi = s->has_psi ? s->psi : m->x0[ix[FDC_FL_PSI]];
    if (!(P->V > 0)) {
      free(fixed);
      return fail(res, FDC_ERR_USAGE, "the airspeed must be positive (got V = %g; --V)",
                  P->V);
    }
    if (s->has_H && ix[FDC_FL_H] < 0) {
      free(fixed);
      return fail(res, FDC_ERR_USAGE, "--H: the diagram has no state %s.H", P->fl.prefix);
    }
    P->gamma = s->has_gamma ? s->gamma : 0.0;
    if (s->has_climb_rate) {
      if (fabs(s->climb_rate) >= P->V) {
        free(fixed);
        return fail(res, FDC_ERR_USAGE, "a rate of climb of %g is not possible at V = %g",
                    s->climb_rate, P->V);
      }
      P->gamma = asin(s->climb_rate / P->V);
    }
    if (add_unknown(P, U_ALPHA, ix[FDC_FL_ALPHA], NULL, m->state_names[ix[FDC_FL_ALPHA]],
                    -15 * DEG, 30 * DEG) != 0 ||
        add_unknown(P, U_BETA, ix[FDC_FL_BETA], NULL, m->state_names[ix[FDC_FL_BETA]],
                    -30 * DEG, 30 * DEG) != 0) {
      free(fixed);
      return fail(res, FDC_ERR_MEMORY, "out of memory");
    }
    /* FDC's trim cost weights: J = Vdot^2 + 2(alphadot^2 + betadot^2) +
       5(pdot^2 + qdot^2 + rdot^2). */
    static const double weight[6] = {1,
                                     1.4142135623730951,
                                     1.4142135623730951,
                                     2.2360679774997898,
                                     2.2360679774997898,
                                     2.2360679774997898};
    for (int k = 0; k < 6; k++)
      if (add_equation(P, ix[FDC_FL_V + k], weight[k]) != 0) {
        free(fixed);
        return fail(res, FDC_ERR_MEMORY, "out of memory");
      }
  }

  /* Free inputs (and gamma). */
  int gamma_free = 0;
  for (int i = 0; i < s->nfree; i++) {
    const char *name = s->free_names[i];
    if (strcmp(name, "gamma") == 0) {
      if (!P->flight) {
        free(fixed);
        return fail(res, FDC_ERR_USAGE,
                    "--free gamma: only a flight trim has a flight-path "
                    "angle");
      }
      if (s->has_gamma || s->has_climb_rate) {
        free(fixed);
        return fail(
            res, FDC_ERR_USAGE,
            "--free gamma conflicts with --gamma/--climb-rate: gamma is either given "
            "or solved for");
      }
      if (!gamma_free &&
          add_unknown(P, U_GAMMA, -1, NULL, "gamma", -45 * DEG, 45 * DEG) != 0) {
        free(fixed);
        return fail(res, FDC_ERR_MEMORY, "out of memory");
      }
      gamma_free = 1;
      continue;
    }
    fdc_input_list l = {0};
    if (fdc_resolve_inputs(m, name, &l, err, sizeof err) != 0) {
      fdc_input_list_free(&l);
      free(fixed);
      return fail(res, FDC_ERR_USAGE, "--free: %s", err);
    }
    for (int k = 0; k < l.n; k++) {
      int dup = 0;
      for (int j = 0; j < P->nz; j++)
        dup |= P->u[j].slot == l.slot[k];
      if (!dup &&
          add_unknown(P, U_INPUT, -1, l.slot[k], l.name[k], -INFINITY, INFINITY)) {
        fdc_input_list_free(&l);
        free(fixed);
        return fail(res, FDC_ERR_MEMORY, "out of memory");
      }
    }
    fdc_input_list_free(&l);
  }

  /* Every other state is at rest, and solved for unless fixed. */
  for (int i = 0; i < m->nx; i++) {
    if (fixed[i] == 2 || (P->flight && fdc_flight_role(&P->fl, i) >= 0)) continue;
    if ((!fixed[i] &&
         add_unknown(P, U_STATE, i, NULL, m->state_names[i], -INFINITY, INFINITY) != 0) ||
        add_equation(P, i, 1.0) != 0) {
      free(fixed);
      return fail(res, FDC_ERR_MEMORY, "out of memory");
    }
  }
  free(fixed);

  if (P->nz != P->neq) {
    char cand[600];
    candidates(m, P, cand, sizeof cand);
    int nin = 0;
    for (int k = 0; k < P->nz; k++)
      nin += P->u[k].what == U_INPUT || P->u[k].what == U_GAMMA;
    int want = nin + P->neq - P->nz;
    const char *what = P->flight ? "Vdot alphadot betadot pdot qdot rdot" : "";
    char eqs[200];
    if (P->flight)
      snprintf(eqs, sizeof eqs, "%s%s", what,
               P->neq > 6 ? " and other states' rates" : "");
    else
      snprintf(eqs, sizeof eqs, "the rates of the states not drifting");
    return fail(res, FDC_ERR_USAGE,
                "the %s has %d equations (%s) but %d unknowns: %s %d input%s with --free "
                "(you gave %d)%s%s%s",
                kind_text(P->kind), P->neq, eqs, P->nz, want < nin ? "free only" : "free",
                want, want == 1 ? "" : "s", nin,
                P->flight ? ""
                          : "; a state held with --fix needs a free input, one let drift "
                            "with --drift does not",
                cand[0] ? "; inputs: " : "", cand);
  }

  /* Ranges. */
  for (int r = 0; r < s->nranges; r++) {
    const fdc_trim_range *g = &s->ranges[r];
    if (!(g->lo <= g->hi))
      return fail(res, FDC_ERR_USAGE, "--range %s: the lower limit is above the upper",
                  g->name);
    int hit = -1;
    for (int k = 0; k < P->nz && hit < 0; k++) {
      const unknown *u = &P->u[k];
      if ((u->what == U_ALPHA && strcmp(g->name, "alpha") == 0) ||
          (u->what == U_BETA && strcmp(g->name, "beta") == 0) ||
          (u->what == U_GAMMA && strcmp(g->name, "gamma") == 0) ||
          strcmp(g->name, u->name) == 0)
        hit = k;
    }
    if (hit < 0) {
      fdc_input_list l = {0};
      if (fdc_resolve_inputs(m, g->name, &l, err, sizeof err) == 0 && l.n == 1)
        for (int k = 0; k < P->nz; k++)
          if (P->u[k].slot == l.slot[0]) hit = k;
      fdc_input_list_free(&l);
    }
    if (hit < 0) {
      int st = fdc_resolve_state(m, &P->fl, g->name, err, sizeof err);
      for (int k = 0; k < P->nz && st >= 0; k++)
        if (P->u[k].what != U_INPUT && P->u[k].what != U_GAMMA && P->u[k].state == st)
          hit = k;
    }
    if (hit < 0)
      return fail(res, FDC_ERR_USAGE, "--range %s: not a trim variable of this trim",
                  g->name);
    int w = P->u[hit].what;
    double unit = g->degrees && (w == U_ALPHA || w == U_BETA || w == U_GAMMA) ? DEG : 1.0;
    P->u[hit].lo = g->lo * unit;
    P->u[hit].hi = g->hi * unit;
  }
  return FDC_OK;
}

static void problem_free(problem *P) {
  free(P->base);
  free(P->x);
  free(P->dx);
  free(P->u);
  free(P->eq_state);
  free(P->w);
}

/* ---- the trim ---------------------------------------------------------------- */

static void describe(const problem *P, char *buf, size_t len) {
  const fdc_trim_spec *s = P->spec;
  int gamma_free = 0;
  for (int k = 0; k < P->nz; k++)
    gamma_free |= P->u[k].what == U_GAMMA;
  if (!P->flight) {
    snprintf(buf, len, "%s", kind_text(P->kind));
    return;
  }
  int n = snprintf(buf, len, "%s at V = %g, H = %g", kind_text(P->kind), P->V, P->H);
  if (n < 0 || (size_t)n >= len) return;
  if (gamma_free)
    n += snprintf(buf + n, len - (size_t)n, ", gamma free");
  else if (P->gamma != 0)
    n += snprintf(buf + n, len - (size_t)n, ", gamma = %g deg", P->gamma / DEG);
  if ((size_t)n >= len) return;
  if (P->kind == FDC_TRIM_TURN)
    snprintf(buf + n, len - (size_t)n, ", turn rate %g deg/s%s", s->rate / DEG,
             s->has_phi ? " (bank angle given)" : " (coordinated)");
  else if (P->kind == FDC_TRIM_PULLUP)
    snprintf(buf + n, len - (size_t)n, ", pitch rate %g deg/s", s->rate / DEG);
  else if (P->kind == FDC_TRIM_ROLL)
    snprintf(buf + n, len - (size_t)n, ", roll rate %g deg/s about the %s axis",
             s->rate / DEG, s->body_axis_roll ? "body x" : "stability x");
}

static int fill_result(problem *P, const double *z, fdc_trim_result *res) {
  fdc_model *m = P->m;
  res->nvar = P->nz;
  res->neq = P->neq;
  res->var = calloc((size_t)P->nz + 1, sizeof *res->var);
  res->eq_name = calloc((size_t)P->neq + 1, sizeof *res->eq_name);
  res->residual = calloc((size_t)P->neq + 1, sizeof(double));
  if (!res->var || !res->eq_name || !res->residual) return -1;
  for (int k = 0; k < P->nz; k++) {
    fdc_trim_var *v = &res->var[k];
    snprintf(v->name, sizeof v->name, "%s", P->u[k].name);
    v->value = z[k];
    v->lo = P->u[k].lo;
    v->hi = P->u[k].hi;
    v->is_angle =
        P->u[k].what == U_ALPHA || P->u[k].what == U_BETA || P->u[k].what == U_GAMMA;
  }
  for (int i = 0; i < P->neq; i++) {
    res->eq_name[i] = malloc(strlen(m->state_names[P->eq_state[i]]) + 1);
    if (!res->eq_name[i]) return -1;
    strcpy(res->eq_name[i], m->state_names[P->eq_state[i]]);
  }
  /* The point reached goes into the model, and the residual is taken there.
     Where it cannot be evaluated, residual() may stop before building the
     states (a non-finite z), so they are built here: P->x would otherwise
     be from an earlier evaluation, or never written. */
  if (residual(P, z, res->residual) != 0) {
    kinematics(P, z);
    for (int i = 0; i < P->neq; i++)
      res->residual[i] = NAN;
    res->max_residual = INFINITY;
  } else {
    res->max_residual = max_abs(res->residual, P->neq);
  }
  memcpy(m->x0, P->x, (size_t)m->nx * sizeof(double));
  res->gamma = P->k_gamma;
  res->theta = P->k_theta;
  res->phi = P->k_phi;
  res->psidot = P->k_psidot;
  res->thetadot = P->k_thetadot;
  res->phidot = P->k_phidot;
  res->evaluations = P->nfev;
  res->iterations = P->iters;
  return 0;
}

/* Appends to res->message why the closest point is not a steady state. */
static void explain(problem *P, const double *z, const double *z_out, int out_found,
                    fdc_trim_result *res) {
  size_t n = strlen(res->message);
  char *b = res->message;
  size_t len = sizeof res->message;
  for (int k = 0; k < P->nz && n < len; k++) {
    const unknown *u = &P->u[k];
    int lo = z[k] <= u->lo, hi = z[k] >= u->hi;
    if (!lo && !hi) continue;
    int angle = u->what == U_ALPHA || u->what == U_BETA || u->what == U_GAMMA;
    n += (size_t)snprintf(
        b + n, len - n, "; %s is at its %s limit %g%s", u->name, lo ? "lower" : "upper",
        angle ? (lo ? u->lo : u->hi) / DEG : (lo ? u->lo : u->hi), angle ? " deg" : "");
  }
  if (out_found && n < len) {
    n += (size_t)snprintf(b + n, len - n,
                          "; a steady state outside the accepted ranges exists (");
    int first = 1;
    for (int k = 0; k < P->nz && n < len; k++) {
      const unknown *u = &P->u[k];
      if (z_out[k] >= u->lo && z_out[k] <= u->hi) continue;
      int angle = u->what == U_ALPHA || u->what == U_BETA || u->what == U_GAMMA;
      n += (size_t)snprintf(b + n, len - n, "%s%s = %g%s", first ? "" : ", ", u->name,
                            angle ? z_out[k] / DEG : z_out[k], angle ? " deg" : "");
      first = 0;
    }
    if (n < len) n += (size_t)snprintf(b + n, len - n, "); --range widens a range");
  }
  /* An equation that no trim variable moves: a frozen state, typically. */
  size_t sz = (size_t)(P->nz > P->neq ? P->nz : P->neq) + 1;
  double *J = calloc(sz * sz, sizeof(double)), *zt = calloc(sz, sizeof(double));
  double *Fa = calloc(sz, sizeof(double)), *Fb = calloc(sz, sizeof(double));
  if (J && zt && Fa && Fb && jacobian(P, z, J, zt, Fa, Fb) == 0) {
    for (int i = 0; i < P->neq && n < len; i++) {
      int zero = 1;
      for (int j = 0; j < P->nz; j++)
        zero &= J[i * P->nz + j] == 0.0;
      if (zero)
        n += (size_t)snprintf(
            b + n, len - n,
            "; the rate of %s does not depend on any trim variable (is the "
            "state frozen, e.g. by an xfix of 0?)",
            P->m->state_names[P->eq_state[i]]);
    }
  }
  /* The Jacobian left the free inputs at perturbed values: the model must
     hold the closest point as reported. */
  kinematics(P, z);
  free(J), free(zt), free(Fa), free(Fb);
}

int fdc_trim(fdc_model *m, const fdc_trim_spec *spec, fdc_trim_result *res) {
  memset(res, 0, sizeof *res);
  problem P;
  memset(&P, 0, sizeof P);
  if (setup(&P, m, spec, res) != FDC_OK) {
    problem_free(&P);
    return res->status;
  }
  int n = P.nz;
  double *z0 = calloc((size_t)n + 1, sizeof(double)),
         *z = calloc((size_t)n + 1, sizeof(double));
  double *zl = calloc((size_t)n + 1, sizeof(double)),
         *F = calloc((size_t)P.neq + 1, sizeof(double));
  if (!z0 || !z || !zl || !F) {
    free(z0), free(z), free(zl), free(F);
    problem_free(&P);
    return fail(res, FDC_ERR_MEMORY, "out of memory");
  }
  /* The start: the diagram's (or --init's) values, inside the ranges. */
  for (int k = 0; k < n; k++) {
    const unknown *u = &P.u[k];
    double v = u->what == U_INPUT   ? *u->slot
               : u->what == U_GAMMA ? 0.0
                                    : P.base[u->state];
    z0[k] = fmin(fmax(v, u->lo), u->hi);
  }
  char what[400];
  describe(&P, what, sizeof what);
  double tol = spec->tol;
  int solved = 0, out_found = 0;
  double *z_out = calloc((size_t)n + 1, sizeof(double));

  memcpy(z, z0, (size_t)n * sizeof(double));
  if (n == 0) {
    solved = residual(&P, z, F) == 0 && max_abs(F, P.neq) <= tol;
    res->method = "evaluation (nothing to solve for)";
  } else {
    newton(&P, z);
    if (residual(&P, z, F) == 0 && max_abs(F, P.neq) <= tol) {
      if (in_range(&P, z)) {
        solved = 1;
        res->method = "KINSOL (Newton, line search, difference-quotient Jacobian)";
      } else if (z_out) {
        out_found = 1;
        memcpy(z_out, z, (size_t)n * sizeof(double));
      }
    }
  }
  if (!solved && n > 0) {
    memcpy(zl, z0, (size_t)n * sizeof(double));
    levenberg_marquardt(&P, zl);
    memcpy(z, zl, (size_t)n * sizeof(double));
    if (residual(&P, z, F) == 0 && max_abs(F, P.neq) <= 1e-3) {
      newton(&P, z);
      if (residual(&P, z, F) == 0 && max_abs(F, P.neq) <= tol && in_range(&P, z)) {
        solved = 1;
        res->method = "Levenberg-Marquardt, then KINSOL (Newton, line search)";
      } else {
        memcpy(z, zl, (size_t)n * sizeof(double));
      }
    }
    if (!solved && residual(&P, z, F) == 0 && max_abs(F, P.neq) <= tol) {
      solved = 1;
      res->method = "Levenberg-Marquardt";
    }
  }
  if (fill_result(&P, z, res) != 0) {
    free(z0), free(z), free(zl), free(F), free(z_out);
    problem_free(&P);
    return fail(res, FDC_ERR_MEMORY, "out of memory");
  }
  if (solved) {
    res->status = FDC_OK;
  } else {
    int worst = 0;
    for (int i = 0; i < P.neq; i++)
      if (fabs(res->residual[i]) > fabs(res->residual[worst])) worst = i;
    if (!res->method) res->method = "Levenberg-Marquardt (bounded least squares)";
    fail(res, FDC_ERR_NO_TRIM,
         "no steady state found for the %s: the closest point has max |residual| = %.3g "
         "(rate of %s = %.3g)",
         what, res->max_residual, P.neq > 0 ? P.m->state_names[P.eq_state[worst]] : "-",
         P.neq > 0 ? res->residual[worst] : 0.0);
    explain(&P, z, z_out, out_found, res);
  }
  free(z0), free(z), free(zl), free(F), free(z_out);
  problem_free(&P);
  return res->status;
}

void fdc_trim_result_free(fdc_trim_result *res) {
  if (res->eq_name)
    for (int i = 0; i < res->neq; i++)
      free(res->eq_name[i]);
  free(res->eq_name);
  free(res->var);
  free(res->residual);
  res->eq_name = NULL;
  res->var = NULL;
  res->residual = NULL;
}

int fdc_trim_kind_parse(const char *name, fdc_trim_kind *kind) {
  static const struct {
    const char *name;
    fdc_trim_kind kind;
  } kinds[] = {{"level", FDC_TRIM_LEVEL},       {"climb", FDC_TRIM_LEVEL},
               {"wings-level", FDC_TRIM_LEVEL}, {"turn", FDC_TRIM_TURN},
               {"pullup", FDC_TRIM_PULLUP},     {"pull-up", FDC_TRIM_PULLUP},
               {"roll", FDC_TRIM_ROLL},         {"steady", FDC_TRIM_STEADY}};
  for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
    if (strcmp(name, kinds[i].name) == 0) {
      *kind = kinds[i].kind;
      return 0;
    }
  return -1;
}
