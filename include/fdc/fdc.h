/*
 * fdc/fdc.h: using fdc from C (and, through python/fdc, from Python).
 *
 * A simulation handle, fdc_sim, does everything fdcrun does:
 *
 *   char err[1024];
 *   int status;
 *   const char *sets[] = {"beaver.x0=35 0.2 0 0 0 0 0 0.2 0 0 0 609.6"};
 *   fdc_open_options opt = {.sets = sets, .nsets = 1};
 *   fdc_sim *s = fdc_sim_open("diagrams/beaver.xml", &opt, &status, err, sizeof err);
 *   if (!s) { fprintf(stderr, "%s\n", err); return status; }
 *   fdc_sim_set(s, "uaero.y.de", "-0.12");       // input, parameter, data entry
 *   fdc_sim_advance(s, 1.5);                    // integrate to t = 1.5 s
 *   double V;
 *   fdc_sim_get(s, "beaver.x.V", &V, 1, NULL);  // any signal or element by name
 *   fdc_sim_close(s);
 *
 * Trim and linearise (docs/trim-lin.md): fdc_sim_trim, fdc_sim_lin. The
 * whole API with examples in C and Python: docs/api.md.
 *
 * Status codes: every function that can fail returns an fdc_status
 * (fdc/status.h; FDC_OK is 0). The message of the last failure is held by
 * the handle (fdc_sim_error), located as fdcrun locates it:
 * "lib/beaver.xml:54: error: ...", or naming the call's argument. A failed
 * call leaves the simulation as it was before the call.
 *
 * Ownership: the caller owns what it passes in (nothing is kept after a
 * call returns, except where noted); strings returned by the name
 * functions belong to the handle and stay valid until the next call that
 * rebuilds the model (fdc_sim_set, fdc_sim_set_values, fdc_sim_set_experiment)
 * or fdc_sim_close.
 * Results of fdc_sim_trim and fdc_sim_lin belong to the caller, freed with
 * one call each (fdc_operating_point_free, fdc_linear_model_free).
 *
 * Threads: handles are independent. Different handles may be used from
 * different threads at the same time (opening and rebuilding a diagram
 * take a lock inside the library for a moment; runs, trims and linear
 * models run in parallel). One handle must not be used by two threads at
 * once.
 *
 * Units: SI and radians throughout (fdcrun's trim options take degrees;
 * this API does not).
 *
 * The older calls below (fdc_open .. fdc_close on an fdc_model) keep
 * working; fdc_sim_model gives the fdc_model under a handle.
 *
 * Block authors: see fdc/block.h.
 */
#ifndef FDC_FDC_H
#define FDC_FDC_H

#include <stddef.h>
#include <stdio.h>

#include "fdc/block.h"
#include "fdc/status.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- the built model (the first API) ----------------------------------- */

typedef struct fdc_model fdc_model;

/* Loads, validates and builds a diagram. NULL on error, with the first
   located message in err. */
fdc_model *fdc_open(const char *diagram_path, char *err, size_t errlen);

int fdc_num_states(const fdc_model *m);
const char *fdc_state_name(const fdc_model *m, int i);
/* Copies the initial state (fdc_num_states values) into x0. */
void fdc_initial_state(const fdc_model *m, double *x0);

/* Evaluates every block at (t, x) and writes dx/dt. */
void fdc_rhs(fdc_model *m, double t, const double *x, double *dx);

/* Runs the diagram's experiment and writes the logged signals as CSV.
   Returns an fdc_status; msg says why a run ended early. */
int fdc_run_csv(fdc_model *m, FILE *out, char *msg, size_t msglen);

void fdc_close(fdc_model *m);

/* ---- opening a simulation ---------------------------------------------- */

typedef struct fdc_sim fdc_sim;

typedef struct fdc_open_options {
  const char *const *lib_dirs; /* searched first for lib= (fdcrun -I) */
  int nlib_dirs;
  const char *const *sets; /* "PATH.PARAM=VALUE", as fdcrun --set takes them */
  int nsets;
  const char *init; /* an operating-point file to start from (fdcrun --init) */
  const char *plan; /* "fast" (NULL, the default) or "reference" (fdcrun --plan) */
} fdc_open_options;

