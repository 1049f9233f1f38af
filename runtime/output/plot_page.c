/* plot_page.c: a PLplot page written whole or not at all, its title and a
   panel's axes (see plot_parts.h). */
#define _POSIX_C_SOURCE 200809L
#include "plot_parts.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <plplot.h>

static const int palette[][3] = {
    {255, 255, 255}, {0, 0, 0},     {205, 205, 205}, {0, 90, 181},  {220, 50, 32},
    {0, 150, 80},    {230, 140, 0}, {130, 60, 160},  {0, 160, 190}, {120, 120, 120},
};

static const char *const devices[] = {"pdf", "pdfcairo", "svg", "svgcairo",
                                      "png", "pngcairo", NULL};

int fdc_plot_format_ok(const char *path) {
  char err[8];
  return fdc_format_for(path, devices, err, sizeof err) != NULL;
}

int fdc_plot_begin_page(const char *path, fdc_outfile *of, int w, int h, char *err,
                        size_t len) {
  const char *dev = fdc_format_for(path, devices, err, len);
  if (!dev) return -1;
  if (fdc_outfile_begin(of, path, err, len) != 0) return -1;
  plsdev(dev);
  plsfnam(of->tmp);
  plspage(0, 0, w, h, 0, 0);
  plscmap0n(16);
  for (size_t i = 0; i < sizeof palette / sizeof palette[0]; i++)
    plscol0((PLINT)i, palette[i][0], palette[i][1], palette[i][2]);
  plsfam(0, 0, 0);
  plinit();
  pladv(0);
  plfontld(1);
  return 0;
}

int fdc_plot_end_page(fdc_outfile *of, char *err, size_t len) {
  plend();
  /* PLplot reports no write errors: an empty file is the sign of one. */
  FILE *f = fopen(of->tmp, "rb");
  long size = -1;
  if (f && fseek(f, 0, SEEK_END) == 0) size = ftell(f);
  if (f) fclose(f);
  if (size <= 0) {
    snprintf(err, len, "%s: write failed", of->path);
    fdc_outfile_abandon(of);
    return -1;
  }
  return fdc_outfile_commit(of, err, len);
}

void fdc_plot_page_title(const char *title) {
  plvpor(0.0, 1.0, 0.0, 1.0);
  plwind(0.0, 1.0, 0.0, 1.0);
  plcol0(COL_AXES);
  plschr(0, 1.1);
  plmtex("t", -1.6, 0.5, 0.5, title);
  plschr(0, 0.8);
}

/* Nice limits for [lo, hi] with a little room. */
void fdc_plot_pad_range(double *lo, double *hi) {
  if (!(*hi > *lo)) {
    double m = fabs(*lo) > 0 ? 0.05 * fabs(*lo) : 1.0;
    *lo -= m, *hi += m;
    return;
  }
  double d = 0.05 * (*hi - *lo);
  *lo -= d, *hi += d;
}

void fdc_plot_axes(const fdc_plot_box *b, const char *title, const char *xl,
                   const char *yl) {
  plvpor(b->vx0, b->vx1, b->vy0, b->vy1);
  plwind(b->wx0, b->wx1, b->wy0, b->wy1);
  plcol0(COL_GRID);
  pllsty(1);
  plwidth(0.5);
  plbox("g", 0, 0, "g", 0, 0);
  plcol0(COL_AXES);
  plwidth(1.0);
  plschr(0, 0.7);
  plbox("bcnst", 0, 0, "bcnstv", 0, 0);
  plschr(0, 0.8);
  plmtex("t", 0.7, 0.0, 0.0, title);
  plschr(0, 0.7);
  plmtex("b", 2.8, 0.5, 0.5, xl);
  plmtex("l", 4.4, 0.5, 0.5, yl);
}
