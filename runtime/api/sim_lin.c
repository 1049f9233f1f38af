/*
 * sim_lin.c: linear models through an fdc_sim (fdc_sim_lin).
 */
#define _POSIX_C_SOURCE 200809L
#include "fdc/fdc.h"

#include <stdlib.h>
#include <string.h>

#include "instance.h"
#include "lin.h"
#include "sim_internal.h"
#include "value.h"

/* ---- linear models ----------------------------------------------------------------- */

/* The states a request names: indices into *states (malloc'd). */
static int lin_states(fdc_sim *s, const fdc_lin_request *r, const fdc_flight *fl,
                      int **states, int *n) {
  fdc_model *m = s->m;
  *n = 0;
  *states = malloc(((size_t)m->nx + 1) * sizeof **states);
  if (!*states) return sim_fail(s, FDC_ERR_MEMORY, "out of memory");
  const char *subset = r ? r->subset : NULL;
  int preset = subset && strcmp(subset, "long") == 0  ? 1
               : subset && strcmp(subset, "lat") == 0 ? 2
                                                      : 0;
  if (preset) {
    if (!fl->found)
      return sim_fail(
          s, FDC_ERR_USAGE,
          "lin: subset %s needs flight states (V alpha beta p q r psi theta phi); "
          "this diagram has none (states names them)",
          subset);
    static const int lng[] = {FDC_FL_V, FDC_FL_ALPHA, FDC_FL_Q, FDC_FL_THETA};
    static const int lat[] = {FDC_FL_BETA, FDC_FL_P, FDC_FL_R, FDC_FL_PHI};
    for (int k = 0; k < 4; k++)
      (*states)[(*n)++] = fl->idx[preset == 1 ? lng[k] : lat[k]];
    return FDC_OK;
  }
  if (!subset) {
    for (int i = 0; i < m->nx; i++)
      (*states)[(*n)++] = i;
    return FDC_OK;
  }
  char **words;
  int nw = fdc_split_words(subset, &words);
  int st = nw < 0 ? sim_fail(s, FDC_ERR_MEMORY, "out of memory") : FDC_OK;
  for (int k = 0; k < nw && st == FDC_OK; k++) {
    char err[700];
    int i = fdc_resolve_state(m, fl, words[k], err, sizeof err);
    if (i < 0) {
      st = sim_fail(s, FDC_ERR_USAGE, "lin: subset: %s", err);
      break;
    }
    int dup = 0;
    for (int j = 0; j < *n; j++)
      dup |= (*states)[j] == i;
    if (!dup) (*states)[(*n)++] = i;
  }
  if (nw > 0) fdc_words_free(words, nw);
  return st;
}

static int lin_inputs(fdc_sim *s, const char *names, fdc_input_list *in) {
  if (!names)
    return fdc_top_inputs(s->m, in) == 0 ? FDC_OK
                                         : sim_fail(s, FDC_ERR_MEMORY, "out of memory");
  char **words;
  int nw = fdc_split_words(names, &words);
  int st = nw < 0 ? sim_fail(s, FDC_ERR_MEMORY, "out of memory") : FDC_OK;
  for (int k = 0; k < nw && st == FDC_OK; k++) {
    char err[700];
    if (fdc_resolve_inputs(s->m, words[k], in, err, sizeof err) != 0)
      st = sim_fail(s, FDC_ERR_USAGE, "lin: inputs: %s", err);
  }
  if (nw > 0) fdc_words_free(words, nw);
  return st;
}

static int lin_outputs(fdc_sim *s, const char *names, const fdc_flight *fl,
                       const int *states, int nstates, fdc_lin_output **out, int *n) {
  char **words = NULL;
  int nw = names ? fdc_split_words(names, &words) : nstates;
  int st = nw < 0 ? sim_fail(s, FDC_ERR_MEMORY, "out of memory") : FDC_OK;
  for (int k = 0; k < nw && st == FDC_OK; k++) {
    char err[700];
    const char *ref = names ? words[k] : s->m->state_names[states[k]];
    if (fdc_lin_resolve_output(s->m, fl, ref, out, n, err, sizeof err) != 0)
      st = sim_fail(s, FDC_ERR_USAGE, "lin: outputs: %s", err);
  }
  if (names && nw > 0) fdc_words_free(words, nw);
  return st;
}

