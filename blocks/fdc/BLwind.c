/*
 * BLwind: wind in the atmospheric boundary layer (FDC's BLwind), a wind
 * field for BodyWind. FDC's profile of the wind speed with height:
 *
 *   Vw(H) = (H^0.2545 - 0.4097) / 1.3470   for 0 <= H <= 300 m
 *   Vw(H) = 2.8658 m/s                       above 300 m
 *
 * (about 1.03 m/s at 10 m, continuous at 300 m), blowing along psi_w,
 * gamma_w as in Cwind: W_E = Vw(H) [-cos gamma_w cos psi_w, -cos gamma_w
 * sin psi_w, -sin gamma_w]. Unlike FDC, the field gives its change with
 * height, dW_E/dH = Vw'(H) [...], Vw'(H) = 0.2545 H^-0.7455 / 1.3470 below
 * 300 m, so that BodyWind makes the shear of a climb or descent felt.
 * FDC's formula turns negative below H = 0.4097^(1/0.2545) = 0.030 m; the
 * speed is held at 0 there (and below the ground).
 *
 * Ports
 *   input  x     12  V alpha beta p q r psi theta phi xe ye H (uses H [m])
 *   output wind   3  wx wy wz, the wind in Earth axes [m/s]
 *   output grad  12  its derivatives (only those w.r.t. H are nonzero)
 *
 * Parameters
 *   psi_w    direction the wind comes from (default pi: blowing North)  [rad]
 *   gamma_w  vertical angle, > 0 up (default 0)                          [rad]
 */
#include "signals.h"
#include "windfield.h"

enum { IN_X };
enum { OUT_WIND, OUT_GRAD };
enum { P_PSI, P_GAMMA };

#define BL_TOP      300.0  /* m */
#define BL_EXPONENT 0.2545 /* FDC's fit */
#define BL_OFFSET   0.4097
#define BL_DIVISOR  1.3470
#define BL_ABOVE    2.8658 /* m/s */

static const fdc_port_spec inputs[] = {
    [IN_X] = WIND_X_INPUT_SPEC("aircraft state (uses H)"),
};

static const fdc_port_spec outputs[] = {
    [OUT_WIND] = WIND_OUTPUT_SPEC,
    [OUT_GRAD] = GRAD_OUTPUT_SPEC,
};

static const fdc_param_spec params[] = {
    [P_PSI] = {.name = "psi_w",
               .kind = FDC_NUMBER,
               .rows = 1,
               .cols = 1,
               .default_value = "3.141592653589793",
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

/* FDC's profile and its slope at H. */
static void profile(double H, double *Vw, double *dVw) {
  if (H > BL_TOP) {
    *Vw = BL_ABOVE, *dVw = 0.0;
    return;
  }
  double v = H > 0.0 ? (pow(H, BL_EXPONENT) - BL_OFFSET) / BL_DIVISOR : 0.0;
  if (!(v > 0.0)) {
    *Vw = 0.0, *dVw = 0.0;
    return;
  }
  *Vw = v;
  *dVw = BL_EXPONENT * pow(H, BL_EXPONENT - 1.0) / BL_DIVISOR;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  double d[3], Vw, dVw;
  wind_direction(b->p[P_PSI].v[0], b->p[P_GAMMA].v[0], d);
  profile(b->u[IN_X][X_H], &Vw, &dVw);
  double *w = b->y[OUT_WIND], *g = b->y[OUT_GRAD];
  grad_zero(g);
  for (int i = 0; i < 3; i++) {
    w[i] = Vw * d[i];
    g[GRAD_H + i] = dVw * d[i];
  }
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_BLwind = {
    .name = "BLwind",
    .summary = "wind in the boundary layer, FDC's profile with height (FDC's BLwind)",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .output = output,
};
