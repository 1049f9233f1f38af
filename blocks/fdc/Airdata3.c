/*
 * Airdata3: total temperature and Reynolds numbers.
 *
 *   Tt = T (1 + (gamma-1)/2 M^2)     (= T (1 + 0.2 M^2) for gamma = 1.4)
 *   Re = rho V / mu                  Reynolds number per metre
 *   Rc = rho V cbar / mu             Reynolds number on the mean chord
 *
 * Ports
 *   input  yatm  5   rho ps T mu g                               (uses rho, T, mu)
 *   input  yad1  3   a M qdyn                                    (uses M)
 *   input  x     12  V alpha beta p q r psi theta phi xe ye H    (uses V [m/s])
 *   output yad3  3   Tt [K], Re [1/m], Rc [-]
 *
 * Parameters
 *   GM1    vector of 10, required: cbar b S Ix Iy Iz Jxy Jxz Jyz m
 *          (m, m, m^2, kg m^2 x 6, kg); only cbar (> 0) is used here
 *   gamma  1.4   ratio of specific heats of air, > 1   [-]
 */
#include <stddef.h>

#include "fdc/block.h"
#include "gm1.h"
#include "isa.h"
#include "param.h"
#include "signals.h"

enum { P_GM1, P_GAMMA };
enum { IN_YATM, IN_YAD1, IN_X };

static const fdc_port_spec inputs[] = {
    [IN_YATM] = {.name = "yatm",
                 .width = YATM_WIDTH,
                 .elements = YATM_ELEMENTS,
                 .direct = 1,
                 .doc = "atmosphere (uses rho, T and mu)"},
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

enum { OUT_YAD3 };

static const fdc_port_spec outputs[] = {
    [OUT_YAD3] = {.name = "yad3",
                  .width = 3,
                  .elements = "Tt Re Rc",
                  .doc = "total temperature, Reynolds number per metre and on the chord"},
};

static const fdc_param_spec params[] = {
    [P_GM1] = GM1_PARAM_SPEC,
    [P_GAMMA] = ISA_GAMMA_PARAM_SPEC,
};

static int setup(fdc_block *b) {
  if (gm1_require_positive(b, P_GM1, GM1_CBAR) != 0) return -1;
  return param_require_above(b, P_GAMMA, 1);
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double *atm = b->u[IN_YATM];
  const double M = b->u[IN_YAD1][YAD1_M];
  const double V = b->u[IN_X][X_V];
  const double re = atm[YATM_RHO] * V / atm[YATM_MU];
  double *y = b->y[OUT_YAD3];
  y[0] = atm[YATM_T] * (1 + 0.5 * (b->p[P_GAMMA].v[0] - 1) * M * M);
  y[1] = re;
  y[2] = re * b->p[P_GM1].v[GM1_CBAR];
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Airdata3 = {
    .name = "Airdata3",
    .summary = "air data: total temperature, Reynolds numbers",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
};
