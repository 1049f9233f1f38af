/*
 * FromFile: a time series read from a CSV file, interpolated linearly.
 *
 *   y(t) = the rows around t, interpolated linearly in time;
 *          the first row before the first time, the last row after the last
 *
 * The file holds comma-separated numbers, one row per line: the first
 * column is the time [s], strictly increasing, the other columns are the
 * signal. A first line in which no cell is a number is a header of names
 * and is skipped, as are empty lines and lines starting with '#'. The file
 * is read once per model, when the first block naming it is set up: every
 * instance that names the same file shares that one table. The rows are not events: the
 * signal is continuous, only its slope changes at a row.
 *
 * Ports
 *   output y   width = number of columns - 1
 *
 * Parameters
 *   file   path of the CSV file. In a diagram the runtime resolves it
 *          before setup (relative to the file that gives it) and refuses a
 *          file outside the diagram's directory tree and the library (-I)
 *          directories, so the block always opens an absolute real path
 */
#define _POSIX_C_SOURCE 200809L /* getline */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fdc/block.h"
#include "interval.h"

enum { P_FILE };

enum { OUT_Y };

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y", .width = 0, .doc = "the signal columns at time t"},
};

static const fdc_param_spec params[] = {
    [P_FILE] = {.name = "file",
                .kind = FDC_FILE,
                .rows = 1,
                .cols = 1,
                .unit = "",
                .doc = "CSV file: time, then the signal columns"},
};

/* The table, in one allocation owned by b->work. */
typedef struct table {
  int rows, cols;  /* cols counts the time column */
  size_t capacity; /* doubles v can hold */
  double v[];      /* rows x cols, row by row */
} table;

/* State of one read; every failure path ends in read_table's cleanup. */
typedef struct reader {
  fdc_block *b;
  const char *path;
  table *tab;
  int lineno;
  int header_possible;       /* no content line seen yet */
  int first_line, prev_line; /* where the column count and last time came from */
} reader;

/* The cell [*s, end) with blanks trimmed. */
static void trim(const char **s, const char **end) {
  while (*s < *end && isspace((unsigned char)**s))
    (*s)++;
  while (*end > *s && isspace((unsigned char)(*end)[-1]))
    (*end)--;
}

/* 1 if the cell [s, end) is exactly one number (NaN and inf included). */
static int cell_number(const char *s, const char *end, double *d) {
  trim(&s, &end);
  if (s == end) return 0;
  char *stop;
  *d = strtod(s, &stop);
  return stop == end;
}

static int count_cells(const char *line, int *numeric) {
  int n = 0;
  *numeric = 0;
  for (const char *s = line;; s++) {
    const char *end = strchr(s, ',');
    if (!end) end = s + strlen(s);
    double d;
    n++;
    *numeric += cell_number(s, end, &d);
    if (!*end) return n;
    s = end;
  }
}

static int grow(reader *r, int cols) {
  table *t = r->tab;
  size_t need = ((size_t)t->rows + 1) * (size_t)cols;
  if (need <= t->capacity) return 0;
  size_t cap = t->capacity * 2 > need ? t->capacity * 2 : need;
  table *bigger = realloc(t, sizeof *t + cap * sizeof(double));
  if (!bigger)
    return fdc_block_fail(r->b, "%s: out of memory at line %d", r->path, r->lineno);
  bigger->capacity = cap;
  r->tab = bigger;
  return 0;
}

/* Appends one data line, known to have tab->cols cells. */
static int add_row(reader *r, const char *line) {
  table *t = r->tab;
  if (grow(r, t->cols) != 0) return -1;
  t = r->tab;
  double *row = t->v + (size_t)t->rows * (size_t)t->cols;
  const char *s = line;
  for (int c = 0; c < t->cols; c++) {
    const char *end = strchr(s, ',');
    if (!end) end = s + strlen(s);
    if (!cell_number(s, end, &row[c])) {
      trim(&s, &end);
      return fdc_block_fail(r->b, "%s:%d: column %d is '%.*s', not a number", r->path,
                            r->lineno, c + 1, (int)(end - s > 40 ? 40 : end - s), s);
    }
    if (!isfinite(row[c]))
      return fdc_block_fail(r->b, "%s:%d: column %d is %g; only finite numbers allowed",
                            r->path, r->lineno, c + 1, row[c]);
    s = end + 1;
  }
  if (t->rows > 0 && !(row[0] > row[-t->cols]))
    return fdc_block_fail(r->b,
                          "%s:%d: time %g is not after %g on line %d; time must increase "
                          "strictly",
                          r->path, r->lineno, row[0], row[-t->cols], r->prev_line);
  t->rows++;
  r->prev_line = r->lineno;
  return 0;
}

