/* plot.c: runs and poles as pictures with PLplot (see plot.h). */
#define _POSIX_C_SOURCE 200809L
#include "plot.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <plplot.h>

#include "fdc/status.h"
#include "loader.h"
#include "outfile.h"
#include "suggest.h"

/* ---- tables --------------------------------------------------------------- */

int fdc_table_init(fdc_table *t, const char *label, int ncols, char *const *names) {
  memset(t, 0, sizeof *t);
  t->label = strdup(label ? label : "");
  t->names = calloc((size_t)ncols + 1, sizeof *t->names);
  if (!t->label || !t->names) return -1;
  t->ncols = ncols;
  for (int i = 0; i < ncols; i++)
    if (!(t->names[i] = strdup(names[i]))) return -1;
  return 0;
}

int fdc_table_add_row(fdc_table *t, const double *row) {
  if (t->rows == t->cap) {
    long cap = t->cap ? 2 * t->cap : 1024;
    double *v = realloc(t->v, (size_t)cap * (size_t)t->ncols * sizeof *v);
    if (!v) return -1;
    t->v = v;
    t->cap = cap;
  }
  memcpy(t->v + (size_t)t->rows * (size_t)t->ncols, row, (size_t)t->ncols * sizeof *row);
  t->rows++;
  return 0;
}

void fdc_table_free(fdc_table *t) {
  for (int i = 0; t->names && i < t->ncols; i++)
    free(t->names[i]);
  free(t->names);
  free(t->label);
  free(t->v);
  memset(t, 0, sizeof *t);
}

/* Splits line at commas in place (trailing CR/LF removed). */
static int split(char *line, char **field, int max) {
  size_t n = strcspn(line, "\r\n");
  line[n] = '\0';
  int k = 0;
  for (char *p = line;; p++) {
    if (k < max) field[k] = p;
    k++;
    p += strcspn(p, ",");
    if (!*p) break;
    *p = '\0';
  }
  return k;
}

static char *read_line(FILE *f, char **buf, size_t *cap) {
  return getline(buf, cap, f) < 0 ? NULL : *buf;
}

int fdc_table_read_csv(fdc_table *t, const char *path, char *err, size_t len) {
  memset(t, 0, sizeof *t);
  FILE *f = fopen(path, "r");
  if (!f) {
    snprintf(err, len, "%s: cannot read: %s", path, strerror(errno));
    return -1;
  }
  char *buf = NULL, **field = NULL;
  size_t cap = 0;
  double *row = NULL;
  int rc = -1, ncols = 0, time_col = -1;
  long line = 1;
  if (!read_line(f, &buf, &cap)) {
    snprintf(err, len, "%s:1: error: empty file (a run's CSV starts with a header row)",
             path);
    goto done;
  }
  for (char *p = buf; *p; p++)
    ncols += *p == ',';
  ncols++;
  field = calloc((size_t)ncols + 1, sizeof *field);
  row = calloc((size_t)ncols + 1, sizeof *row);
  if (!field || !row) {
    snprintf(err, len, "out of memory");
    goto done;
  }
  split(buf, field, ncols);
  for (int i = 0; i < ncols; i++)
    if (strcmp(field[i], "time") == 0 && time_col < 0) time_col = i;
  if (time_col < 0) {
    snprintf(err, len,
             "%s:1: error: no 'time' column (the header row of a run's CSV names it)",
             path);
    goto done;
  }
  /* Time goes first. */
  char **names = calloc((size_t)ncols, sizeof *names);
  if (!names) goto done;
  names[0] = field[time_col];
  for (int i = 0, k = 1; i < ncols; i++)
    if (i != time_col) names[k++] = field[i];
  const char *base = strrchr(path, '/');
  int bad = fdc_table_init(t, base ? base + 1 : path, ncols, names);
  free(names);
  if (bad) {
    snprintf(err, len, "out of memory");
    goto done;
  }
  while (read_line(f, &buf, &cap)) {
    line++;
    if (buf[strspn(buf, " \t\r\n")] == '\0') continue;
    int n = split(buf, field, ncols);
    if (n != ncols) {
      snprintf(err, len, "%s:%ld: error: %d values where the header has %d columns", path,
               line, n, ncols);
      goto done;
    }
    for (int i = 0, k = 1; i < ncols; i++) {
      char *end;
      double d = strtod(field[i], &end);
      if (end == field[i] || *end) {
        snprintf(err, len, "%s:%ld: error: column '%s': '%s' is not a number", path, line,
                 i == time_col ? "time" : t->names[k], field[i]);
        goto done;
      }
      row[i == time_col ? 0 : k++] = d;
    }
    if (fdc_table_add_row(t, row) != 0) {
      snprintf(err, len, "out of memory");
      goto done;
    }
  }
  if (ferror(f)) {
    snprintf(err, len, "%s: read failed: %s", path, strerror(errno));
    goto done;
  }
  if (t->rows == 0) {
    snprintf(err, len, "%s: no rows after the header", path);
    goto done;
  }
  rc = 0;
done:
  if (rc != 0) fdc_table_free(t);
  free(buf);
  free(field);
  free(row);
  fclose(f);
  return rc;
}

