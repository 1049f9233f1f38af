/* solver.c: ARKODE time integration of a model (see solver.h). */
#include "solver.h"

#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "diag.h"
#include "settings_check.h"
#include "signals.h"
#include "fdc/status.h"

typedef struct run {
  fdc_model *m;
  const fdc_calls *stop_calls; /* what roots() evaluates (NULL: every output) */
  volatile sig_atomic_t *interrupt;
  int nonfinite; /* the right-hand side produced NaN or inf */
  double nonfinite_t;
  double *nonfinite_x; /* the (stage) state it was given: nx values */
  void *mem;
  int implicit;
  SUNContext ctx;
  N_Vector y;
  SUNMatrix A;
  SUNLinearSolver LS;
  int *root_info;   /* nstops flags: which stop condition ARKODE found */
  int block_failed; /* a block returned FDC_BLOCK_FAIL (m->failed) */
  int block_retried;
  int step_carried;
  /* a sample hit set the first step (carry_step) */ /* the last right-hand side met
                                                        FDC_BLOCK_RETRY */
  double block_t;                                    /* when */
  double retry_t;                                    /* where the last retry restarted */
} run;

/* A block's status other than OK in the right-hand side: a retry asks
   ARKODE for a smaller step (a positive return is a recoverable error),
   a failure stops the run. */
static int block_status(run *r, int st, double t) {
  r->block_t = t;
  if (st > 0) {
    r->block_retried = 1;
    return 1;
  }
  r->block_failed = 1;
  return -1;
}

static int rhs(realtype t, N_Vector y, N_Vector ydot, void *user) {
  run *r = user;
  fdc_model *m = r->m;
  double *dx = NV_DATA_S(ydot);
  int st = fdc_model_derivatives(m, t, NV_DATA_S(y), dx);
  if (st != FDC_BLOCK_OK) return block_status(r, st, t);
  r->block_retried = 0;
  for (int i = 0; i < m->nx; i++) {
    if (!isfinite(dx[i])) {
      if (!r->nonfinite) {
        r->nonfinite_t = t;
        memcpy(r->nonfinite_x, N_VGetArrayPointer(y), (size_t)m->nx * sizeof(double));
      }
      r->nonfinite = 1;
      return -1;
    }
  }
  if (r->interrupt && *r->interrupt) return -1;
  return 0;
}

static double stop_value(const fdc_model *m, const fdc_stop_condition *c) {
  return m->signals[c->signal].data[c->element];
}

static int roots(realtype t, N_Vector y, realtype *g, void *user) {
  run *r = user;
  fdc_model *m = r->m;
  /* Only what the stop conditions read: the solver calls this after
     every step. */
  int st = fdc_model_outputs_of(m, r->stop_calls, t, NV_DATA_S(y));
  if (st != FDC_BLOCK_OK) {
    block_status(r, FDC_BLOCK_FAIL, t); /* no smaller step for a root search */
    return -1;
  }
  for (int i = 0; i < m->nstops; i++)
    g[i] = stop_value(m, &m->stops[i]) - m->stops[i].threshold;
  return 0;
}

/*
 * Three of the serial vector's operations, as ARKODE calls them for every
 * step. SUNDIALS 6.4 makes each linear combination one scale and nvec - 1
 * linear sums through the vector's operation table, which for the dozen
 * states of an aircraft cost more than the arithmetic (a third of a
 * Beaver flight's instructions). These do the same arithmetic in the same
 * order, so every run gives the same bits as before: z = c0 X0, then z =
 * z + ci Xi for i = 1, 2, ... (a product and a sum, each rounded), the
 * scale with its own cases, the WRMS norm's sum in index order. (SUNDIALS'
 * own fused operation is not that: for two vectors with c0 = c1 it
 * computes c0 (X0 + X1).)
 */
