/*
 * model.h: a flattened, ordered diagram ready to evaluate.
 *
 * The builder (build.c) turns a netlist into this: primitive blocks in
 * evaluation order, every output in one signal buffer, every input a
 * pointer into it, the states in one vector; the plan (plan.h) says what
 * an evaluation calls. Evaluating the right-hand side is then two loops
 * over arrays: no names, no XML, no allocation.
 */
#ifndef FDC_MODEL_H
#define FDC_MODEL_H

#include <stddef.h>

#include "diag.h"
#include "names.h"
#include "plan.h"
#include "runconfig.h"
#include "fdc/block.h"

typedef struct fdc_signal {
  char *name; /* display name: the top-most alias, e.g. "ac.x" */
  int block;  /* index in model->blocks of the block that drives it */
  int port;   /* output index there */
  int width;
  double *data;    /* into model->sig */
  char **elements; /* width names (entries may be NULL) */
} fdc_signal;

typedef struct fdc_model_block {
  fdc_block b;
  char *path;
  char *file; /* where its <block> element is */
  long line;
  fdc_value *values;
  int x_offset;              /* its states in the state vector */
  int signal0;               /* index of its first output signal */
  int driver[FDC_MAX_PORTS]; /* signal index of each input */
} fdc_model_block;

/* One logged quantity: a signal, or one element of it. */
typedef struct fdc_log_item {
  int signal;
  int element; /* -1: every element */
  char *name;  /* the signal as the user named it, for the header */
} fdc_log_item;

/* A stop condition: signal element crosses a threshold. */
typedef struct fdc_stop_condition {
  int signal, element;
  double threshold;
  int above; /* 1: stop when the value rises above; 0: falls below */
  int exit_code;
  char *text; /* "ac.x.H below 0", for messages */
} fdc_stop_condition;

/* A sampled block and its next hit, offset + k * period. */
typedef struct fdc_sampled {
  fdc_block *b;
  long k;      /* index of the next hit */
  double next; /* its time */
} fdc_sampled;

/* Another name for a signal: a subsystem port it passes through. */
typedef struct fdc_alias {
  char *name;
  int signal;
} fdc_alias;

typedef struct fdc_model {
  fdc_model_block *blocks;
  int nblocks;
  int *order;    /* evaluation order: indices into blocks */
  fdc_plan plan; /* what the evaluations call (plan.h) */
  int *stateful; /* blocks with states, in evaluation order */
  int nstateful;
  int *evented; /* blocks with next_event */
  int nevented;
  fdc_sampled *sampled; /* sampled blocks, in evaluation order; their
                           outputs are in neither call list */
  int nsampled;
  double *z0; /* the sampled states as init wrote them */
  double *z;  /* the sampled states now (each block's b.z points here) */
  int nz;
  /* The block whose function last returned other than FDC_BLOCK_OK (its
     reason in its message), and what it returned. */
  const fdc_block *failed;
  int failed_status;

  fdc_signal *signals;
  int nsignals;
  double *sig;
  int nsig;
  fdc_alias *aliases;
  int naliases;

  int nx;
  double *x0;
  char **state_names;
  double *work_x; /* scratch state vector for output evaluation */
  double *work_dx;

  double t_segment;
  fdc_run_config run; /* the run's settings (runconfig.h), final once built */
  fdc_log_item *log;
  int nlog;
  fdc_stop_condition *stops;
  int nstops;
  char *diagram_path;
  /* Name lookups, made once the names are final (fdc_model_index_names). */
  fdc_name_index signal_ix; /* aliases, then signal names -> signal */
  fdc_name_index state_ix;  /* state names -> state */
} fdc_model;

/* Every block's port pointers at its signals' values, where they are now. */
void fdc_model_bind_ports(fdc_model *m);

/* A sampled block (sample_period > 0): its output is its own, written at
   its hits only, never aliased, skipped or shared by a plan. */
int fdc_is_sampled(const fdc_block *b);

/* A block whose output 0 is its states (FDC_STATES_ARE_OUTPUT, not
   sampled, and the widths agree): its states take that output's element names, and it is
   logged by that output when a diagram has no log. */
int fdc_states_are_output(const fdc_model_block *mb);

/* Outputs of every block at (t, x), in evaluation order; a sampled
   block's output is held. FDC_BLOCK_OK, or the first other status a block
   returned (the evaluation stops there; m->failed names the block). */
int fdc_model_outputs(fdc_model *m, double t, const double *x);

/* The same for only the calls given (fdc_plan_calls_for), or every
   output when calls is NULL. */
int fdc_model_outputs_of(fdc_model *m, const fdc_calls *calls, double t, const double *x);

/* Every state derivative into dx: outputs of only the blocks the
   derivatives depend on, then the derivatives. Signals no state depends
   on (additional outputs) are left as they were: fdc_model_outputs
   brings every signal up to date. Status as fdc_model_outputs. */
int fdc_model_derivatives(fdc_model *m, double t, const double *x, double *dx);

/* The earliest block event or sample hit strictly after t (INFINITY if
   none). */
double fdc_model_next_event(const fdc_model *m, double t);

/*
 * The sampled states back to their initial values and the hits from t0
 * on; then every output at (t0, x), each sampled block's once (its first
 * value), and the update of those hit at t0. Status as fdc_model_outputs.
 */
int fdc_model_start_samples(fdc_model *m, double t0, const double *x);

/* The earliest pending sample hit (INFINITY if none). */
double fdc_model_next_hit(const fdc_model *m);

/* 1 when some sampled block's next hit is at or before t (to rounding). */
int fdc_model_hit_due(const fdc_model *m, double t);

/* The hit at t: every output at (t, x) with the sampled blocks hit at t,
   then their updates, in evaluation order. Status as fdc_model_outputs. */
int fdc_model_sample(fdc_model *m, double t, const double *x);

/*
 * After a non-finite value: the first block in evaluation order with a
 * non-finite output or derivative, or NULL. Re-evaluates at (t, x).
 */
const fdc_model_block *fdc_model_find_nonfinite(fdc_model *m, double t, const double *x,
                                                char *what, size_t len);

/*
 * Looks up a signal by any of its names or aliases: "path.port",
 * "path.port.element", "path.port[3]" (1-based). Not a state's name as
 * such (fdc_model_find_state): a state named after its output's element
 * ("ac.x.V") is found as that element, "ss.x[2]" is not found. Sets
 * *signal and *element (-1 for the whole signal) and returns 0, or -1
 * with a message (nearest name suggested).
 */
int fdc_model_find_signal(const fdc_model *m, const char *ref, int *signal, int *element,
                          char *err, size_t len);

/* Index of the state called name, or -1. */
int fdc_model_find_state(const fdc_model *m, const char *name);

/* The block at path, or NULL. */
fdc_model_block *fdc_model_find_block(const fdc_model *m, const char *path);

/* Name of signal element k for headers: "ac.x.V", or "y[3]" (1-based). */
void fdc_element_name(const fdc_signal *s, int k, char *buf, size_t len);
/* The same on the heap, however long (NULL when out of memory). */
char *fdc_element_name_dup(const fdc_signal *s, int k);
/* The same with another name for the whole signal (an alias). */
void fdc_element_name_as(const fdc_signal *s, const char *name, int k, char *buf,
                         size_t len);

/* Indexes the signal, alias and state names for the lookups above, so a
   diagram with many of them is not searched linearly per lookup. */
int fdc_model_index_names(fdc_model *m);

void fdc_model_free(fdc_model *m);

#endif