/* ---- what a column is ------------------------------------------------------ */

/* Units of FDC's element names; angle 1 for an angle, 2 for a rate. */
typedef struct known_name {
  const char *name, *unit;
  int angle;
} known_name;

static const known_name known[] = {
    {"V", "m/s", 0},      {"alpha", "", 1},     {"beta", "", 1},    {"p", "", 2},
    {"q", "", 2},         {"r", "", 2},         {"psi", "", 1},     {"theta", "", 1},
    {"phi", "", 1},       {"xe", "m", 0},       {"ye", "m", 0},     {"H", "m", 0},
    {"de", "", 1},        {"da", "", 1},        {"dr", "", 1},      {"df", "", 1},
    {"n", "RPM", 0},      {"pz", "inch Hg", 0}, {"Ax", "g", 0},     {"Ay", "g", 0},
    {"Az", "g", 0},       {"axk", "g", 0},      {"ayk", "g", 0},    {"azk", "g", 0},
    {"gamma", "", 1},     {"fpa", "g", 0},      {"chi", "", 1},     {"Phi", "", 1},
    {"Vdot", "m/s^2", 0}, {"alphadot", "", 2},  {"betadot", "", 2}, {"Hdot", "m/s", 0},
    {"rho", "kg/m^3", 0}, {"ps", "Pa", 0},      {"T", "K", 0},      {"g", "m/s^2", 0},
    {"a", "m/s", 0},      {"M", "-", 0},        {"qdyn", "Pa", 0},  {"qc", "Pa", 0},
    {"Ve", "m/s", 0},     {"Vc", "m/s", 0},     {"u", "m/s", 0},    {"v", "m/s", 0},
    {"w", "m/s", 0},      {"ug", "m/s", 0},     {"vg", "m/s", 0},   {"wg", "m/s", 0},
    {"Vg", "m/s", 0},     {"gammag", "", 1},    {"chig", "", 1},    {"P", "kW", 0},
};

static const char *element_of(const char *column) {
  const char *dot = strrchr(column, '.');
  return dot ? dot + 1 : column;
}

static const known_name *lookup_known(const char *column) {
  const char *el = element_of(column);
  for (size_t i = 0; i < sizeof known / sizeof known[0]; i++)
    if (strcmp(known[i].name, el) == 0) return &known[i];
  return NULL;
}

/* The unit of a column as plotted ("" unknown) and the factor applied. */
static const char *unit_of(const char *column, int radians, double *scale) {
  const known_name *k = lookup_known(column);
  *scale = 1.0;
  if (!k) return "";
  if (k->angle && !radians) *scale = 45.0 / atan(1.0);
  if (k->angle == 1) return radians ? "rad" : "deg";
  if (k->angle == 2) return radians ? "rad/s" : "deg/s";
  return k->unit;
}