/*
 * Opens a diagram file (opt may be NULL). NULL on failure, with the status
 * in *status (FDC_ERR_IO: the file cannot be read; FDC_ERR_DIAGRAM: it is
 * invalid; FDC_ERR_MEMORY) and the first located message in err (either
 * may be NULL).
 */
fdc_sim *fdc_sim_open(const char *path, const fdc_open_options *opt, int *status,
                      char *err, size_t errlen);

/*
 * The same for a diagram held in a string. Its <include> and <data> use
 * lib= (searched on the library path and opt->lib_dirs); messages name it
 * "<string>".
 */
fdc_sim *fdc_sim_open_string(const char *xml, const fdc_open_options *opt, int *status,
                             char *err, size_t errlen);

void fdc_sim_close(fdc_sim *s);

/* The message of the last call: why it failed, "" after a success (or,
   for a run or an advance, the stop condition that ended it). */
const char *fdc_sim_error(const fdc_sim *s);

/* The model as built now (for fdc_rhs and the like): valid until the next
   fdc_sim_set, fdc_sim_set_values or fdc_sim_set_experiment, which rebuild
   it. */
fdc_model *fdc_sim_model(fdc_sim *s);

/* ---- names ------------------------------------------------------------- */

/* Signals: every block output, named as fdcrun names them ("beaver.x"). */
int fdc_sim_num_signals(const fdc_sim *s);
const char *fdc_sim_signal_name(const fdc_sim *s, int i);
int fdc_sim_signal_width(const fdc_sim *s, int i);
/* Name of element k of signal i ("beaver.x.V", or "y[3]" when unnamed). */
const char *fdc_sim_signal_element(fdc_sim *s, int i, int k);

/* States, in the order of the state vector ("beaver.x.V"). */
int fdc_sim_num_states(const fdc_sim *s);
const char *fdc_sim_state_name(const fdc_sim *s, int i);

/* Parameters: the primitive blocks' ("beaver.aero.AM"), with their shape
   (rows, cols; 0 x 0 for a text parameter such as a file name), then the
   subsystems' ("beaver.GM1", 0 x 0: text until a block takes it). */
int fdc_sim_num_params(const fdc_sim *s);
const char *fdc_sim_param_name(const fdc_sim *s, int i);
void fdc_sim_param_shape(const fdc_sim *s, int i, int *rows, int *cols);

/* Data entries of the diagram's <data> files ("aircraft.GM1"). */
int fdc_sim_num_data(const fdc_sim *s);
const char *fdc_sim_data_name(const fdc_sim *s, int i);

/* Inputs: every element of the top-level Constant blocks, as fdcrun trim
   finds them ("uaero.y.de"); --free takes these names. */
int fdc_sim_num_inputs(const fdc_sim *s);
const char *fdc_sim_input_name(const fdc_sim *s, int i);

/* ---- changing the diagram ---------------------------------------------- */

/*
 * Sets, for the next run or step, one of:
 *   an input:           "uaero.y.de"           (one number)
 *   a parameter:        "beaver.aero.AM", "beaver.GM1" (a subsystem's)
 *   a data entry:       "aircraft.GM1"
 *   one element of a parameter or data entry: "beaver.GM1[10]" (1-based,
 *                       row by row) or "beaver.aero.AM[2,19]"
 * value is text as in a diagram ("1 2; 3 4"; rows by ';'). The diagram is
 * rebuilt with the new value and checked as its own values are (shape,
 * range, every block's setup); the state and time reached are kept. A bad
 * name (the nearest one suggested), shape or value leaves everything as it
 * was and returns FDC_ERR_DIAGRAM (FDC_ERR_USAGE for a bad name).
 */
int fdc_sim_set(fdc_sim *s, const char *name, const char *value);

/* The same with numbers: rows x cols of them, row by row. */
int fdc_sim_set_values(fdc_sim *s, const char *name, const double *values, int rows,
                       int cols);

