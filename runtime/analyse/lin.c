/* lin.c: linear models and their modes (see lin.h). */
#define _POSIX_C_SOURCE 200809L /* strdup */
#include "lin.h"

#include "wholefile.h"

#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

static int push_output(fdc_lin_output **list, int *n, int state, int signal, int element,
                       const char *name) {
  fdc_lin_output *l = realloc(*list, (size_t)(*n + 1) * sizeof *l);
  if (!l) return -1;
  *list = l;
  fdc_lin_output *o = &l[(*n)++];
  o->state = state;
  o->signal = signal;
  o->element = element;
  snprintf(o->name, sizeof o->name, "%s", name);
  return 0;
}

int fdc_lin_resolve_output(const fdc_model *m, const fdc_flight *fl, const char *ref,
                           fdc_lin_output **list, int *n, char *err, size_t len) {
  int k = fdc_model_find_state(m, ref);
  if (k >= 0) return push_output(list, n, k, -1, -1, m->state_names[k]);
  int s, e;
  char ferr[600];
  if (fdc_model_find_signal(m, ref, &s, &e, ferr, sizeof ferr) == 0) {
    const fdc_signal *sg = &m->signals[s];
    for (int i = e < 0 ? 0 : e; i < (e < 0 ? sg->width : e + 1); i++) {
      char name[300];
      fdc_element_name(sg, i, name, sizeof name);
      if (push_output(list, n, -1, s, i, name) != 0) return -1;
    }
    return 0;
  }
  char serr[600];
  k = fdc_resolve_state(m, fl, ref, serr, sizeof serr);
  if (k >= 0) return push_output(list, n, k, -1, -1, m->state_names[k]);
  /* A name that ends several states' names says so; otherwise the signal
     lookup's message (with its nearest name) is the helpful one. */
  snprintf(err, len, "output '%s': %s", ref, k == -2 ? serr : ferr);
  return -1;
}

double fdc_lin_default_step(void) { return cbrt(DBL_EPSILON); }

void fdc_linear_free(fdc_linear *lin) {
  free(lin->A), free(lin->B), free(lin->C), free(lin->D);
  for (int i = 0; lin->xname && i < lin->nx; i++)
    free(lin->xname[i]);
  for (int i = 0; lin->uname && i < lin->nu; i++)
    free(lin->uname[i]);
  for (int i = 0; lin->yname && i < lin->ny; i++)
    free(lin->yname[i]);
  free(lin->xname), free(lin->uname), free(lin->yname), free(lin->xstate);
  free(lin->x0), free(lin->u0), free(lin->y0), free(lin->f0);
  memset(lin, 0, sizeof *lin);
}

/* Rates of the chosen states and the outputs at x (inputs as they are). */
static void evaluate(fdc_model *m, const fdc_linear *lin, const fdc_lin_output *out,
                     double *x, double *dx, double *f, double *y) {
  double t = m->run.start;
  m->t_segment = t;
  /* Outputs asked for are read after the outputs' pass and before the
     derivatives' pass, which may point a signal straight into dx. Without
     outputs that pass alone computes all the derivatives need. */
  if (lin->ny > 0) {
    fdc_model_outputs(m, t, x);
    for (int i = 0; i < lin->ny; i++)
      y[i] = out[i].state >= 0 ? x[out[i].state]
                               : m->signals[out[i].signal].data[out[i].element];
  }
  fdc_model_derivatives(m, t, x, dx);
  for (int i = 0; i < lin->nx; i++)
    f[i] = dx[lin->xstate[i]];
}

/* A step of about rel * max(|v|, 1) for which v + h and v - h are exact. */
static double step_for(double v, double rel) {
  double h = rel * fmax(fabs(v), 1.0);
  volatile double up = v + h;
  return up - v;
}

