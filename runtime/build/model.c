/* model.c: evaluating a built model, and finding things in it by name. */
#include "model.h"

#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "suggest.h"
#include "value.h"

void fdc_model_bind_ports(fdc_model *m) {
  for (int b = 0; b < m->nblocks; b++) {
    fdc_model_block *mb = &m->blocks[b];
    for (int o = 0; o < mb->b.nout; o++)
      mb->b.y[o] = m->signals[mb->signal0 + o].data;
    for (int i = 0; i < mb->b.nin; i++)
      mb->b.u[i] = m->signals[mb->driver[i]].data;
  }
}

int fdc_is_sampled(const fdc_block *b) { return b->sample_period > 0; }

int fdc_states_are_output(const fdc_model_block *mb) {
  return (mb->b.type->flags & FDC_STATES_ARE_OUTPUT) && !fdc_is_sampled(&mb->b) &&
         mb->b.nout == 1 && mb->b.out_width[0] == mb->b.nx;
}

/* Only blocks with states read x: point them at this call's vectors. */
static void bind_states(fdc_model *m, const double *x, double *dx) {
  for (int k = 0; k < m->nstateful; k++) {
    fdc_model_block *mb = &m->blocks[m->stateful[k]];
    mb->b.x = x + mb->x_offset;
    if (dx) mb->b.dx = dx + mb->x_offset;
  }
}

/*
 * Element by element on purpose: a libc memcpy moves these few values in
 * wide vector loads and stores, and a wide load of values just written
 * one by one (or a narrow load of part of a wide store that straddles an
 * alignment boundary) stalls until the stores retire, a cost that came
 * and went with where the heap put the signals.
 */
static void copy_states_out(const fdc_model *m, const double *x) {
  for (int k = 0; k < m->plan.nstate_outs; k++) {
    const fdc_state_copy *c = &m->plan.state_outs[k];
    const double *from = x + c->x_offset;
    double *to = c->out;
    for (int i = 0; i < c->n; i++)
      to[i] = from[i];
  }
}

/* Records which block returned st (not FDC_BLOCK_OK) and returns st. */
static int note_failure(fdc_model *m, const fdc_block *b, int st) {
  m->failed = b;
  m->failed_status = st;
  return st;
}

int fdc_model_outputs_of(fdc_model *m, const fdc_calls *calls, double t,
                         const double *x) {
  bind_states(m, x, NULL);
  copy_states_out(m, x);
  const fdc_call *c = calls ? calls->call : m->plan.out_calls;
  const fdc_call *end = c + (calls ? calls->n : m->plan.nout_calls);
  for (; c < end; c++) {
    int st = c->fn(c->b, t);
    if (st != FDC_BLOCK_OK) return note_failure(m, c->b, st);
  }
  return FDC_BLOCK_OK;
}

int fdc_model_outputs(fdc_model *m, double t, const double *x) {
  return fdc_model_outputs_of(m, NULL, t, x);
}

int fdc_model_derivatives(fdc_model *m, double t, const double *x, double *dx) {
  bind_states(m, x, dx);
  copy_states_out(m, x);
  for (int k = 0; k < m->plan.nwriters; k++)
    *m->plan.writers[k].slot = dx + m->plan.writers[k].x_offset;
  const fdc_call *c = m->plan.rhs_calls, *end = c + m->plan.nrhs_calls;
  int st = FDC_BLOCK_OK;
  for (; c < end; c++) {
    st = c->fn(c->b, t);
    if (st != FDC_BLOCK_OK) break;
  }
  for (int k = 0; k < m->plan.nwriters; k++)
    *m->plan.writers[k].slot = m->plan.writers[k].home;
  if (st != FDC_BLOCK_OK) return note_failure(m, c->b, st);
  for (int k = 0; k < m->plan.nderivative_ins; k++) {
    const fdc_derivative_copy *d = &m->plan.derivative_ins[k];
    const double *from = d->in;
    double *to = dx + d->x_offset;
    for (int i = 0; i < d->n; i++)
      to[i] = from[i];
  }
  return FDC_BLOCK_OK;
}

