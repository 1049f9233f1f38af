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

/*
 * The six FDC blocks share their functions. Their parameters are [V, L,
 * sigma] with a constant airspeed (UDRYD1, ...) and [L, sigma] with the
 * airspeed as input 1 (UDRYD2, ...); input 0 is the noise w, output 0 the
 * gust and output 1 its rate.
 */
enum { DRYDEN_IN_W, DRYDEN_IN_V };
enum { DRYDEN_OUT_G, DRYDEN_OUT_GDOT };

static inline int dryden_V_is_input(const fdc_block *b) { return b->type->ninputs == 2; }
/* index of L; sigma follows it */
static inline int dryden_p_L(const fdc_block *b) { return dryden_V_is_input(b) ? 0 : 1; }

static inline double dryden_V(const fdc_block *b) {
  return dryden_V_is_input(b) ? b->u[DRYDEN_IN_V][0] : b->p[0].v[0];
}

/* Refuses L <= 0, sigma < 0 and (as a parameter) V <= 0. */
static inline int dryden_setup(fdc_block *b) {
  int L = dryden_p_L(b);
  if (param_require_above(b, L, 0.0) || param_require_nonnegative(b, L + 1)) return -1;
  if (!dryden_V_is_input(b) && param_require_above(b, 0, 0.0)) return -1;
  return 0;
}

static inline void dryden_u_at(fdc_block *b, double *g, double *gdot) {
  int L = dryden_p_L(b);
  dryden_u_eval(dryden_V(b), b->p[L].v[0], b->p[L + 1].v[0], b->x, b->u[DRYDEN_IN_W][0],
                g, gdot);
}

static inline void dryden_vw_at(fdc_block *b, double *g, double *gdot, double *dx2) {
  int L = dryden_p_L(b);
  dryden_vw_eval(dryden_V(b), b->p[L].v[0], b->p[L + 1].v[0], b->x, b->u[DRYDEN_IN_W][0],
                 g, gdot, dx2);
}

static inline fdc_block_status dryden_u_output(fdc_block *b, double t) {
  (void)t;
  dryden_u_at(b, b->y[DRYDEN_OUT_G], b->y[DRYDEN_OUT_GDOT]);
  return FDC_BLOCK_OK;
}

static inline fdc_block_status dryden_u_derivative(fdc_block *b, double t) {
  (void)t;
  double g;
  dryden_u_at(b, &g, &b->dx[0]);
  return FDC_BLOCK_OK;
}

static inline fdc_block_status dryden_vw_output(fdc_block *b, double t) {
  (void)t;
  double dx2;
  dryden_vw_at(b, b->y[DRYDEN_OUT_G], b->y[DRYDEN_OUT_GDOT], &dx2);
  return FDC_BLOCK_OK;
}

static inline fdc_block_status dryden_vw_derivative(fdc_block *b, double t) {
  (void)t;
  double g, gdot;
  dryden_vw_at(b, &g, &gdot, &b->dx[1]);
  b->dx[0] = b->x[1];
  return FDC_BLOCK_OK;
}

static inline int dryden_zero_init(fdc_block *b, double *x0) {
  for (int i = 0; i < b->nx; i++)
    x0[i] = 0.0;
  return 0;
}

/* The parameters' table entries; doc names the axis's L_u, sigma_u, ... */
#define DRYDEN_V_PARAM                                                                   \
  {                                                                                      \
    .name = "V", .kind = FDC_NUMBER, .rows = 1, .cols = 1, .default_value = "45",        \
    .unit = "m/s", .doc = "airspeed"                                                     \
  }
#define DRYDEN_L_PARAM(what)                                                             \
  {                                                                                      \
    .name = "L", .kind = FDC_NUMBER, .rows = 1, .cols = 1, .default_value = "300",       \
    .unit = "m", .doc = "scale length " what                                             \
  }
#define DRYDEN_SIGMA_PARAM(what)                                                         \
  {                                                                                      \
    .name = "sigma", .kind = FDC_NUMBER, .rows = 1, .cols = 1, .default_value = "1",     \
    .unit = "m/s", .doc = "RMS intensity " what                                          \
  }
#define DRYDEN_W_INPUT                                                                   \
  { .name = "w", .width = 1, .direct = 1, .doc = "unit white noise" }
#define DRYDEN_V_INPUT                                                                   \
  { .name = "V", .width = 1, .direct = 1, .doc = "airspeed" }

/*
 * One of FDC's six filter blocks, from its axis's names alone:
 *   DRYDEN_BLOCK(VDRYD2, VW, 2, "lateral", "vg", "y", "L_v", "sigma_v")
 * NAME the type, FILTER U (H_u, one state) or VW (H_v, H_w, two), KIND 1
 * (V a parameter) or 2 (V an input), then the gust's word, its name, the
 * body axis it acts along and the names of its L and sigma. It defines
 * the port and parameter tables and fdc_block_NAME, with the help text
 * `fdcrun help NAME` prints made from the same words.
 */
