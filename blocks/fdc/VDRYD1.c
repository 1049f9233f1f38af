/*
 * VDRYD1: Dryden filter for the lateral gust vg, constant airspeed (FDC's
 * VDRYD1; MIL-F-8785C's Dryden form).
 *
 *   H_vg(s) = (b1 s + b0) / (s^2 + a1 s + a0)
 *   a0 = (V/L)^2,  a1 = 2 V/L,
 *   b0 = sigma sqrt(L/V) (V/L)^2,  b1 = sigma sqrt(3 L/V) (V/L)
 *
 * Driven by white noise of unit two-sided power spectral density (a
 * WhiteNoise with PSD 1); the variance of vg is then sigma^2. Two states
 * in controllable canonical form (dx1 = x2, dx2 = w - a0 x1 - a1 x2,
 * vg = b0 x1 + b1 x2); vgdot = b0 x2 + b1 dx2 is the exact rate, with a
 * direct term in w. The gust acts along the body y-axis; MIL-F-8785C's
 * scale length and intensity come from MIL8785C.
 *
 * Ports
 *   input  w      1  unit white noise [-]
 *   output vg     1  lateral gust velocity [m/s]
 *   output vgdot  1  its time derivative [m/s^2]
 *
 * Parameters
 *   V      airspeed the filter is made for, > 0 (default 45)   [m/s]
 *   L      scale length L_v, > 0 (default 300)                 [m]
 *   sigma  RMS intensity sigma_v, >= 0 (default 1)             [m/s]
 */
#include "dryden.h"

enum { IN_W = DRYDEN_IN_W };
enum { OUT_G = DRYDEN_OUT_G, OUT_GDOT = DRYDEN_OUT_GDOT };
enum { P_V, P_L, P_SIGMA };

static const fdc_port_spec inputs[] = {
    [IN_W] = DRYDEN_W_INPUT,
};

static const fdc_port_spec outputs[] = {
    [OUT_G] = {.name = "vg", .width = 1, .doc = "lateral gust velocity"},
    [OUT_GDOT] = {.name = "vgdot", .width = 1, .doc = "its time derivative"},
};

static const fdc_param_spec params[] = {
    [P_V] = DRYDEN_V_PARAM,
    [P_L] = DRYDEN_L_PARAM("L_v"),
    [P_SIGMA] = DRYDEN_SIGMA_PARAM("sigma_v"),
};

const fdc_block_type fdc_block_VDRYD1 = {
    .name = "VDRYD1",
    .summary = "Dryden lateral gust filter, constant airspeed (FDC's VDRYD1)",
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