static int read_line(reader *r, char *line) {
  line[strcspn(line, "\r\n")] = '\0';
  if (r->lineno == 1 && strncmp(line, "\xEF\xBB\xBF", 3) == 0) line += 3; /* UTF-8 BOM */
  const char *s = line;
  while (isspace((unsigned char)*s))
    s++;
  if (*s == '\0' || *s == '#') return 0;
  int numeric, n = count_cells(line, &numeric);
  if (r->header_possible) {
    r->header_possible = 0;
    r->first_line = r->lineno;
    r->tab->cols = n;
    if (n < 2)
      return fdc_block_fail(
          r->b, "%s:%d: one column only; need the time and at least one signal", r->path,
          r->lineno);
    if (n - 1 > FDC_MAX_WIDTH)
      return fdc_block_fail(r->b, "%s:%d: %d signal columns; at most %d allowed", r->path,
                            r->lineno, n - 1, FDC_MAX_WIDTH);
    if (numeric == 0) return 0; /* the header */
  } else if (n != r->tab->cols) {
    return fdc_block_fail(r->b, "%s:%d: %d columns, but line %d has %d", r->path,
                          r->lineno, n, r->first_line, r->tab->cols);
  }
  return add_row(r, line);
}

static int read_table(fdc_block *b, const char *path, table **out) {
  reader r = {
      .b = b, .path = path, .tab = calloc(1, sizeof(table)), .header_possible = 1};
  if (!r.tab) return fdc_block_fail(b, "%s: out of memory", path);
  FILE *f = fopen(path, "r");
  if (!f) {
    free(r.tab);
    return fdc_block_fail(b, "cannot open data file '%s': %s", path, strerror(errno));
  }
  char *line = NULL;
  size_t cap = 0;
  int rc = 0;
  while (rc == 0 && getline(&line, &cap, f) != -1) {
    r.lineno++;
    rc = read_line(&r, line);
  }
  if (rc == 0 && ferror(f))
    rc = fdc_block_fail(b, "%s: read error after line %d", path, r.lineno);
  if (rc == 0 && r.tab->rows == 0) rc = fdc_block_fail(b, "%s: no data rows", path);
  free(line);
  fclose(f);
  if (rc != 0) {
    free(r.tab);
    return -1;
  }
  *out = r.tab;
  return 0;
}

static void *make_table(fdc_block *b, const char *path) {
  table *tab = NULL;
  return read_table(b, path, &tab) == 0 ? tab : NULL;
}

static int setup(fdc_block *b) {
  const char *file = b->p[P_FILE].text;
  if (!file[0]) return fdc_block_fail(b, "file is empty; give the path of a CSV file");
  /* The model owns the table (shared by every block naming the file). */
  const table *tab = fdc_block_shared(b, file, make_table, free);
  if (!tab) return -1;
  b->work = (void *)tab;
  b->out_width[OUT_Y] = tab->cols - 1;
  return 0;
}

static fdc_block_status output(fdc_block *b, double t) {
  const table *tab = b->work;
  int n = tab->rows, c = tab->cols;
  const double *v = tab->v;
  double *y = b->y[OUT_Y];
  if (n == 1 || t <= v[0]) {
    memcpy(y, v + 1, (size_t)(c - 1) * sizeof *y);
    return FDC_BLOCK_OK;
  }
  if (t >= v[(size_t)(n - 1) * c]) {
    memcpy(y, v + (size_t)(n - 1) * c + 1, (size_t)(c - 1) * sizeof *y);
    return FDC_BLOCK_OK;
  }
  /* The rows around t: the time column is every c-th value, from v[0]. */
  int lo = interval_find(v, (size_t)c, n, t), hi = lo + 1;
  const double *a = v + (size_t)lo * c, *z = v + (size_t)hi * c;
  double s = (t - a[0]) / (z[0] - a[0]);
  for (int k = 1; k < c; k++)
    y[k - 1] = a[k] + s * (z[k] - a[k]);
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_FromFile = {
    .name = "FromFile",
    .summary = "time series from a CSV file, linearly interpolated",
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
};