static int find_column(const fdc_table *t, const char *name) {
  for (int i = 1; i < t->ncols; i++)
    if (strcmp(t->names[i], name) == 0) return i;
  return -1;
}

static int find_element(const fdc_table *t, const char *element) {
  for (int i = 1; i < t->ncols; i++)
    if (strcmp(element_of(t->names[i]), element) == 0) return i;
  return -1;
}

/* ---- panels --------------------------------------------------------------- */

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

typedef struct std_panel {
  const char *title;
  const char *series[4];
  const char *xseries;
} std_panel;

static const std_panel standard[] = {
    {"Airspeed", {"V"}, NULL},
    {"Aerodynamic angles", {"alpha", "beta"}, NULL},
    {"Body rates", {"p", "q", "r"}, NULL},
    {"Attitude", {"psi", "theta", "phi"}, NULL},
    {"Height", {"H"}, NULL},
    {"Ground track", {"xe"}, "ye"},
    {"Control deflections", {"de", "da", "dr", "df"}, NULL},
    {"Engine speed", {"n"}, NULL},
    {"Manifold pressure", {"pz"}, NULL},
    {"Load factors", {"Ax", "Ay", "Az"}, NULL},
};

/* Which runs have a series; returns the column in run r or -1. */
static int series_column(const fdc_table *t, const panel *p, int s) {
  return p->by_element ? find_element(t, p->series[s]) : find_column(t, p->series[s]);
}

static void set_labels(panel *p, const fdc_table *t, int radians) {
  /* The unit of the first series present (a standard panel's series share
     theirs). */
  const char *unit = "";
  char name[128] = "";
  for (int s = 0; s < p->nseries; s++) {
    int c = series_column(t, p, s);
    if (c < 0) continue;
    double k;
    unit = unit_of(t->names[c], radians, &k);
    snprintf(name, sizeof name, "%s", p->by_element ? p->series[s] : t->names[c]);
    break;
  }
  if (p->nseries == 1 || !p->by_element)
    snprintf(p->ylabel, sizeof p->ylabel, "%s%s%s%s", name, *unit ? " [" : "", unit,
             *unit ? "]" : "");
  else
    snprintf(p->ylabel, sizeof p->ylabel, "[%s]", *unit ? unit : "-");
  if (p->xseries) {
    double k;
    int c = find_element(t, p->xseries);
    const char *xu = c >= 0 ? unit_of(t->names[c], radians, &k) : "";
    snprintf(p->xlabel, sizeof p->xlabel, "%s (east) [%s]", p->xseries, xu);
    snprintf(p->ylabel, sizeof p->ylabel, "%s (north) [%s]", p->series[0], unit);
  } else {
    snprintf(p->xlabel, sizeof p->xlabel, "time [s]");
  }
}

/* The standard panels the runs have data for. */
static int standard_panels(const fdc_table *runs, int nruns, panel *out, int radians) {
  int n = 0;
  for (size_t k = 0; k < sizeof standard / sizeof standard[0]; k++) {
    panel p;
    memset(&p, 0, sizeof p);
    snprintf(p.title, sizeof p.title, "%s", standard[k].title);
    p.by_element = 1;
    p.xseries = standard[k].xseries;
    for (int s = 0; s < 4 && standard[k].series[s]; s++)
      p.series[p.nseries++] = standard[k].series[s];
    int have = 0;
    for (int r = 0; r < nruns; r++)
      for (int s = 0; s < p.nseries; s++)
        have |= series_column(&runs[r], &p, s) >= 0;
    if (p.xseries)
      for (int r = 0; r < nruns; r++)
        have &= find_element(&runs[r], p.xseries) >= 0;
    if (!have) continue;
    set_labels(&p, &runs[0], radians);
    out[n++] = p;
  }
  return n;
}

static const char *column_name(int i, const void *ctx) {
  const fdc_table *t = ctx;
  return t->names[i + 1];
}

/* --signal a,b: one panel each (or one for all); a name may be a column or a
   signal whose elements are columns (beaver.x). */
