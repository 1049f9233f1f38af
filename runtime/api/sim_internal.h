/*
 * sim_internal.h: what the files of the simulation handle (api/sim*.c)
 * share: the handle itself and the few helpers each of them needs. Not
 * part of the public API (fdc/fdc.h has that).
 *
 * sim.c: errors, overrides, the rebuild, saved points, open and close;
 * sim_names.c: names and the run's columns; sim_set.c: setting values;
 * sim_run.c: stepping and runs; sim_trim.c, sim_lin.c: trim and lin.
 */
#ifndef FDC_SIM_INTERNAL_H
#define FDC_SIM_INTERNAL_H

#include <pthread.h>
#include <stddef.h>

#include "fdc/fdc.h"
#include "build.h"
#include "instance.h"
#include "loader.h"
#include "oppoint.h"

/* Loading and building touch libxml2's and the registry's shared state (a
   schema parsed once, the block list made once): one at a time. */
extern pthread_mutex_t sim_build_lock;

typedef struct column {
  int signal, element;
  char *name;
} column;

struct fdc_sim {
  fdc_loader loader;
  fdc_diag diag; /* the loader keeps a pointer to it */
  fdc_model *m;
  char *string_file; /* the temporary file of a diagram given as a string */
  fdc_override *ovr; /* keys and values owned */
  int novr;
  fdc_plan_kind plan;
  fdc_run_overrides runovr; /* the experiment as set through here */
  char *method;             /* runovr.method's text */
  double t_now;
  double *x_now;
  double *base_x0; /* x0 as the last build made it */
  double *x0_user; /* x0 from an operating point or a trim, if has_x0_user */
  int has_x0_user;
  double *const_base; /* every Constant's values as the last build made them */
  char **params;      /* "path.NAME" of every block and subsystem parameter */
  int *param_block, *param_index, nparams;
  char **scope_path, **scope_type; /* the subsystem instances */
  int nscopes;
  fdc_input_list inputs;
  char **select; /* names the caller chose for runs; none: the log */
  int nselect;
  column *cols;
  int ncols;
  double *row;
  char element[600]; /* fdc_sim_signal_element's answer */
  char err[1600];
};

/* The message of the last call: msg, with a diagram given as a string
   named "<string>" rather than by its temporary file. */
void sim_put_error(fdc_sim *s, const char *msg);
/* Sets the message (printf-style) and returns status. */
#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
int sim_fail(fdc_sim *s, int status, const char *fmt, ...);
/* Clears the message and returns FDC_OK. */
int sim_ok(fdc_sim *s);
/* Numbers as diagram text: 17 digits, rows by ';'. NULL: out of memory. */
char *sim_format_numbers(const double *v, int rows, int cols);

/* Sets override key to value (taking value, a malloc'd string); *old gets
   the value it replaces (NULL if new). -1: out of memory (value freed). */
int sim_put_override(fdc_sim *s, const char *key, char *value, char **old);
/* Puts back what sim_put_override replaced: old, or no override at all. */
void sim_restore_override(fdc_sim *s, const char *key, char *old);
/* Each Constant that differs from the build becomes an override, so that
   the values survive the next rebuild. 0, or -1 out of memory. */
int sim_constants_record(fdc_sim *s);

/* Builds the model from the documents and the overrides (sim.c). On
   failure the old model stays and the status is returned, message set. */
int sim_rebuild(fdc_sim *s);
/* After an operating point or a trim changed x0 and the Constants in
   place: both kept across rebuilds, and the run starts there. */
int sim_keep_point(fdc_sim *s);

/* Saved x0 and Constants, to undo a change that failed part way. */
typedef struct saved_point {
  double *x0, *constants;
} saved_point;
/* 0, or -1 out of memory (sim_end_point frees what was made). */
int sim_save_point(fdc_model *m, saved_point *p);
/* Frees p, putting its values back into m first if restore. */
void sim_end_point(fdc_model *m, saved_point *p, int restore);

/* The names of model m's parameters, subsystem parameters and inputs, and
   the columns, into s (sim_names.c). 0, -1 (out of memory), -2 (a
   selected name is gone; message set). */
int sim_make_names(fdc_sim *s, fdc_model *m, const fdc_loader *l, const fdc_netlist *nl);
/* Frees what sim_make_names made. */
void sim_free_names(fdc_sim *s);

#endif
