/* plot_table.c: a run's log as a table, read from fdcrun's CSV (see plot.h). */
#define _POSIX_C_SOURCE 200809L
#include "plot.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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

int fdc_table_set_unit(fdc_table *t, int col, const char *unit) {
  if (!unit || !*unit || col < 0 || col >= t->ncols) return 0;
  if (!t->units && !(t->units = calloc((size_t)t->ncols, sizeof *t->units))) return -1;
  free(t->units[col]);
  return (t->units[col] = strdup(unit)) ? 0 : -1;
}

void fdc_table_units_from_model(fdc_table *t, const fdc_model *m) {
  for (int c = 1; c < t->ncols; c++) {
    int s, e;
    char err[8];
    if (fdc_model_find_signal(m, t->names[c], &s, &e, err, sizeof err) != 0) continue;
    const fdc_signal *sg = &m->signals[s];
    if (e < 0 && sg->width == 1) e = 0;
    if (e >= 0 && sg->units) fdc_table_set_unit(t, c, sg->units[e]);
  }
}

void fdc_table_free(fdc_table *t) {
  for (int i = 0; t->units && i < t->ncols; i++)
    free(t->units[i]);
  free(t->units);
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
