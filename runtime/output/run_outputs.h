/*
 * run_outputs.h: what a run gives besides its CSV: a MAT file (-o
 * run.mat), a plot straight after the run (--plot flight.pdf), and a
 * progress line on a terminal (none with --quiet). One sink for
 * fdc_simulate passes every row to the CSV (when it is the output), the
 * MAT file, the plot's copy and the progress line.
 */
#ifndef FDC_RUN_OUTPUTS_H
#define FDC_RUN_OUTPUTS_H

#include "matfile.h"
#include "options.h"
#include "plot.h"
#include "progress.h"
#include "solver.h"

typedef struct fdc_run_outputs {
  const char *plot; /* --plot FILE */
  int quiet;        /* --quiet */
  int mat73;        /* --mat73: -o FILE.mat as MAT 7.3, written as the run goes */
  /* During the run. */
  const fdc_sink *inner; /* the CSV, or NULL */
  fdc_sink sink;
  fdc_progress progress;
  fdc_table log; /* the rows, for the plot */
  int recording;
  double *row;
  fdc_mat mat;
  int to_mat;
  const char *diagram;
} fdc_run_outputs;

/* The run's own options (--plot FILE, --quiet, --mat73), for fdc_cli's
   extra; their handlers take an fdc_run_outputs. */
extern const fdc_option fdc_run_outputs_options[];

/* Does -o output go to a MAT file (not the CSV)? */
int fdc_run_outputs_claims(const char *output);

/*
 * The sink to run with, around csv (NULL when the output is not CSV).
 * NULL after printing why (an output that cannot be written); the exit
 * code is then FDC_ERR_IO.
 */
const fdc_sink *fdc_run_outputs_begin(fdc_run_outputs *r, fdc_model *m,
                                      const char *diagram, const char *output,
                                      const fdc_sink *csv);

/* Ends the progress line, writes the MAT file and the plot. Returns the
   exit code: code, or FDC_ERR_IO when one of these could not be written. */
int fdc_run_outputs_finish(fdc_run_outputs *r, fdc_model *m, int code);

/* fdcrun lin: does -o output name a MAT file? */
int fdc_lin_mat_output(const char *output);

/* fdcrun lin's -o FILE.mat (output may be NULL or another kind) and --plot
   FILE (plot may be NULL), titled with the diagram's name and the operating
   point's file (point, NULL: the initial state); says what it wrote. 0, or
   -1 after printing why not. */
int fdc_lin_results(const fdc_linear *lin, const fdc_mode *modes, int nmodes,
                    const char *output, const char *plot, const char *diagram,
                    const char *point);

#endif