static int linear_combination(int nvec, realtype *c, N_Vector *X, N_Vector z) {
  if (nvec < 1) return -1;
  sunindextype n = NV_LENGTH_S(z);
  double *zd = NV_DATA_S(z);
  int z_is_term = 0; /* a later term that is z reads the sum so far */
  for (int i = 1; i < nvec; i++)
    z_is_term |= X[i] == z;
  if (!z_is_term && nvec <= 16) {
    const double *xd[16];
    for (int i = 0; i < nvec; i++)
      xd[i] = NV_DATA_S(X[i]);
    for (sunindextype j = 0; j < n; j++) {
      double sum = c[0] * xd[0][j];
      for (int i = 1; i < nvec; i++)
        sum = sum + c[i] * xd[i][j];
      zd[j] = sum;
    }
    return 0;
  }
  const double *x0 = NV_DATA_S(X[0]);
  for (sunindextype j = 0; j < n; j++)
    zd[j] = c[0] * x0[j];
  for (int i = 1; i < nvec; i++) {
    const double *xd = NV_DATA_S(X[i]);
    for (sunindextype j = 0; j < n; j++)
      zd[j] = zd[j] + c[i] * xd[j];
  }
  return 0;
}

static void scale(realtype c, N_Vector x, N_Vector z) {
  sunindextype n = NV_LENGTH_S(x);
  const double *xd = NV_DATA_S(x);
  double *zd = NV_DATA_S(z);
  if (z == x) {
    for (sunindextype j = 0; j < n; j++)
      zd[j] *= c;
  } else if (c == 1.0) {
    for (sunindextype j = 0; j < n; j++)
      zd[j] = xd[j];
  } else if (c == -1.0) {
    for (sunindextype j = 0; j < n; j++)
      zd[j] = -xd[j];
  } else {
    for (sunindextype j = 0; j < n; j++)
      zd[j] = c * xd[j];
  }
}

static realtype wrms_norm(N_Vector x, N_Vector w) {
  sunindextype n = NV_LENGTH_S(x);
  const double *xd = NV_DATA_S(x), *wd = NV_DATA_S(w);
  double sum = 0.0;
  for (sunindextype j = 0; j < n; j++) {
    double p = xd[j] * wd[j];
    sum += p * p;
  }
  sum /= (double)n;
  return sum <= 0.0 ? 0.0 : sqrt(sum);
}

/* ARKODE prints its own messages by default; fdcrun words its own. */
static void quiet(int code, const char *module, const char *function, char *msg,
                  void *data) {
  (void)code, (void)module, (void)function, (void)msg, (void)data;
}

/* The stop conditions as roots, each found only in its own direction. */
static int init_roots(run *r) {
  fdc_model *m = r->m;
  if (m->nstops == 0) return 0;
  int *dir = malloc((size_t)m->nstops * sizeof *dir);
  r->root_info = calloc((size_t)m->nstops, sizeof *r->root_info);
  if (!dir || !r->root_info) {
    free(dir);
    return -1;
  }
  for (int i = 0; i < m->nstops; i++)
    dir[i] = m->stops[i].above ? 1 : -1;
  int rc = 0;
  if (r->implicit) {
    rc |= ARKStepRootInit(r->mem, m->nstops, roots);
    rc |= ARKStepSetRootDirection(r->mem, dir);
    rc |= ARKStepSetNoInactiveRootWarn(r->mem);
  } else {
    rc |= ERKStepRootInit(r->mem, m->nstops, roots);
    rc |= ERKStepSetRootDirection(r->mem, dir);
    rc |= ERKStepSetNoInactiveRootWarn(r->mem);
  }
  free(dir); /* ARKODE keeps its own copy */
  return rc == 0 ? 0 : -1;
}