static int signal_panels(const fdc_table *runs, const fdc_plot_opts *o, panel *out,
                         char *err, size_t len) {
  int n = 0;
  const fdc_table *t = &runs[0];
  for (int k = 0; k < o->nsignals; k++) {
    const char *want = o->signals[k];
    const char *cols[MAX_SERIES];
    int nc = 0;
    int c = find_column(t, want);
    if (c >= 0) {
      cols[nc++] = t->names[c];
    } else {
      size_t wl = strlen(want);
      for (int i = 1; i < t->ncols && nc < MAX_SERIES; i++)
        if (strncmp(t->names[i], want, wl) == 0 && t->names[i][wl] == '.')
          cols[nc++] = t->names[i];
    }
    if (nc == 0) {
      const char *near = fdc_nearest_name(want, t->ncols - 1, column_name, t);
      snprintf(err, len, "%s has no signal '%s'%s%s%s", t->label, want,
               near ? " (did you mean '" : "", near ? near : "", near ? "'?)" : "");
      return -1;
    }
    /* A signal's elements share a panel; --overlay puts all in one. */
    if (!o->overlay || n == 0) {
      if (n == MAX_PANELS) break;
      memset(&out[n], 0, sizeof out[n]);
      n++;
    }
    panel *p = &out[n - 1];
    for (int i = 0; i < nc && p->nseries < MAX_SERIES; i++)
      p->series[p->nseries++] = cols[i];
  }
  for (int i = 0; i < n; i++) {
    panel *p = &out[i];
    if (p->nseries == 1)
      snprintf(p->title, sizeof p->title, "%s", p->series[0]);
    else if (!o->overlay)
      snprintf(p->title, sizeof p->title, "%.*s",
               (int)(element_of(p->series[0]) - p->series[0] - 1), p->series[0]);
    set_labels(p, t, o->radians);
  }
  return n;
}

/* ---- drawing ---------------------------------------------------------------- */

/* Colour map 0: 0 background, 1 axes and text, 2 grid, 3.. curves. */
enum { COL_AXES = 1, COL_GRID = 2, COL_CURVE0 = 3, NCURVE_COLOURS = 7 };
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

