/* plot_poles.c: the s-plane of a linear model (see plot.h). */
#define _POSIX_C_SOURCE 200809L
#include "plot_parts.h"

#include <math.h>
#include <stdio.h>

#include <plplot.h>

static double nice_step(double span) {
  double e = pow(10, floor(log10(span)));
  double f = span / e;
  return (f < 2 ? 0.2 : f < 5 ? 0.5 : 1.0) * e;
}

/* Is the pole shown in a panel of radius rmax (the slow panel shows only
   those within it)? */
static int shown_in(const fdc_mode *q, double rmax, int only_slow) {
  return !only_slow || hypot(q->re, q->im) <= rmax;
}

static void s_plane(const fdc_mode *md, int n, double rmax, const char *title,
                    fdc_plot_box *b, int only_slow, double aspect) {
  /* Window: every pole shown (both of a pair), the origin and a margin, at
     one scale on both axes (aspect: the viewport's width over its height),
     so that circles are circles. */
  double xlo = -rmax * 1.2, xhi = rmax * 0.2, ylo = -rmax * 1.15, yhi = rmax * 1.15;
  double xs = xhi - xlo, ys = yhi - ylo;
  if (xs / ys < aspect)
    xlo = xhi - ys * aspect;
  else
    ylo = -0.5 * xs / aspect, yhi = 0.5 * xs / aspect;
  b->wx0 = xlo, b->wx1 = xhi, b->wy0 = ylo, b->wy1 = yhi;
  char xl[] = "real part [1/s]", yl[] = "imaginary part [rad/s]";
  fdc_plot_axes(b, title, xl, yl);
  /* Lines of constant damping: rays at acos(zeta) from the negative real
     axis, labelled at the edge of the window. */
  static const double zetas[] = {0.1, 0.3, 0.5, 0.7, 0.9};
  plcol0(COL_NOTE);
  plwidth(0.6);
  plschr(0, 0.6);
  for (size_t k = 0; k < sizeof zetas / sizeof zetas[0]; k++) {
    double z = zetas[k], r = 4 * (xhi - xlo + yhi - ylo), c = sqrt(1 - z * z);
    double x[2] = {0, -z * r}, y[2] = {0, c * r};
    pllsty(2);
    plline(2, x, y);
    y[1] = -y[1];
    plline(2, x, y);
    /* Where the upper ray leaves the window: the top edge or the left. */
    double d = fmin(yhi / c, -xlo / z) * 0.93;
    char lab[32];
    snprintf(lab, sizeof lab, "#gz %.1f", z);
    plptex(-z * d, c * d, 0, 0, 0.5, lab);
  }
  /* Circles of constant natural frequency, on the stable side. */
  double step = nice_step(-xlo);
  pllsty(1);
  plcol0(COL_GRID);
  for (double wn = step; wn <= -xlo * 0.999; wn += step) {
    plarc(0, 0, wn, wn, 90, 270, 0, 0);
    char lab[48];
    snprintf(lab, sizeof lab, "%g", wn);
    plcol0(COL_NOTE);
    plptex(-wn, -0.035 * (yhi - ylo), 0, 0, 0.5, lab);
    plcol0(COL_GRID);
  }
  plcol0(COL_NOTE);
  plptex(xlo + 0.02 * (xhi - xlo), ylo + 0.03 * (yhi - ylo), 1, 0, 0,
         "circles: #gw#dn#u [rad/s]   rays: damping ratio #gz");
  pllsty(1);
  plwidth(1.0);
  /* The axes through the origin. */
  plcol0(COL_AXES);
  double ax[2] = {0, 0}, ay[2] = {ylo, yhi};
  plline(2, ax, ay);
  /* Poles and their names. Several roots at the origin (the neutral
     position and heading states) are named once. */
  int nzero = 0, nreal = 0;
  for (int k = 0; k < n; k++) {
    const fdc_mode *q = &md[k];
    if (!shown_in(q, rmax, only_slow)) continue;
    int colour = COL_CURVE0 + k % NCURVE_COLOURS;
    plcol0(colour);
    plssym(0, 1.4);
    PLFLT x[2] = {q->re, q->re}, y[2] = {q->im, -q->im};
    plpoin(q->im > 0 ? 2 : 1, x, y, 5);
    /* The main panel leaves the slow modes' names to the enlarged one. */
    if (!only_slow && hypot(q->re, q->im) < 0.12 * rmax && n > 1) continue;
    char lab[160];
    const char *name = q->name[0] ? q->name : "mode";
    int zero = q->wn == 0;
    if (zero && nzero++) continue;
    if (q->im > 0)
      snprintf(lab, sizeof lab, "%s: #gw#dn#u %.3g rad/s, #gz %.2f", name, q->wn,
               q->zeta);
    else if (zero)
      snprintf(lab, sizeof lab, "%s: 0", name);
    else
      snprintf(lab, sizeof lab, "%s: %.3g 1/s", name, q->re);
    plschr(0, 0.65);
    /* Pairs are named above the upper pole; real roots in turn above and
       below the axis, further out each time, so neighbours stay apart. */
    double h = yhi - ylo, ty;
    if (q->im > 0) {
      ty = q->im + 0.035 * h;
    } else {
      int j = nreal++;
      ty = (j % 2 ? -1 : 1) * (0.07 + 0.05 * (j / 2)) * h;
    }
    double just = q->re < xlo + 0.3 * (xhi - xlo)   ? 0.0
                  : q->re > xlo + 0.6 * (xhi - xlo) ? 1.0
                                                    : 0.5;
    plptex(q->re, ty, 1, 0, just, lab);
  }
  plschr(0, 0.8);
}

int fdc_plot_poles(const fdc_mode *md, int n, const char *title, const char *path,
                   fdc_plot_opts *o, char *err, size_t len) {
  if (n <= 0) {
    snprintf(err, len, "no poles to plot (the linear model has no states)");
    return -1;
  }
  double rmax = 0;
  for (int k = 0; k < n; k++)
    rmax = fmax(rmax, hypot(md[k].re, md[k].im));
  if (!(rmax > 0)) rmax = 1;
  /* Slow modes (phugoid, spiral) sit near the origin at the fast modes'
     scale: a second panel shows them at their own. */
  double slow = 0;
  for (int k = 0; k < n; k++) {
    double lam = hypot(md[k].re, md[k].im);
    if (lam < 0.12 * rmax && lam > 0) slow = fmax(slow, lam);
  }
  int panels = slow > 0 ? 2 : 1;
  int w = o && o->width ? o->width : 560 * panels + 40;
  int h = o && o->height ? o->height : 600;
  fdc_outfile of;
  if (fdc_plot_begin_page(path, &of, w, h, err, len) != 0) return -1;
  fdc_plot_page_title(title);
  if (o) o->nboxes = 0;
  for (int p = 0; p < panels; p++) {
    /* Side by side, each as square as the page allows. */
    double cw = 1.0 / panels;
    fdc_plot_box b = {
        p * cw + 80.0 / w, (p + 1) * cw - 25.0 / w, 60.0 / h, 1 - 80.0 / h, 0, 0, 0, 0};
    double aspect = (b.vx1 - b.vx0) * w / ((b.vy1 - b.vy0) * h);
    s_plane(md, n, p == 0 ? rmax : slow * 1.1,
            p == 0 ? "All modes" : "Slow modes, enlarged", &b, p == 1, aspect);
    if (o && o->boxes && o->nboxes < o->max_boxes) o->boxes[o->nboxes++] = b;
  }
  return fdc_plot_end_page(&of, err, len);
}
