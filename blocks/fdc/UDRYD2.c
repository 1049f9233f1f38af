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

enum { IN_W = DRYDEN_IN_W, IN_V = DRYDEN_IN_V };
enum { OUT_G = DRYDEN_OUT_G, OUT_GDOT = DRYDEN_OUT_GDOT };
enum { P_L, P_SIGMA };

static const fdc_port_spec inputs[] = {
    [IN_W] = DRYDEN_W_INPUT,
    [IN_V] = DRYDEN_V_INPUT,
};

static const fdc_port_spec outputs[] = {
    [OUT_G] = {.name = "ug", .width = 1, .doc = "longitudinal gust velocity"},
    [OUT_GDOT] = {.name = "ugdot", .width = 1, .doc = "its time derivative"},
};

static const fdc_param_spec params[] = {
    [P_L] = DRYDEN_L_PARAM("L_u"),
    [P_SIGMA] = DRYDEN_SIGMA_PARAM("sigma_u"),
};

const fdc_block_type fdc_block_UDRYD2 = {
    .name = "UDRYD2",
    .summary = "Dryden longitudinal gust filter, airspeed as input (FDC's UDRYD2)",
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
