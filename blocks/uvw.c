/*
 * uvw: body-axis velocity components with respect to the air and to the
 * ground.
 *
 *   u = V cos alpha cos beta,  v = V sin beta,  w = V sin alpha cos beta
 *   ug = u + uw,  vg = v + vw,  wg = w + ww
 *
 * The sines and cosines come from yhlp, which Hlpfcn works out once per
 * evaluation for all the blocks, not from the angles in x.
 *
 * Ports
 *   input  x      12  V alpha beta p q r psi theta phi xe ye H   (uses V [m/s])
 *   input  yhlp   11  cosa sina cosb sinb tanb sinpsi cospsi sintheta costheta
 *                     sinphi cosphi   from Hlpfcn (uses cosa sina cosb sinb) [-]
 *   input  uwind   6  uw vw ww uwdot vwdot wwdot   (uses uw vw ww [m/s])
 *   output yuvw    3  u v w      velocity w.r.t. the air      [m/s]
 *   output ybvel   3  ug vg wg   velocity w.r.t. the ground   [m/s]
 *
 * No parameters.
 */
#include "fdc/block.h"
#include "signals.h"
#include "yhlp.h"

enum { IN_X, IN_YHLP, IN_UWIND };

static const fdc_port_spec inputs[] = {
    {"x", X_WIDTH, X_ELEMENTS, 1, "aircraft state (uses V)"},
    {"yhlp", YHLP_WIDTH, YHLP_ELEMENTS, 1,
     "sines and cosines from Hlpfcn (uses cosa, sina, cosb, sinb)"},
    {"uwind", 6, "uw vw ww uwdot vwdot wwdot", 1,
     "wind velocity along the body axes (uses uw, vw, ww)"},
};

static const fdc_port_spec outputs[] = {
    {"yuvw", 3, "u v w", 0, "body-axis velocity with respect to the air"},
    {"ybvel", 3, "ug vg wg", 0, "body-axis velocity with respect to the ground"},
};

static void output(fdc_block *b, double t) {
  (void)t;
  const double *h = b->u[IN_YHLP];
  const double *wind = b->u[IN_UWIND];
  const double V = b->u[IN_X][X_V], cosb = h[YHLP_COSB];
  const double u = V * h[YHLP_COSA] * cosb, v = V * h[YHLP_SINB];
  const double w = V * h[YHLP_SINA] * cosb;
  const double ug = u + wind[0], vg = v + wind[1], wg = w + wind[2];
  double *air = b->y[0], *ground = b->y[1];
  air[0] = u, air[1] = v, air[2] = w;
  ground[0] = ug, ground[1] = vg, ground[2] = wg;
}

const fdc_block_type fdc_block_uvw = {
    .name = "uvw",
    .summary = "body velocity components w.r.t. the air (u v w) and ground (ug vg wg)",
    .inputs = inputs,
    .ninputs = 3,
    .outputs = outputs,
    .noutputs = 2,
    .output = output,
};
