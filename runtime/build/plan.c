/* plan.c: the fast and the reference evaluation plans (see plan.h). */
#include "plan.h"

#include <stdlib.h>
#include <string.h>

#include "model.h"

/* A block whose output already holds what output() would write: a Constant
   pointed at its parameter, a Mux whose drivers write into it. */
static int output_in_place(const fdc_model *m, const fdc_model_block *mb) {
  if (mb->b.nout != 1) return 0;
  const double *out = m->signals[mb->signal0].data;
  if (mb->b.type->flags & FDC_OUTPUT_IS_PARAMETER) return out == mb->values[0].v;
  if (!(mb->b.type->flags & FDC_OUTPUT_IS_INPUTS)) return 0;
  long off = 0;
  for (int i = 0; i < mb->b.nin; i++) {
    if (m->signals[mb->driver[i]].data != out + off) return 0;
    off += mb->b.in_width[i];
  }
  return 1;
}

/*
 * Has each Mux's drivers write straight into the Mux's output, where every
 * driver is a distinct signal of its own buffer (not a Constant's
 * parameter, not already placed in another Mux). Outer Muxes go first (in
 * reverse evaluation order), so an inner Mux moved into an outer one then
 * places its own drivers at its new place.
 */
static void place_mux_inputs(fdc_model *m) {
  unsigned char *placed = calloc((size_t)m->nsignals + 1, 1);
  if (!placed) return;
  for (int k = m->nblocks - 1; k >= 0; k--) {
    fdc_model_block *mb = &m->blocks[m->order[k]];
    if (!(mb->b.type->flags & FDC_OUTPUT_IS_INPUTS) || mb->b.nout != 1) continue;
    int ok = 1;
    for (int i = 0; i < mb->b.nin && ok; i++) {
      int s = mb->driver[i];
      const fdc_signal *sg = &m->signals[s];
      ok = !placed[s] && s != mb->signal0 && !fdc_is_sampled(&m->blocks[sg->block].b) &&
           sg->data >= m->sig && sg->data < m->sig + m->nsig &&
           sg->width == mb->b.in_width[i];
      for (int j = 0; j < i && ok; j++)
        ok = mb->driver[j] != s;
    }
    if (!ok) continue;
    double *out = m->signals[mb->signal0].data;
    long off = 0;
    for (int i = 0; i < mb->b.nin; i++) {
      m->signals[mb->driver[i]].data = out + off;
      placed[mb->driver[i]] = 1;
      off += mb->b.in_width[i];
    }
  }
  free(placed);
}

/*
 * A block whose init found output 0 to be input 0 unchanged reads as its
 * driver: its output points at the driver's values and it is not called.
 * In evaluation order, so that a pass-through fed by another one points at
 * the values themselves. Then every block's port pointers again.
 */
static void alias_pass_throughs(fdc_model *m) {
  int any = 0;
  for (int k = 0; k < m->nblocks; k++) {
    fdc_model_block *mb = &m->blocks[m->order[k]];
    if (!mb->b.output_is_input) continue;
    if (fdc_is_sampled(&mb->b) || mb->b.nin < 1 || mb->b.nout != 1 ||
        mb->b.in_width[0] != mb->b.out_width[0]) {
      mb->b.output_is_input = 0;
      continue;
    }
    m->signals[mb->signal0].data = m->signals[mb->driver[0]].data;
    any = 1;
  }
  if (any) fdc_model_bind_ports(m);
}

/* The integrator-like blocks whose derivative the runtime copies itself
   (FDC_DERIVATIVE_IS_INPUT); fdc_states_are_output for their output. */
static int derivative_copied_in(const fdc_model_block *mb) {
  return (mb->b.type->flags & FDC_DERIVATIVE_IS_INPUT) && mb->b.nin >= 1 &&
         mb->b.in_width[0] == mb->b.nx;
}

static int overlaps(const double *p, int n, const double *q, int nq) {
  return p < q + nq && q < p + n;
}

/*
 * The output slot of the one block that writes an integrator's input,
 * when that block is evaluated for the derivatives and no other block
 * evaluated for them, and no other integrator, reads or writes those
 * values: the output may then point into dx during the evaluation
 * (fdc_model_derivatives). NULL otherwise, and the derivatives are copied.
 */
static double **sole_writer(fdc_model *m, const fdc_derivative_copy *d) {
  double **writer = NULL;
  for (int k = 0; k < m->plan.nderivative_ins; k++) {
    const fdc_derivative_copy *e = &m->plan.derivative_ins[k];
    if (e != d && overlaps(e->in, e->n, d->in, d->n)) return NULL;
  }
  for (int k = 0; k < m->plan.nrhs_calls; k++) {
    fdc_block *b = m->plan.rhs_calls[k].b;
    for (int i = 0; i < b->nin; i++)
      if (overlaps(b->u[i], b->in_width[i], d->in, d->n)) return NULL;
    /* A derivative() call writes dx, not its outputs. */
    if (m->plan.rhs_calls[k].fn != b->type->output) continue;
    for (int o = 0; o < b->nout; o++) {
      if (!overlaps(b->y[o], b->out_width[o], d->in, d->n)) continue;
      if (writer || b->y[o] != d->in || b->out_width[o] != d->n) return NULL;
      writer = &b->y[o];
    }
  }
  return writer;
}

