/*
 * Eulerdot: time derivatives of the Euler angles (FDC's Eulerdot, one of the
 * 12 ODEs):
 *
 *   psidot   = (q sin phi + r cos phi) / cos theta
 *   thetadot = q cos phi - r sin phi
 *   phidot   = p + psidot sin theta
 *
 * The sines and cosines come from yhlp, which Hlpfcn works out once per
 * evaluation for all the blocks, not from the angles in x. Singular at
 * theta = +-90 deg (the Euler-angle gimbal lock); the Beaver's flight
 * envelope stays well away from it.
 *
 * Ports
 *   input  x         12  V alpha beta p q r psi theta phi xe ye H   state
 *                        (uses p q r [rad/s])
 *   input  yhlp      11  cosa sina cosb sinb tanb sinpsi cospsi sintheta costheta
 *                        sinphi cosphi   from Hlpfcn (uses sintheta costheta sinphi
 *                        cosphi) [-]
 *   output Eulerdot   3  psidot thetadot phidot   [rad/s]
 *
 * No parameters.
 */
#include "fdc/block.h"
#include "signals.h"
#include "yhlp.h"

enum { IN_X, IN_YHLP };

static const fdc_port_spec inputs[] = {
    [IN_X] = {.name = "x",
              .width = X_WIDTH,
              .elements = X_ELEMENTS,
              .direct = 1,
              .doc = "aircraft state (uses p, q, r)"},
    [IN_YHLP] =
        {.name = "yhlp",
         .width = YHLP_WIDTH,
         .elements = YHLP_ELEMENTS,
         .direct = 1,
         .doc =
             "sines and cosines from Hlpfcn (uses sintheta, costheta, sinphi, cosphi)"},
};

enum { OUT_EULERDOT };

static const fdc_port_spec outputs[] = {
    [OUT_EULERDOT] = {.name = "Eulerdot",
                      .width = 3,
                      .elements = "psidot thetadot phidot",
                      .doc = "rates of the Euler angles"},
};

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double *x = b->u[IN_X], *h = b->u[IN_YHLP];
  double p = x[X_P], q = x[X_Q], r = x[X_R];
  double cphi = h[YHLP_COSPHI], sphi = h[YHLP_SINPHI];
  double psidot = (q * sphi + r * cphi) / h[YHLP_COSTHETA];
  double *y = b->y[OUT_EULERDOT];
  y[0] = psidot;
  y[1] = q * cphi - r * sphi;
  y[2] = p + psidot * h[YHLP_SINTHETA];
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Eulerdot = {
    .name = "Eulerdot",
    .summary = "rates of the Euler angles psi, theta, phi",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .output = output,
};
