/*
 * WDRYD1: Dryden filter for the vertical gust wg, constant airspeed (FDC's
 * WDRYD1; MIL-F-8785C's Dryden form).
 *
 *   H_wg(s) = (b1 s + b0) / (s^2 + a1 s + a0)
 *   a0 = (V/L)^2,  a1 = 2 V/L,
 *   b0 = sigma sqrt(L/V) (V/L)^2,  b1 = sigma sqrt(3 L/V) (V/L)
 *
 * Driven by white noise of unit two-sided power spectral density (a
 * WhiteNoise with PSD 1); the variance of wg is then sigma^2. Two states
 * in controllable canonical form (dx1 = x2, dx2 = w - a0 x1 - a1 x2,
 * wg = b0 x1 + b1 x2); wgdot = b0 x2 + b1 dx2 is the exact rate, with a
 * direct term in w. The gust acts along the body z-axis; MIL-F-8785C's
 * scale length and intensity come from MIL8785C.
 *
 * Ports
 *   input  w      1  unit white noise [-]
 *   output wg     1  vertical gust velocity [m/s]
 *   output wgdot  1  its time derivative [m/s^2]
 *
 * Parameters
 *   V      airspeed the filter is made for, > 0 (default 45)   [m/s]
 *   L      scale length L_w, > 0 (default 300)                 [m]
 *   sigma  RMS intensity sigma_w, >= 0 (default 1)             [m/s]
 */
#include "dryden.h"

enum { IN_W };
enum { OUT_G, OUT_GDOT };
enum { P_V, P_L, P_SIGMA };

static const fdc_port_spec inputs[] = {
    [IN_W] = {.name = "w", .width = 1, .direct = 1, .doc = "unit white noise"},
};

static const fdc_port_spec outputs[] = {
    [OUT_G] = {.name = "wg", .width = 1, .doc = "vertical gust velocity"},
    [OUT_GDOT] = {.name = "wgdot", .width = 1, .doc = "its time derivative"},
};

static const fdc_param_spec params[] = {
    [P_V] = {.name = "V",
             .kind = FDC_NUMBER,
             .rows = 1,
             .cols = 1,
             .default_value = "45",
             .unit = "m/s",
             .doc = "airspeed"},
    [P_L] = {.name = "L",
             .kind = FDC_NUMBER,
             .rows = 1,
             .cols = 1,
             .default_value = "300",
             .unit = "m",
             .doc = "scale length L_w"},
    [P_SIGMA] = {.name = "sigma",
                 .kind = FDC_NUMBER,
                 .rows = 1,
                 .cols = 1,
                 .default_value = "1",
                 .unit = "m/s",
                 .doc = "RMS intensity sigma_w"},
};

static int setup(fdc_block *b) { return dryden_check(b, P_L, P_SIGMA, P_V); }

static void eval(fdc_block *b, double *g, double *gdot, double *dx2) {
  dryden_vw_eval(b->p[P_V].v[0], b->p[P_L].v[0], b->p[P_SIGMA].v[0], b->x, b->u[IN_W][0],
                 g, gdot, dx2);
}

static void output(fdc_block *b, double t) {
  (void)t;
  double dx2;
  eval(b, b->y[OUT_G], b->y[OUT_GDOT], &dx2);
}

static void derivative(fdc_block *b, double t) {
  (void)t;
  double g, gdot;
  eval(b, &g, &gdot, &b->dx[1]);
  b->dx[0] = b->x[1];
}

const fdc_block_type fdc_block_WDRYD1 = {
    .name = "WDRYD1",
    .summary = "Dryden vertical gust filter, constant airspeed (FDC's WDRYD1)",
    .inputs = inputs,
    .ninputs = sizeof inputs / sizeof inputs[0],
    .outputs = outputs,
    .noutputs = sizeof outputs / sizeof outputs[0],
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .nstates = DRYDEN_VW_STATES,
    .setup = setup,
    .init = dryden_zero_init,
    .output = output,
    .derivative = derivative,
};