static int begin_page(const char *path, fdc_outfile *of, int w, int h, char *err,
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

static int end_page(fdc_outfile *of, char *err, size_t len) {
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

static void page_title(const char *title) {
  plvpor(0.0, 1.0, 0.0, 1.0);
  plwind(0.0, 1.0, 0.0, 1.0);
  plcol0(COL_AXES);
  plschr(0, 1.1);
  plmtex("t", -1.6, 0.5, 0.5, title);
  plschr(0, 0.8);
}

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

/* Nice limits for [lo, hi] with a little room. */
static void pad_range(double *lo, double *hi) {
  if (!(*hi > *lo)) {
    double m = fabs(*lo) > 0 ? 0.05 * fabs(*lo) : 1.0;
    *lo -= m, *hi += m;
    return;
  }
  double d = 0.05 * (*hi - *lo);
  *lo -= d, *hi += d;
}

static void axes(const fdc_plot_box *b, const char *title, const char *xl,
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
  int xc = p->xseries ? find_element(t, p->xseries) : 0;
  int c = series_column(t, p, s);
  if (c < 0 || xc < 0) return -1;
  double k, kx = 1.0;
  unit_of(t->names[c], o->radians, &k);
  if (p->xseries) unit_of(t->names[xc], o->radians, &kx);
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
    pad_range(&xlo, &xhi);
  } else {
    if (o->has_from) xlo = o->from;
    if (o->has_to) xhi = o->to;
    if (!(xhi > xlo)) xhi = xlo + 1;
  }
  pad_range(&ylo, &yhi);
  b->wx0 = xlo, b->wx1 = xhi, b->wy0 = ylo, b->wy1 = yhi;
  axes(b, p->title, p->xlabel, p->ylabel);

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
      const char *sn = p->by_element ? p->series[s] : element_of(p->series[s]);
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
  int n = o->signals ? signal_panels(runs, o, panels, err, len)
                     : standard_panels(runs, nruns, panels, o->radians);
  if (n == 0 && !o->signals)
    snprintf(err, len,
             "%s has none of the standard panels' signals (V alpha beta p q r psi theta "
             "phi H xe ye, inputs, load factors): name some with --signal",
             runs[0].label);
  /* Every run must have what is asked for by name. */
  for (int r = 1; n > 0 && o->signals && r < nruns; r++)
    for (int i = 0; i < n && n > 0; i++)
      for (int s = 0; s < panels[i].nseries; s++)
        if (series_column(&runs[r], &panels[i], s) < 0) {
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
  if (begin_page(path, &of, w, h, err, len) != 0) {
    free(panels);
    return -1;
  }
  char title[300];
  snprintf(title, sizeof title, "%s", o->title ? o->title : runs[0].label);
  page_title(title);
  if (nruns > 1) runs_key(runs, nruns, w, h);
  o->nboxes = 0;
  for (int i = 0; i < n; i++) {
    fdc_plot_box b;
    panel_viewport(i, n, cols, w, h, right, nruns > 1 ? 80 : 50, &b);
    draw_panel(runs, nruns, &panels[i], o, &b);
    if (o->boxes && o->nboxes < o->max_boxes) o->boxes[o->nboxes++] = b;
  }
  free(panels);
  return end_page(&of, err, len);
}

/* ---- the s-plane ------------------------------------------------------------ */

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
  axes(b, title, xl, yl);
  /* Lines of constant damping: rays at acos(zeta) from the negative real
     axis, labelled at the edge of the window. */
  static const double zetas[] = {0.1, 0.3, 0.5, 0.7, 0.9};
  plcol0(9);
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
    plcol0(9);
    plptex(-wn, -0.035 * (yhi - ylo), 0, 0, 0.5, lab);
    plcol0(COL_GRID);
  }
  plcol0(9);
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
  if (begin_page(path, &of, w, h, err, len) != 0) return -1;
  page_title(title);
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
  return end_page(&of, err, len);
}

/* ---- titles and the command --------------------------------------------------- */

void fdc_diagram_title(const char *path, char *buf, size_t len) {
  fdc_diag quiet;
  fdc_diag_init(&quiet, NULL);
  if (len) buf[0] = '\0';
  xmlDoc *doc = fdc_read_xml_file(path, "diagram", &quiet);
  if (!doc) return;
  char *name = fdc_attr(xmlDocGetRootElement(doc), "name");
  if (name) snprintf(buf, len, "%s", name);
  xmlFree(name);
  xmlFreeDoc(doc);
}

static const char plot_help[] =
    "usage: fdcrun plot RUN.csv [RUN2.csv ...] -o FILE.pdf|.svg|.png [options]\n"
    "\n"
    "Plots runs written by fdcrun. Without --signal: FDC's standard panels, found\n"
    "by element name (V; alpha, beta; p q r; psi theta phi; H; the ground track\n"
    "xe/ye; the control deflections and engine inputs; the load factors Ax Ay Az),\n"
    "those the runs logged. Several runs are overlaid, with a legend.\n"
    "\n"
    "  -o FILE            the picture; its extension chooses PDF, SVG or PNG\n"
    "  --signal A,B       these columns (or signals: beaver.x gives its elements),\n"
    "                     one panel each (repeatable)\n"
    "  --overlay          the signals of --signal in one panel\n"
    "  --from T --to T    the time range [s]\n"
    "  --rad              angles in rad and rates in rad/s (default degrees)\n"
    "  --title TEXT       the page's title (default the first file's name)\n";

static int add_list(char ***list, int *n, const char *text) {
  const char *p = text;
  while (*p) {
    size_t k = strcspn(p, ",");
    if (k > 0) {
      char **g = realloc(*list, (size_t)(*n + 1) * sizeof *g);
      if (!g) return -1;
      *list = g;
      if (!(g[*n] = strndup(p, k))) return -1;
      (*n)++;
    }
    p += k;
    if (*p == ',') p++;
  }
  return 0;
}

