/*
 * Hlpfcn: sines, cosines and tangent of the aerodynamic and Euler angles,
 * worked out once per evaluation for the blocks that need them (Vabdot,
 * uvw, Gravity, Eulerdot, xyHdot, xdotcorr read them from yhlp).
 *
 *   yhlp = [cos alpha, sin alpha, cos beta, sin beta, tan beta,
 *           sin psi, cos psi, sin theta, cos theta, sin phi, cos phi]
 *
 * tan beta is taken as sin beta / cos beta (the same to rounding, and a
 * division is cheaper than a call of tan).
 *
 * Ports
 *   input  x    12  V alpha beta p q r psi theta phi xe ye H
 *                   (uses alpha beta psi theta phi [rad])
 *   output yhlp 11  cosa sina cosb sinb tanb sinpsi cospsi sintheta costheta
 *                   sinphi cosphi [-]
 *
 * No parameters.
 */
#include <math.h>

#include "fdc/block.h"
#include "signals.h"
#include "yhlp.h"

enum { IN_X };

static const fdc_port_spec inputs[] = {
    [IN_X] = {.name = "x",
              .width = X_WIDTH,
              .elements = X_ELEMENTS,
              .direct = 1,
              .doc = "aircraft state (uses alpha, beta, psi, theta, phi)"},
};

enum { OUT_YHLP };

static const fdc_port_spec outputs[] = {
    [OUT_YHLP] = {.name = "yhlp",
                  .width = YHLP_WIDTH,
                  .elements = YHLP_ELEMENTS,
                  .doc = "trigonometric functions of alpha, beta, psi, theta, phi"},
};

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  /* The angles are read into locals first: y may alias x as far as the
     compiler knows, and with every sin/cos taking its argument from the
     same local it merges each pair into one sincos call. */
  const double *x = b->u[IN_X];
  const double alpha = x[X_ALPHA], beta = x[X_BETA], psi = x[X_PSI];
  const double theta = x[X_THETA], phi = x[X_PHI];
  double *y = b->y[OUT_YHLP];
  y[YHLP_COSA] = cos(alpha);
  y[YHLP_SINA] = sin(alpha);
  const double cosb = cos(beta), sinb = sin(beta);
  y[YHLP_COSB] = cosb;
  y[YHLP_SINB] = sinb;
  y[YHLP_TANB] = sinb / cosb;
  y[YHLP_SINPSI] = sin(psi);
  y[YHLP_COSPSI] = cos(psi);
  y[YHLP_SINTHETA] = sin(theta);
  y[YHLP_COSTHETA] = cos(theta);
  y[YHLP_SINPHI] = sin(phi);
  y[YHLP_COSPHI] = cos(phi);
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Hlpfcn = {
    .name = "Hlpfcn",
    .summary = "helper trigonometric functions of alpha, beta, psi, theta, phi",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .output = output,
};
