/*
 * Airdata1: speed of sound, Mach number and dynamic pressure.
 *
 *   a    = sqrt(gamma R T)
 *   M    = V / a
 *   qdyn = 0.5 rho V^2
 *
 * Ports
 *   input  yatm  5   rho ps T mu g                               (uses rho, T)
 *   input  x     12  V alpha beta p q r psi theta phi xe ye H    (uses V [m/s])
 *   output yad1  3   a [m/s], M [-], qdyn [Pa]
 *
 * Parameters
 *   gamma  1.4      ratio of specific heats of air, > 1   [-]
 *   R      287.053  gas constant of air, > 0              [J/(kg K)]
 */
#include <math.h>

#include "fdc/block.h"
#include "isa.h"
#include "param.h"
#include "signals.h"

enum { P_GAMMA, P_R };
enum { IN_YATM, IN_X };

static const fdc_port_spec inputs[] = {
    [IN_YATM] = {.name = "yatm",
                 .width = YATM_WIDTH,
                 .elements = YATM_ELEMENTS,
                 .direct = 1,
                 .doc = "atmosphere (uses rho and T)"},
    [IN_X] = {.name = "x",
              .width = X_WIDTH,
              .elements = X_ELEMENTS,
              .direct = 1,
              .doc = "aircraft state (uses V)"},
};

enum { OUT_YAD1 };

static const fdc_port_spec outputs[] = {
    [OUT_YAD1] = {.name = "yad1",
                  .width = YAD1_WIDTH,
                  .elements = YAD1_ELEMENTS,
                  .doc = "speed of sound, Mach number, dynamic pressure"},
};

static const fdc_param_spec params[] = {
    [P_GAMMA] = ISA_GAMMA_PARAM_SPEC,
    [P_R] = ISA_R_PARAM_SPEC,
};

static int setup(fdc_block *b) {
  if (param_require_above(b, P_GAMMA, 1) != 0) return -1;
  return param_require_above(b, P_R, 0);
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double *atm = b->u[IN_YATM];
  const double V = b->u[IN_X][X_V];
  const double a = sqrt(b->p[P_GAMMA].v[0] * b->p[P_R].v[0] * atm[YATM_T]);
  double *y = b->y[OUT_YAD1];
  y[YAD1_A] = a;
  y[YAD1_M] = V / a;
  y[YAD1_QDYN] = 0.5 * atm[YATM_RHO] * V * V;
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Airdata1 = {
    .name = "Airdata1",
    .summary = "air data: speed of sound, Mach number, dynamic pressure",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
};
