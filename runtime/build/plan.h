/*
 * plan.h: how a model is evaluated: where each signal's value lives, and
 * what is called.
 *
 * Takes a model (build.h) whose signals each have a buffer of their own
 * in model->sig, every block bound to them and initialised. Gives the
 * lists fdc_model_outputs and fdc_model_derivatives run through, and,
 * in the fast plan, signals moved to where their values already are.
 *
 * The fast plan (the default) takes the block types' hints:
 *   - a Constant's output is its parameter's storage (FDC_OUTPUT_IS_PARAMETER);
 *   - a Mux's drivers write into the Mux's output (FDC_OUTPUT_IS_INPUTS);
 *   - a pass-through (output_is_input set by init) reads as its driver;
 *   - an integrator's states are copied to its output, its input to its
 *     derivatives, by the runtime (FDC_STATES_ARE_OUTPUT,
 *     FDC_DERIVATIVE_IS_INPUT), or its input's sole writer writes into
 *     the solver's derivative vector itself during the evaluation;
 *   - the derivatives evaluate only the blocks upstream of a state.
 * None of those blocks is called. The reference plan ignores every hint:
 * every block's output and derivative is called, every signal stays in
 * its own buffer. In both, a sampled block (contract 2: sample_period >
 * 0) is never aliased, placed or copied: its output is its own buffer,
 * written only in the pass at its sample hits (hit_calls), and held
 * between them; neither call list calls it. Both give the same values, bit for bit (a
 * test runs every diagram both ways); the reference plan is there to show it.
 */
#ifndef FDC_PLAN_H
#define FDC_PLAN_H

#include "fdc/block.h"

typedef enum fdc_plan_kind { FDC_PLAN_FAST = 0, FDC_PLAN_REFERENCE = 1 } fdc_plan_kind;

/* One step of an evaluation: a block function and its block, packed so
   that the right-hand side is a single pass over a small array. */
typedef struct fdc_call {
  fdc_block_status (*fn)(fdc_block *b, double t);
  fdc_block *b;
} fdc_call;

/* One output in a sample hit's pass: every output in evaluation order,
   the sampled blocks' among them (sampled >= 0: its index in
   model->sampled, called only when that block is hit). */
typedef struct fdc_hit_call {
  fdc_call call;
  int sampled;
} fdc_hit_call;

/* The runtime's own copies in place of calling an integrator: its states
   into its output, and its input into its derivatives. */
typedef struct fdc_state_copy {
  double *out; /* the output signal */
  int x_offset, n;
} fdc_state_copy;

typedef struct fdc_derivative_copy {
  const double *in; /* the input signal */
  int x_offset, n;
} fdc_derivative_copy;

/* An integrator's input whose only writer is one block's output that
   nothing else evaluated for the derivatives reads: during
   fdc_model_derivatives that output points into dx itself (no copy), and
   back home after. */
typedef struct fdc_writer {
  double **slot; /* the writer's output pointer, b->y[o] */
  double *home;  /* where it points otherwise: its signal */
  int x_offset;  /* the integrator's derivatives in dx */
} fdc_writer;

/* Some output calls, in evaluation order: what a few signals need. */
typedef struct fdc_calls {
  fdc_call *call;
  int n;
} fdc_calls;

typedef struct fdc_plan {
  fdc_plan_kind kind;
  int nrhs;            /* how many blocks the derivatives depend on */
  fdc_call *out_calls; /* outputs, in evaluation order */
  int nout_calls;
  fdc_call *rhs_calls; /* outputs the derivatives need, then the derivatives */
  int nrhs_calls;
  fdc_state_copy *state_outs; /* done before the calls of either list */
  int nstate_outs;
  fdc_derivative_copy *derivative_ins; /* done after rhs_calls */
  int nderivative_ins;
  fdc_writer *writers; /* pointed into dx around rhs_calls */
  int nwriters;
  fdc_hit_call *hit_calls; /* the pass at a sample hit */
  int nhit_calls;
  /* The outputs the stop conditions read (fdc_plan_stop_calls), made on
     first use. */
  fdc_calls stop_calls;
  int stop_calls_made;
} fdc_plan;

struct fdc_model;

/* Makes m->plan of the given kind. 0, or -1 when out of memory. */
int fdc_plan_make(struct fdc_model *m, fdc_plan_kind kind);

void fdc_plan_free(fdc_plan *p);

/*
 * The output calls that give the signals listed (whole signals, by index
 * in m->signals) and every stop condition's signal: the blocks upstream
 * of them through direct inputs, in evaluation order; in the reference
 * plan every output call.
 * Evaluating only these gives those signals the values a full evaluation
 * would, bit for bit (a block's output depends only on its inputs, its
 * states and t). 0, or -1 when out of memory. Free with fdc_calls_free.
 */
int fdc_plan_calls_for(const struct fdc_model *m, const int *signals, int nsignals,
                       fdc_calls *out);

void fdc_calls_free(fdc_calls *c);

/* The stop conditions' calls (fdc_plan_calls_for with no other signal),
   made the first time; NULL when out of memory (then evaluate every
   output). */
const fdc_calls *fdc_plan_stop_calls(struct fdc_model *m);

/* "fast" or "reference" into *kind; 0, or -1 for another name. */
int fdc_plan_parse(const char *text, fdc_plan_kind *kind);

#endif
