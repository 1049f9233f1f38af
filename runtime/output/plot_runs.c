/* plot_runs.c: runs drawn as time histories (see plot.h). */
#define _POSIX_C_SOURCE 200809L
#include "plot_parts.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <plplot.h>

/* Under the title: each run's line style and name. */
static void runs_key(const fdc_table *runs, int nruns, int w, int h) {
  plvpor(0.0, 1.0, 0.0, 1.0);
  plwind(0.0, w, 0.0, h);
  plschr(0, 0.75);
  PLFLT def, ht, sx0, sx1, sy0, sy1;
  plgchr(&def, &ht);
  plgspa(&sx0, &sx1, &sy0, &sy1);
  double px_per_mm = w / (sx1 - sx0), total = 0;
  for (int r = 0; r < nruns; r++)
    total += 50 + 0.75 * ht * px_per_mm * (double)strlen(runs[r].label) + 30;
  double x = 0.5 * (w - total), y = h - 60.0;
  plcol0(COL_AXES);
  for (int r = 0; r < nruns; r++) {
    double lx[2] = {x, x + 40}, ly[2] = {y, y};
    pllsty(1 + r % 4);
    plwidth(1.6);
    plline(2, lx, ly);
    pllsty(1);
    plwidth(1.0);
    plptex(x + 48, y - 0.35 * ht * px_per_mm, 1, 0, 0, runs[r].label);
    x += 50 + 0.75 * ht * px_per_mm * (double)strlen(runs[r].label) + 30;
  }
  plschr(0, 0.8);
}

/* The viewport of panel i of n on a grid of cols columns, on a page of
   w x h pixels: margins in pixels, so labels fit whatever the page size. */
static void panel_viewport(int i, int n, int cols, int w, int h, int right, int top_px,
                           fdc_plot_box *b) {
  int rows = (n + cols - 1) / cols;
  int r = i / cols, c = i % cols;
  double top = 1.0 - (double)top_px / h, cw = 1.0 / cols, rh = top / rows;
  b->vx0 = c * cw + 92.0 / w;
  b->vx1 = (c + 1) * cw - (double)right / w;
  b->vy0 = top - (r + 1) * rh + 58.0 / h;
  b->vy1 = top - r * rh - 26.0 / h;
}

static int in_range(const fdc_plot_opts *o, double t) {
  return (!o->has_from || t >= o->from) && (!o->has_to || t <= o->to);
}

/* The points of series s of run t in the time range, in the units
   plotted, into xs, ys (room for t->rows); -1 when the run lacks it. */
static long series_points(const fdc_table *t, const panel *p, int s,
                          const fdc_plot_opts *o, double *xs, double *ys) {
  int xc = p->xseries ? fdc_plot_find_element(t, p->xseries) : 0;
  int c = fdc_plot_series_column(t, p, s);
  if (c < 0 || xc < 0) return -1;
  double k, kx = 1.0;
  fdc_plot_unit_of(t, c, o->radians, &k);
  if (p->xseries) fdc_plot_unit_of(t, xc, o->radians, &kx);
  long n = 0;
  for (long i = 0; i < t->rows; i++) {
    const double *row = t->v + (size_t)i * (size_t)t->ncols;
    if (!in_range(o, row[0])) continue;
    xs[n] = kx * row[xc], ys[n] = k * row[c];
    n++;
  }
  return n;
}