int fdc_linearise(fdc_model *m, const int *states, int nx, const fdc_input_list *inputs,
                  const fdc_lin_output *outputs, int ny, double rel_step, fdc_linear *lin,
                  char *err, size_t len) {
  memset(lin, 0, sizeof *lin);
  int nu = inputs ? inputs->n : 0;
  lin->nx = nx;
  lin->nu = nu;
  lin->ny = ny;
  size_t X = (size_t)nx, U = (size_t)nu, Y = (size_t)ny, N = (size_t)m->nx;
  lin->A = calloc(X * X + 1, sizeof(double));
  lin->B = calloc(X * U + 1, sizeof(double));
  lin->C = calloc(Y * X + 1, sizeof(double));
  lin->D = calloc(Y * U + 1, sizeof(double));
  lin->xname = calloc(X + 1, sizeof(char *));
  lin->uname = calloc(U + 1, sizeof(char *));
  lin->yname = calloc(Y + 1, sizeof(char *));
  lin->xstate = calloc(X + 1, sizeof(int));
  lin->x0 = calloc(X + 1, sizeof(double));
  lin->u0 = calloc(U + 1, sizeof(double));
  lin->y0 = calloc(Y + 1, sizeof(double));
  lin->f0 = calloc(X + 1, sizeof(double));
  double *x = malloc((N + 1) * sizeof(double)), *dx = malloc((N + 1) * sizeof(double));
  double *fp = malloc((X + 1) * sizeof(double)), *fm = malloc((X + 1) * sizeof(double));
  double *yp = malloc((Y + 1) * sizeof(double)), *ym = malloc((Y + 1) * sizeof(double));
  int rc = -1;
  if (!lin->A || !lin->B || !lin->C || !lin->D || !lin->xname || !lin->uname ||
      !lin->yname || !lin->xstate || !lin->x0 || !lin->u0 || !lin->y0 || !lin->f0 || !x ||
      !dx || !fp || !fm || !yp || !ym) {
    snprintf(err, len, "out of memory");
    goto done;
  }
  for (int i = 0; i < nx; i++) {
    lin->xstate[i] = states[i];
    lin->xname[i] = strdup(m->state_names[states[i]]);
    lin->x0[i] = m->x0[states[i]];
  }
  for (int i = 0; i < nu; i++) {
    lin->uname[i] = strdup(inputs->name[i]);
    lin->u0[i] = *inputs->slot[i];
  }
  for (int i = 0; i < ny; i++)
    lin->yname[i] = strdup(outputs[i].name);
  memcpy(x, m->x0, N * sizeof(double));
  evaluate(m, lin, outputs, x, dx, lin->f0, lin->y0);
  for (int i = 0; i < nx; i++)
    if (!isfinite(lin->f0[i])) {
      snprintf(err, len, "the rate of %s is not finite at the operating point",
               lin->xname[i]);
      goto done;
    }
  for (int j = 0; j < nx; j++) {
    int s = states[j];
    double v = x[s], h = step_for(v, rel_step);
    x[s] = v + h;
    evaluate(m, lin, outputs, x, dx, fp, yp);
    x[s] = v - h;
    evaluate(m, lin, outputs, x, dx, fm, ym);
    x[s] = v;
    for (int i = 0; i < nx; i++)
      lin->A[i * X + (size_t)j] = (fp[i] - fm[i]) / (2 * h);
    for (int i = 0; i < ny; i++)
      lin->C[i * X + (size_t)j] = (yp[i] - ym[i]) / (2 * h);
  }
  for (int j = 0; j < nu; j++) {
    double *slot = inputs->slot[j];
    double v = *slot, h = step_for(v, rel_step);
    *slot = v + h;
    evaluate(m, lin, outputs, x, dx, fp, yp);
    *slot = v - h;
    evaluate(m, lin, outputs, x, dx, fm, ym);
    *slot = v;
    for (int i = 0; i < nx; i++)
      lin->B[i * U + (size_t)j] = (fp[i] - fm[i]) / (2 * h);
    for (int i = 0; i < ny; i++)
      lin->D[i * U + (size_t)j] = (yp[i] - ym[i]) / (2 * h);
  }
  /* Leave every signal at the operating point (the outputs' pass: evaluate
     leaves it out when no outputs are asked for). */
  fdc_model_outputs(m, m->run.start, x);
  rc = 0;
  for (size_t k = 0; k < X * X + X * U + Y * X + Y * U && rc == 0; k++) {
    double a = k < X * X                   ? lin->A[k]
               : k < X * X + X * U         ? lin->B[k - X * X]
               : k < X * X + X * U + Y * X ? lin->C[k - X * X - X * U]
                                           : lin->D[k - X * X - X * U - Y * X];
    if (!isfinite(a)) {
      snprintf(err, len,
               "a derivative is not finite: the model is not smooth at the "
               "operating point");
      rc = -1;
    }
  }
done:
  free(x), free(dx), free(fp), free(fm), free(yp), free(ym);
  if (rc != 0) fdc_linear_free(lin);
  return rc;
}

