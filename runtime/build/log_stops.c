/*
 * log_stops.c: a model's log (the signals a run writes) and its stop
 * conditions, from the netlist's <log> and <stop> or --log (builder.h).
 */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "builder.h"
#include "settings_check.h"

/* ---- experiment, log, stop conditions ------------------------------------ */

static int add_log(builder *bd, const char *ref, const fdc_net_place *where) {
  fdc_model *m = bd->m;
  int s, e;
  char err[600];
  if (fdc_model_find_signal(m, ref, &s, &e, err, sizeof err) != 0) {
    if (where)
      ERR(where, "log: %s", err);
    else
      fdc_error_at(bd->diag, NULL, 0, "--log %s: %s", ref, err);
    return -1;
  }
  /* The header names the signal as written: "q.y" stays "q.y" even where
     the signal's own display name is another alias of it. */
  char whole[600];
  snprintf(whole, sizeof whole, "%s", ref);
  if (e >= 0) {
    char *cut = strchr(whole, '[');
    if (!cut) cut = strrchr(whole, '.');
    if (cut) *cut = '\0';
  }
  int ws, we;
  int known = fdc_model_find_signal(m, whole, &ws, &we, err, sizeof err) == 0;
  fdc_log_item *log = realloc(m->log, (size_t)(m->nlog + 1) * sizeof *log);
  if (!log) return builder_out_of_memory(bd);
  m->log = log;
  log[m->nlog].signal = s;
  log[m->nlog].element = e;
  log[m->nlog].name = strdup(known ? whole : m->signals[s].name);
  if (!log[m->nlog].name) return builder_out_of_memory(bd);
  m->nlog++;
  return 0;
}

int builder_read_log(builder *bd) {
  int rc = 0;
  fdc_model *m = bd->m;
  if (bd->opt->nextra_log > 0) {
    for (int i = 0; i < bd->opt->nextra_log; i++)
      rc |= add_log(bd, bd->opt->extra_log[i], NULL);
    return rc ? -1 : 0;
  }
  const fdc_netlist *nl = bd->nl;
  for (int k = 0; k < nl->nlog; k++)
    rc |= builder_stop(bd) ? -1 : add_log(bd, nl->log[k].ref, &nl->log[k].at);
  if (!nl->has_log) {
    /* Without a log section: every state, by its signal. */
    for (int k = 0; k < m->nstateful; k++) {
      fdc_model_block *mb = &m->blocks[m->stateful[k]];
      if (fdc_states_are_output(mb)) {
        fdc_log_item *log = realloc(m->log, (size_t)(m->nlog + 1) * sizeof *log);
        if (!log) return builder_out_of_memory(bd);
        m->log = log;
        log[m->nlog].signal = mb->signal0;
        log[m->nlog].element = -1;
        log[m->nlog].name = strdup(m->signals[mb->signal0].name);
        if (!log[m->nlog].name) return builder_out_of_memory(bd);
        m->nlog++;
      }
    }
  }
  return rc ? -1 : 0;
}

int builder_read_stops(builder *bd) {
  fdc_model *m = bd->m;
  int rc = 0;
  for (int k = 0; k < bd->nl->nstops; k++) {
    const fdc_net_setting *el = &bd->nl->stops[k];
    if (builder_stop(bd)) return -1;
    const char *ref = fdc_net_setting_get(el, "signal");
    char err[600];
    int s, e;
    double below = NAN, above = NAN, code = 0;
    int bad = fdc_net_setting_number(el, "below", &below, bd->diag) |
              fdc_net_setting_number(el, "above", &above, bd->diag) |
              fdc_net_setting_number(el, "exit", &code, bd->diag);
    if (bad) {
      rc = -1;
    } else if (fdc_model_find_signal(m, ref, &s, &e, err, sizeof err) != 0) {
      ERR(&el->at, "stop: %s", err);
      rc = -1;
    } else if (e < 0 && m->signals[s].width != 1) {
      ERR(&el->at, "stop: '%s' has %d elements; name one (signal.element or signal[k])",
          ref, m->signals[s].width);
      rc = -1;
    } else if (isnan(below) == isnan(above)) {
      ERR(&el->at, "stop: give exactly one of below= or above=");
      rc = -1;
    } else if (fdc_settings_check_stop_exit(code, err, sizeof err) != 0) {
      ERR(&el->at, "stop: %s", err);
      rc = -1;
    } else {
      fdc_stop_condition *stops =
          realloc(m->stops, (size_t)(m->nstops + 1) * sizeof *stops);
      if (!stops) return builder_out_of_memory(bd);
      m->stops = stops;
      fdc_stop_condition *c = &m->stops[m->nstops++];
      c->signal = s;
      c->element = e < 0 ? 0 : e;
      c->above = !isnan(above);
      c->threshold = c->above ? above : below;
      c->exit_code = (int)code;
      char text[600];
      snprintf(text, sizeof text, "%s %s %g", ref, c->above ? "above" : "below",
               c->threshold);
      c->text = strdup(text);
      if (!c->text) rc = builder_out_of_memory(bd);
    }
  }
  return rc;
}
