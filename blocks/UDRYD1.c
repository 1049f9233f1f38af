/*
 * UDRYD1: Dryden filter for the longitudinal gust ug, constant airspeed
 * (FDC's UDRYD1; MIL-F-8785C's Dryden form).
 *
 *   H_ug(s) = K / (1 + tau s),   K = sigma sqrt(2 L / V),   tau = L / V
 *
 * Driven by white noise of unit two-sided power spectral density (a
 * WhiteNoise with PSD 1); the variance of ug is then sigma^2. Realised
 * with ug as the state, dug/dt = (K w - ug) / tau, so ugdot is the exact
 * rate, with a direct term in w. The gust acts along the body x-axis;
 * MIL-F-8785C's scale length and intensity come from MIL8785C.
 *
 * Ports
 *   input  w      1  unit white noise [-]
 *   output ug     1  longitudinal gust velocity [m/s]
 *   output ugdot  1  its time derivative [m/s^2]
 *
 * Parameters
 *   V      airspeed the filter is made for, > 0 (default 45)   [m/s]
 *   L      scale length L_u, > 0 (default 300)                 [m]
 *   sigma  RMS intensity sigma_u, >= 0 (default 1)             [m/s]
 */
#include "dryden.h"

enum { IN_W };
enum { OUT_G, OUT_GDOT };
enum { P_V, P_L, P_SIGMA };

static const fdc_port_spec inputs[] = {
    [IN_W] = {.name = "w", .width = 1, .direct = 1, .doc = "unit white noise"},
};

static const fdc_port_spec outputs[] = {
    [OUT_G] = {.name = "ug", .width = 1, .doc = "longitudinal gust velocity"},
    [OUT_GDOT] = {.name = "ugdot", .width = 1, .doc = "its time derivative"},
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
             .doc = "scale length L_u"},
    [P_SIGMA] = {.name = "sigma",
                 .kind = FDC_NUMBER,
                 .rows = 1,
                 .cols = 1,
                 .default_value = "1",
                 .unit = "m/s",
                 .doc = "RMS intensity sigma_u"},
};

static int setup(fdc_block *b) { return dryden_check(b, P_L, P_SIGMA, P_V); }

static void eval(fdc_block *b, double *g, double *gdot) {
  dryden_u_eval(b->p[P_V].v[0], b->p[P_L].v[0], b->p[P_SIGMA].v[0], b->x, b->u[IN_W][0],
                g, gdot);
}

static void output(fdc_block *b, double t) {
  (void)t;
  eval(b, b->y[OUT_G], b->y[OUT_GDOT]);
}

static void derivative(fdc_block *b, double t) {
  (void)t;
  double g;
  eval(b, &g, &b->dx[0]);
}

const fdc_block_type fdc_block_UDRYD1 = {
    .name = "UDRYD1",
    .summary = "Dryden longitudinal gust filter, constant airspeed (FDC's UDRYD1)",
    .inputs = inputs,
    .ninputs = sizeof inputs / sizeof inputs[0],
    .outputs = outputs,
    .noutputs = sizeof outputs / sizeof outputs[0],
    .params = params,
    .nparams = sizeof params / sizeof params[0],
    .nstates = DRYDEN_U_STATES,
    .setup = setup,
    .init = dryden_zero_init,
    .output = output,
    .derivative = derivative,
};