static void draw_panel(const fdc_table *runs, int nruns, const panel *p,
                       const fdc_plot_opts *o, fdc_plot_box *b) {
  long cap = 1;
  for (int r = 0; r < nruns; r++)
    if (runs[r].rows > cap) cap = runs[r].rows;
  double *xs = malloc((size_t)cap * sizeof *xs), *ys = malloc((size_t)cap * sizeof *ys);
  if (!xs || !ys) {
    free(xs), free(ys);
    return;
  }
  /* Data limits over every curve in the time range. */
  double xlo = INFINITY, xhi = -INFINITY, ylo = INFINITY, yhi = -INFINITY;
  for (int r = 0; r < nruns; r++)
    for (int s = 0; s < p->nseries; s++) {
      long n = series_points(&runs[r], p, s, o, xs, ys);
      for (long i = 0; i < n; i++) {
        if (!isfinite(xs[i]) || !isfinite(ys[i])) continue;
        xlo = fmin(xlo, xs[i]), xhi = fmax(xhi, xs[i]);
        ylo = fmin(ylo, ys[i]), yhi = fmax(yhi, ys[i]);
      }
    }
  if (!(xlo <= xhi)) xlo = o->has_from ? o->from : 0, xhi = o->has_to ? o->to : 1;
  if (!(ylo <= yhi)) ylo = -1, yhi = 1;
  if (p->xseries) {
    /* A ground track keeps its shape: both axes span the same distance. */
    double span = fmax(fmax(xhi - xlo, yhi - ylo), 1.0);
    double xm = 0.5 * (xlo + xhi), ym = 0.5 * (ylo + yhi);
    xlo = xm - 0.5 * span, xhi = xm + 0.5 * span;
    ylo = ym - 0.5 * span, yhi = ym + 0.5 * span;
    fdc_plot_pad_range(&xlo, &xhi);
  } else {
    if (o->has_from) xlo = o->from;
    if (o->has_to) xhi = o->to;
    if (!(xhi > xlo)) xhi = xlo + 1;
  }
  fdc_plot_pad_range(&ylo, &yhi);
  b->wx0 = xlo, b->wx1 = xhi, b->wy0 = ylo, b->wy1 = yhi;
  fdc_plot_axes(b, p->title, p->xlabel, p->ylabel);

  /* Colour by series, line style by run (the page's key names the runs). */
  for (int r = 0; r < nruns; r++) {
    for (int s = 0; s < p->nseries; s++) {
      long n = series_points(&runs[r], p, s, o, xs, ys);
      if (n < 0) continue;
      plcol0(COL_CURVE0 + s % NCURVE_COLOURS);
      pllsty(1 + r % 4);
      plwidth(1.6);
      plline((PLINT)n, xs, ys);
    }
  }
  free(xs), free(ys);
  pllsty(1);
  plwidth(1.0);
  /* The series' key: their names in their colours, right-aligned above the
     axes, where no curve can be hidden by it. */
  if (p->nseries > 1) {
    plschr(0, 0.7);
    PLFLT def, ht, sx0, sx1, sy0, sy1;
    plgchr(&def, &ht);
    plgspa(&sx0, &sx1, &sy0, &sy1);
    double vp_mm = (b->vx1 - b->vx0) * (sx1 - sx0), pos = 1.0;
    for (int s = p->nseries - 1; s >= 0; s--) {
      const char *sn = p->by_element ? p->series[s] : fdc_plot_element_of(p->series[s]);
      plcol0(COL_CURVE0 + s % NCURVE_COLOURS);
      plmtex("t", 0.7, pos, 1.0, sn);
      /* Characters are about 0.75 of their height wide. */
      pos -= (0.75 * ht * (double)strlen(sn) + 1.5 * ht) / vp_mm;
    }
  }
  plcol0(COL_AXES);
}

int fdc_plot_runs(const fdc_table *runs, int nruns, fdc_plot_opts *o, const char *path,
                  char *err, size_t len) {
  panel *panels = calloc(MAX_PANELS, sizeof *panels);
  if (!panels) {
    snprintf(err, len, "out of memory");
    return -1;
  }
  int n = o->signals ? fdc_plot_signal_panels(runs, o, panels, err, len)
                     : fdc_plot_standard_panels(runs, nruns, panels, o->radians);
  if (n == 0 && !o->signals)
    snprintf(err, len,
             "%s has none of the standard panels' signals (V alpha beta p q r psi theta "
             "phi H xe ye, inputs, load factors): name some with --signal",
             runs[0].label);
  /* Every run must have what is asked for by name. */
  for (int r = 1; n > 0 && o->signals && r < nruns; r++)
    for (int i = 0; i < n && n > 0; i++)
      for (int s = 0; s < panels[i].nseries; s++)
        if (fdc_plot_series_column(&runs[r], &panels[i], s) < 0) {
          snprintf(err, len, "%s has no signal '%s'", runs[r].label, panels[i].series[s]);
          n = 0;
          break;
        }
  if (n <= 0) {
    free(panels);
    return -1;
  }
  int right = 22;
  int cols = n > 3 ? 2 : 1;
  int rows = (n + cols - 1) / cols;
  int w = o->width ? o->width : (cols == 2 ? 1100 : 800);
  int h = o->height ? o->height : 60 + 250 * rows + (nruns > 1 ? 30 : 0);
  fdc_outfile of;
  if (fdc_plot_begin_page(path, &of, w, h, err, len) != 0) {
    free(panels);
    return -1;
  }
  char title[300];
  snprintf(title, sizeof title, "%s", o->title ? o->title : runs[0].label);
  fdc_plot_page_title(title);
  if (nruns > 1) runs_key(runs, nruns, w, h);
  o->nboxes = 0;
  for (int i = 0; i < n; i++) {
    fdc_plot_box b;
    panel_viewport(i, n, cols, w, h, right, nruns > 1 ? 80 : 50, &b);
    draw_panel(runs, nruns, &panels[i], o, &b);
    if (o->boxes && o->nboxes < o->max_boxes) o->boxes[o->nboxes++] = b;
  }
  free(panels);
  return fdc_plot_end_page(&of, err, len);
}