double fdc_model_next_event(const fdc_model *m, double t) {
  double next = INFINITY;
  for (int k = 0; k < m->nevented; k++) {
    const fdc_model_block *mb = &m->blocks[m->evented[k]];
    double e = mb->b.type->next_event(&mb->b, t);
    if (e > t && e < next) next = e;
  }
  for (int k = 0; k < m->nsampled; k++)
    if (m->sampled[k].next > t && m->sampled[k].next < next) next = m->sampled[k].next;
  return next;
}

/* ---- sample hits ---------------------------------------------------------- */

/* How far apart two times may be and still be one hit: a hit computed as
   offset + k period and an output time as start + k dt-out differ by
   rounding only. */
static double hit_tolerance(double t) { return 1e-12 * fmax(1.0, fabs(t)); }

static int is_due(const fdc_sampled *s, double t) {
  return s->next <= t + hit_tolerance(t);
}

int fdc_model_hit_due(const fdc_model *m, double t) {
  for (int k = 0; k < m->nsampled; k++)
    if (is_due(&m->sampled[k], t)) return 1;
  return 0;
}

/* The outputs at t in evaluation order, sampled blocks' only when hit
   (or all of them: first), then the updates of those hit. */
static int hit_pass(fdc_model *m, double t, const double *x, int first) {
  bind_states(m, x, NULL);
  copy_states_out(m, x);
  for (int k = 0; k < m->plan.nhit_calls; k++) {
    const fdc_hit_call *h = &m->plan.hit_calls[k];
    if (h->sampled >= 0 && !first && !is_due(&m->sampled[h->sampled], t)) continue;
    int st = h->call.fn(h->call.b, t);
    if (st != FDC_BLOCK_OK) return note_failure(m, h->call.b, st);
  }
  for (int k = 0; k < m->nsampled; k++) {
    fdc_sampled *s = &m->sampled[k];
    if (!is_due(s, t)) continue;
    int st = s->b->type->update(s->b, t);
    if (st != FDC_BLOCK_OK) return note_failure(m, s->b, st);
    s->k++;
    s->next = s->b->sample_offset + (double)s->k * s->b->sample_period;
  }
  return FDC_BLOCK_OK;
}

int fdc_model_start_samples(fdc_model *m, double t0, const double *x) {
  if (m->nz > 0) memcpy(m->z, m->z0, (size_t)m->nz * sizeof(double));
  for (int k = 0; k < m->nsampled; k++) {
    fdc_sampled *s = &m->sampled[k];
    double offset = s->b->sample_offset, period = s->b->sample_period;
    double first = t0 > offset ? ceil((t0 - offset) / period) : 0;
    s->k = (long)first;
    /* A hit that rounding put just before t0 is t0's. */
    if (s->k > 0 && offset + (double)(s->k - 1) * period >= t0 - hit_tolerance(t0))
      s->k--;
    s->next = offset + (double)s->k * period;
  }
  return hit_pass(m, t0, x, 1);
}

double fdc_model_next_hit(const fdc_model *m) {
  double next = INFINITY;
  for (int k = 0; k < m->nsampled; k++)
    next = fmin(next, m->sampled[k].next);
  return next;
}

int fdc_model_sample(fdc_model *m, double t, const double *x) {
  return hit_pass(m, t, x, 0);
}