static int create(run *r, double t0, const fdc_run_config *x) {
  fdc_model *m = r->m;
  r->nonfinite_x = malloc((size_t)m->nx * sizeof *r->nonfinite_x);
  if (!r->nonfinite_x) return -1;
  if (SUNContext_Create(NULL, &r->ctx) != 0) return -1;
  r->y = N_VNew_Serial(m->nx, r->ctx);
  if (!r->y) return -1;
  /* ARKODE's vectors are clones of y and take its operations. */
  r->y->ops->nvlinearcombination = linear_combination;
  r->y->ops->nvscale = scale;
  r->y->ops->nvwrmsnorm = wrms_norm;
  memcpy(N_VGetArrayPointer(r->y), m->work_x, (size_t)m->nx * sizeof(double));
  r->implicit = x->method == FDC_METHOD_IMPLICIT;
  int rc = 0;
  if (!r->implicit) {
    r->mem = ERKStepCreate(rhs, t0, r->y, r->ctx);
    if (!r->mem) return -1;
    rc |= ERKStepSetUserData(r->mem, r);
    rc |= ERKStepSetErrHandlerFn(r->mem, quiet, r);
    rc |= ERKStepSStolerances(r->mem, x->rtol, x->atol);
    if (x->table[0])
      rc |= ERKStepSetTableName(r->mem, x->table);
    else if (x->order > 0)
      rc |= ERKStepSetOrder(r->mem, x->order);
    if (x->step > 0) rc |= ERKStepSetFixedStep(r->mem, x->step);
    if (x->max_step > 0) rc |= ERKStepSetMaxStep(r->mem, x->max_step);
    rc |= ERKStepSetMaxNumSteps(r->mem, x->max_steps);
  } else {
    r->mem = ARKStepCreate(NULL, rhs, t0, r->y, r->ctx);
    if (!r->mem) return -1;
    rc |= ARKStepSetUserData(r->mem, r);
    rc |= ARKStepSetErrHandlerFn(r->mem, quiet, r);
    rc |= ARKStepSStolerances(r->mem, x->rtol, x->atol);
    r->A = SUNDenseMatrix(m->nx, m->nx, r->ctx);
    r->LS = SUNLinSol_Dense(r->y, r->A, r->ctx);
    if (!r->A || !r->LS) return -1;
    rc |= ARKStepSetLinearSolver(r->mem, r->LS, r->A);
    /* A fresh Newton matrix every step: with ARKODE's default reuse (up
       to 20 steps) the stage solutions of SUNDIALS 6.4 were off by far
       more than the tolerances asked for (a linear oscillator at rtol
       1e-6 came out 1.7e-4 wrong; every step: 2.4e-7). */
    rc |= ARKStepSetLSetupFrequency(r->mem, 1);
    if (x->table[0])
      rc |= ARKStepSetTableName(r->mem, x->table, "ARKODE_ERK_NONE");
    else if (x->order > 0)
      rc |= ARKStepSetOrder(r->mem, x->order);
    if (x->step > 0) rc |= ARKStepSetFixedStep(r->mem, x->step);
    if (x->max_step > 0) rc |= ARKStepSetMaxStep(r->mem, x->max_step);
    rc |= ARKStepSetMaxNumSteps(r->mem, x->max_steps);
  }
  if (init_roots(r) != 0) rc = -1;
  return rc == 0 ? 0 : -1;
}

static int set_stop(run *r, double t) {
  return r->implicit ? ARKStepSetStopTime(r->mem, t) : ERKStepSetStopTime(r->mem, t);
}

static int advance(run *r, double tout, double *tret) {
  return r->implicit ? ARKStepEvolve(r->mem, tout, r->y, tret, ARK_NORMAL)
                     : ERKStepEvolve(r->mem, tout, r->y, tret, ARK_NORMAL);
}

static int restart(run *r, double t) {
  return r->implicit ? ARKStepReset(r->mem, t, r->y) : ERKStepReset(r->mem, t, r->y);
}

/* ARKODE's Evolve can return success with tret = tout when it took no
   step at all (a first step sized 0 leaves it at t0, and its failed
   interpolation to tout is only reported to the error handler): a row is
   written only from a time the solver has really reached. */
static int reached(run *r, double tret) {
  double tcur = tret;
  if (r->implicit)
    ARKStepGetCurrentTime(r->mem, &tcur);
  else
    ERKStepGetCurrentTime(r->mem, &tcur);
  return tcur >= tret - 4 * DBL_EPSILON * fmax(1.0, fabs(tret));
}

/* Why the solver could not move from t: the state whose derivative is
   largest against the tolerances, in the user's terms. */
static void not_reached(run *r, double t, const double *y, const fdc_run_config *x,
                        fdc_run_result *res) {
  fdc_model *m = r->m;
  double *dx = malloc((size_t)m->nx * sizeof *dx);
  int worst = 0;
  double rate = 0;
  if (dx) {
    fdc_model_derivatives(m, t, y, dx);
    for (int i = 0; i < m->nx; i++) {
      double scaled = fabs(dx[i]) / (x->rtol * fabs(y[i]) + x->atol);
      if (scaled > rate) {
        rate = scaled;
        worst = i;
      }
    }
    rate = dx[worst];
  }
  res->status = res->exit_code = FDC_ERR_SOLVER;
  snprintf(
      res->message, sizeof res->message,
      "simulation failed at t = %.10g: the derivatives are too large for the "
      "tolerances: state '%s' changes at %.3g per unit time, and no step a double can "
      "hold keeps its error within rtol %g, atol %g (scale the model's units or "
      "loosen the tolerances); output kept up to t = %.10g",
      t, dx ? m->state_names[worst] : "?", rate, x->rtol, x->atol, res->t_end);
  free(dx);
}