/* ---- modes ------------------------------------------------------------------- */

enum { GROUP_NONE, GROUP_LONG, GROUP_LAT };

/* psi, xe and ye are left out: nothing depends on them but their own
   integrals, so they pick up large components in every slow root and say
   nothing about which motion it is. */
static int group_of(int role) {
  switch (role) {
  case FDC_FL_V:
  case FDC_FL_ALPHA:
  case FDC_FL_Q:
  case FDC_FL_THETA:
  case FDC_FL_H:
    return GROUP_LONG;
  case FDC_FL_BETA:
  case FDC_FL_P:
  case FDC_FL_R:
  case FDC_FL_PHI:
    return GROUP_LAT;
  default:
    return GROUP_NONE;
  }
}

typedef struct mode_info {
  int group;
  double comp[FDC_FL_COUNT]; /* scaled eigenvector magnitude per flight role */
  int top;                   /* the role with the largest of them, or -1 */
  int zero;
  int other;       /* the state outside the flight set moving most, or -1 */
  double other_c;  /* its component */
  double flight_c; /* the sum of the flight states' components */
} mode_info;

static int by_wn(const void *a, const void *b) {
  const fdc_mode *x = a, *y = b;
  return (x->wn > y->wn) - (x->wn < y->wn);
}

/* Names the modes md[0..count-1] where the states say which motion a root
   belongs to (short period, phugoid, Dutch roll, roll, spiral, ...). */
static void name_modes(const fdc_linear *lin, const fdc_flight *fl, fdc_mode *md,
                       const mode_info *info, int count) {
  int sp = -1, ph = -1, dr = -1, roll = -1, spiral = -1;
  int nlongc = 0;
  for (int k = 0; k < count; k++)
    if (!info[k].zero && info[k].group == GROUP_LONG && md[k].im > 0) nlongc++;
  for (int k = 0; k < count; k++) {
    const mode_info *mi = &info[k];
    if (mi->zero || mi->group == GROUP_NONE || mi->other_c > mi->flight_c) continue;
    if (mi->group == GROUP_LONG && md[k].im > 0) {
      if (nlongc >= 2) {
        if (sp < 0 || md[k].wn > md[sp].wn) sp = k;
        if (ph < 0 || md[k].wn < md[ph].wn) ph = k;
      } else if (mi->comp[FDC_FL_ALPHA] > mi->comp[FDC_FL_V]) {
        sp = k;
      } else {
        ph = k;
      }
    } else if (mi->group == GROUP_LAT && md[k].im > 0) {
      if (dr < 0 || md[k].wn > md[dr].wn) dr = k;
    } else if (mi->group == GROUP_LAT) {
      if (roll < 0 || md[k].wn > md[roll].wn) roll = k;
      if (spiral < 0 || md[k].wn < md[spiral].wn) spiral = k;
    }
  }
  if (roll >= 0 && roll == spiral) {
    /* One real lateral root: the roll subsidence moves p more than phi. */
    if (info[roll].comp[FDC_FL_P] < info[roll].comp[FDC_FL_PHI])
      roll = -1;
    else
      spiral = -1;
  }
  for (int k = 0; k < count; k++) {
    const mode_info *mi = &info[k];
    const char *name = "";
    if (mi->zero && fl && fl->found) {
      name = "neutral";
    } else if (k == sp)
      name = "short period";
    else if (k == ph)
      name = "phugoid";
    else if (k == dr)
      name = "Dutch roll";
    else if (k == roll)
      name = "roll";
    else if (k == spiral)
      name = "spiral";
    else if (fl && fl->found && mi->other >= 0 && mi->other_c > mi->flight_c) {
      /* Mostly a state of its own (an engine lag, an actuator): named
         after it. */
      snprintf(md[k].name, sizeof md[k].name, "%s", lin->xname[mi->other]);
      continue;
    } else if (mi->group == GROUP_LONG && md[k].im == 0 && mi->top == FDC_FL_H)
      name = "height";
    else if (mi->group == GROUP_LONG && md[k].im == 0 &&
             (mi->top == FDC_FL_ALPHA || mi->top == FDC_FL_Q) && sp < 0)
      /* A statically unstable aircraft: the short period's pair has split
         into two real roots moving alpha and q. */
      name = "short period (real)";
    snprintf(md[k].name, sizeof md[k].name, "%s", name);
  }
}

