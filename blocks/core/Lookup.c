/*
 * Lookup: an n-dimensional table (1 to 4 axes), linearly interpolated
 * along every axis, with one or more tables over the same breakpoints.
 *
 *   y[o] = T_o(u[a1], u[a2], ...),   o = 1 .. outputs
 *
 * Each axis k has its breakpoints bpk (at least 2, strictly increasing)
 * and reads element ak of u (parameter axes, default 1 2 .. n). Between
 * breakpoints the value is multilinear in the cell's corners. Past the
 * first or last breakpoint an axis either continues along its end interval
 * ("linear") or holds its end value ("clip"): extrapolate is one word for
 * every axis or one word per axis.
 *
 * The table: the values in row-major order with the last axis varying
 * fastest and the output slowest. Written as a matrix it has
 *   1 axis:   outputs rows of n1 values (one row per output; a column of
 *             n1 values is accepted for a single output)
 *   n axes:   outputs*n1 rows of n2*...*nn values
 * so a 2-D table is printed as it is read: rows along bp1, columns along
 * bp2. A table whose shape does not match its breakpoints is refused.
 *
 * Each axis remembers the interval it found last and looks there and in
 * the neighbouring intervals first (a solver moves the point a little
 * from one evaluation to the next); only a jump further away is a
 * bisection. Nothing is allocated after init.
 *
 * Lookup1D is the one-axis table applied to every element of its input.
 *
 * Ports
 *   input  u   width any (at least the largest element named in axes)
 *   output y   width outputs
 *
 * Parameters
 *   bp1           breakpoints of axis 1, strictly increasing   [unit of u[a1]]
 *   bp2 .. bp4    breakpoints of axes 2 .. 4; the default, a single 0, means
 *                 the table has no such axis (axes are used in order)
 *   table         the table values, as above
 *   outputs       number of tables over the breakpoints (default 1)
 *   axes          element of u (1-based) read by each axis (default 1 .. n)
 *   extrapolate   "linear" (default) or "clip": one word, or one per axis
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fdc/block.h"
#include "interval.h"

#define LOOKUP_MAX_AXES 4

enum { P_BP1, P_BP2, P_BP3, P_BP4, P_TABLE, P_OUTPUTS, P_AXES, P_EXTRAPOLATE };
enum { IN_U };
enum { OUT_Y };

static const fdc_port_spec inputs[] = {
    [IN_U] = {.name = "u",
              .width = FDC_WIDTH_ANY,
              .direct = 1,
              .doc = "the point: the elements named by axes"},
};

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y", .width = 1, .doc = "the interpolated value of each table"},
};

static const fdc_param_spec params[] = {
    [P_BP1] = {.name = "bp1",
               .kind = FDC_NUMBER,
               .rows = 1,
               .cols = FDC_ANY_SIZE,
               .doc = "breakpoints of axis 1, strictly increasing"},
    [P_BP2] = {.name = "bp2",
               .kind = FDC_NUMBER,
               .rows = 1,
               .cols = FDC_ANY_SIZE,
               .default_value = "0",
               .doc = "breakpoints of axis 2 (a single 0: no axis 2)"},
    [P_BP3] = {.name = "bp3",
               .kind = FDC_NUMBER,
               .rows = 1,
               .cols = FDC_ANY_SIZE,
               .default_value = "0",
               .doc = "breakpoints of axis 3 (a single 0: no axis 3)"},
    [P_BP4] = {.name = "bp4",
               .kind = FDC_NUMBER,
               .rows = 1,
               .cols = FDC_ANY_SIZE,
               .default_value = "0",
               .doc = "breakpoints of axis 4 (a single 0: no axis 4)"},
    [P_TABLE] = {.name = "table",
                 .kind = FDC_NUMBER,
                 .rows = FDC_ANY_SIZE,
                 .cols = FDC_ANY_SIZE,
                 .doc = "values, last axis fastest, output slowest"},
    [P_OUTPUTS] = {.name = "outputs",
                   .kind = FDC_NUMBER,
                   .rows = 1,
                   .cols = 1,
                   .default_value = "1",
                   .doc = "number of tables over the same breakpoints"},
    [P_AXES] = {.name = "axes",
                .kind = FDC_TEXT,
                .rows = 1,
                .cols = 1,
                .default_value = "",
                .doc = "element of u read by each axis, 1-based (default 1 .. n)"},
    [P_EXTRAPOLATE] = {.name = "extrapolate",
                       .kind = FDC_TEXT,
                       .rows = 1,
                       .cols = 1,
                       .default_value = "linear",
                       .doc = "\"linear\" or \"clip\", one word or one per axis"},
};

typedef struct axis {
  const double *bp;
  int n;
  int element; /* of u, 0-based */
  int clip;
  int last;   /* the interval found last */
  int stride; /* of the table, in values */
} axis;

