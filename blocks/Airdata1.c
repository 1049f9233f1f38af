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
    {"yatm", YATM_WIDTH, YATM_ELEMENTS, 1, "atmosphere (uses rho and T)"},
    {"x", X_WIDTH, X_ELEMENTS, 1, "aircraft state (uses V)"},
};

static const fdc_port_spec outputs[] = {
    {"yad1", YAD1_WIDTH, YAD1_ELEMENTS, 0,
     "speed of sound, Mach number, dynamic pressure"},
};

static const fdc_param_spec params[] = {
    ISA_GAMMA_PARAM_SPEC,
    ISA_R_PARAM_SPEC,
};

static int setup(fdc_block *b) {
  if (param_require_above(b, P_GAMMA, 1) != 0) return -1;
  return param_require_above(b, P_R, 0);
}

static void output(fdc_block *b, double t) {
  (void)t;
  const double *atm = b->u[IN_YATM];
  const double V = b->u[IN_X][X_V];
  const double a = sqrt(b->p[P_GAMMA].v[0] * b->p[P_R].v[0] * atm[YATM_T]);
  double *y = b->y[0];
  y[YAD1_A] = a;
  y[YAD1_M] = V / a;
  y[YAD1_QDYN] = 0.5 * atm[YATM_RHO] * V * V;
}

const fdc_block_type fdc_block_Airdata1 = {
    .name = "Airdata1",
    .summary = "air data: speed of sound, Mach number, dynamic pressure",
    .inputs = inputs,
    .ninputs = 2,
    .outputs = outputs,
    .noutputs = 1,
    .params = params,
    .nparams = 2,
    .setup = setup,
    .output = output,
};
