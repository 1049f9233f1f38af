/*
 * plot_parts.h: what the plot's files share (inside fdc only; the public
 * contract is plot.h).
 *
 *   plot_table.c   a run's log as a table, read from CSV
 *   plot_panels.c  which panels a plot has, their series and axis labels
 *   plot_page.c    a PLplot page written whole or not at all, axes
 *   plot_runs.c    the time histories drawn into the panels
 *   plot_poles.c   the s-plane of a linear model
 *   plot_cmd.c     `fdcrun plot`
 */
#ifndef FDC_PLOT_PARTS_H
#define FDC_PLOT_PARTS_H

#include <stddef.h>

#include "outfile.h"
#include "plot.h"

/* ---- panels (plot_panels.c) ---------------------------------------------- */

enum { MAX_SERIES = 8, MAX_PANELS = 64 };

typedef struct panel {
  char title[128];
  char ylabel[128];
  char xlabel[128];
  const char *series[MAX_SERIES]; /* element names or full column names */
  int nseries;
  int by_element;      /* series are element names (standard panels) */
  const char *xseries; /* NULL: time */
} panel;

/* The element name of a column ("ac.x.V" -> "V"). */
const char *fdc_plot_element_of(const char *column);
/* The unit of column c of t as plotted ("" unknown) and the factor applied:
   the table's unit (else rad for the angles' names), radians in degrees
   unless radians is set. */
const char *fdc_plot_unit_of(const fdc_table *t, int c, int radians, double *scale);
/* The column of t with this name, or with this element name; -1 if none. */
int fdc_plot_find_column(const fdc_table *t, const char *name);
int fdc_plot_find_element(const fdc_table *t, const char *element);
/* The column of t that panel p's series s is, or -1. */
int fdc_plot_series_column(const fdc_table *t, const panel *p, int s);
/* The standard panels the runs have data for, into out (MAX_PANELS). */
int fdc_plot_standard_panels(const fdc_table *runs, int nruns, panel *out, int radians);
/* The panels of o->signals, into out; -1 with err for a name run 0 lacks. */
int fdc_plot_signal_panels(const fdc_table *runs, const fdc_plot_opts *o, panel *out,
                           char *err, size_t len);

/* ---- the page (plot_page.c) ---------------------------------------------- */

/* Colour map 0: 0 background, 1 axes and text, 2 grid, 3.. curves, 9 notes. */
enum { COL_AXES = 1, COL_GRID = 2, COL_CURVE0 = 3, NCURVE_COLOURS = 7, COL_NOTE = 9 };

/* Starts a page of w x h for path (its device by the extension) into a
   temporary file of of. 0, or -1 with err. */
int fdc_plot_begin_page(const char *path, fdc_outfile *of, int w, int h, char *err,
                        size_t len);
/* Ends the page and renames it into place; nothing is left on failure. */
int fdc_plot_end_page(fdc_outfile *of, char *err, size_t len);
void fdc_plot_page_title(const char *title);
/* Nice limits for [lo, hi] with a little room. */
void fdc_plot_pad_range(double *lo, double *hi);
/* A panel's frame, grid, title and axis labels, in b's viewport and window. */
void fdc_plot_axes(const fdc_plot_box *b, const char *title, const char *xl,
                   const char *yl);

#endif