/*
 * The experiment, as fdcrun's options: key "start", "stop", "dt-out" [s],
 * "rtol", "atol", "step" (fixed step [s]), or "method" (erk,
 * implicit, an ARKODE table name); value as text. Checked as fdcrun checks
 * them (FDC_ERR_USAGE); the model is rebuilt with them, as by fdc_sim_set.
 */
int fdc_sim_set_experiment(fdc_sim *s, const char *key, const char *value);
/* The experiment's start, stop and output interval. */
void fdc_sim_times(const fdc_sim *s, double *start, double *stop, double *dt_out);

/* Applies an operating-point file (fdcrun --init): initial states and
   inputs; the simulation goes back to the start. */
int fdc_sim_apply_oppoint(fdc_sim *s, const char *path);
/* Writes the initial states and inputs as an operating-point file. */
int fdc_sim_write_oppoint(fdc_sim *s, const char *path);

/* ---- stepping ---------------------------------------------------------- */

/* Back to the experiment's start time and initial state. */
int fdc_sim_reset(fdc_sim *s);

/*
 * Integrates from the time reached to t (>= fdc_sim_time). A stop
 * condition of the diagram that fires ends it early: FDC_OK, with the time
 * reached at the crossing and the condition in fdc_sim_error. A solver
 * failure: FDC_ERR_SOLVER, staying at the last good point. A diagram with
 * sampled (discrete-time) blocks is stepped from its start only: a second
 * advance is FDC_ERR_USAGE (fdc_sim_run runs it whole).
 */
int fdc_sim_advance(fdc_sim *s, double t);
double fdc_sim_time(const fdc_sim *s);
/* The state reached (fdc_sim_num_states values). */
void fdc_sim_state(const fdc_sim *s, double *x);

/*
 * Reads a signal ("beaver.x": every element), an element ("beaver.x.V",
 * "beaver.x[12]") or a state by name, at the time reached: up to max values
 * into values, the signal's width into *n (may be NULL). FDC_ERR_USAGE for
 * a name the diagram does not have (nearest suggested) or max too small.
 */
int fdc_sim_get(fdc_sim *s, const char *name, double *values, int max, int *n);

/* ---- runs -------------------------------------------------------------- */

/*
 * What runs report, one column per element: signals or elements by name;
 * NULL (n = 0) for the diagram's <log>, the default. Kept across rebuilds.
 */
int fdc_sim_select(fdc_sim *s, const char *const *names, int n);
int fdc_sim_num_columns(const fdc_sim *s);
const char *fdc_sim_column_name(const fdc_sim *s, int j);

/* A row of a run: time and fdc_sim_num_columns values. Nonzero stops the
   run (FDC_ERR_IO). */
typedef int (*fdc_row_fn)(void *ctx, double t, const double *values, int ncols);

/*
 * Runs the experiment from its start and initial state, a row at the start,
 * every output interval, at a stop condition and at the end. Afterwards the
 * time reached is where the run ended. Returns FDC_OK (also when a stop
 * condition ended it; see fdc_sim_error), FDC_ERR_SOLVER (rows kept up to
 * the failure) or FDC_ERR_IO (the callback refused).
 */
int fdc_sim_run(fdc_sim *s, fdc_row_fn row, void *ctx);

/* The most rows a run of the experiment can write. */
long fdc_sim_max_rows(const fdc_sim *s);

/* The same run into caller-owned arrays: t[max_rows] and values[max_rows *
   ncols] (row by row); *nrows gets the rows written. FDC_ERR_IO when more
   rows come than max_rows (those that fit are kept). */
int fdc_sim_run_arrays(fdc_sim *s, double *t, double *values, long max_rows, long *nrows);

/* ---- trim (fdcrun trim; docs/trim-lin.md) ------------------------------- */

typedef struct fdc_trim_range_request {
  const char *name; /* alpha, beta, gamma, an input or a state */
  double lo, hi;    /* rad for alpha, beta, gamma */
} fdc_trim_range_request;

