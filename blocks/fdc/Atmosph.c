/*
 * Atmosph: the ISA troposphere at the aircraft's altitude.
 *
 *   T   = T0 + lambda H
 *   g   = g0 (Rearth / (Rearth + H))^2
 *   ps  = p0 (T / T0)^(-g / (lambda R))      (the local g, as FDC does)
 *   rho = ps / (R T)
 *   mu  = beta_s T^1.5 / (T + S)             (Sutherland's law; T^1.5 is
 *                                             worked out as T sqrt(T))
 *
 * Ports
 *   input  x     12  V alpha beta p q r psi theta phi xe ye H   (uses H [m])
 *   output yatm   5  rho [kg/m^3], ps [Pa], T [K], mu [kg/(m s)], g [m/s^2]
 *
 * Parameters (ISA and Earth, with ISA defaults)
 *   T0      288.15     sea-level temperature                    [K]
 *   lambda  -0.0065    temperature gradient, nonzero            [K/m]
 *   p0      101325     sea-level pressure                       [Pa]
 *   R       287.053    gas constant of air                      [J/(kg K)]
 *   g0      9.80665    gravity at sea level                     [m/s^2]
 *   Rearth  6371020    Earth radius                             [m]
 *   beta_s  1.458e-6   Sutherland constant                      [kg/(m s K^0.5)]
 *   S       110.4      Sutherland temperature                   [K]
 *
 * The troposphere formulas hold up to H = 11000 m; above that the block
 * goes on with the same formulas (it has no stratosphere). The local g in
 * the pressure exponent makes ps differ slightly from the ISA table (which
 * uses g0) away from sea level; at H = 0 both agree (rho = 1.225 kg/m^3).
 */
#include <math.h>
#include <stddef.h>

#include "fdc/block.h"
#include "isa.h"
#include "param.h"
#include "signals.h"

enum { P_T0, P_LAMBDA, P_P0, P_R, P_G0, P_REARTH, P_BETA_S, P_S };

enum { IN_X };

static const fdc_port_spec inputs[] = {
    [IN_X] = {.name = "x",
              .width = X_WIDTH,
              .elements = X_ELEMENTS,
              .direct = 1,
              .doc = "aircraft state (uses H)"},
};

enum { OUT_YATM };

static const fdc_port_spec outputs[] = {
    [OUT_YATM] =
        {.name = "yatm",
         .width = YATM_WIDTH,
         .elements = YATM_ELEMENTS,
         .doc = "air density, static pressure, temperature, dynamic viscosity, gravity"},
};

static const fdc_param_spec params[] = {
    [P_T0] = {.name = "T0",
              .kind = FDC_NUMBER,
              .rows = 1,
              .cols = 1,
              .default_value = "288.15",
              .unit = "K",
              .doc = "sea-level temperature"},
    [P_LAMBDA] = {.name = "lambda",
                  .kind = FDC_NUMBER,
                  .rows = 1,
                  .cols = 1,
                  .default_value = "-0.0065",
                  .unit = "K/m",
                  .doc = "temperature gradient"},
    [P_P0] = ISA_P0_PARAM_SPEC,
    [P_R] = ISA_R_PARAM_SPEC,
    [P_G0] = ISA_G0_PARAM_SPEC("gravity at sea level"),
    [P_REARTH] = {.name = "Rearth",
                  .kind = FDC_NUMBER,
                  .rows = 1,
                  .cols = 1,
                  .default_value = "6371020",
                  .unit = "m",
                  .doc = "Earth radius"},
    [P_BETA_S] = {.name = "beta_s",
                  .kind = FDC_NUMBER,
                  .rows = 1,
                  .cols = 1,
                  .default_value = "1.458e-6",
                  .unit = "kg/(m s K^0.5)",
                  .doc = "Sutherland constant"},
    [P_S] = {.name = "S",
             .kind = FDC_NUMBER,
             .rows = 1,
             .cols = 1,
             .default_value = "110.4",
             .unit = "K",
             .doc = "Sutherland temperature"},
};

static double par(const fdc_block *b, int k) { return b->p[k].v[0]; }

static int setup(fdc_block *b) {
  static const int positive[] = {P_T0, P_P0, P_R, P_G0, P_REARTH, P_BETA_S};
  for (int i = 0; i < (int)(sizeof positive / sizeof positive[0]); i++)
    if (param_require_above(b, positive[i], 0) != 0) return -1;
  if (par(b, P_LAMBDA) == 0)
    return fdc_block_fail(b, "parameter 'lambda' must be nonzero: the troposphere "
                             "pressure formula divides by it");
  if (!(par(b, P_S) >= 0))
    return fdc_block_fail(b, "parameter 'S' must not be negative, got %g", par(b, P_S));
  return 0;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double H = b->u[IN_X][X_H];
  const double T0 = par(b, P_T0), lambda = par(b, P_LAMBDA), R = par(b, P_R);
  const double Re = par(b, P_REARTH);
  double *y = b->y[OUT_YATM];
  const double T = T0 + lambda * H;
  /* Outside the formulas' domain (far above the troposphere, or below
     the Earth's centre) the powers below are not numbers. */
  if (!(T > 0))
    return fdc_block_retry(b, "temperature %g K at H = %g m: not positive", T, H);
  if (!(Re + H > 0)) return fdc_block_retry(b, "H = %g m is below the Earth's centre", H);
  const double ratio = Re / (Re + H);
  const double g = par(b, P_G0) * ratio * ratio;
  const double ps = par(b, P_P0) * pow(T / T0, -g / (lambda * R));
  y[YATM_RHO] = ps / (R * T);
  y[YATM_PS] = ps;
  y[YATM_T] = T;
  /* T sqrt(T), not pow(T, 1.5): equal to rounding, and several times cheaper. */
  y[YATM_MU] = par(b, P_BETA_S) * T * sqrt(T) / (T + par(b, P_S));
  y[YATM_G] = g;
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Atmosph = {
    .name = "Atmosph",
    .summary = "ISA troposphere: rho, ps, T, mu and g at altitude H",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
};
