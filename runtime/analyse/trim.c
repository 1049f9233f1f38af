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

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fdc/status.h"
#include "trim_problem.h"

void fdc_trim_spec_init(fdc_trim_spec *spec) {
  memset(spec, 0, sizeof *spec);
  spec->kind = FDC_TRIM_DEFAULT;
  spec->g0 = 9.80665;
  spec->tol = 1e-12;
  spec->max_iter = 200;
}

/* ---- the trim ---------------------------------------------------------------- */

static void describe(const problem *P, char *buf, size_t len) {
  const fdc_trim_spec *s = P->spec;
  int gamma_free = 0;
  for (int k = 0; k < P->nz; k++)
    gamma_free |= P->u[k].what == U_GAMMA;
  if (!P->flight) {
    snprintf(buf, len, "%s", trim_kind_text(P->kind));
    return;
  }
  int n = snprintf(buf, len, "%s at V = %g, H = %g", trim_kind_text(P->kind), P->V, P->H);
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
     Where it cannot be evaluated, trim_residual() may stop before building the
     states (a non-finite z), so they are built here: P->x would otherwise
     be from an earlier evaluation, or never written. */
  if (trim_residual(P, z, res->residual) != 0) {
    trim_kinematics(P, z);
    for (int i = 0; i < P->neq; i++)
      res->residual[i] = NAN;
    res->max_residual = INFINITY;
  } else {
    res->max_residual = trim_max_abs(res->residual, P->neq);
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
  if (J && zt && Fa && Fb && trim_jacobian(P, z, J, zt, Fa, Fb) == 0) {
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
  trim_kinematics(P, z);
  free(J), free(zt), free(Fa), free(Fb);
}

int fdc_trim(fdc_model *m, const fdc_trim_spec *spec, fdc_trim_result *res) {
  memset(res, 0, sizeof *res);
  problem P;
  memset(&P, 0, sizeof P);
  if (trim_setup(&P, m, spec, res) != FDC_OK) {
    trim_problem_free(&P);
    return res->status;
  }
  int n = P.nz;
  double *z0 = calloc((size_t)n + 1, sizeof(double)),
         *z = calloc((size_t)n + 1, sizeof(double));
  double *zl = calloc((size_t)n + 1, sizeof(double)),
         *F = calloc((size_t)P.neq + 1, sizeof(double));
  if (!z0 || !z || !zl || !F) {
    free(z0), free(z), free(zl), free(F);
    trim_problem_free(&P);
    return trim_fail(res, FDC_ERR_MEMORY, "out of memory");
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
    solved = trim_residual(&P, z, F) == 0 && trim_max_abs(F, P.neq) <= tol;
    res->method = "evaluation (nothing to solve for)";
  } else {
    trim_newton(&P, z);
    if (trim_residual(&P, z, F) == 0 && trim_max_abs(F, P.neq) <= tol) {
      if (trim_in_range(&P, z)) {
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
    trim_levenberg_marquardt(&P, zl);
    memcpy(z, zl, (size_t)n * sizeof(double));
    if (trim_residual(&P, z, F) == 0 && trim_max_abs(F, P.neq) <= 1e-3) {
      trim_newton(&P, z);
      if (trim_residual(&P, z, F) == 0 && trim_max_abs(F, P.neq) <= tol &&
          trim_in_range(&P, z)) {
        solved = 1;
        res->method = "Levenberg-Marquardt, then KINSOL (Newton, line search)";
      } else {
        memcpy(z, zl, (size_t)n * sizeof(double));
      }
    }
    if (!solved && trim_residual(&P, z, F) == 0 && trim_max_abs(F, P.neq) <= tol) {
      solved = 1;
      res->method = "Levenberg-Marquardt";
    }
  }
  if (fill_result(&P, z, res) != 0) {
    free(z0), free(z), free(zl), free(F), free(z_out);
    trim_problem_free(&P);
    return trim_fail(res, FDC_ERR_MEMORY, "out of memory");
  }
  if (solved) {
    res->status = FDC_OK;
  } else {
    int worst = 0;
    for (int i = 0; i < P.neq; i++)
      if (fabs(res->residual[i]) > fabs(res->residual[worst])) worst = i;
    if (!res->method) res->method = "Levenberg-Marquardt (bounded least squares)";
    trim_fail(
        res, FDC_ERR_NO_TRIM,
        "no steady state found for the %s: the closest point has max |residual| = %.3g "
        "(rate of %s = %.3g)",
        what, res->max_residual, P.neq > 0 ? P.m->state_names[P.eq_state[worst]] : "-",
        P.neq > 0 ? res->residual[worst] : 0.0);
    explain(&P, z, z_out, out_found, res);
  }
  free(z0), free(z), free(zl), free(F), free(z_out);
  trim_problem_free(&P);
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
