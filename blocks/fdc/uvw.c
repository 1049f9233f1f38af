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
    [IN_X] = {.name = "x",
              .width = X_WIDTH,
              .elements = X_ELEMENTS,
              .direct = 1,
              .doc = "aircraft state (uses V)"},
    [IN_YHLP] = {.name = "yhlp",
                 .width = YHLP_WIDTH,
                 .elements = YHLP_ELEMENTS,
                 .direct = 1,
                 .doc = "sines and cosines from Hlpfcn (uses cosa, sina, cosb, sinb)"},
    [IN_UWIND] = {.name = "uwind",
                  .width = 6,
                  .elements = "uw vw ww uwdot vwdot wwdot",
                  .direct = 1,
                  .doc = "wind velocity along the body axes (uses uw, vw, ww)"},
};

enum { OUT_YUVW, OUT_YBVEL };

static const fdc_port_spec outputs[] = {
    [OUT_YUVW] = {.name = "yuvw",
                  .width = 3,
                  .elements = "u v w",
                  .doc = "body-axis velocity with respect to the air"},
    [OUT_YBVEL] = {.name = "ybvel",
                   .width = 3,
                   .elements = "ug vg wg",
                   .doc = "body-axis velocity with respect to the ground"},
};

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double *h = b->u[IN_YHLP];
  const double *wind = b->u[IN_UWIND];
  const double V = b->u[IN_X][X_V], cosb = h[YHLP_COSB];
  const double u = V * h[YHLP_COSA] * cosb, v = V * h[YHLP_SINB];
  const double w = V * h[YHLP_SINA] * cosb;
  const double ug = u + wind[0], vg = v + wind[1], wg = w + wind[2];
  double *air = b->y[OUT_YUVW], *ground = b->y[OUT_YBVEL];
  air[0] = u, air[1] = v, air[2] = w;
  ground[0] = ug, ground[1] = vg, ground[2] = wg;
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_uvw = {
    .name = "uvw",
    .summary = "body velocity components w.r.t. the air (u v w) and ground (ug vg wg)",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .output = output,
};