int fdc_cmd_plot(int argc, char **argv) {
  fdc_plot_opts o;
  memset(&o, 0, sizeof o);
  const char *output = NULL;
  const char **files = calloc((size_t)argc + 1, sizeof *files);
  char **signals = NULL;
  int nfiles = 0, nsignals = 0, status = FDC_ERR_USAGE;
  fdc_table *runs = NULL;
  char err[1200];
  if (!files) return FDC_ERR_MEMORY;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i], *next = i + 1 < argc ? argv[i + 1] : NULL;
    int value = strcmp(a, "-o") == 0 || strcmp(a, "--signal") == 0 ||
                strcmp(a, "--from") == 0 || strcmp(a, "--to") == 0 ||
                strcmp(a, "--title") == 0;
    if (value && !next) {
      fprintf(stderr, "fdcrun: plot: %s needs a value\n", a);
      goto out;
    }
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      fputs(plot_help, stdout);
      status = FDC_OK;
      goto out;
    } else if (strcmp(a, "-o") == 0) {
      output = next;
    } else if (strcmp(a, "--signal") == 0) {
      if (add_list(&signals, &nsignals, next) != 0) {
        status = FDC_ERR_MEMORY;
        goto out;
      }
    } else if (strcmp(a, "--from") == 0 || strcmp(a, "--to") == 0) {
      char *end;
      double d = strtod(next, &end);
      if (end == next || *end || !isfinite(d)) {
        fprintf(stderr, "fdcrun: plot: %s '%s': not a finite number\n", a, next);
        goto out;
      }
      if (a[2] == 'f')
        o.from = d, o.has_from = 1;
      else
        o.to = d, o.has_to = 1;
    } else if (strcmp(a, "--title") == 0) {
      o.title = next;
    } else if (strcmp(a, "--overlay") == 0) {
      o.overlay = 1;
    } else if (strcmp(a, "--rad") == 0) {
      o.radians = 1;
    } else if (a[0] == '-' && a[1]) {
      fprintf(stderr, "fdcrun: plot: unknown option '%s' (see fdcrun plot --help)\n", a);
      goto out;
    } else {
      files[nfiles++] = a;
    }
    i += value;
  }
  if (nfiles == 0 || !output) {
    fprintf(stderr,
            "fdcrun: plot: give the run%s to plot and -o FILE (see fdcrun plot "
            "--help)\n",
            nfiles ? "" : "s");
    goto out;
  }
  if (!fdc_plot_format_ok(output)) {
    fprintf(stderr,
            "fdcrun: plot: %s: cannot tell the format: give a name ending in "
            ".pdf, .svg or .png\n",
            output);
    goto out;
  }
  if (o.has_from && o.has_to && !(o.to > o.from)) {
    fprintf(stderr, "fdcrun: plot: --to must be after --from\n");
    goto out;
  }
  o.signals = signals;
  o.nsignals = nsignals;
  runs = calloc((size_t)nfiles, sizeof *runs);
  if (!runs) {
    status = FDC_ERR_MEMORY;
    goto out;
  }
  for (int i = 0; i < nfiles; i++)
    if (fdc_table_read_csv(&runs[i], files[i], err, sizeof err) != 0) {
      fprintf(stderr, "fdcrun: %s\n", err);
      status = FDC_ERR_IO;
      goto out;
    }
  if (fdc_plot_runs(runs, nfiles, &o, output, err, sizeof err) != 0) {
    fprintf(stderr, "fdcrun: plot: %s\n", err);
    /* A signal the runs lack is the command line's mistake. */
    status = strstr(err, "cannot write") || strstr(err, "write failed") ? FDC_ERR_IO
                                                                        : FDC_ERR_USAGE;
    goto out;
  }
  status = FDC_OK;
out:
  for (int i = 0; runs && i < nfiles; i++)
    fdc_table_free(&runs[i]);
  free(runs);
  for (int i = 0; i < nsignals; i++)
    free(signals[i]);
  free(signals);
  free(files);
  return status;
}