/* An ARKODE failure in the user's terms: what happened and what to do. */
static void failure_reason(int flag, const fdc_run_config *x, char *why, size_t len) {
  switch (flag) {
  case ARK_TOO_MUCH_WORK:
    snprintf(why, len,
             "the solver took max-steps=%ld steps without reaching the next output time "
             "(raise max-steps, or loosen the tolerances if the model is stiff: method "
             "implicit)",
             x->max_steps);
    break;
  case ARK_TOO_MUCH_ACC:
    snprintf(why, len,
             "the tolerances (rtol %g, atol %g) are tighter than double arithmetic can "
             "meet here: loosen them",
             x->rtol, x->atol);
    break;
  case ARK_ERR_FAILURE:
    snprintf(why, len,
             "the step size shrank to nothing without meeting the tolerances (the model "
             "may jump or be discontinuous here: declare the event, or loosen the "
             "tolerances)");
    break;
  case ARK_CONV_FAILURE:
  case ARK_NLS_SETUP_RECVR:
    snprintf(why, len,
             "the implicit method's Newton iteration did not converge, even with smaller "
             "steps (try method erk, or smaller max-step)");
    break;
  case ARK_LSETUP_FAIL:
  case ARK_LSOLVE_FAIL:
    snprintf(why, len,
             "the implicit method's linear solve failed (its Jacobian is singular here): "
             "try method erk");
    break;
  case ARK_RHSFUNC_FAIL:
  case ARK_FIRST_RHSFUNC_ERR:
  case ARK_REPTD_RHSFUNC_ERR:
  case ARK_UNREC_RHSFUNC_ERR:
    snprintf(why, len, "the model's derivatives could not be evaluated");
    break;
  case ARK_RTFUNC_FAIL:
    snprintf(why, len, "a stop condition could not be evaluated");
    break;
  case ARK_MEM_FAIL:
    snprintf(why, len, "out of memory");
    break;
  case ARK_TOO_CLOSE:
    snprintf(why, len,
             "the next output time is too close to the current one for a double to tell "
             "apart (use a larger dt-out or times nearer 0)");
    break;
  default:
    snprintf(why, len,
             "the solver stopped with an error fdc has no words for (ARKODE flag %d): "
             "please report it with the diagram",
             flag);
    break;
  }
}

/* Most retries in a row at one time before a block's retry fails the run. */
enum { MAX_RETRIES = 20 };

/*
 * ERKStep (SUNDIALS 6.4) gives up on any nonzero return of the right-hand
 * side, a positive one too; a block's retry is honoured here instead: the
 * integration restarts at the last accepted step t (where ARKODE left y)
 * with a quarter of the step it tried, at most MAX_RETRIES times in a row
 * at one t. 1 when it restarted, 0 when no smaller step is to be had.
 */
static int retry_smaller(run *r, double t, double fixed_step, int *left) {
  if (t > r->retry_t) *left = MAX_RETRIES; /* progress since the last retry */
  r->retry_t = t;
  if (fixed_step > 0 || (*left)-- <= 0) return 0;
  double h = 0;
  if (r->implicit)
    ARKStepGetCurrentStep(r->mem, &h);
  else
    ERKStepGetCurrentStep(r->mem, &h);
  if (!(h > 0) || restart(r, t) != 0) return 0;
  int rc = r->implicit ? ARKStepSetInitStep(r->mem, 0.25 * h)
                       : ERKStepSetInitStep(r->mem, 0.25 * h);
  r->block_retried = 0;
  return rc == 0;
}

/* After a retry's restart has gone well: later restarts (events) estimate
   their first step again. */
