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

enum { IN_W = DRYDEN_IN_W };
enum { OUT_G = DRYDEN_OUT_G, OUT_GDOT = DRYDEN_OUT_GDOT };
enum { P_V, P_L, P_SIGMA };

static const fdc_port_spec inputs[] = {
    [IN_W] = DRYDEN_W_INPUT,
};

static const fdc_port_spec outputs[] = {
    [OUT_G] = {.name = "ug", .width = 1, .doc = "longitudinal gust velocity"},
    [OUT_GDOT] = {.name = "ugdot", .width = 1, .doc = "its time derivative"},
};

static const fdc_param_spec params[] = {
    [P_V] = DRYDEN_V_PARAM,
    [P_L] = DRYDEN_L_PARAM("L_u"),
    [P_SIGMA] = DRYDEN_SIGMA_PARAM("sigma_u"),
};

const fdc_block_type fdc_block_UDRYD1 = {
    .name = "UDRYD1",
    .summary = "Dryden longitudinal gust filter, constant airspeed (FDC's UDRYD1)",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .nstates = DRYDEN_U_STATES,
    .setup = dryden_setup,
    .init = dryden_zero_init,
    .output = dryden_u_output,
    .derivative = dryden_u_derivative,
};