#define DRYDEN_BLOCK(NAME, FILTER, KIND, WHAT, G, AXIS, LNAME, SNAME)                    \
  static const fdc_port_spec inputs[] = {DRYDEN_INPUTS_##KIND};                          \
  static const fdc_port_spec outputs[] = {                                               \
      [DRYDEN_OUT_G] = {.name = G, .width = 1, .doc = WHAT " gust velocity"},            \
      [DRYDEN_OUT_GDOT] = {.name = G "dot", .width = 1, .doc = "its time derivative"},   \
  };                                                                                     \
  static const fdc_param_spec params[] = {DRYDEN_PARAMS_##KIND(LNAME, SNAME)};           \
  const fdc_block_type fdc_block_##NAME = {                                              \
      .name = #NAME,                                                                     \
      .summary =                                                                         \
          "Dryden " WHAT " gust filter, " DRYDEN_SUMMARY_##KIND " (FDC's " #NAME ")",    \
      .help =                                                                            \
          #NAME ": Dryden filter for the " WHAT " gust " G ", " DRYDEN_SUMMARY_##KIND    \
      "\n(FDC's " #NAME "; MIL-F-8785C's Dryden form).\n\n" DRYDEN_TF_##FILTER(          \
          G) "\nDriven by white noise of unit two-sided power spectral density (a\n"     \
             "WhiteNoise with PSD 1); the variance of " G                                \
             " is then sigma^2" DRYDEN_AT_##KIND ".\n" DRYDEN_REALISED_##FILTER(         \
                 G) " The gust acts along the body " AXIS                                \
                    "-axis;\nMIL-F-8785C's scale length and intensity come from "        \
                    "MIL8785C." DRYDEN_V_NOTE_##KIND(                                    \
                        G) "\n\nPorts\n  input  w      1  unit white noise "             \
                           "[-]\n" DRYDEN_V_PORT_##KIND                                  \
      "  output " G "     1  " WHAT " gust velocity [m/s]\n  output " G                  \
      "dot  1  its time derivative [m/s^2]\n\nParameters\n" DRYDEN_V_HELP_##KIND         \
      "  L      scale length " LNAME ", > 0 (default 300)        [m]\n"                  \
      "  sigma  RMS intensity " SNAME ", >= 0 (default 1)    [m/s]\n",                   \
      .inputs = inputs,                                                                  \
      .ninputs = FDC_COUNT(inputs),                                                      \
      .outputs = outputs,                                                                \
      .noutputs = FDC_COUNT(outputs),                                                    \
      .params = params,                                                                  \
      .nparams = FDC_COUNT(params),                                                      \
      .nstates = DRYDEN_STATES_##FILTER,                                                 \
      .setup = dryden_setup,                                                             \
      .init = dryden_zero_init,                                                          \
      .output = dryden_output_##FILTER,                                                  \
      .derivative = dryden_derivative_##FILTER,                                          \
  }

/* What DRYDEN_BLOCK's FILTER and KIND choose. */
#define DRYDEN_STATES_U       DRYDEN_U_STATES
#define DRYDEN_STATES_VW      DRYDEN_VW_STATES
#define dryden_output_U       dryden_u_output
#define dryden_output_VW      dryden_vw_output
#define dryden_derivative_U   dryden_u_derivative
#define dryden_derivative_VW  dryden_vw_derivative
#define DRYDEN_INPUTS_1       [DRYDEN_IN_W] = DRYDEN_W_INPUT
#define DRYDEN_INPUTS_2       [DRYDEN_IN_W] = DRYDEN_W_INPUT, [DRYDEN_IN_V] = DRYDEN_V_INPUT
#define DRYDEN_PARAMS_1(L, S) DRYDEN_V_PARAM, DRYDEN_L_PARAM(L), DRYDEN_SIGMA_PARAM(S)
#define DRYDEN_PARAMS_2(L, S) DRYDEN_L_PARAM(L), DRYDEN_SIGMA_PARAM(S)
#define DRYDEN_SUMMARY_1      "constant airspeed"
#define DRYDEN_SUMMARY_2      "airspeed as input"
#define DRYDEN_AT_1           ""
#define DRYDEN_AT_2           " at constant V"
#define DRYDEN_V_PORT_1       ""
#define DRYDEN_V_PORT_2       "  input  V      1  airspeed [m/s]\n"
#define DRYDEN_V_HELP_1                                                                  \
  "  V      airspeed the filter is made for, > 0 (default 45)   [m/s]\n"
#define DRYDEN_V_HELP_2    ""
#define DRYDEN_V_NOTE_1(G) ""
#define DRYDEN_V_NOTE_2(G)                                                               \
  " V is read at\neach instant; " G                                                      \
  "dot is the rate at the present V (the change of the\n"                                \
  "coefficients with V is left out, as in FDC); V < 0 is taken as 0."
#define DRYDEN_TF_U(G)                                                                   \
  "  H_ug(s) = K / (1 + tau s),   K = sigma sqrt(2 L / V),   tau = L / V\n"
#define DRYDEN_TF_VW(G)                                                                  \
  "  H_" G "(s) = (b1 s + b0) / (s^2 + a1 s + a0)\n"                                     \
  "  a0 = (V/L)^2,  a1 = 2 V/L,\n"                                                       \
  "  b0 = sigma sqrt(L/V) (V/L)^2,  b1 = sigma sqrt(3 L/V) (V/L)\n"
#define DRYDEN_REALISED_U(G)                                                             \
  "Realised with ug as the state, dug/dt = (K w - ug) / tau, so ugdot is\n"              \
  "the exact rate, with a direct term in w."
#define DRYDEN_REALISED_VW(G)                                                            \
  "Two states in controllable canonical form (dx1 = x2,\n"                               \
  "dx2 = w - a0 x1 - a1 x2, " G " = b0 x1 + b1 x2); " G "dot = b0 x2 + b1 dx2\n"         \
  "is the exact rate, with a direct term in w."

#endif