static void unforce_step(run *r) {
  if (r->implicit)
    ARKStepSetInitStep(r->mem, 0.0);
  else
    ERKStepSetInitStep(r->mem, 0.0);
}

/*
 * The first step after a restart. At a sample hit (noise sampled at 100 Hz
 * restarts the solver 100 times a second) the step the solver was about to
 * take is carried over, instead of ARKODE estimating a first step again
 * (its estimate costs right-hand sides and starts small); the error test
 * still shrinks it when the hit changed too much. At any other event the
 * first step is estimated afresh.
 */
static void carry_step(run *r, int hit) {
  double h = 0.0;
  if (hit) {
    if (r->implicit)
      ARKStepGetCurrentStep(r->mem, &h);
    else
      ERKStepGetCurrentStep(r->mem, &h);
  }
  if (!(h > 0.0)) h = 0.0;
  /* a diagram without sampled blocks never gets here with a step to
     carry, and its runs stay exactly as they were */
  if (h == 0.0 && !r->step_carried) return;
  r->step_carried = h > 0.0;
  if (r->implicit)
    ARKStepSetInitStep(r->mem, h);
  else
    ERKStepSetInitStep(r->mem, h);
}

static void counters(run *r, fdc_run_result *res) {
  long steps = 0, fe = 0, fi = 0;
  if (!r->mem) return;
  if (r->implicit) {
    ARKStepGetNumSteps(r->mem, &steps);
    ARKStepGetNumRhsEvals(r->mem, &fe, &fi);
    fe += fi;
  } else {
    ERKStepGetNumSteps(r->mem, &steps);
    ERKStepGetNumRhsEvals(r->mem, &fe);
  }
  res->steps = steps;
  res->rhs_evals = fe;
}

static void destroy(run *r) {
  if (r->mem) {
    if (r->implicit)
      ARKStepFree(&r->mem);
    else
      ERKStepFree(&r->mem);
  }
  if (r->LS) SUNLinSolFree(r->LS);
  if (r->A) SUNMatDestroy(r->A);
  if (r->y) N_VDestroy(r->y);
  if (r->ctx) SUNContext_Free(&r->ctx);
  free(r->root_info);
  free(r->nonfinite_x);
}

/*
 * The run's end when a block returned other than OK (m->failed): located
 * at the block's element, with its reason. Outside the solver's
 * right-hand side a retry is a failure too.
 */
static int block_failure(const fdc_model *m, double t, fdc_run_result *res) {
  const fdc_model_block *mb = (const fdc_model_block *)m->failed; /* b comes first */
  const char *why = mb->b.message[0]       ? mb->b.message
                    : m->failed_status > 0 ? "a value outside the block's domain"
                                           : "the block failed";
  char kept[80] = "no output rows written";
  if (res->rows > 0)
    snprintf(kept, sizeof kept, "output kept up to t = %.10g", res->t_end);
  res->status = res->exit_code = FDC_ERR_SOLVER;
  res->located = 1;
  if (mb->line > 0)
    snprintf(res->message, sizeof res->message,
             "%s:%ld: error: simulation failed at t = %.10g: block '%s' (%s): %s; %s",
             mb->file, mb->line, t, mb->path, mb->b.type->name, why, kept);
  else
    snprintf(res->message, sizeof res->message,
             "%s: error: simulation failed at t = %.10g: block '%s' (%s): %s; %s",
             mb->file ? mb->file : "fdc", t, mb->path, mb->b.type->name, why, kept);
  return res->status;
}

/* Where the rows go, and what a row evaluates (NULL: every output). */
typedef struct rows_to {
  const fdc_sink *sink;
  const fdc_calls *calls;
} rows_to;

static int write_row(const rows_to *to, fdc_model *m, double t, const double *x,
                     fdc_run_result *res) {
  const fdc_sink *sink = to->sink;
  if (fdc_model_outputs_of(m, to->calls, t, x) != FDC_BLOCK_OK) {
    block_failure(m, t, res);
    return -1;
  }
  if (sink && sink->row && sink->row(sink->ctx, m, t) != 0) {
    res->status = FDC_ERR_IO;
    res->exit_code = FDC_ERR_IO;
    snprintf(res->message, sizeof res->message, "writing the output at t = %g failed", t);
    return -1;
  }
  res->t_end = t;
  res->rows++;
  /* The state at t_end, for a caller that goes on from there (api.c). */
  if (x != m->work_x) memcpy(m->work_x, x, (size_t)m->nx * sizeof *x);
  return 0;
}

