/*
 * trim_setup.c: a trim's problem from its specification (trim_problem.h):
 * the flight condition, the unknowns (alpha, beta, gamma, free inputs,
 * states), the equations (the rates at rest) with their weights, and the
 * accepted ranges. Every mistake in the specification is found here.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "diag.h"
#include "fdc/status.h"
#include "oppoint.h"
#include "trim_problem.h"

/* ---- setting the problem up -------------------------------------------------- */

const char *trim_kind_text(int kind) {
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
int
trim_fail(fdc_trim_result *res, int status, const char *fmt, ...) {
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

/* The kind of trim, the aircraft's g0, and whether the spec's flight
   condition suits the diagram. */
static int take_condition(problem *P, fdc_model *m, const fdc_trim_spec *s,
                          fdc_trim_result *res) {
  char err[700];
  P->m = m;
  P->spec = s;
  P->t = m->run.start;
  if (fdc_flight_find(m, s->states_prefix, &P->fl, err, sizeof err) != 0)
    return trim_fail(res, FDC_ERR_USAGE, "%s", err);
  P->kind = s->kind == FDC_TRIM_DEFAULT ? (P->fl.found ? FDC_TRIM_LEVEL : FDC_TRIM_STEADY)
                                        : (int)s->kind;
  P->g0 = s->g0;
  if (!s->has_g0 && P->fl.found && aircraft_g0(m, P->fl.prefix, &P->g0) < 0)
    return trim_fail(res, FDC_ERR_USAGE,
                     "the aircraft's g0 signal is not a positive number");
  res->kind = P->kind;
  P->flight = P->kind != FDC_TRIM_STEADY;
  res->flight = P->flight;
  if (P->flight && !P->fl.found)
    return trim_fail(
        res, FDC_ERR_USAGE,
        "a %s needs the flight states V alpha beta p q r psi theta phi (and H), found "
        "by element name; this diagram has none (use --kind steady, or --states "
        "PREFIX if they are named differently)",
        trim_kind_text(P->kind));
  if (!P->flight && (s->has_V || s->has_H || s->has_psi || s->has_gamma ||
                     s->has_climb_rate || s->has_phi || s->rate != 0))
    return trim_fail(
        res, FDC_ERR_USAGE,
        "%s: the flight condition (--V, --H, --psi, --gamma, --climb-rate, --phi, "
        "the rates) needs flight states (V alpha beta p q r psi theta phi, found by "
        "element name)%s",
        P->fl.found ? "a steady-state trim has no flight condition"
                    : "this diagram has no flight states",
        P->fl.found ? "; leave --kind steady out for a flight trim" : "");
  return FDC_OK;
}

/* Marks the states --fix holds (1) and --drift lets move (2) in fixed. */
static int mark_fixed(problem *P, fdc_model *m, const fdc_trim_spec *s,
                      unsigned char *fixed, fdc_trim_result *res) {
  char err[700];
  for (int pass = 1; pass <= 2; pass++) {
    char **names = pass == 1 ? s->fix_names : s->drift_names;
    int count = pass == 1 ? s->nfix : s->ndrift;
    const char *opt = pass == 1 ? "--fix" : "--drift";
    for (int i = 0; i < count; i++) {
      int k = fdc_resolve_state(m, &P->fl, names[i], err, sizeof err);
      if (k < 0) {
        return trim_fail(res, FDC_ERR_USAGE, "%s: %s", opt, err);
      }
      int role = P->flight ? fdc_flight_role(&P->fl, k) : -1;
      /* Position drifts in flight anyway. */
      if (pass == 2 && (role == FDC_FL_XE || role == FDC_FL_YE)) continue;
      if (role >= 0) {
        return trim_fail(
            res, FDC_ERR_USAGE,
            "%s %s: a flight state is set by the kind of trim (--V, --H, --psi, "
            "--gamma, the rates) or solved for; it cannot be fixed",
            opt, m->state_names[k]);
      }
      if (fixed[k] && fixed[k] != pass) {
        return trim_fail(res, FDC_ERR_USAGE, "%s is given both to --fix and to --drift",
                         m->state_names[k]);
      }
      fixed[k] = (unsigned char)pass;
    }
  }
  return FDC_OK;
}

/* A flight trim's given V, H, psi and gamma, its unknowns alpha and beta,
   and the equations of the flight states with FDC's weights. */
static int flight_unknowns(problem *P, fdc_model *m, const fdc_trim_spec *s,
                           fdc_trim_result *res) {
  const int *ix = P->fl.idx;
  P->V = s->has_V ? s->V : m->x0[ix[FDC_FL_V]];
  P->H = s->has_H ? s->H : (ix[FDC_FL_H] >= 0 ? m->x0[ix[FDC_FL_H]] : 0.0);
  P->psi = s->has_psi ? s->psi : m->x0[ix[FDC_FL_PSI]];
  if (!(P->V > 0)) {
    return trim_fail(res, FDC_ERR_USAGE,
                     "the airspeed must be positive (got V = %g; --V)", P->V);
  }
  if (s->has_H && ix[FDC_FL_H] < 0) {
    return trim_fail(res, FDC_ERR_USAGE, "--H: the diagram has no state %s.H",
                     P->fl.prefix);
  }
  P->gamma = s->has_gamma ? s->gamma : 0.0;
  if (s->has_climb_rate) {
    if (fabs(s->climb_rate) >= P->V) {
      return trim_fail(res, FDC_ERR_USAGE,
                       "a rate of climb of %g is not possible at V = %g", s->climb_rate,
                       P->V);
    }
    P->gamma = asin(s->climb_rate / P->V);
  }
  if (add_unknown(P, U_ALPHA, ix[FDC_FL_ALPHA], NULL, m->state_names[ix[FDC_FL_ALPHA]],
                  -15 * DEG, 30 * DEG) != 0 ||
      add_unknown(P, U_BETA, ix[FDC_FL_BETA], NULL, m->state_names[ix[FDC_FL_BETA]],
                  -30 * DEG, 30 * DEG) != 0) {
    return trim_fail(res, FDC_ERR_MEMORY, "out of memory");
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
      return trim_fail(res, FDC_ERR_MEMORY, "out of memory");
    }
  return FDC_OK;
}

/* The unknowns --free names: Constant elements, and gamma. */
static int free_unknowns(problem *P, fdc_model *m, const fdc_trim_spec *s,
                         fdc_trim_result *res) {
  char err[700];
  int gamma_free = 0;
  for (int i = 0; i < s->nfree; i++) {
    const char *name = s->free_names[i];
    if (strcmp(name, "gamma") == 0) {
      if (!P->flight) {
        return trim_fail(res, FDC_ERR_USAGE,
                         "--free gamma: only a flight trim has a flight-path "
                         "angle");
      }
      if (s->has_gamma || s->has_climb_rate) {
        return trim_fail(
            res, FDC_ERR_USAGE,
            "--free gamma conflicts with --gamma/--climb-rate: gamma is either given "
            "or solved for");
      }
      if (!gamma_free &&
          add_unknown(P, U_GAMMA, -1, NULL, "gamma", -45 * DEG, 45 * DEG) != 0) {
        return trim_fail(res, FDC_ERR_MEMORY, "out of memory");
      }
      gamma_free = 1;
      continue;
    }
    fdc_input_list l = {0};
    if (fdc_resolve_inputs(m, name, &l, err, sizeof err) != 0) {
      fdc_input_list_free(&l);
      return trim_fail(res, FDC_ERR_USAGE, "--free: %s", err);
    }
    for (int k = 0; k < l.n; k++) {
      int dup = 0;
      for (int j = 0; j < P->nz; j++)
        dup |= P->u[j].slot == l.slot[k];
      if (!dup &&
          add_unknown(P, U_INPUT, -1, l.slot[k], l.name[k], -INFINITY, INFINITY)) {
        fdc_input_list_free(&l);
        return trim_fail(res, FDC_ERR_MEMORY, "out of memory");
      }
    }
    fdc_input_list_free(&l);
  }
  return FDC_OK;
}

/* Every other state is at rest, and solved for unless fixed. */
static int state_unknowns(problem *P, fdc_model *m, const unsigned char *fixed,
                          fdc_trim_result *res) {
  for (int i = 0; i < m->nx; i++) {
    if (fixed[i] == 2 || (P->flight && fdc_flight_role(&P->fl, i) >= 0)) continue;
    if ((!fixed[i] &&
         add_unknown(P, U_STATE, i, NULL, m->state_names[i], -INFINITY, INFINITY) != 0) ||
        add_equation(P, i, 1.0) != 0) {
      return trim_fail(res, FDC_ERR_MEMORY, "out of memory");
    }
  }
  return FDC_OK;
}

/* As many unknowns as equations, or a message on what to free. */
static int check_count(problem *P, fdc_model *m, fdc_trim_result *res) {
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
    return trim_fail(
        res, FDC_ERR_USAGE,
        "the %s has %d equations (%s) but %d unknowns: %s %d input%s with --free "
        "(you gave %d)%s%s%s",
        trim_kind_text(P->kind), P->neq, eqs, P->nz, want < nin ? "free only" : "free",
        want, want == 1 ? "" : "s", nin,
        P->flight ? ""
                  : "; a state held with --fix needs a free input, one let drift "
                    "with --drift does not",
        cand[0] ? "; inputs: " : "", cand);
  }
  return FDC_OK;
}

/* The accepted ranges --range gives, each on a trim variable. */
static int take_ranges(problem *P, fdc_model *m, const fdc_trim_spec *s,
                       fdc_trim_result *res) {
  char err[700];
  for (int r = 0; r < s->nranges; r++) {
    const fdc_trim_range *g = &s->ranges[r];
    if (!(g->lo <= g->hi))
      return trim_fail(res, FDC_ERR_USAGE,
                       "--range %s: the lower limit is above the upper", g->name);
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
      return trim_fail(res, FDC_ERR_USAGE, "--range %s: not a trim variable of this trim",
                       g->name);
    int w = P->u[hit].what;
    double unit = g->degrees && (w == U_ALPHA || w == U_BETA || w == U_GAMMA) ? DEG : 1.0;
    P->u[hit].lo = g->lo * unit;
    P->u[hit].hi = g->hi * unit;
  }
  return FDC_OK;
}

int trim_setup(problem *P, fdc_model *m, const fdc_trim_spec *s, fdc_trim_result *res) {
  int st = take_condition(P, m, s, res);
  if (st != FDC_OK) return st;
  P->base = malloc(((size_t)m->nx + 1) * sizeof(double));
  P->x = malloc(((size_t)m->nx + 1) * sizeof(double));
  P->dx = malloc(((size_t)m->nx + 1) * sizeof(double));
  if (!P->base || !P->x || !P->dx) return trim_fail(res, FDC_ERR_MEMORY, "out of memory");
  memcpy(P->base, m->x0, (size_t)m->nx * sizeof(double));

  /* Fixed states (1) keep their values and must still be at rest; drifting
     ones (2) keep their values and may move. */
  unsigned char *fixed = calloc((size_t)m->nx + 1, 1);
  if (!fixed) return trim_fail(res, FDC_ERR_MEMORY, "out of memory");
  st = mark_fixed(P, m, s, fixed, res);
  if (st == FDC_OK && P->flight) st = flight_unknowns(P, m, s, res);
  if (st == FDC_OK) st = free_unknowns(P, m, s, res);
  if (st == FDC_OK) st = state_unknowns(P, m, fixed, res);
  free(fixed);
  if (st == FDC_OK) st = check_count(P, m, res);
  if (st == FDC_OK) st = take_ranges(P, m, s, res);
  return st;
}

void trim_problem_free(problem *P) {
  free(P->base);
  free(P->x);
  free(P->dx);
  free(P->u);
  free(P->eq_state);
  free(P->w);
}
