/* plot_panels.c: which panels a plot has and how their axes are labelled
   (see plot_parts.h). */
#define _POSIX_C_SOURCE 200809L
#include "plot_parts.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "suggest.h"

/* fdc's angles are in rad and its rates in rad/s whatever the aircraft's
   other units. When a run's table does not say (a CSV plotted without its
   diagram), these element names are taken for an angle (1) or a rate (2);
   nothing else is guessed. */
typedef struct angle_name {
  const char *name;
  int kind;
} angle_name;

static const angle_name angles[] = {
    {"alpha", 1},    {"beta", 1},    {"p", 2},      {"q", 2},    {"r", 2},
    {"psi", 1},      {"theta", 1},   {"phi", 1},    {"de", 1},   {"da", 1},
    {"dr", 1},       {"df", 1},      {"gamma", 1},  {"chi", 1},  {"Phi", 1},
    {"alphadot", 2}, {"betadot", 2}, {"gammag", 1}, {"chig", 1},
};

const char *fdc_plot_element_of(const char *column) {
  const char *dot = strrchr(column, '.');
  return dot ? dot + 1 : column;
}

static const char *guessed_unit(const char *column) {
  const char *el = fdc_plot_element_of(column);
  for (size_t i = 0; i < sizeof angles / sizeof angles[0]; i++)
    if (strcmp(angles[i].name, el) == 0) return angles[i].kind == 1 ? "rad" : "rad/s";
  return "";
}

const char *fdc_plot_unit_of(const fdc_table *t, int c, int radians, double *scale) {
  const char *unit = t->units && t->units[c] ? t->units[c] : guessed_unit(t->names[c]);
  *scale = 1.0;
  if (radians) return unit;
  /* Radians shown in degrees. */
  static const char *const rad[][2] = {
      {"rad", "deg"}, {"rad/s", "deg/s"}, {"rad/s^2", "deg/s^2"}};
  for (size_t i = 0; i < sizeof rad / sizeof rad[0]; i++)
    if (strcmp(unit, rad[i][0]) == 0) {
      *scale = 45.0 / atan(1.0);
      return rad[i][1];
    }
  return unit;
}

int fdc_plot_find_column(const fdc_table *t, const char *name) {
  for (int i = 1; i < t->ncols; i++)
    if (strcmp(t->names[i], name) == 0) return i;
  return -1;
}

int fdc_plot_find_element(const fdc_table *t, const char *element) {
  for (int i = 1; i < t->ncols; i++)
    if (strcmp(fdc_plot_element_of(t->names[i]), element) == 0) return i;
  return -1;
}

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
    /* The F-16's inputs (Stevens and Lewis): elevator, aileron, rudder and
       throttle, and its engine's power state. */
    {"Control deflections", {"el", "ail", "rdr"}, NULL},
    {"Throttle", {"thtl"}, NULL},
    {"Engine power", {"POW"}, NULL},
    {"Engine speed", {"n"}, NULL},
    {"Manifold pressure", {"pz"}, NULL},
    {"Load factors", {"Ax", "Ay", "Az"}, NULL},
    {"Load factors", {"an", "alat"}, NULL},
};

/* Which runs have a series; returns the column in run r or -1. */
int fdc_plot_series_column(const fdc_table *t, const panel *p, int s) {
  return p->by_element ? fdc_plot_find_element(t, p->series[s])
                       : fdc_plot_find_column(t, p->series[s]);
}

static void set_labels(panel *p, const fdc_table *t, int radians) {
  /* The unit of the first series present (a standard panel's series share
     theirs). */
  const char *unit = "";
  char name[128] = "";
  for (int s = 0; s < p->nseries; s++) {
    int c = fdc_plot_series_column(t, p, s);
    if (c < 0) continue;
    double k;
    unit = fdc_plot_unit_of(t, c, radians, &k);
    snprintf(name, sizeof name, "%s", p->by_element ? p->series[s] : t->names[c]);
    break;
  }
  /* A unit nobody declared is left out rather than guessed. */
  const char *open = *unit ? " [" : "", *close = *unit ? "]" : "";
  if (p->nseries == 1 || !p->by_element)
    snprintf(p->ylabel, sizeof p->ylabel, "%s%s%s%s", name, open, unit, close);
  else if (*unit)
    snprintf(p->ylabel, sizeof p->ylabel, "[%s]", unit);
  else
    /* No unit to show: the series' names instead. */
    for (int s = 0, n = 0; s < p->nseries; s++)
      if (n < (int)sizeof p->ylabel)
        n += snprintf(p->ylabel + n, sizeof p->ylabel - (size_t)n, "%s%s", s ? ", " : "",
                      p->series[s]);
  if (p->xseries) {
    double k;
    int c = fdc_plot_find_element(t, p->xseries);
    const char *xu = c >= 0 ? fdc_plot_unit_of(t, c, radians, &k) : "";
    snprintf(p->xlabel, sizeof p->xlabel, "%s (east)%s%s%s", p->xseries, *xu ? " [" : "",
             xu, *xu ? "]" : "");
    snprintf(p->ylabel, sizeof p->ylabel, "%s (north)%s%s%s", p->series[0], open, unit,
             close);
  } else {
    snprintf(p->xlabel, sizeof p->xlabel, "time [s]");
  }
}

/* The standard panels the runs have data for. */
int fdc_plot_standard_panels(const fdc_table *runs, int nruns, panel *out, int radians) {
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
        have |= fdc_plot_series_column(&runs[r], &p, s) >= 0;
    if (p.xseries)
      for (int r = 0; r < nruns; r++)
        have &= fdc_plot_find_element(&runs[r], p.xseries) >= 0;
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
int fdc_plot_signal_panels(const fdc_table *runs, const fdc_plot_opts *o, panel *out,
                           char *err, size_t len) {
  int n = 0;
  const fdc_table *t = &runs[0];
  for (int k = 0; k < o->nsignals; k++) {
    const char *want = o->signals[k];
    const char *cols[MAX_SERIES];
    int nc = 0;
    int c = fdc_plot_find_column(t, want);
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
               (int)(fdc_plot_element_of(p->series[0]) - p->series[0] - 1), p->series[0]);
    set_labels(p, t, o->radians);
  }
  return n;
}