/* Stop conditions already true at the start end the run at once. */
static int initial_stop(const fdc_model *m) {
  for (int i = 0; i < m->nstops; i++) {
    double v = stop_value(m, &m->stops[i]);
    if (m->stops[i].above ? v > m->stops[i].threshold : v < m->stops[i].threshold)
      return i;
  }
  return -1;
}

/* The run was asked to stop (by a signal, when the flag holds its number). */
static void interrupted(int flag, double t, fdc_run_result *res) {
  res->status = res->exit_code = FDC_ERR_INTERRUPT;
  int n = snprintf(res->message, sizeof res->message, "interrupted at t = %.10g", t);
  const char *name = fdc_signal_name(flag);
  if (name && n > 0 && (size_t)n < sizeof res->message)
    snprintf(res->message + n, sizeof res->message - (size_t)n, " (%s)", name);
  if (res->rows > 0 && res->t_end < t) {
    n = (int)strlen(res->message);
    snprintf(res->message + n, sizeof res->message - (size_t)n,
             "; output kept up to t = %.10g", res->t_end);
  }
}

static void fired(fdc_model *m, int which, double t, fdc_run_result *res) {
  const fdc_stop_condition *c = &m->stops[which];
  res->stop_fired = which;
  res->status = FDC_OK;
  res->exit_code = c->exit_code;
  snprintf(res->message, sizeof res->message, "stop condition '%s' reached at t = %.10g",
           c->text, t);
}

static int stop_holds(const fdc_model *m, const fdc_stop_condition *c) {
  double v = stop_value(m, c);
  return c->above ? v > c->threshold : v < c->threshold;
}

/* Without states the signals are known functions of time: where a stop
   condition that held at neither lo nor before holds at hi, bisection finds
   the first time it holds, to the resolution of a double. Returns the
   earliest such time over the conditions, *which the one found there. */
static double first_stop_between(fdc_model *m, double lo, double hi, int *which) {
  double first = INFINITY;
  *which = -1;
  fdc_model_outputs(m, hi, m->work_x);
  for (int i = 0; i < m->nstops; i++) {
    if (!stop_holds(m, &m->stops[i])) continue;
    double a = lo, b = hi;
    while (b - a > 2 * DBL_EPSILON * fmax(fabs(a), fabs(b))) {
      double mid = a + 0.5 * (b - a);
      if (mid <= a || mid >= b) break;
      fdc_model_outputs(m, mid, m->work_x);
      if (stop_holds(m, &m->stops[i]))
        b = mid;
      else
        a = mid;
    }
    if (b < first) {
      first = b;
      *which = i;
    }
    fdc_model_outputs(m, hi, m->work_x);
  }
  return first;
}

/* A stop condition that first holds inside (lo, hi), where the sampled
   blocks hold their values: its row written and the run ended there. 1
   when the run ended (res says how), 0 when no condition held before hi. */
static int stop_inside(fdc_model *m, const rows_to *sink, double lo, double hi,
                       fdc_run_result *res) {
  if (m->nstops == 0) return 0;
  m->t_segment = lo;
  int s = -1;
  double t_stop = first_stop_between(m, lo, hi, &s);
  if (s < 0 || !(t_stop < hi)) return 0;
  if (write_row(sink, m, t_stop, m->work_x, res) == 0) fired(m, s, t_stop, res);
  return 1;
}