/* Nothing to call for the block's output: it is in place already (a
   Constant, a Mux), its input (a pass-through), or the runtime's copy of
   its states. */
static int output_not_called(const fdc_model *m, const fdc_model_block *mb) {
  return output_in_place(m, mb) || mb->b.output_is_input || fdc_states_are_output(mb);
}

/* A Constant's output is its parameter: readers see the value itself,
   and an operating point that changes the value changes the signal. */
static void constants_in_place(fdc_model *m) {
  for (int s = 0; s < m->nsignals; s++) {
    fdc_model_block *owner = &m->blocks[m->signals[s].block];
    if ((owner->b.type->flags & FDC_OUTPUT_IS_PARAMETER) && !fdc_is_sampled(&owner->b) &&
        m->signals[s].port == 0 && owner->b.type->nparams > 0 && owner->values[0].v &&
        owner->values[0].count == m->signals[s].width)
      m->signals[s].data = (double *)owner->values[0].v;
  }
}

/* The blocks upstream of every stateful block: what the derivatives need
   (the rest, additional outputs, is evaluated only when logged). Into
   needed[], their number into p->nrhs. 0, or -1. */
static int mark_needed(fdc_model *m, fdc_plan *p, unsigned char *needed) {
  int *stack = malloc(((size_t)m->nblocks + 1) * sizeof *stack);
  if (!stack) return -1;
  int top = 0;
  p->nrhs = m->nstateful;
  for (int k = 0; k < m->nstateful; k++) {
    needed[m->stateful[k]] = 1;
    stack[top++] = m->stateful[k];
  }
  while (top > 0) {
    fdc_model_block *mb = &m->blocks[stack[--top]];
    for (int i = 0; i < mb->b.nin; i++) {
      int from = m->signals[mb->driver[i]].block;
      if (!needed[from]) {
        needed[from] = 1;
        p->nrhs++;
        stack[top++] = from;
      }
    }
  }
  free(stack);
  return 0;
}

/* Every call of the plan; the fast plan leaves out what its hints make
   unnecessary and copies or redirects in their place. A sampled block's
   output is called in the hit pass only, in either plan. */
static void make_calls(fdc_model *m, fdc_plan *p, const unsigned char *needed) {
  int fast = p->kind == FDC_PLAN_FAST;
  for (int k = 0; k < m->nblocks; k++) {
    fdc_model_block *mb = &m->blocks[m->order[k]];
    if (fdc_is_sampled(&mb->b) || (fast && output_not_called(m, mb))) continue;
    fdc_call call = {mb->b.type->output, &mb->b};
    p->out_calls[p->nout_calls++] = call;
    if (!fast || needed[m->order[k]]) p->rhs_calls[p->nrhs_calls++] = call;
  }
  for (int k = 0; k < m->nstateful; k++) {
    fdc_model_block *mb = &m->blocks[m->stateful[k]];
    if (fast && fdc_states_are_output(mb))
      p->state_outs[p->nstate_outs++] =
          (fdc_state_copy){mb->b.y[0], mb->x_offset, mb->b.nx};
    if (fast && derivative_copied_in(mb))
      p->derivative_ins[p->nderivative_ins++] =
          (fdc_derivative_copy){mb->b.u[0], mb->x_offset, mb->b.nx};
    else
      p->rhs_calls[p->nrhs_calls++] = (fdc_call){mb->b.type->derivative, &mb->b};
  }
}

/* A copy with one writer becomes that writer, pointed into dx. Each is
   judged against every copy, so the lists are split only after (in
   place: neither list's end passes the copy being moved). */
static void make_writers(fdc_model *m, fdc_plan *p) {
  for (int k = 0; k < p->nderivative_ins; k++)
    p->writers[k].slot = sole_writer(m, &p->derivative_ins[k]);
  int ncopies = 0;
  for (int k = 0; k < p->nderivative_ins; k++) {
    double **slot = p->writers[k].slot;
    const fdc_derivative_copy d = p->derivative_ins[k];
    if (slot)
      p->writers[p->nwriters++] = (fdc_writer){slot, *slot, d.x_offset};
    else
      p->derivative_ins[ncopies++] = d;
  }
  p->nderivative_ins = ncopies;
}

/* The hit pass: every output called, in evaluation order, a sampled
   block's among them. */
