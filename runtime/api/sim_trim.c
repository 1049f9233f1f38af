/*
 * sim_trim.c: trimming through an fdc_sim (fdc_sim_trim) and the
 * operating points it gives and takes.
 */
#define _POSIX_C_SOURCE 200809L
#include "fdc/fdc.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "instance.h"
#include "sim_internal.h"
#include "trim.h"
#include "value.h"

/* ---- trim ----------------------------------------------------------------------------
 */

void fdc_trim_request_init(fdc_trim_request *r) {
  memset(r, 0, sizeof *r);
  r->V = r->H = r->psi = r->gamma = r->climb_rate = NAN;
  r->turn_rate = r->pitch_rate = r->roll_rate = r->phi = NAN;
  r->tol = r->g0 = NAN;
}

/* The request as the trim's specification; words and ranges are allocated
   into spec (free_spec). FDC_OK or FDC_ERR_USAGE with the message set. */
static int make_spec(fdc_sim *s, const fdc_trim_request *r, fdc_trim_spec *spec,
                     fdc_trim_range **ranges) {
  fdc_trim_spec_init(spec);
  *ranges = NULL;
  int nrates = !isnan(r->turn_rate) + !isnan(r->pitch_rate) + !isnan(r->roll_rate);
  if (nrates > 1)
    return sim_fail(s, FDC_ERR_USAGE,
                    "trim: give one of turn_rate, pitch_rate, roll_rate");
  fdc_trim_kind implied = !isnan(r->turn_rate)    ? FDC_TRIM_TURN
                          : !isnan(r->pitch_rate) ? FDC_TRIM_PULLUP
                          : !isnan(r->roll_rate)  ? FDC_TRIM_ROLL
                                                  : FDC_TRIM_DEFAULT;
  spec->kind = implied;
  if (r->kind) {
    /* The kinds fdcrun trim's --kind takes (and their other spellings). */
    if (fdc_trim_kind_parse(r->kind, &spec->kind) != 0)
      return sim_fail(s, FDC_ERR_USAGE,
                      "trim: kind '%s': use level, climb, turn, pullup, roll or steady",
                      r->kind);
    if (implied != FDC_TRIM_DEFAULT && implied != spec->kind)
      return sim_fail(s, FDC_ERR_USAGE, "trim: kind %s does not go with the rate given",
                      r->kind);
    if (spec->kind != FDC_TRIM_LEVEL && spec->kind != FDC_TRIM_STEADY &&
        implied == FDC_TRIM_DEFAULT)
      return sim_fail(s, FDC_ERR_USAGE, "trim: kind %s needs its rate", r->kind);
  }
  spec->rate = !isnan(r->turn_rate)    ? r->turn_rate
               : !isnan(r->pitch_rate) ? r->pitch_rate
               : !isnan(r->roll_rate)  ? r->roll_rate
                                       : 0.0;
  if (!isnan(r->gamma) && !isnan(r->climb_rate))
    return sim_fail(s, FDC_ERR_USAGE, "trim: give gamma or climb_rate, not both");
  if (!isnan(r->phi) && spec->kind != FDC_TRIM_TURN && spec->kind != FDC_TRIM_ROLL)
    return sim_fail(s, FDC_ERR_USAGE,
                    "trim: phi is for a turn (uncoordinated) or a roll");
  if (spec->kind == FDC_TRIM_STEADY && (!isnan(r->V) || !isnan(r->H) || !isnan(r->psi) ||
                                        !isnan(r->gamma) || !isnan(r->climb_rate)))
    return sim_fail(s, FDC_ERR_USAGE, "trim: kind steady takes no flight condition");
#define GIVEN(field)                                                                     \
  if (!isnan(r->field)) spec->field = r->field, spec->has_##field = 1
  GIVEN(V);
  GIVEN(H);
  GIVEN(psi);
  GIVEN(gamma);
  GIVEN(climb_rate);
  GIVEN(phi);
#undef GIVEN
  if (!isnan(r->tol)) spec->tol = r->tol;
  if (!isnan(r->g0)) spec->g0 = r->g0;
  if (r->max_iter > 0) spec->max_iter = r->max_iter;
  spec->body_axis_roll = r->body_axis_roll;
  spec->states_prefix = r->states;
  spec->nfree = r->free ? fdc_split_words(r->free, &spec->free_names) : 0;
  spec->nfix = r->fix ? fdc_split_words(r->fix, &spec->fix_names) : 0;
  spec->ndrift = r->drift ? fdc_split_words(r->drift, &spec->drift_names) : 0;
  if (spec->nfree < 0 || spec->nfix < 0 || spec->ndrift < 0)
    return sim_fail(s, FDC_ERR_MEMORY, "out of memory");
  if (r->nranges > 0) {
    *ranges = calloc((size_t)r->nranges, sizeof **ranges);
    if (!*ranges) return sim_fail(s, FDC_ERR_MEMORY, "out of memory");
    for (int i = 0; i < r->nranges; i++)
      (*ranges)[i] =
          (fdc_trim_range){r->ranges[i].name, r->ranges[i].lo, r->ranges[i].hi, 0};
    spec->ranges = *ranges;
    spec->nranges = r->nranges;
  }
  return FDC_OK;
}