typedef struct lookup {
  int naxes, nout, ncorners;
  int corner[1 << LOOKUP_MAX_AXES]; /* each corner's place from the cell's first */
  int per_output;                   /* values of one table */
  axis ax[LOOKUP_MAX_AXES];
} lookup;

static int count_axes(fdc_block *b, int *naxes) {
  int n = 1;
  for (int k = 1; k < LOOKUP_MAX_AXES; k++) {
    const fdc_value *bp = &b->p[P_BP1 + k];
    int absent = bp->count == 1 && bp->v[0] == 0.0;
    if (absent) continue;
    if (n != k)
      return fdc_block_fail(b, "bp%d is given but bp%d is not; axes are used in order",
                            k + 1, n + 1);
    n++;
  }
  for (int k = 0; k < n; k++) {
    const fdc_value *bp = &b->p[P_BP1 + k];
    if (bp->count < 2)
      return fdc_block_fail(b, "bp%d has %d breakpoint; an axis needs at least 2", k + 1,
                            bp->count);
    for (int i = 1; i < bp->count; i++)
      if (!(bp->v[i] > bp->v[i - 1]))
        return fdc_block_fail(b,
                              "bp%d must be strictly increasing: bp%d[%d] = %g follows "
                              "bp%d[%d] = %g",
                              k + 1, k + 1, i + 1, bp->v[i], k + 1, i, bp->v[i - 1]);
  }
  *naxes = n;
  return 0;
}

/* The table's shape against the breakpoints (see the header comment). */
static int check_table(fdc_block *b, int naxes, int nout) {
  const fdc_value *t = &b->p[P_TABLE];
  int n1 = b->p[P_BP1].count;
  long rest = 1;
  for (int k = 1; k < naxes; k++)
    rest *= b->p[P_BP1 + k].count;
  int want_rows, want_cols;
  if (naxes == 1) {
    want_rows = nout;
    want_cols = n1;
    if (nout == 1 && t->rows == n1 && t->cols == 1) return 0;
  } else {
    want_rows = nout * n1;
    want_cols = (int)rest;
  }
  if (t->rows == want_rows && t->cols == want_cols) return 0;
  char sizes[96] = "";
  size_t len = 0;
  for (int k = 0; k < naxes && len < sizeof sizes; k++)
    len += (size_t)snprintf(sizes + len, sizeof sizes - len, "%s%d", k ? " x " : "",
                            b->p[P_BP1 + k].count);
  return fdc_block_fail(b,
                        "table is %dx%d but the breakpoints (%s) and %d output%s need "
                        "%dx%d",
                        t->rows, t->cols, sizes, nout, nout == 1 ? "" : "s", want_rows,
                        want_cols);
}

/* The elements of u read by the axes, 0-based, into element[]. */
static int read_axes(fdc_block *b, int naxes, int *element) {
  const char *s = b->p[P_AXES].text;
  int n = 0;
  for (;;) {
    while (*s == ' ' || *s == '\t' || *s == '\n' || *s == ',')
      s++;
    if (!*s) break;
    char *end;
    long v = strtol(s, &end, 10);
    if (end == s || v < 1 || v > FDC_MAX_WIDTH || n == naxes)
      return fdc_block_fail(b,
                            "axes is \"%s\"; give %d element number%s of u (1, 2, ...), "
                            "one per axis",
                            b->p[P_AXES].text, naxes, naxes == 1 ? "" : "s");
    element[n++] = (int)v - 1;
    s = end;
  }
  if (n == 0) {
    for (int k = 0; k < naxes; k++)
      element[k] = k;
    return 0;
  }
  if (n != naxes)
    return fdc_block_fail(b, "axes names %d element%s but the table has %d axes", n,
                          n == 1 ? "" : "s", naxes);
  return 0;
}

static int read_extrapolate(fdc_block *b, int naxes, int *clip) {
  const char *s = b->p[P_EXTRAPOLATE].text;
  int n = 0;
  for (;;) {
    while (*s == ' ' || *s == '\t' || *s == '\n' || *s == ',')
      s++;
    if (!*s) break;
    size_t len = strcspn(s, " \t\n,");
    int c;
    if (len == 6 && strncmp(s, "linear", 6) == 0)
      c = 0;
    else if (len == 4 && strncmp(s, "clip", 4) == 0)
      c = 1;
    else
      return fdc_block_fail(b, "extrapolate is \"%s\"; use \"clip\" or \"linear\"",
                            b->p[P_EXTRAPOLATE].text);
    if (n == naxes)
      return fdc_block_fail(b, "extrapolate has more words than the table has axes (%d)",
                            naxes);
    clip[n++] = c;
    s += len;
  }
  if (n == 1)
    for (int k = 1; k < naxes; k++)
      clip[k] = clip[0];
  else if (n != naxes)
    return fdc_block_fail(b, "extrapolate has %d words; give one, or one per axis (%d)",
                          n, naxes);
  return 0;
}

