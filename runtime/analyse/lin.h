/*
 * lin.h: linear models of a diagram about an operating point (FDC's
 * ACLIN), the engine behind `fdcrun lin`; docs/trim-lin.md.
 *
 *   d(dx)/dt = A dx + B du,   dy = C dx + D du
 *
 * for deviations dx, du, dy from the operating point (the model's x0 and
 * Constant values). The states may be a subset of the diagram's: the
 * others are held at the operating point. Each column is a central
 * difference with its own step h = rel * max(|v|, 1) (rel = cbrt(eps) by
 * default, the step that balances the O(h^2) truncation error against
 * rounding), rounded so that v + h and v - h are exact.
 */
#ifndef FDC_LIN_H
#define FDC_LIN_H

#include "model.h"
#include "oppoint.h"

/* One output: a state (state >= 0) or a signal element. */
typedef struct fdc_lin_output {
  int state;
  int signal, element;
  char name[300];
} fdc_lin_output;

/*
 * Appends the outputs ref stands for: a state's name, a signal element or
 * a whole signal (every element). 0, or -1 with err.
 */
int fdc_lin_resolve_output(const fdc_model *m, const fdc_flight *fl, const char *ref,
                           fdc_lin_output **list, int *n, char *err, size_t len);

typedef struct fdc_linear {
  int nx, nu, ny;
  double *A, *B, *C, *D; /* row-major: A[i * nx + j] */
  char **xname, **uname, **yname;
  int *xstate;               /* state index of each linear state */
  double *x0, *u0, *y0, *f0; /* the operating point and its rates f0 = dx/dt */
} fdc_linear;

/* The default relative step: cbrt(DBL_EPSILON). */
double fdc_lin_default_step(void);

/* Linearises m at (m->run.start, m->x0, its inputs). 0, or -1 with err. */
int fdc_linearise(fdc_model *m, const int *states, int nx, const fdc_input_list *inputs,
                  const fdc_lin_output *outputs, int ny, double rel_step, fdc_linear *lin,
                  char *err, size_t len);

void fdc_linear_free(fdc_linear *lin);

/* One eigenvalue (a complex pair is listed once, with im > 0). */
typedef struct fdc_mode {
  double re, im;
  double wn;     /* natural frequency |lambda|, rad/s */
  double zeta;   /* damping ratio -re/|lambda| */
  double period; /* 2 pi / im, s (0 for a real root) */
  double t_half; /* ln 2 / -re: time to half amplitude; < 0: -(time to double) */
  char name[40]; /* short period, phugoid, Dutch roll, roll, spiral, ... or "" */
} fdc_mode;

/*
 * Eigenvalues of A (LAPACKE_dgeev) with the modes named where the states
 * are flight states (fl may be NULL). V0 scales the airspeed and position
 * components when comparing eigenvectors. *modes is malloc'd; returns the
 * count, or -1 with err.
 */
int fdc_lin_modes(const fdc_linear *lin, const fdc_flight *fl, double V0,
                  fdc_mode **modes, char *err, size_t len);

/* Writes A, B, C, D, the names and the operating point as an Octave/MATLAB
   script. 0, or -1 (errno). */
int fdc_lin_write_octave(const fdc_linear *lin, const char *path, const char *what);

/* Writes PREFIX_A.txt ... PREFIX_D.txt for numpy.loadtxt(f, ndmin=2), the
   names in '#' header lines. 0, or -1 (errno; *failed names the file). */
int fdc_lin_write_txt(const fdc_linear *lin, const char *prefix, const char *what,
                      char *failed, size_t len);

#endif