static void free_spec(fdc_trim_spec *spec, fdc_trim_range *ranges) {
  fdc_words_free(spec->free_names, spec->nfree > 0 ? spec->nfree : 0);
  fdc_words_free(spec->fix_names, spec->nfix > 0 ? spec->nfix : 0);
  fdc_words_free(spec->drift_names, spec->ndrift > 0 ? spec->ndrift : 0);
  free(ranges);
}

static char **dup_names(char *const *names, int n) {
  char **d = calloc((size_t)n + 1, sizeof *d);
  for (int i = 0; d && i < n; i++)
    if (!(d[i] = strdup(names[i]))) {
      fdc_words_free(d, i);
      return NULL;
    }
  return d;
}

static double *dup_numbers(const double *v, int n) {
  double *d = malloc(((size_t)n + 1) * sizeof *d);
  if (d && n) memcpy(d, v, (size_t)n * sizeof *d);
  return d;
}

/* The point the model now starts from: its states, the top-level inputs and
   the free ones, and the trim's account of it. NULL: out of memory. */
static fdc_operating_point *make_point(fdc_model *m, const fdc_trim_spec *spec,
                                       const fdc_trim_result *res) {
  fdc_operating_point *p = calloc(1, sizeof *p);
  if (!p) return NULL;
  fdc_input_list in = {0};
  char err[700];
  int rc = fdc_top_inputs(m, &in);
  for (int i = 0; rc == 0 && i < spec->nfree; i++)
    if (strcmp(spec->free_names[i], "gamma") != 0)
      fdc_resolve_inputs(m, spec->free_names[i], &in, err, sizeof err);
  p->status = res->status;
  p->nx = m->nx;
  p->state_name = dup_names(m->state_names, m->nx);
  p->x = dup_numbers(m->x0, m->nx);
  p->nu = in.n;
  p->input_name = dup_names(in.name, in.n);
  p->u = malloc(((size_t)in.n + 1) * sizeof *p->u);
  for (int i = 0; p->u && i < in.n; i++)
    p->u[i] = *in.slot[i];
  fdc_input_list_free(&in);
  p->nvar = res->nvar;
  p->var_name = calloc((size_t)res->nvar + 1, sizeof *p->var_name);
  p->var_value = malloc(((size_t)res->nvar + 1) * sizeof *p->var_value);
  for (int i = 0; p->var_name && p->var_value && i < res->nvar; i++) {
    p->var_name[i] = strdup(res->var[i].name);
    p->var_value[i] = res->var[i].value;
    if (!p->var_name[i]) rc = -1;
  }
  p->neq = res->neq;
  p->eq_name = dup_names(res->eq_name, res->neq);
  p->residual = dup_numbers(res->residual, res->neq);
  p->max_residual = res->max_residual;
  p->flight = res->flight;
  p->gamma = res->gamma, p->theta = res->theta, p->phi = res->phi;
  p->psidot = res->psidot, p->thetadot = res->thetadot, p->phidot = res->phidot;
  p->iterations = res->iterations, p->evaluations = res->evaluations;
  snprintf(p->message, sizeof p->message, "%s",
           res->status == FDC_OK ? "" : res->message);
  if (rc != 0 || !p->state_name || !p->x || !p->input_name || !p->u || !p->var_name ||
      !p->var_value || !p->eq_name || !p->residual) {
    fdc_operating_point_free(p);
    return NULL;
  }
  return p;
}