void fdc_linear_model_free(fdc_linear_model *p) {
  if (!p) return;
  fdc_linear lin = {p->nx,      p->nu, p->ny,     p->A,      p->B,
                    p->C,       p->D,  p->x_name, p->u_name, p->y_name,
                    p->x_index, p->x0, p->u0,     p->y0,     p->f0};
  fdc_linear_free(&lin);
  free(p->modes);
  free(p);
}

int fdc_sim_lin(fdc_sim *s, const fdc_lin_request *r, fdc_linear_model **result) {
  *result = NULL;
  fdc_model *m = s->m;
  fdc_flight fl;
  char err[800];
  if (fdc_flight_find(m, r ? r->states : NULL, &fl, err, sizeof err) != 0)
    return sim_fail(s, FDC_ERR_USAGE, "lin: %s", err);
  int *states = NULL, nstates = 0, nout = 0;
  fdc_input_list in = {0};
  fdc_lin_output *out = NULL;
  fdc_linear lin;
  memset(&lin, 0, sizeof lin);
  fdc_mode *md = NULL;
  int st = lin_states(s, r, &fl, &states, &nstates);
  if (st == FDC_OK) st = lin_inputs(s, r ? r->inputs : NULL, &in);
  if (st == FDC_OK)
    st = lin_outputs(s, r ? r->outputs : NULL, &fl, states, nstates, &out, &nout);
  double rel = r && r->perturb > 0 ? r->perturb : fdc_lin_default_step();
  if (st == FDC_OK && !(rel < 0.1))
    st = sim_fail(s, FDC_ERR_USAGE, "lin: perturb must be between 0 and 0.1");
  if (st == FDC_OK &&
      fdc_linearise(m, states, nstates, &in, out, nout, rel, &lin, err, sizeof err) != 0)
    st = sim_fail(s, FDC_ERR_SOLVER, "lin: %s", err);
  int nm = 0;
  if (st == FDC_OK) {
    double V0 = fl.found ? m->x0[fl.idx[FDC_FL_V]] : 0.0;
    nm = fdc_lin_modes(&lin, &fl, V0, &md, err, sizeof err);
    if (nm < 0) st = sim_fail(s, FDC_ERR_SOLVER, "lin: %s", err);
  }
  fdc_linear_model *p = st == FDC_OK ? calloc(1, sizeof *p) : NULL;
  if (st == FDC_OK && p) p->modes = calloc((size_t)nm + 1, sizeof *p->modes);
  if (st == FDC_OK && (!p || !p->modes)) {
    if (p) free(p);
    p = NULL;
    st = sim_fail(s, FDC_ERR_MEMORY, "out of memory");
  }
  if (st == FDC_OK) {
    p->nx = lin.nx, p->nu = lin.nu, p->ny = lin.ny;
    p->A = lin.A, p->B = lin.B, p->C = lin.C, p->D = lin.D;
    p->x_name = lin.xname, p->u_name = lin.uname, p->y_name = lin.yname;
    p->x_index = lin.xstate;
    p->x0 = lin.x0, p->u0 = lin.u0, p->y0 = lin.y0, p->f0 = lin.f0;
    memset(&lin, 0, sizeof lin);
    p->nmodes = nm;
    for (int k = 0; k < nm; k++) {
      fdc_lin_mode *o = &p->modes[k];
      o->re = md[k].re, o->im = md[k].im, o->wn = md[k].wn, o->zeta = md[k].zeta;
      o->period = md[k].period, o->t_half = md[k].t_half;
      snprintf(o->name, sizeof o->name, "%s", md[k].name);
    }
    *result = p;
    sim_ok(s);
  }
  fdc_linear_free(&lin);
  free(md);
  free(out);
  free(states);
  fdc_input_list_free(&in);
  return st;
}