/* NAN (or NULL) means "not given" wherever fdcrun's option is optional. */
typedef struct fdc_trim_request {
  const char *kind;   /* level (default), climb, turn, pullup, roll, steady */
  const char *states; /* the flight states' signal (beaver.x); NULL: searched */
  double V, H, psi;   /* m/s, m, rad; NAN: the diagram's initial values */
  double gamma;       /* flight-path angle [rad] */
  double climb_rate;  /* m/s */
  double turn_rate, pitch_rate, roll_rate; /* rad/s: a turn, pull-up, roll */
  double phi;                              /* rad: an uncoordinated turn */
  int body_axis_roll;                      /* a roll about the body x-axis */
  const char *free; /* inputs to solve for: "de,da,dr,pz" (and gamma) */
  const char *fix;  /* states held at their values, still at rest */
  const char *drift;
  const fdc_trim_range_request *ranges;
  int nranges;
  double tol; /* max |residual| (default 1e-12) */
  int max_iter;
  double g0;
} fdc_trim_request;

/* Every field "not given", the defaults of fdcrun trim. */
void fdc_trim_request_init(fdc_trim_request *r);

typedef struct fdc_operating_point {
  int status; /* FDC_OK, or FDC_ERR_NO_TRIM: the closest point found */
  int nx;
  char **state_name;
  double *x;
  int nu;
  char **input_name; /* top-level inputs and the free ones */
  double *u;
  int nvar; /* the trim variables and their values */
  char **var_name;
  double *var_value;
  int neq; /* the derivatives that had to vanish, and what they are */
  char **eq_name;
  double *residual;
  double max_residual;
  int flight; /* 1: a flight trim; then: */
  double gamma, theta, phi, psidot, thetadot, phidot;
  long iterations, evaluations;
  char message[1200]; /* why not, for FDC_ERR_NO_TRIM */
} fdc_operating_point;

/*
 * Trims the simulation (r NULL: a default trim). On FDC_OK and on
 * FDC_ERR_NO_TRIM *point gets the point (free with
 * fdc_operating_point_free) and the simulation starts from it, at its start
 * time; any other status gives no point.
 */
int fdc_sim_trim(fdc_sim *s, const fdc_trim_request *r, fdc_operating_point **point);

/* Makes point the initial state and inputs (states and inputs by name). */
int fdc_sim_apply_point(fdc_sim *s, const fdc_operating_point *point);

void fdc_operating_point_free(fdc_operating_point *point);

/* ---- linear models (fdcrun lin) ------------------------------------------ */

typedef struct fdc_lin_request {
  const char *states;  /* the flight states' signal; NULL: searched */
  const char *subset;  /* states to keep: "long", "lat", or names; NULL: all */
  const char *inputs;  /* NULL: every top-level input */
  const char *outputs; /* NULL: the states */
  double perturb;      /* relative step; 0: cbrt(eps) */
} fdc_lin_request;

typedef struct fdc_lin_mode {
  double re, im; /* a complex pair once, im > 0 */
  double wn;     /* natural frequency [rad/s] */
  double zeta;   /* damping ratio */
  double period; /* s; 0 for a real root */
  double t_half; /* time to half amplitude [s]; < 0: -(time to double) */
  char name[40]; /* short period, phugoid, Dutch roll, roll, spiral, or "" */
} fdc_lin_mode;

/* d(dx)/dt = A dx + B du, dy = C dx + D du: matrices row by row. */
typedef struct fdc_linear_model {
  int nx, nu, ny;
  double *A, *B, *C, *D;
  char **x_name, **u_name, **y_name;
  int *x_index; /* each linear state's index in the full state vector */
  double *x0, *u0, *y0, *f0;
  int nmodes;
  fdc_lin_mode *modes;
} fdc_linear_model;

/* Linearises about the initial state and inputs (a trimmed point after
   fdc_sim_trim or fdc_sim_apply_point). *lin: free with
   fdc_linear_model_free. */
int fdc_sim_lin(fdc_sim *s, const fdc_lin_request *r, fdc_linear_model **lin);

void fdc_linear_model_free(fdc_linear_model *lin);

#ifdef __cplusplus
}
#endif
#endif
