/*
 * dryden.h: the Dryden turbulence filters of MIL-F-8785C in the form FDC's
 * UDRYD/VDRYD/WDRYD blocks use, shared by the six of them. Driven by white
 * noise w of unit two-sided power spectral density; V airspeed, L scale
 * length, sigma intensity (any consistent units: m, m/s).
 *
 * Longitudinal, H_u(s) = K/(1 + tau s), K = sigma sqrt(2L/V), tau = L/V,
 * realised with the gust itself as the state:
 *   dx/dt = sigma sqrt(2V/L) w - (V/L) x,     g = x,   gdot = dx/dt.
 *
 * Lateral and vertical, H(s) = (b1 s + b0)/(s^2 + a1 s + a0), a0 = (V/L)^2,
 * a1 = 2V/L, b0 = sigma sqrt(L/V) (V/L)^2, b1 = sigma sqrt(3L/V) (V/L), in
 * controllable canonical form:
 *   dx1/dt = x2,   dx2/dt = w - a0 x1 - a1 x2,
 *   g = b0 x1 + b1 x2,   gdot = b0 x2 + b1 dx2/dt.
 * Both have relative degree 1: gdot carries a direct white-noise term.
 *
 * With V an input, gdot is the derivative at the present V (the change of
 * the coefficients with V is left out, as in FDC). V below zero is taken
 * as zero, where the filter stands still.
 */
#ifndef FDC_BLOCKS_DRYDEN_H
#define FDC_BLOCKS_DRYDEN_H

#include <math.h>

#include "fdc/block.h"
#include "param.h"

/* States of each filter. */
enum { DRYDEN_U_STATES = 1, DRYDEN_VW_STATES = 2 };

/* The longitudinal filter at state x: gust g, its rate gdot (= dx/dt). */
static inline void dryden_u_eval(double V, double L, double sigma, const double *x,
                                 double w, double *g, double *gdot) {
  double k = fmax(V, 0.0) / L;
  *g = x[0];
  *gdot = sigma * sqrt(2.0 * k) * w - k * x[0];
}

/* The lateral/vertical filter at state x: g, gdot and dx2/dt. */
static inline void dryden_vw_eval(double V, double L, double sigma, const double *x,
                                  double w, double *g, double *gdot, double *dx2) {
  double k = fmax(V, 0.0) / L;
  double b0 = sigma * k * sqrt(k), b1 = sigma * sqrt(3.0 * k);
  *dx2 = w - k * k * x[0] - 2.0 * k * x[1];
  *g = b0 * x[0] + b1 * x[1];
  *gdot = b0 * x[1] + b1 * *dx2;
}

/* The checks every filter makes of its scale length and intensity (and
   airspeed where it is a parameter, p_V >= 0). */
static inline int dryden_check(fdc_block *b, int p_L, int p_sigma, int p_V) {
  if (param_require_above(b, p_L, 0.0)) return -1;
  if (param_require_nonnegative(b, p_sigma)) return -1;
  if (p_V >= 0 && param_require_above(b, p_V, 0.0)) return -1;
  return 0;
}

static inline int dryden_zero_init(fdc_block *b, double *x0) {
  for (int i = 0; i < b->nx; i++)
    x0[i] = 0.0;
  return 0;
}

#endif
