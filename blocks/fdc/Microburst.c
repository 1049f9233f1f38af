/*
 * Microburst: the analytic downburst of Oseguera and Bowles (NASA
 * TM-100632, 1988), an axisymmetric stagnation-point flow over the ground
 * with a boundary layer, as a wind field for BodyWind.
 *
 * At radius r from the centre (xc, yc) and height H above the ground:
 *   outflow   u_r = (lambda R^2 / (2 r)) (1 - e^{-(r/R)^2}) (e^{-H/zs} - e^{-H/eps})
 *   downflow  w_d = lambda (eps (e^{-H/eps} - 1) - zs (e^{-H/zs} - 1)) e^{-(r/R)^2}
 * (w_d > 0 downward: the Earth-axis z component). The flow satisfies mass
 * continuity, (1/r) d(r u_r)/dr - dw_d/dH = 0, everywhere, and is smooth:
 * at the centre u_r/r -> lambda/2 (e^{-H/zs} - e^{-H/eps}). The field gives
 * all nine partial derivatives in closed form. R is the radius of the
 * downdraft column, zs the height of the outflow out of the boundary
 * layer, eps the depth of the boundary layer, lambda a scale factor: the
 * strongest outflow, 0.3191 lambda R (e^{-Hm/zs} - e^{-Hm/eps}) at
 * r = 1.1209 R and Hm = zs eps ln(zs/eps) / (zs - eps), and the downflow
 * at the centre tends to lambda (zs - eps) high above the ground.
 *
 * Ports
 *   input  x     12  V alpha beta p q r psi theta phi xe ye H (uses xe, ye, H [m])
 *   output wind   3  wx wy wz, the wind in Earth axes [m/s]
 *   output grad  12  its derivatives w.r.t. xe, ye, H (and t: zero)
 *
 * Parameters
 *   centre  xc yc, the downburst's centre (default 0 0)       [m]
 *   R       downdraft radius, > 0 (default 1000)              [m]
 *   zstar   outflow height zs, > eps (default 600)            [m]
 *   eps     boundary-layer depth, > 0 (default 30)            [m]
 *   lambda  scale factor, >= 0 (default 0.02)                 [1/s]
 */
#include "param.h"
#include "signals.h"
#include "windfield.h"

enum { IN_X };
enum { OUT_WIND, OUT_GRAD };
enum { P_CENTRE, P_R, P_ZSTAR, P_EPS, P_LAMBDA };

static const fdc_port_spec inputs[] = {
    [IN_X] = WIND_X_INPUT_SPEC("aircraft state (uses xe, ye, H)"),
};

static const fdc_port_spec outputs[] = {
    [OUT_WIND] = WIND_OUTPUT_SPEC,
    [OUT_GRAD] = GRAD_OUTPUT_SPEC,
};

static const fdc_param_spec params[] = {
    [P_CENTRE] = {.name = "centre",
                  .kind = FDC_NUMBER,
                  .rows = 1,
                  .cols = 2,
                  .default_value = "0 0",
                  .unit = "m",
                  .doc = "xc yc"},
    [P_R] = {.name = "R",
             .kind = FDC_NUMBER,
             .rows = 1,
             .cols = 1,
             .default_value = "1000",
             .unit = "m",
             .doc = "downdraft radius"},
    [P_ZSTAR] = {.name = "zstar",
                 .kind = FDC_NUMBER,
                 .rows = 1,
                 .cols = 1,
                 .default_value = "600",
                 .unit = "m",
                 .doc = "outflow height"},
    [P_EPS] = {.name = "eps",
               .kind = FDC_NUMBER,
               .rows = 1,
               .cols = 1,
               .default_value = "30",
               .unit = "m",
               .doc = "boundary-layer depth"},
    [P_LAMBDA] = {.name = "lambda",
                  .kind = FDC_NUMBER,
                  .rows = 1,
                  .cols = 1,
                  .default_value = "0.02",
                  .unit = "1/s",
                  .doc = "scale factor"},
};

static int setup(fdc_block *b) {
  if (param_require_above(b, P_R, 0.0) || param_require_above(b, P_EPS, 0.0) ||
      param_require_above(b, P_ZSTAR, b->p[P_EPS].v[0]) ||
      param_require_nonnegative(b, P_LAMBDA))
    return -1;
  return 0;
}

/* phi(s) = (1 - e^{-s})/s and its derivative, by series near s = 0. */
static void radial_shape(double s, double *phi, double *dphi) {
  if (s < 1e-4) {
    *phi = 1.0 - s / 2.0 + s * s / 6.0;
    *dphi = -0.5 + s / 3.0 - s * s / 8.0;
    return;
  }
  double e = exp(-s);
  *phi = -expm1(-s) / s;
  *dphi = (e * (1.0 + s) - 1.0) / (s * s);
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double *xs = b->u[IN_X], *c = b->p[P_CENTRE].v;
  const double R = b->p[P_R].v[0], zs = b->p[P_ZSTAR].v[0], eps = b->p[P_EPS].v[0],
               lam = b->p[P_LAMBDA].v[0];
  double dx = xs[X_XE] - c[0], dy = xs[X_YE] - c[1], H = fmax(xs[X_H], 0.0);
  double s = (dx * dx + dy * dy) / (R * R), es = exp(-s), phi, dphi;
  radial_shape(s, &phi, &dphi);
  double ez = exp(-H / zs), ee = exp(-H / eps);
  double f = ez - ee;                            /* outflow shape with height */
  double df = -ez / zs + ee / eps;               /* its slope */
  double h = eps * (ee - 1.0) - zs * (ez - 1.0); /* downflow shape, dh/dH = f */
  /* u_r / r = (lambda/2) phi(s) f: wx = that dx, wy = that dy */
  double k = 0.5 * lam * f, ds_dx = 2.0 * dx / (R * R), ds_dy = 2.0 * dy / (R * R);
  double *w = b->y[OUT_WIND], *g = b->y[OUT_GRAD];
  w[0] = k * phi * dx;
  w[1] = k * phi * dy;
  w[2] = lam * h * es;
  g[GRAD_XE + 0] = k * (phi + dx * dphi * ds_dx);
  g[GRAD_XE + 1] = k * dy * dphi * ds_dx;
  g[GRAD_XE + 2] = -lam * h * es * ds_dx;
  g[GRAD_YE + 0] = k * dx * dphi * ds_dy;
  g[GRAD_YE + 1] = k * (phi + dy * dphi * ds_dy);
  g[GRAD_YE + 2] = -lam * h * es * ds_dy;
  /* below the ground the field is held at its ground value */
  double above = xs[X_H] > 0.0 ? 1.0 : 0.0;
  g[GRAD_H + 0] = above * 0.5 * lam * df * phi * dx;
  g[GRAD_H + 1] = above * 0.5 * lam * df * phi * dy;
  g[GRAD_H + 2] = above * lam * f * es;
  g[GRAD_T + 0] = g[GRAD_T + 1] = g[GRAD_T + 2] = 0.0;
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Microburst = {
    .name = "Microburst",
    .summary = "Oseguera-Bowles analytic downburst (NASA TM-100632), a wind field",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
};