const fdc_model_block *fdc_model_find_nonfinite(fdc_model *m, double t, const double *x,
                                                char *what, size_t len) {
  for (int i = 0; i < m->nx; i++) {
    if (!isfinite(x[i])) {
      snprintf(what, len, "state '%s' is %g", m->state_names[i], x[i]);
      /* The block that owns the state. */
      for (int b = 0; b < m->nblocks; b++) {
        fdc_model_block *mb = &m->blocks[b];
        if (i >= mb->x_offset && i < mb->x_offset + mb->b.nx) return mb;
      }
    }
  }
  for (int k = 0; k < m->nblocks; k++) {
    fdc_model_block *mb = &m->blocks[m->order[k]];
    mb->b.x = x + mb->x_offset;
    /* A sampled block's output is held: not evaluated off its hits. */
    if (!(mb->b.sample_period > 0)) (void)mb->b.type->output(&mb->b, t);
    for (int o = 0; o < mb->b.nout; o++) {
      const fdc_signal *s = &m->signals[mb->signal0 + o];
      for (int e = 0; e < s->width; e++) {
        if (!isfinite(s->data[e])) {
          char name[300];
          fdc_element_name(s, e, name, sizeof name);
          snprintf(what, len, "output %s is %g", name, s->data[e]);
          return mb;
        }
      }
    }
  }
  for (int k = 0; k < m->nstateful; k++) {
    fdc_model_block *mb = &m->blocks[m->stateful[k]];
    mb->b.dx = m->work_dx + mb->x_offset;
    (void)mb->b.type->derivative(&mb->b, t);
    for (int i = 0; i < mb->b.nx; i++) {
      if (!isfinite(mb->b.dx[i])) {
        snprintf(what, len, "derivative of state '%s' is %g",
                 m->state_names[mb->x_offset + i], mb->b.dx[i]);
        return mb;
      }
    }
  }
  return NULL;
}

void fdc_element_name_as(const fdc_signal *s, const char *name, int k, char *buf,
                         size_t len) {
  if (s->width == 1 && (!s->elements || !s->elements[0]))
    snprintf(buf, len, "%s", name);
  else if (s->elements && s->elements[k])
    snprintf(buf, len, "%s.%s", name, s->elements[k]);
  else
    snprintf(buf, len, "%s[%d]", name, k + 1);
}

void fdc_element_name(const fdc_signal *s, int k, char *buf, size_t len) {
  fdc_element_name_as(s, s->name, k, buf, len);
}

char *fdc_element_name_dup(const fdc_signal *s, int k) {
  const char *el = s->elements ? s->elements[k] : NULL;
  size_t len = strlen(s->name) + (el ? strlen(el) : 0) + 16; /* "." or "[k]" */
  char *buf = malloc(len);
  if (buf) fdc_element_name(s, k, buf, len);
  return buf;
}

int fdc_model_find_state(const fdc_model *m, const char *name) {
  return fdc_name_find(&m->state_ix, name);
}

fdc_model_block *fdc_model_find_block(const fdc_model *m, const char *path) {
  for (int i = 0; i < m->nblocks; i++)
    if (strcmp(m->blocks[i].path, path) == 0) return &m->blocks[i];
  return NULL;
}

/* Whole-signal names: aliases first, then "block.port" (fdc_build indexes
   them before anything is looked up). */
static int lookup_whole(const fdc_model *m, const char *name) {
  return fdc_name_find(&m->signal_ix, name);
}

static const char *candidate(int i, const void *ctx) {
  const fdc_model *m = ctx;
  if (i < m->naliases) return m->aliases[i].name;
  return m->signals[i - m->naliases].name;
}

