/*
 * xyHdot: time derivatives of the position over the flat Earth and of the
 * altitude (FDC's xyHdot, the last of the 12 ODEs): the body-axis velocity
 * with respect to the ground turned into the Earth axes.
 *
 *   xedot = (ug cos theta + (vg sin phi + wg cos phi) sin theta) cos psi
 *           - (vg cos phi - wg sin phi) sin psi
 *   yedot = (ug cos theta + (vg sin phi + wg cos phi) sin theta) sin psi
 *           + (vg cos phi - wg sin phi) cos psi
 *   Hdot  = ug sin theta - (vg sin phi + wg cos phi) cos theta
 *
 * xe points north, ye east, H up (altitude, hence the sign of Hdot). The
 * sines and cosines come from yhlp, which Hlpfcn works out once per
 * evaluation for all the blocks, not from the angles in x.
 *
 * Ports
 *   input  x       12  V alpha beta p q r psi theta phi xe ye H
 *                      (not read: the angles enter through yhlp; no feedthrough)
 *   input  yhlp    11  cosa sina cosb sinb tanb sinpsi cospsi sintheta costheta
 *                      sinphi cosphi   from Hlpfcn (uses sinpsi cospsi sintheta
 *                      costheta sinphi cosphi) [-]
 *   input  ybvel    3  ug vg wg   body-axis velocity w.r.t. the ground
 *                      (u + uw, v + vw, w + ww) [m/s]
 *   output xyHdot   3  xedot yedot Hdot   [m/s]
 *
 * No parameters.
 */
#include "fdc/block.h"
#include "signals.h"
#include "yhlp.h"

enum { IN_X, IN_YHLP, IN_YBVEL };

static const fdc_port_spec inputs[] = {
    [IN_X] = {.name = "x",
              .width = X_WIDTH,
              .elements = X_ELEMENTS,
              .doc = "aircraft state (not read: the angles enter through yhlp)"},
    [IN_YHLP] = {.name = "yhlp",
                 .width = YHLP_WIDTH,
                 .elements = YHLP_ELEMENTS,
                 .direct = 1,
                 .doc = "sines and cosines from Hlpfcn (uses those of psi, theta, phi)"},
    [IN_YBVEL] = {.name = "ybvel",
                  .width = 3,
                  .elements = "ug vg wg",
                  .direct = 1,
                  .doc = "body-axis velocity w.r.t. the ground [m/s]"},
};

enum { OUT_XYHDOT };

static const fdc_port_spec outputs[] = {
    [OUT_XYHDOT] = {.name = "xyHdot",
                    .width = 3,
                    .elements = "xedot yedot Hdot",
                    .doc = "rates of xe, ye and H"},
};

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double *h = b->u[IN_YHLP], *vb = b->u[IN_YBVEL];
  double ug = vb[0], vg = vb[1], wg = vb[2];
  double cpsi = h[YHLP_COSPSI], spsi = h[YHLP_SINPSI];
  double cth = h[YHLP_COSTHETA], sth = h[YHLP_SINTHETA];
  double cphi = h[YHLP_COSPHI], sphi = h[YHLP_SINPHI];
  /* Velocity in the horizontal plane of the body's heading: forward and
     to the right. */
  double fwd = ug * cth + (vg * sphi + wg * cphi) * sth;
  double right = vg * cphi - wg * sphi;
  double *y = b->y[OUT_XYHDOT];
  y[0] = fwd * cpsi - right * spsi;
  y[1] = fwd * spsi + right * cpsi;
  y[2] = ug * sth - (vg * sphi + wg * cphi) * cth;
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_xyHdot = {
    .name = "xyHdot",
    .summary = "rates of the flat-Earth position xe, ye and the altitude H",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .output = output,
};
