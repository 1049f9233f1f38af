/*
 * Cwind: a constant wind (FDC's Cwind), as a wind field for BodyWind.
 *
 *   W_E = Vw [-cos(gamma_w) cos(psi_w), -cos(gamma_w) sin(psi_w), -sin(gamma_w)]
 *
 * in Earth axes (x North, y East, z down). psi_w is the direction the wind
 * comes from (psi_w = 0: from the North, blowing South; pi: blowing to the
 * North); gamma_w > 0 for an upward wind. All derivatives are zero. FDC's
 * Cwind gave the body-axis components itself; here BodyWind turns any sum
 * of fields into the Beaver's uwind, with the derivatives FDC left out.
 *
 * Ports
 *   output wind   3  wx wy wz, the wind in Earth axes [m/s]
 *   output grad  12  its derivatives, all zero
 *
 * Parameters
 *   Vw       wind speed, >= 0, required           [m/s]
 *   psi_w    direction it comes from (default 0)  [rad]
 *   gamma_w  vertical angle, > 0 up (default 0)   [rad]
 */
#include "param.h"
#include "windfield.h"

enum { OUT_WIND, OUT_GRAD };
enum { P_VW, P_PSI, P_GAMMA };

static const fdc_port_spec outputs[] = {
    [OUT_WIND] = WIND_OUTPUT_SPEC,
    [OUT_GRAD] = GRAD_OUTPUT_SPEC,
};

static const fdc_param_spec params[] = {
    [P_VW] = {.name = "Vw",
              .kind = FDC_NUMBER,
              .rows = 1,
              .cols = 1,
              .unit = "m/s",
              .doc = "wind speed"},
    [P_PSI] = {.name = "psi_w",
               .kind = FDC_NUMBER,
               .rows = 1,
               .cols = 1,
               .default_value = "0",
               .unit = "rad",
               .doc = "direction the wind comes from"},
    [P_GAMMA] = {.name = "gamma_w",
                 .kind = FDC_NUMBER,
                 .rows = 1,
                 .cols = 1,
                 .default_value = "0",
                 .unit = "rad",
                 .doc = "vertical angle, > 0 up"},
};

static int setup(fdc_block *b) { return param_require_nonnegative(b, P_VW); }

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  double d[3];
  wind_direction(b->p[P_PSI].v[0], b->p[P_GAMMA].v[0], d);
  for (int i = 0; i < 3; i++)
    b->y[OUT_WIND][i] = b->p[P_VW].v[0] * d[i];
  grad_zero(b->y[OUT_GRAD]);
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Cwind = {
    .name = "Cwind",
    .summary =
        "constant wind: speed, direction it comes from, vertical angle (FDC's Cwind)",
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
};