static int simulate_algebraic(fdc_model *m, const rows_to *sink,
                              volatile sig_atomic_t *interrupt, fdc_run_result *res) {
  /* No states: evaluate at each output time after the start (whose row
     the caller wrote), and between two of them find a stop condition's
     crossing by bisection; events and sample hits still split time. */
  const fdc_run_config *x = &m->run;
  double t_prev = x->start;
  for (long k = 1;; k++) {
    double t = x->start + (double)k * x->dt_out;
    if (t > x->stop || x->stop - t < 1e-12 * fabs(x->stop)) t = x->stop;
    /* The sample hits up to this row's time, the one at it included. */
    while (fdc_model_hit_due(m, t)) {
      double th = fmin(fdc_model_next_hit(m), t);
      if (stop_inside(m, sink, t_prev, th, res)) return res->status;
      m->t_segment = th;
      if (fdc_model_sample(m, th, m->work_x) != FDC_BLOCK_OK)
        return block_failure(m, th, res);
      t_prev = th;
    }
    if (stop_inside(m, sink, t_prev, t, res)) return res->status;
    m->t_segment = t;
    if (write_row(sink, m, t, m->work_x, res) != 0) return res->status;
    int s = initial_stop(m);
    if (s >= 0) {
      fired(m, s, t, res);
      return res->status;
    }
    t_prev = t;
    if (interrupt && *interrupt) {
      interrupted(*interrupt, t, res);
      return res->status;
    }
    if (t >= x->stop) break;
  }
  return FDC_OK;
}

