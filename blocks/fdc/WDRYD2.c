/*
 * WDRYD2: Dryden filter for the vertical gust wg, airspeed as an input (FDC's
 * WDRYD2; MIL-F-8785C's Dryden form).
 *
 *   H_wg(s) = (b1 s + b0) / (s^2 + a1 s + a0)
 *   a0 = (V/L)^2,  a1 = 2 V/L,
 *   b0 = sigma sqrt(L/V) (V/L)^2,  b1 = sigma sqrt(3 L/V) (V/L)
 *
 * Driven by white noise of unit two-sided power spectral density (a
 * WhiteNoise with PSD 1); the variance of wg is then sigma^2 at constant V.
 * Two states in controllable canonical form (dx1 = x2, dx2 = w - a0 x1 - a1 x2,
 * wg = b0 x1 + b1 x2); wgdot = b0 x2 + b1 dx2 is the exact rate, with a
 * direct term in w. The gust acts along the body z-axis; MIL-F-8785C's
 * scale length and intensity come from MIL8785C. V is read at each
 * instant; wgdot is the rate at the present V (the change of the
 * coefficients with V is left out, as in FDC); V < 0 is taken as 0.
 *
 * Ports
 *   input  w      1  unit white noise [-]
 *   input  V      1  airspeed [m/s]
 *   output wg     1  vertical gust velocity [m/s]
 *   output wgdot  1  its time derivative [m/s^2]
 *
 * Parameters
 *   L      scale length L_w, > 0 (default 300)       [m]
 *   sigma  RMS intensity sigma_w, >= 0 (default 1)   [m/s]
 */
#include "dryden.h"

enum { IN_W = DRYDEN_IN_W, IN_V = DRYDEN_IN_V };
enum { OUT_G = DRYDEN_OUT_G, OUT_GDOT = DRYDEN_OUT_GDOT };
enum { P_L, P_SIGMA };

static const fdc_port_spec inputs[] = {
    [IN_W] = DRYDEN_W_INPUT,
    [IN_V] = DRYDEN_V_INPUT,
};

static const fdc_port_spec outputs[] = {
    [OUT_G] = {.name = "wg", .width = 1, .doc = "vertical gust velocity"},
    [OUT_GDOT] = {.name = "wgdot", .width = 1, .doc = "its time derivative"},
};

static const fdc_param_spec params[] = {
    [P_L] = DRYDEN_L_PARAM("L_w"),
    [P_SIGMA] = DRYDEN_SIGMA_PARAM("sigma_w"),
};

const fdc_block_type fdc_block_WDRYD2 = {
    .name = "WDRYD2",
    .summary = "Dryden vertical gust filter, airspeed as input (FDC's WDRYD2)",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .nstates = DRYDEN_VW_STATES,
    .setup = dryden_setup,
    .init = dryden_zero_init,
    .output = dryden_vw_output,
    .derivative = dryden_vw_derivative,
};
