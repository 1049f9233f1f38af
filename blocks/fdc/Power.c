/*
 * Power: engine power and dimensionless pressure increase across the
 * propeller (FDC's Beaver engine model, coefficients as parameters).
 *
 *   P   = c1 (c2 + (c3 (pz + c4)(n + c5) + (c6 + c7 n)(1 - rho/rho0)))   [kW]
 *   dpt = C1 + C2 P / (0.5 rho V^3)
 * with Pcoef = [c1 .. c7] and dptcoef = [C1 C2].
 *
 * P is in kW, as in FDC: the fitted coefficients (c1 = 0.7355 converts
 * metric horsepower to kW) and C2 belong to that unit, so P in W would make
 * dpt wrong by a factor of 1000. (FDC's help page labels P in Nm/s; only kW
 * fits its numbers.)
 *
 * Ports
 *   input  yatm   5  rho ps T mu g                               (uses rho)
 *   input  x     12  V alpha beta p q r psi theta phi xe ye H    (uses V [m/s];
 *                    V must be nonzero)
 *   input  uprop  2  n [RPM], pz [inches Hg]   engine speed, manifold pressure
 *   output ypow   2  dpt [-], P [kW]
 *
 * Parameters
 *   Pcoef    vector of 7, required: c1 .. c7 (Beaver: 0.7355 -326.5 0.00412
 *            7.4 2010 408 -0.0965)
 *   dptcoef  vector of 2, required: C1 C2 (Beaver: 0.08696 191.18)
 *   rho0     1.225   sea-level air density, > 0   [kg/m^3]
 */
#include <stddef.h>

#include "fdc/block.h"
#include "isa.h"
#include "param.h"
#include "signals.h"

enum { P_PCOEF, P_DPTCOEF, P_RHO0 };
enum { IN_YATM, IN_X, IN_UPROP };
enum { U_N, U_PZ };

static const fdc_port_spec inputs[] = {
    [IN_YATM] = {.name = "yatm",
                 .width = YATM_WIDTH,
                 .elements = YATM_ELEMENTS,
                 .direct = 1,
                 .doc = "atmosphere (uses rho)"},
    [IN_X] = {.name = "x",
              .width = X_WIDTH,
              .elements = X_ELEMENTS,
              .direct = 1,
              .doc = "aircraft state (uses V)"},
    [IN_UPROP] = {.name = "uprop",
                  .width = 2,
                  .elements = "n pz",
                  .direct = 1,
                  .doc = "engine speed [RPM] and manifold pressure [inches Hg]"},
};

enum { OUT_YPOW };

static const fdc_port_spec outputs[] = {
    [OUT_YPOW] =
        {.name = "ypow",
         .width = 2,
         .elements = "dpt P",
         .doc =
             "dimensionless pressure increase across the propeller, engine power [kW]"},
};

static const fdc_param_spec params[] = {
    [P_PCOEF] = {.name = "Pcoef",
                 .kind = FDC_NUMBER,
                 .rows = 1,
                 .cols = 7,
                 .unit = "",
                 .doc = "engine power fit c1 .. c7 (P in kW)"},
    [P_DPTCOEF] = {.name = "dptcoef",
                   .kind = FDC_NUMBER,
                   .rows = 1,
                   .cols = 2,
                   .unit = "",
                   .doc = "C1 C2 of dpt = C1 + C2 P / (0.5 rho V^3)"},
    [P_RHO0] = ISA_RHO0_PARAM_SPEC,
};

static int setup(fdc_block *b) { return param_require_above(b, P_RHO0, 0); }

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double *c = b->p[P_PCOEF].v;
  const double *d = b->p[P_DPTCOEF].v;
  const double rho = b->u[IN_YATM][YATM_RHO];
  const double V = b->u[IN_X][X_V];
  const double n = b->u[IN_UPROP][U_N], pz = b->u[IN_UPROP][U_PZ];
  const double P = c[0] * (c[1] + (c[2] * (pz + c[3]) * (n + c[4]) +
                                   (c[5] + c[6] * n) * (1 - rho / b->p[P_RHO0].v[0])));
  b->y[OUT_YPOW][0] = d[0] + d[1] * P / (0.5 * rho * V * V * V);
  b->y[OUT_YPOW][1] = P;
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Power = {
    .name = "Power",
    .summary = "engine power P [kW] and propeller pressure increase dpt",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
};
