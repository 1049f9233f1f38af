/*
 * BodyWind: an Earth-axis wind field turned into the Beaver's uwind, the
 * wind along the body axes and its time derivative as the aircraft feels
 * it, so that Fwind's apparent forces are right.
 *
 *   W_b = T_bE(phi, theta, psi) W_E
 *   dW_b/dt = -omega x W_b + T_bE dW_E/dt,   omega = [p q r]
 *   dW_E/dt = dW/dxe xedot + dW/dye yedot + dW/dH Hdot + dW/dt
 *
 * The first term is the rotation of the body through the wind, the second
 * the change of the wind along the flight path, with the ground velocity
 * [xedot yedot -Hdot] = T_bE' (u_air + W_b), u_air = V [cos a cos b, sin b,
 * sin a cos b]. In a steady wind Fwind's terms then cancel: a turn in a
 * constant wind feels no force from it (FDC fed zero derivatives, leaving
 * a spurious -m omega x W_b). T_bE is the usual 3-2-1 (psi, theta, phi)
 * rotation from Earth to body axes.
 *
 * Ports
 *   input  x      12  V alpha beta p q r psi theta phi xe ye H
 *   input  wind    3  wx wy wz, Earth-axis wind (Cwind, BLwind, ...) [m/s]
 *   input  grad   12  its derivatives w.r.t. xe, ye, H, t (windfield order)
 *   output uwind   6  uw vw ww [m/s], uwdot vwdot wwdot [m/s^2]
 */
#include <math.h>

#include "fdc/block.h"
#include "signals.h"
#include "windfield.h"

enum { IN_X, IN_WIND, IN_GRAD };
enum { OUT_UWIND };

static const fdc_port_spec inputs[] = {
    [IN_X] = {.name = "x",
              .width = X_WIDTH,
              .elements = X_ELEMENTS,
              .direct = 1,
              .doc = "aircraft state"},
    [IN_WIND] = {.name = "wind",
                 .width = WIND_WIDTH,
                 .elements = WIND_ELEMENTS,
                 .direct = 1,
                 .doc = "wind in Earth axes"},
    [IN_GRAD] = {.name = "grad",
                 .width = GRAD_WIDTH,
                 .elements = GRAD_ELEMENTS,
                 .direct = 1,
                 .doc = "its derivatives w.r.t. xe, ye, H and t"},
};

static const fdc_port_spec outputs[] = {
    [OUT_UWIND] = {.name = "uwind",
                   .width = 6,
                   .elements = "uw vw ww uwdot vwdot wwdot",
                   .doc = "wind along the body axes and its time derivative"},
};

/* T_bE row by row from the Euler angles. */
static void earth_to_body(double psi, double theta, double phi, double T[3][3]) {
  double cs = cos(psi), ss = sin(psi), ct = cos(theta), st = sin(theta), cf = cos(phi),
         sf = sin(phi);
  T[0][0] = ct * cs, T[0][1] = ct * ss, T[0][2] = -st;
  T[1][0] = sf * st * cs - cf * ss, T[1][1] = sf * st * ss + cf * cs, T[1][2] = sf * ct;
  T[2][0] = cf * st * cs + sf * ss, T[2][1] = cf * st * ss - sf * cs, T[2][2] = cf * ct;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double *x = b->u[IN_X], *WE = b->u[IN_WIND], *g = b->u[IN_GRAD];
  double T[3][3];
  earth_to_body(x[X_PSI], x[X_THETA], x[X_PHI], T);
  double V = x[X_V], a = x[X_ALPHA], be = x[X_BETA];
  double air[3] = {V * cos(a) * cos(be), V * sin(be), V * sin(a) * cos(be)};
  double Wb[3], ground_b[3], ground_E[3] = {0, 0, 0};
  for (int i = 0; i < 3; i++) {
    Wb[i] = T[i][0] * WE[0] + T[i][1] * WE[1] + T[i][2] * WE[2];
    ground_b[i] = air[i] + Wb[i];
  }
  for (int j = 0; j < 3; j++)
    for (int i = 0; i < 3; i++)
      ground_E[j] += T[i][j] * ground_b[i];
  /* ground_E = [xedot, yedot, zdot], Hdot = -zdot */
  double dWE[3];
  for (int i = 0; i < 3; i++)
    dWE[i] = g[GRAD_XE + i] * ground_E[0] + g[GRAD_YE + i] * ground_E[1] -
             g[GRAD_H + i] * ground_E[2] + g[GRAD_T + i];
  double p = x[X_P], q = x[X_Q], r = x[X_R];
  double wx_b[3] = {q * Wb[2] - r * Wb[1], r * Wb[0] - p * Wb[2], p * Wb[1] - q * Wb[0]};
  double *y = b->y[OUT_UWIND];
  for (int i = 0; i < 3; i++) {
    y[i] = Wb[i];
    y[3 + i] = -wx_b[i] + T[i][0] * dWE[0] + T[i][1] * dWE[1] + T[i][2] * dWE[2];
  }
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_BodyWind = {
    .name = "BodyWind",
    .summary = "Earth-axis wind field to the body-axis uwind with its true derivatives",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .output = output,
};