int fdc_lin_modes(const fdc_linear *lin, const fdc_flight *fl, double V0,
                  fdc_mode **modes, char *err, size_t len) {
  int n = lin->nx;
  *modes = NULL;
  if (n == 0) return 0;
  size_t N = (size_t)n;
  double *a = malloc(N * N * sizeof(double)), *wr = malloc(N * sizeof(double));
  double *wi = malloc(N * sizeof(double)), *vr = malloc(N * N * sizeof(double));
  fdc_mode *md = calloc(N, sizeof *md);
  mode_info *info = calloc(N, sizeof *info);
  int count = -1;
  if (!a || !wr || !wi || !vr || !md || !info) {
    snprintf(err, len, "out of memory");
    goto done;
  }
  memcpy(a, lin->A, N * N * sizeof(double));
  double anorm = 0;
  for (size_t k = 0; k < N * N; k++)
    anorm = fmax(anorm, fabs(a[k]));
  lapack_int rc =
      LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'V', n, a, n, wr, wi, NULL, n, vr, n);
  if (rc != 0) {
    snprintf(err, len, "the eigenvalue computation failed (LAPACK dgeev info %d)",
             (int)rc);
    goto done;
  }
  double scale_pos = V0 > 0 ? 1.0 / V0 : 1.0;
  count = 0;
  for (int j = 0; j < n; j++) {
    if (wi[j] < 0) continue; /* the conjugate of the previous one */
    fdc_mode *o = &md[count];
    mode_info *mi = &info[count];
    o->re = wr[j];
    o->im = wi[j];
    o->wn = hypot(o->re, o->im);
    o->zeta = o->wn > 0 ? -o->re / o->wn : 0.0;
    o->period = o->im > 0 ? 2 * 3.14159265358979323846 / o->im : 0.0;
    o->t_half = o->re != 0 ? -log(2.0) / o->re : INFINITY;
    double big_flight = -1;
    double lg = 0, lt = 0;
    mi->top = -1;
    mi->other = -1;
    for (int i = 0; i < n; i++) {
      double re = vr[(size_t)i * N + (size_t)j];
      double im = wi[j] > 0 && j + 1 < n ? vr[(size_t)i * N + (size_t)j + 1] : 0.0;
      int role = fdc_flight_role(fl, lin->xstate[i]);
      double s =
          (role == FDC_FL_V || role == FDC_FL_XE || role == FDC_FL_YE || role == FDC_FL_H)
              ? scale_pos
              : 1.0;
      double c = hypot(re, im) * s;
      if (role >= 0) mi->comp[role] = c;
      if (group_of(role) != GROUP_NONE && c > big_flight) {
        big_flight = c;
        mi->top = role;
      }
      if (group_of(role) == GROUP_LONG) lg += c;
      if (group_of(role) == GROUP_LAT) lt += c;
      if (role < 0 && c > mi->other_c) {
        mi->other_c = c;
        mi->other = i;
      }
    }
    mi->flight_c = lg + lt;
    mi->group = lg + lt > 0 ? (lg >= lt ? GROUP_LONG : GROUP_LAT) : GROUP_NONE;
    mi->zero = o->wn <= 1e-9 * (1.0 + anorm);
    count++;
  }
  name_modes(lin, fl, md, info, count);
  qsort(md, (size_t)count, sizeof *md, by_wn);
done:
  free(a), free(wr), free(wi), free(vr), free(info);
  if (count < 0) {
    free(md);
    md = NULL;
  }
  *modes = md;
  return count;
}

/* ---- files ------------------------------------------------------------------ */

static void octave_names(FILE *f, const char *var, char **names, int n) {
  if (n == 0) {
    fprintf(f, "%s = cell(0, 1);\n", var);
    return;
  }
  fprintf(f, "%s = {", var);
  for (int i = 0; i < n; i++) {
    fputs(i ? "; '" : "'", f);
    for (const char *c = names[i]; *c; c++) {
      if (*c == '\'') fputc('\'', f);
      fputc(*c, f);
    }
    fputc('\'', f);
  }
  fputs("};\n", f);
}

