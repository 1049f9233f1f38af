/*
 * UDRYD2: Dryden filter for the longitudinal gust ug, airspeed as an input
 * (FDC's UDRYD2; MIL-F-8785C's Dryden form).
 *
 *   H_ug(s) = K / (1 + tau s),   K = sigma sqrt(2 L / V),   tau = L / V
 *
 * As UDRYD1 with V read at each instant: dug/dt = sigma sqrt(2V/L) w -
 * (V/L) ug, ugdot = dug/dt. Driven by unit white noise, the variance of ug
 * is sigma^2 at constant V. V < 0 is taken as 0 (the filter stands still).
 *
 * Ports
 *   input  w      1  unit white noise [-]
 *   input  V      1  airspeed [m/s]
 *   output ug     1  longitudinal gust velocity [m/s]
 *   output ugdot  1  its time derivative [m/s^2]
 *
 * Parameters
 *   L      scale length L_u, > 0 (default 300)       [m]
 *   sigma  RMS intensity sigma_u, >= 0 (default 1)   [m/s]
 */
#include "dryden.h"

enum { IN_W, IN_V };
enum { OUT_G, OUT_GDOT };
enum { P_L, P_SIGMA };

static const fdc_port_spec inputs[] = {
    [IN_W] = {.name = "w", .width = 1, .direct = 1, .doc = "unit white noise"},
    [IN_V] = {.name = "V", .width = 1, .direct = 1, .doc = "airspeed"},
};

static const fdc_port_spec outputs[] = {
    [OUT_G] = {.name = "ug", .width = 1, .doc = "longitudinal gust velocity"},
    [OUT_GDOT] = {.name = "ugdot", .width = 1, .doc = "its time derivative"},
};

static const fdc_param_spec params[] = {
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

static int setup(fdc_block *b) { return dryden_check(b, P_L, P_SIGMA, -1); }

static void eval(fdc_block *b, double *g, double *gdot) {
  dryden_u_eval(b->u[IN_V][0], b->p[P_L].v[0], b->p[P_SIGMA].v[0], b->x, b->u[IN_W][0], g,
                gdot);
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

const fdc_block_type fdc_block_UDRYD2 = {
    .name = "UDRYD2",
    .summary = "Dryden longitudinal gust filter, airspeed as input (FDC's UDRYD2)",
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