void fdc_operating_point_free(fdc_operating_point *p) {
  if (!p) return;
  fdc_words_free(p->state_name, p->state_name ? p->nx : 0);
  fdc_words_free(p->input_name, p->input_name ? p->nu : 0);
  fdc_words_free(p->var_name, p->var_name ? p->nvar : 0);
  fdc_words_free(p->eq_name, p->eq_name ? p->neq : 0);
  free(p->x), free(p->u), free(p->var_value), free(p->residual);
  free(p);
}

int fdc_sim_trim(fdc_sim *s, const fdc_trim_request *r, fdc_operating_point **point) {
  *point = NULL;
  fdc_trim_request defaults;
  if (!r) {
    fdc_trim_request_init(&defaults);
    r = &defaults;
  }
  fdc_trim_spec spec;
  fdc_trim_range *ranges;
  int st = make_spec(s, r, &spec, &ranges);
  saved_point saved = {0};
  if (st == FDC_OK && sim_save_point(s->m, &saved) != 0)
    st = sim_fail(s, FDC_ERR_MEMORY, "out of memory");
  if (st != FDC_OK) {
    sim_end_point(s->m, &saved, 0);
    free_spec(&spec, ranges);
    return st;
  }
  fdc_trim_result res;
  st = fdc_trim(s->m, &spec, &res);
  int has_point = st == FDC_OK || st == FDC_ERR_NO_TRIM;
  sim_end_point(s->m, &saved, !has_point);
  if (has_point) {
    *point = make_point(s->m, &spec, &res);
    int kept = sim_keep_point(s);
    if (!*point || kept != FDC_OK) {
      fdc_operating_point_free(*point);
      *point = NULL;
      st = sim_fail(s, FDC_ERR_MEMORY, "out of memory");
    } else if (st == FDC_OK) {
      sim_ok(s);
    } else {
      sim_fail(s, st, "trim: %s", res.message);
    }
  } else {
    sim_fail(s, st, "trim: %s", res.message);
  }
  fdc_trim_result_free(&res);
  free_spec(&spec, ranges);
  return st;
}

int fdc_sim_apply_point(fdc_sim *s, const fdc_operating_point *p) {
  fdc_model *m = s->m;
  saved_point saved;
  if (sim_save_point(m, &saved) != 0) {
    sim_end_point(m, &saved, 0);
    return sim_fail(s, FDC_ERR_MEMORY, "out of memory");
  }
  int st = FDC_OK;
  for (int i = 0; i < p->nx && st == FDC_OK; i++) {
    int k = fdc_model_find_state(m, p->state_name[i]);
    if (k < 0)
      st = sim_fail(s, FDC_ERR_DIAGRAM, "operating point: the diagram has no state '%s'",
                    p->state_name[i]);
    else
      m->x0[k] = p->x[i];
  }
  for (int i = 0; i < p->nu && st == FDC_OK; i++) {
    double *slot;
    char err[700];
    if (fdc_input_slot(m, p->input_name[i], &slot, err, sizeof err) != 0)
      st = sim_fail(s, FDC_ERR_DIAGRAM, "operating point: %s", err);
    else
      *slot = p->u[i];
  }
  sim_end_point(m, &saved, st != FDC_OK);
  return st == FDC_OK ? sim_keep_point(s) : st;
}
