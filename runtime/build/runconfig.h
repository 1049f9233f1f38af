/*
 * runconfig.h: one run's settings.
 *
 * Takes the diagram's <experiment> elements (as the netlist holds them,
 * netlist.h) and what the command line or a caller sets (fdc_run_overrides).
 * Gives fdc_run_config: the command line's values merged over the
 * diagram's, checked once, by one function. An error names the diagram's
 * line when the value came from the diagram, the option when it came from
 * the command line. The solver takes the configuration as it is: nothing
 * patches it after the build.
 */
#ifndef FDC_RUNCONFIG_H
#define FDC_RUNCONFIG_H

#include "diag.h"
#include "netlist.h"

typedef enum fdc_method { FDC_METHOD_ERK = 0, FDC_METHOD_IMPLICIT = 1 } fdc_method;

typedef struct fdc_run_config {
  double start, stop;
  fdc_method method;
  char table[64]; /* an ARKODE Butcher table name, or "" for the default */
  int order;      /* 0: ARKODE's default */
  double rtol, atol;
  double step;     /* > 0: fixed step */
  double max_step; /* 0: unlimited */
  long max_steps;
  /* The output interval: as given (dt-out=, --dt-out), or a 100th of the
     final span. */
  double dt_out;
  int dt_out_given;
  const char *output; /* where the CSV goes (NULL or "-": standard output) */
} fdc_run_config;

/* The command line's settings: each used only when its has_ flag is set
   (method and output when not NULL). */
typedef struct fdc_run_overrides {
  double start, stop, dt_out, rtol, atol, step;
  int has_start, has_stop, has_dt_out, has_rtol, has_atol, has_step;
  const char *method;
  const char *output;
} fdc_run_overrides;

/*
 * The configuration of a run of the netlist's diagram with the overrides
 * (NULL: none). 0, or -1 after reporting to diag. diagram names the file
 * for a message about times when the diagram has no <experiment>.
 */
int fdc_run_config_make(fdc_run_config *c, const fdc_netlist *nl,
                        const fdc_run_overrides *cli, fdc_diag *diag);

#endif
