/*
 * plot.h: pictures of runs and of linear models with PLplot (its cairo
 * driver: PDF, SVG or PNG by the output's extension).
 *
 *   fdcrun plot RUN.csv [RUN2.csv ...] -o flight.pdf    FDC's standard panels
 *   fdcrun plot RUN.csv --signal beaver.x.V,beaver.x.H -o v.svg
 *   fdcrun DIAGRAM.xml --plot flight.pdf                 straight after a run
 *   fdcrun lin ... --plot poles.svg                      the s-plane
 *
 * The standard panels are found by element name, as trim finds the flight
 * states: V; alpha and beta; p q r; psi theta phi; H; the ground track
 * (xe north against ye east); the control deflections (de da dr df, or any
 * logged element of that name), the engine inputs (n, pz) and the load
 * factors (Ax Ay Az) when logged. Angles and rates are in degrees unless
 * radians are asked for. Several runs are overlaid with a legend.
 */
#ifndef FDC_PLOT_H
#define FDC_PLOT_H

#include <stddef.h>

#include "lin.h"
#include "model.h"

/* A run's log: column 0 is time, rows * ncols values row by row. */
typedef struct fdc_table {
  char *label; /* for the legend: the file name */
  int ncols;
  char **names;
  char **units; /* ncols units (NULL entries: not known), or NULL: none known */
  double *v;
  long rows, cap;
} fdc_table;

/* Reads a CSV with a header row, one column of which is "time". 0, or -1
   with a located message in err. */
int fdc_table_read_csv(fdc_table *t, const char *path, char *err, size_t len);
/* An empty table with these columns (names copied; names[0] is "time"). */
int fdc_table_init(fdc_table *t, const char *label, int ncols, char *const *names);
int fdc_table_add_row(fdc_table *t, const double *row);
/* Column col's unit (copied; NULL or "" leaves it unknown). 0, or -1 when out
   of memory. */
int fdc_table_set_unit(fdc_table *t, int col, const char *unit);
/* The units of t's columns from the model that wrote them (the CSV's
   diagram): each column is looked up as a signal element of m. */
void fdc_table_units_from_model(fdc_table *t, const fdc_model *m);
void fdc_table_free(fdc_table *t);

/* Where a panel's axes are: viewport in normalised page coordinates (0..1,
   y up) and the data window, for tests that look at the picture. */
typedef struct fdc_plot_box {
  double vx0, vx1, vy0, vy1;
  double wx0, wx1, wy0, wy1;
} fdc_plot_box;

typedef struct fdc_plot_opts {
  const char *title;    /* NULL: the first run's label */
  char *const *signals; /* NULL: the standard panels */
  int nsignals;
  int overlay;     /* the signals in one panel */
  int radians;     /* angles in rad, rates in rad/s */
  double from, to; /* time range */
  int has_from, has_to;
  fdc_plot_box *boxes; /* optional: filled with each panel's axes */
  int max_boxes, nboxes;
  int width, height; /* page in pixels (points for PDF); 0: chosen */
} fdc_plot_opts;

/* Is the extension one the plots can write (pdf, svg, png)? */
int fdc_plot_format_ok(const char *path);

/* Plots runs to path (written whole or not at all). 0, or -1 with err. */
int fdc_plot_runs(const fdc_table *runs, int nruns, fdc_plot_opts *o, const char *path,
                  char *err, size_t len);

/* The s-plane: poles with their modes named, lines of constant damping and
   circles of constant natural frequency; a second panel zooms on the slow
   modes when they are too close to the origin to tell apart. */
int fdc_plot_poles(const fdc_mode *modes, int n, const char *title, const char *path,
                   fdc_plot_opts *o, char *err, size_t len);

/* The name= of a diagram file's root element, or "" (quietly). */
void fdc_diagram_title(const char *path, char *buf, size_t len);

/* `fdcrun plot ...`; argv[0] is "plot". Returns the exit code. */
int fdc_cmd_plot(int argc, char **argv);

#endif
