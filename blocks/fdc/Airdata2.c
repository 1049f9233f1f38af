/*
 * Airdata2: impact pressure, equivalent and calibrated airspeed.
 *
 *   qc = ps ((1 + (gamma-1)/2 M^2)^(gamma/(gamma-1)) - 1)
 *   Ve = V sqrt(rho / rho0)
 *   Vc = sqrt(2 gamma/(gamma-1) p0/rho0 ((1 + qc/p0)^((gamma-1)/gamma) - 1))
 * (with gamma = 1.4: qc = ps((1 + 0.2 M^2)^3.5 - 1), subsonic flow)
 *
 * Ports
 *   input  yatm  5   rho ps T mu g                               (uses rho, ps)
 *   input  yad1  3   a M qdyn                                    (uses M)
 *   input  x     12  V alpha beta p q r psi theta phi xe ye H    (uses V [m/s])
 *   output yad2  3   qc [Pa], Ve [m/s], Vc [m/s]
 *
 * Parameters
 *   p0     101325  sea-level pressure, > 0              [Pa]
 *   rho0   1.225   sea-level air density, > 0           [kg/m^3]
 *   gamma  1.4     ratio of specific heats of air, > 1  [-]
 */
#include <math.h>

#include "fdc/block.h"
#include "isa.h"
#include "param.h"
#include "signals.h"

enum { P_P0, P_RHO0, P_GAMMA };
enum { IN_YATM, IN_YAD1, IN_X };

static const fdc_port_spec inputs[] = {
    [IN_YATM] = {.name = "yatm",
                 .width = YATM_WIDTH,
                 .elements = YATM_ELEMENTS,
                 .direct = 1,
                 .doc = "atmosphere (uses rho and ps)"},
    [IN_YAD1] = {.name = "yad1",
                 .width = YAD1_WIDTH,
                 .elements = YAD1_ELEMENTS,
                 .direct = 1,
                 .doc = "air data 1 (uses M)"},
    [IN_X] = {.name = "x",
              .width = X_WIDTH,
              .elements = X_ELEMENTS,
              .direct = 1,
              .doc = "aircraft state (uses V)"},
};

enum { OUT_YAD2 };

static const fdc_port_spec outputs[] = {
    [OUT_YAD2] = {.name = "yad2",
                  .width = 3,
                  .elements = "qc Ve Vc",
                  .doc = "impact pressure, equivalent and calibrated airspeed"},
};

static const fdc_param_spec params[] = {
    [P_P0] = ISA_P0_PARAM_SPEC,
    [P_RHO0] = ISA_RHO0_PARAM_SPEC,
    [P_GAMMA] = ISA_GAMMA_PARAM_SPEC,
};

static int setup(fdc_block *b) {
  if (param_require_above(b, P_P0, 0) != 0 || param_require_above(b, P_RHO0, 0) != 0)
    return -1;
  return param_require_above(b, P_GAMMA, 1);
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double p0 = b->p[P_P0].v[0], rho0 = b->p[P_RHO0].v[0];
  const double gamma = b->p[P_GAMMA].v[0];
  const double *atm = b->u[IN_YATM];
  const double M = b->u[IN_YAD1][YAD1_M];
  const double V = b->u[IN_X][X_V];
  const double k = (gamma - 1) / gamma;
  const double qc = atm[YATM_PS] * (pow(1 + 0.5 * (gamma - 1) * M * M, 1 / k) - 1);
  double *y = b->y[OUT_YAD2];
  y[0] = qc;
  y[1] = V * sqrt(atm[YATM_RHO] / rho0);
  y[2] = sqrt(2 / k * p0 / rho0 * (pow(1 + qc / p0, k) - 1));
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Airdata2 = {
    .name = "Airdata2",
    .summary = "air data: impact pressure, equivalent and calibrated airspeed",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
};