static int simulate(fdc_model *m, const double *x0, const rows_to *to,
                    volatile sig_atomic_t *interrupt, fdc_run_result *res) {
  const fdc_sink *sink = to->sink;
  memset(res, 0, sizeof *res);
  res->stop_fired = -1;
  const fdc_run_config *x = &m->run;
  memcpy(m->work_x, x0 ? x0 : m->x0, (size_t)m->nx * sizeof(double));
  m->t_segment = x->start;
  /* fdc_cli_load refuses these before anything runs; a caller that did not
     go through it still gets no header and no row. */
  if (fdc_settings_check_model(m, res->message, sizeof res->message) != 0) {
    res->status = res->exit_code = FDC_ERR_SOLVER;
    return res->status;
  }
  if (sink && sink->begin && sink->begin(sink->ctx, m) != 0) {
    res->status = res->exit_code = FDC_ERR_IO;
    snprintf(res->message, sizeof res->message, "writing the output header failed");
    return res->status;
  }
  if (m->nsampled > 0 && fdc_model_start_samples(m, x->start, m->work_x) != FDC_BLOCK_OK)
    return block_failure(m, x->start, res);
  if (write_row(to, m, x->start, m->work_x, res) != 0) return res->status;
  int s0 = initial_stop(m);
  if (s0 >= 0) {
    fired(m, s0, x->start, res);
    return res->status;
  }
  if (m->nx == 0) return simulate_algebraic(m, to, interrupt, res);

  run r;
  memset(&r, 0, sizeof r);
  r.m = m;
  r.stop_calls = fdc_plan_stop_calls(m);
  r.interrupt = interrupt;
  r.retry_t = -INFINITY;
  if (create(&r, x->start, x) != 0) {
    destroy(&r);
    res->status = res->exit_code = FDC_ERR_SOLVER;
    snprintf(res->message, sizeof res->message, "the solver could not be set up");
    return res->status;
  }
  double t = x->start;
  long k_out = 1;
  int retries_left = MAX_RETRIES;
  double next_event = fdc_model_next_event(m, t);
  /* Output times are start + k dt, computed by product so they do not drift. */
  for (;;) {
    double t_out = x->start + (double)k_out * x->dt_out;
    if (t_out > x->stop || x->stop - t_out < 1e-12 * fabs(x->stop)) t_out = x->stop;
    double target = t_out < next_event ? t_out : next_event;
    /* A sample hit within rounding of the output time is taken there. */
    if (m->nsampled > 0 &&
        fabs(fdc_model_next_hit(m) - t_out) <= 1e-12 * fmax(1.0, fabs(t_out)))
      target = t_out;
    set_stop(&r, target);
    double tret = t;
    int flag = advance(&r, target, &tret);
    double *y = N_VGetArrayPointer(r.y);
    if (flag < 0 && r.block_retried && !r.block_failed && !(interrupt && *interrupt) &&
        retry_smaller(&r, tret, x->step, &retries_left)) {
      t = tret;
      continue;
    }
    if (flag >= 0 && retries_left < MAX_RETRIES) {
      retries_left = MAX_RETRIES;
      unforce_step(&r);
    }
    if (flag < 0) {
      counters(&r, res);
      if (interrupt && *interrupt) {
        interrupted(*interrupt, tret, res);
      } else if (r.block_failed || r.block_retried) {
        block_failure(m, r.block_t, res);
      } else if (r.nonfinite) {
        /* The blocks again, at the state the solver tried: the first whose
           state, output or derivative is not finite is named. */
        char what[400] = "";
        const fdc_model_block *b =
            fdc_model_find_nonfinite(m, r.nonfinite_t, r.nonfinite_x, what, sizeof what);
        res->status = res->exit_code = FDC_ERR_SOLVER;
        if (b)
          snprintf(res->message, sizeof res->message,
                   "simulation failed at t = %.10g: block '%s' (%s): %s (the model "
                   "diverges here, or the block divided by zero); output kept up to "
                   "t = %.10g",
                   r.nonfinite_t, b->path, b->b.type->name, what, res->t_end);
        else
          snprintf(res->message, sizeof res->message,
                   "simulation failed at t = %.10g: a derivative was not a finite number "
                   "(the model diverges here); output kept up to t = %.10g",
                   r.nonfinite_t, res->t_end);
      } else {
        char why[300];
        failure_reason(flag, x, why, sizeof why);
        res->status = res->exit_code = FDC_ERR_SOLVER;
        snprintf(res->message, sizeof res->message,
                 "simulation failed at t = %.10g: %s; output kept up to t = %.10g", tret,
                 why, res->t_end);
        if (flag == ARK_MEM_FAIL) res->exit_code = FDC_ERR_MEMORY;
      }
      destroy(&r);
      return res->status;
    }
    if (!reached(&r, tret)) {
      counters(&r, res);
      double tcur = t;
      if (r.implicit)
        ARKStepGetCurrentTime(r.mem, &tcur);
      else
        ERKStepGetCurrentTime(r.mem, &tcur);
      /* The state where the solver stands, tcur, into r.y. */
      if (r.implicit)
        ARKStepGetDky(r.mem, tcur, 0, r.y);
      else
        ERKStepGetDky(r.mem, tcur, 0, r.y);
      not_reached(&r, tcur, N_VGetArrayPointer(r.y), x, res);
      destroy(&r);
      return res->status;
    }
    t = tret;
    if (flag == ARK_ROOT_RETURN) {
      int which = 0;
      if (r.implicit)
        ARKStepGetRootInfo(r.mem, r.root_info);
      else
        ERKStepGetRootInfo(r.mem, r.root_info);
      for (int i = 0; i < m->nstops; i++)
        if (r.root_info[i]) {
          which = i;
          break;
        }
      counters(&r, res);
      /* A crossing that lands on an output time is found a rounding error
         after the row written there: that row is the stop row. */
      int just_written = res->rows > 0 && t - res->t_end <= 1e-12 * fmax(1.0, fabs(t));
      if (just_written || write_row(to, m, t, y, res) == 0) fired(m, which, t, res);
      destroy(&r);
      return res->status;
    }
    int hit = m->nsampled > 0 && fdc_model_hit_due(m, t);
    if (t >= next_event || hit) {
      /* Exactly at a discontinuity: the next segment starts here, fresh. */
      m->t_segment = t;
      if (hit && fdc_model_sample(m, t, y) != FDC_BLOCK_OK) {
        counters(&r, res);
        block_failure(m, t, res);
        break;
      }
      restart(&r, t);
      if (x->step <= 0) carry_step(&r, hit);
      next_event = fdc_model_next_event(m, t);
    }
    if (t >= t_out) {
      if (write_row(to, m, t, y, res) != 0) break;
      k_out++;
      if (t >= x->stop) break;
    }
    if (interrupt && *interrupt) {
      interrupted(*interrupt, t, res);
      break;
    }
  }
  counters(&r, res);
  destroy(&r);
  return res->status;
}

int fdc_simulate_rows(fdc_model *m, const double *x0, const fdc_sink *sink,
                      const fdc_calls *rows, volatile sig_atomic_t *interrupt,
                      fdc_run_result *res) {
  rows_to to = {sink, rows};
  int status = simulate(m, x0, &to, interrupt, res);
  /* The message may quote a block's words about a value from a file. */
  fdc_diag_sanitize(res->message);
  return status;
}

int fdc_simulate(fdc_model *m, const double *x0, const fdc_sink *sink,
                 volatile sig_atomic_t *interrupt, fdc_run_result *res) {
  return fdc_simulate_rows(m, x0, sink, NULL, interrupt, res);
}