static void make_hit_calls(fdc_model *m, fdc_plan *p) {
  int ns = 0;
  for (int k = 0; k < m->nblocks; k++) {
    fdc_model_block *mb = &m->blocks[m->order[k]];
    fdc_call call = {mb->b.type->output, &mb->b};
    if (fdc_is_sampled(&mb->b))
      p->hit_calls[p->nhit_calls++] = (fdc_hit_call){call, ns++};
    else if (p->kind == FDC_PLAN_REFERENCE || !output_not_called(m, mb))
      p->hit_calls[p->nhit_calls++] = (fdc_hit_call){call, -1};
  }
}

int fdc_plan_make(fdc_model *m, fdc_plan_kind kind) {
  fdc_plan *p = &m->plan;
  fdc_plan_free(p);
  p->kind = kind;
  if (kind == FDC_PLAN_FAST) {
    constants_in_place(m);
    place_mux_inputs(m);
    fdc_model_bind_ports(m);
    alias_pass_throughs(m);
  }
  int nstateful = m->nstateful;
  unsigned char *needed = calloc((size_t)m->nblocks + 1, 1);
  if (!needed || mark_needed(m, p, needed) != 0) {
    free(needed);
    return -1;
  }
  size_t nrhs = kind == FDC_PLAN_FAST ? (size_t)p->nrhs : (size_t)m->nblocks;
  p->out_calls = malloc(((size_t)m->nblocks + 1) * sizeof *p->out_calls);
  p->rhs_calls = malloc((nrhs + (size_t)nstateful + 1) * sizeof *p->rhs_calls);
  p->state_outs = malloc(((size_t)nstateful + 1) * sizeof *p->state_outs);
  p->derivative_ins = malloc(((size_t)nstateful + 1) * sizeof *p->derivative_ins);
  p->writers = malloc(((size_t)nstateful + 1) * sizeof *p->writers);
  p->hit_calls = calloc((size_t)m->nblocks + 1, sizeof *p->hit_calls);
  if (!p->out_calls || !p->rhs_calls || !p->state_outs || !p->derivative_ins ||
      !p->writers || !p->hit_calls) {
    free(needed);
    return -1;
  }
  make_calls(m, p, needed);
  free(needed);
  make_writers(m, p);
  make_hit_calls(m, p);
  return 0;
}

int fdc_plan_calls_for(const fdc_model *m, const int *signals, int nsignals,
                       fdc_calls *out) {
  out->call = malloc(((size_t)m->plan.nout_calls + 1) * sizeof *out->call);
  unsigned char *needed = calloc((size_t)m->nblocks + 1, 1);
  int *stack = malloc(((size_t)m->nblocks + 1) * sizeof *stack);
  out->n = 0;
  if (!out->call || !needed || !stack) {
    free(needed);
    free(stack);
    fdc_calls_free(out);
    return -1;
  }
  int top = 0;
  for (int k = 0; k < nsignals + m->nstops; k++) {
    int s = k < nsignals ? signals[k] : m->stops[k - nsignals].signal;
    int b = m->signals[s].block;
    if (!needed[b]) needed[b] = 1, stack[top++] = b;
  }
  while (top > 0) {
    const fdc_model_block *mb = &m->blocks[stack[--top]];
    /* An input no output reads at the same instant (an integrator's)
       needs nothing upstream. */
    for (int i = 0; i < mb->b.nin; i++) {
      int from = m->signals[mb->driver[i]].block;
      if (mb->b.direct[i] && !needed[from]) needed[from] = 1, stack[top++] = from;
    }
  }
  int all = m->plan.kind == FDC_PLAN_REFERENCE;
  for (int k = 0; k < m->plan.nout_calls; k++) {
    /* A block's fdc_block is the first member of its fdc_model_block. */
    const fdc_model_block *mb = (const fdc_model_block *)m->plan.out_calls[k].b;
    if (all || needed[mb - m->blocks]) out->call[out->n++] = m->plan.out_calls[k];
  }
  free(needed);
  free(stack);
  return 0;
}

void fdc_calls_free(fdc_calls *c) {
  free(c->call);
  c->call = NULL;
  c->n = 0;
}

const fdc_calls *fdc_plan_stop_calls(fdc_model *m) {
  fdc_plan *p = &m->plan;
  if (!p->stop_calls_made) {
    if (fdc_plan_calls_for(m, NULL, 0, &p->stop_calls) != 0) return NULL;
    p->stop_calls_made = 1;
  }
  return &p->stop_calls;
}

void fdc_plan_free(fdc_plan *p) {
  fdc_calls_free(&p->stop_calls);
  free(p->out_calls);
  free(p->rhs_calls);
  free(p->state_outs);
  free(p->derivative_ins);
  free(p->writers);
  free(p->hit_calls);
  memset(p, 0, sizeof *p);
}

int fdc_plan_parse(const char *text, fdc_plan_kind *kind) {
  if (strcmp(text, "fast") == 0)
    *kind = FDC_PLAN_FAST;
  else if (strcmp(text, "reference") == 0)
    *kind = FDC_PLAN_REFERENCE;
  else
    return -1;
  return 0;
}