/* fdc_model_find_signal with name, a copy of ref it may cut up. */
static int find_signal(const fdc_model *m, const char *ref, char *name, int *signal,
                       int *element, char *err, size_t len) {
  int index = -1;
  char *bracket = strchr(name, '[');
  if (bracket) {
    char *end;
    long k = strtol(bracket + 1, &end, 10);
    if (k > INT_MAX) k = INT_MAX; /* beyond any signal: refused below */
    if (*end != ']' || end[1] != '\0' || k < 1) {
      snprintf(err, len, "'%s': an element index is written [k] with k from 1", ref);
      return -1;
    }
    index = (int)k - 1;
    *bracket = '\0';
  }
  int s = lookup_whole(m, name);
  if (s >= 0) {
    if (index >= m->signals[s].width) {
      snprintf(err, len, "'%s': signal has %d elements", ref, m->signals[s].width);
      return -1;
    }
    *signal = s;
    *element = index;
    return 0;
  }
  /* "signal.element": split at the last dot. */
  char *dot = strrchr(name, '.');
  if (dot && !bracket) {
    *dot = '\0';
    s = lookup_whole(m, name);
    if (s >= 0) {
      const fdc_signal *sg = &m->signals[s];
      for (int k = 0; k < sg->width; k++) {
        if (sg->elements && sg->elements[k] && strcmp(sg->elements[k], dot + 1) == 0) {
          *signal = s;
          *element = k;
          return 0;
        }
      }
      snprintf(err, len, "signal '%s' has no element '%s'", name, dot + 1);
      return -1;
    }
    *dot = '.';
  }
  const char *near = fdc_nearest_name(ref, m->naliases + m->nsignals, candidate, m);
  if (near)
    snprintf(err, len, "no signal '%s' (did you mean '%s'?)", ref, near);
  else
    snprintf(err, len, "no signal '%s'", ref);
  return -1;
}

int fdc_model_find_signal(const fdc_model *m, const char *ref, int *signal, int *element,
                          char *err, size_t len) {
  /* On the heap: a name cut to fit a buffer could be another signal's. */
  size_t n = strlen(ref) + 1;
  char *name = malloc(n);
  if (!name) {
    snprintf(err, len, "out of memory");
    return -1;
  }
  memcpy(name, ref, n);
  int rc = find_signal(m, ref, name, signal, element, err, len);
  free(name);
  return rc;
}

void fdc_model_free(fdc_model *m) {
  if (!m) return;
  for (int i = 0; i < m->nblocks; i++) {
    fdc_model_block *mb = &m->blocks[i];
    if (mb->b.type && mb->b.type->release) mb->b.type->release(&mb->b);
    if (mb->values)
      for (int k = 0; k < mb->b.type->nparams; k++)
        fdc_value_free(&mb->values[k]);
    free(mb->values);
    free(mb->path);
    free(mb->file);
  }
  free(m->blocks);
  for (int i = 0; i < m->nsignals; i++) {
    free(m->signals[i].name);
    if (m->signals[i].elements)
      for (int k = 0; k < m->signals[i].width; k++)
        free(m->signals[i].elements[k]);
    free(m->signals[i].elements);
  }
  free(m->signals);
  for (int i = 0; i < m->naliases; i++)
    free(m->aliases[i].name);
  free(m->aliases);
  free(m->sig);
  free(m->order);
  fdc_plan_free(&m->plan);
  free(m->stateful);
  free(m->evented);
  free(m->sampled);
  free(m->z0);
  free(m->z);
  free(m->x0);
  for (int i = 0; i < m->nx; i++)
    free(m->state_names ? m->state_names[i] : NULL);
  free(m->state_names);
  free(m->work_x);
  free(m->work_dx);
  for (int i = 0; i < m->nlog; i++)
    free(m->log[i].name);
  free(m->log);
  for (int i = 0; i < m->nstops; i++)
    free(m->stops[i].text);
  free(m->stops);
  free(m->diagram_path);
  fdc_name_index_free(&m->signal_ix);
  fdc_name_index_free(&m->state_ix);
  free(m);
}

int fdc_model_index_names(fdc_model *m) {
  /* The first of equal names wins, as in a search in this order. */
  for (int i = 0; i < m->naliases; i++)
    if (fdc_name_add(&m->signal_ix, m->aliases[i].name, m->aliases[i].signal) == -2)
      return -1;
  for (int i = 0; i < m->nsignals; i++)
    if (fdc_name_add(&m->signal_ix, m->signals[i].name, i) == -2) return -1;
  for (int i = 0; i < m->nx; i++)
    if (m->state_names[i] && fdc_name_add(&m->state_ix, m->state_names[i], i) == -2)
      return -1;
  return 0;
}