static void octave_matrix(FILE *f, const char *var, const double *a, int rows, int cols) {
  if (rows == 0 || cols == 0) {
    fprintf(f, "%s = zeros(%d, %d);\n", var, rows, cols);
    return;
  }
  fprintf(f, "%s = [\n", var);
  for (int i = 0; i < rows; i++) {
    fputs(" ", f);
    for (int j = 0; j < cols; j++)
      fprintf(f, " %.17g", a[(size_t)i * (size_t)cols + (size_t)j]);
    fputs(i + 1 < rows ? ";\n" : "\n", f);
  }
  fputs("];\n", f);
}

int fdc_lin_write_octave(const fdc_linear *lin, const char *path, const char *what) {
  fdc_wholefile w;
  if (fdc_wholefile_open(&w, path) != 0) return -1;
  FILE *f = w.f;
  fprintf(f, "%% %s\n", what);
  fputs("% Linear model written by fdcrun lin, for deviations from the operating point:\n"
        "%   d/dt (x - x0) = A (x - x0) + B (u - u0),  y - y0 = C (x - x0) + D (u - u0)\n"
        "% (f0 = dx/dt at the operating point: zero at a steady state).\n"
        "% Octave/MATLAB: run this file, e.g. eig(A) or ss(A, B, C, D).\n",
        f);
  octave_names(f, "state_names", lin->xname, lin->nx);
  octave_names(f, "input_names", lin->uname, lin->nu);
  octave_names(f, "output_names", lin->yname, lin->ny);
  octave_matrix(f, "x0", lin->x0, lin->nx, 1);
  octave_matrix(f, "u0", lin->u0, lin->nu, 1);
  octave_matrix(f, "y0", lin->y0, lin->ny, 1);
  octave_matrix(f, "f0", lin->f0, lin->nx, 1);
  octave_matrix(f, "A", lin->A, lin->nx, lin->nx);
  octave_matrix(f, "B", lin->B, lin->nx, lin->nu);
  octave_matrix(f, "C", lin->C, lin->ny, lin->nx);
  octave_matrix(f, "D", lin->D, lin->ny, lin->nu);
  return fdc_wholefile_close(&w, 1);
}

static void txt_names(FILE *f, const char *label, char **names, int n) {
  fprintf(f, "# %s:", label);
  for (int i = 0; i < n; i++)
    fprintf(f, " %s", names[i]);
  fputc('\n', f);
}

int fdc_lin_write_txt(const fdc_linear *lin, const char *prefix, const char *what,
                      char *failed, size_t len) {
  struct {
    const char *m;
    const double *a;
    int rows, cols;
    const char *rl, *cl;
    char **rn, **cn;
  } mats[] = {
      {"A", lin->A, lin->nx, lin->nx, "rows (rates of)", "columns", lin->xname,
       lin->xname},
      {"B", lin->B, lin->nx, lin->nu, "rows (rates of)", "columns", lin->xname,
       lin->uname},
      {"C", lin->C, lin->ny, lin->nx, "rows", "columns", lin->yname, lin->xname},
      {"D", lin->D, lin->ny, lin->nu, "rows", "columns", lin->yname, lin->uname},
  };
  for (int k = 0; k < 4; k++) {
    snprintf(failed, len, "%s_%s.txt", prefix, mats[k].m);
    fdc_wholefile w;
    if (fdc_wholefile_open(&w, failed) != 0) return -1;
    FILE *f = w.f;
    fprintf(f, "# %s: %s (%d x %d), written by fdcrun lin\n", mats[k].m, what,
            mats[k].rows, mats[k].cols);
    fputs("# numpy: numpy.loadtxt(FILE, ndmin=2)\n", f);
    txt_names(f, mats[k].rl, mats[k].rn, mats[k].rows);
    txt_names(f, mats[k].cl, mats[k].cn, mats[k].cols);
    for (int i = 0; i < mats[k].rows && mats[k].cols > 0; i++) {
      for (int j = 0; j < mats[k].cols; j++)
        fprintf(f, "%s%.17g", j ? " " : "",
                mats[k].a[(size_t)i * (size_t)mats[k].cols + (size_t)j]);
      fputc('\n', f);
    }
    if (fdc_wholefile_close(&w, 1) != 0) return -1;
  }
  return 0;
}