static int setup(fdc_block *b) {
  int naxes, element[LOOKUP_MAX_AXES], clip[LOOKUP_MAX_AXES];
  double nout = b->p[P_OUTPUTS].v[0];
  if (!(nout >= 1 && nout <= FDC_MAX_WIDTH && nout == (int)nout))
    return fdc_block_fail(b, "outputs is %g; it must be a whole number from 1", nout);
  if (count_axes(b, &naxes) != 0 || check_table(b, naxes, (int)nout) != 0 ||
      read_axes(b, naxes, element) != 0 || read_extrapolate(b, naxes, clip) != 0)
    return -1;
  b->out_width[OUT_Y] = (int)nout;
  return 0;
}

static int init(fdc_block *b, double *x0) {
  (void)x0;
  lookup *w = calloc(1, sizeof *w);
  if (!w) return fdc_block_fail(b, "out of memory");
  int element[LOOKUP_MAX_AXES], clip[LOOKUP_MAX_AXES];
  count_axes(b, &w->naxes);
  read_axes(b, w->naxes, element);
  read_extrapolate(b, w->naxes, clip);
  w->nout = b->out_width[OUT_Y];
  w->ncorners = 1 << w->naxes;
  int stride = 1;
  for (int k = w->naxes - 1; k >= 0; k--) {
    axis *a = &w->ax[k];
    a->bp = b->p[P_BP1 + k].v;
    a->n = b->p[P_BP1 + k].count;
    a->element = element[k];
    a->clip = clip[k];
    a->last = 0;
    a->stride = stride;
    stride *= a->n;
    if (a->element >= b->in_width[IN_U]) {
      int e = a->element + 1, wu = b->in_width[IN_U];
      free(w);
      return fdc_block_fail(b, "axis %d reads element %d of u, which has width %d", k + 1,
                            e, wu);
    }
  }
  w->per_output = stride;
  for (int c = 0; c < w->ncorners; c++) {
    w->corner[c] = 0;
    for (int k = 0; k < w->naxes; k++)
      if (c & (1 << k)) w->corner[c] += w->ax[k].stride;
  }
  b->work = w;
  return 0;
}

/* Whether interval i (end intervals extended outward) holds v. */
static int holds(const axis *a, int i, double v) {
  return (i == 0 || a->bp[i] <= v) && (i == a->n - 2 || v < a->bp[i + 1]);
}

/* The interval of v: the last one, a neighbour, or a bisection. */
static int find(axis *a, double v) {
  int i = a->last;
  if (!holds(a, i, v)) {
    if (i + 1 <= a->n - 2 && holds(a, i + 1, v))
      i++;
    else if (i >= 1 && holds(a, i - 1, v))
      i--;
    else
      i = interval_find(a->bp, 1, a->n, v);
    a->last = i;
  }
  return i;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  lookup *w = b->work;
  const double *u = b->u[IN_U];
  const double *table = b->p[P_TABLE].v;
  double frac[LOOKUP_MAX_AXES];
  int base = 0;
  for (int k = 0; k < w->naxes; k++) {
    axis *a = &w->ax[k];
    double v = u[a->element];
    if (a->clip) {
      if (v < a->bp[0]) v = a->bp[0];
      if (v > a->bp[a->n - 1]) v = a->bp[a->n - 1];
    }
    int i = find(a, v);
    frac[k] = (v - a->bp[i]) / (a->bp[i + 1] - a->bp[i]);
    base += i * a->stride;
  }
  /* The corners' weights once, for all outputs. */
  double weight[1 << LOOKUP_MAX_AXES];
  weight[0] = 1.0;
  int filled = 1;
  for (int k = 0; k < w->naxes; k++, filled *= 2)
    for (int c = 0; c < filled; c++) {
      weight[filled + c] = weight[c] * frac[k];
      weight[c] *= 1.0 - frac[k];
    }
  const int *corner = w->corner;
  for (int o = 0; o < w->nout; o++) {
    const double *tab = table + (size_t)o * (size_t)w->per_output + base;
    double sum = 0.0;
    for (int c = 0; c < w->ncorners; c++)
      sum += weight[c] * tab[corner[c]];
    b->y[OUT_Y][o] = sum;
  }
  return FDC_BLOCK_OK;
}

static void release(fdc_block *b) {
  free(b->work);
  b->work = NULL;
}

const fdc_block_type fdc_block_Lookup = {
    .name = "Lookup",
    .summary =
        "n-D table lookup (1 to 4 axes), linear interpolation, per-axis extrapolation",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .init = init,
    .output = output,
    .release = release,
};
