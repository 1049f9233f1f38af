/*
 * Fwind: the apparent forces of a non-steady wind along the body axes.
 * The equations of motion are written for the velocity w.r.t. the air; when
 * the wind changes (in time or as the body axes rotate through it) these
 * terms keep Newton's law valid in the ground frame.
 *
 *   Xw = -m (uwdot + q ww - r vw)
 *   Yw = -m (vwdot - p ww + r uw)
 *   Zw = -m (wwdot + p vw - q uw)
 *
 * Ports
 *   input  x      12  V alpha beta p q r psi theta phi xe ye H
 *                     (uses p q r [rad/s])
 *   input  uwind   6  uw vw ww [m/s], uwdot vwdot wwdot [m/s^2]
 *   output Fw      3  Xw Yw Zw [N]
 *
 * Parameters
 *   GM1  vector of 10, required: cbar b S Ix Iy Iz Jxy Jxz Jyz m
 *        (m, m, m^2, kg m^2 x 6, kg); uses the mass m (> 0)
 */
#include <stddef.h>

#include "fdc/block.h"
#include "gm1.h"
#include "signals.h"

enum { P_GM1 };
enum { IN_X, IN_UWIND };
enum { W_U, W_V, W_W, W_UDOT, W_VDOT, W_WDOT };

static const fdc_port_spec inputs[] = {
    [IN_X] = {.name = "x",
              .width = X_WIDTH,
              .elements = X_ELEMENTS,
              .direct = 1,
              .doc = "aircraft state (uses p, q, r)"},
    [IN_UWIND] = {.name = "uwind",
                  .width = 6,
                  .elements = "uw vw ww uwdot vwdot wwdot",
                  .direct = 1,
                  .doc = "wind velocity along the body axes and its time derivative"},
};

enum { OUT_FW };

static const fdc_port_spec outputs[] = {
    [OUT_FW] = {.name = "Fw",
                .width = 3,
                .elements = "Xw Yw Zw",
                .doc = "wind forces along the body axes"},
};

static const fdc_param_spec params[] = {
    [P_GM1] = GM1_PARAM_SPEC,
};

static int setup(fdc_block *b) { return gm1_require_positive(b, P_GM1, GM1_M); }

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double m = b->p[P_GM1].v[GM1_M];
  const double p = b->u[IN_X][X_P], q = b->u[IN_X][X_Q], r = b->u[IN_X][X_R];
  const double *w = b->u[IN_UWIND];
  const double Fx = -m * (w[W_UDOT] + q * w[W_W] - r * w[W_V]);
  const double Fy = -m * (w[W_VDOT] - p * w[W_W] + r * w[W_U]);
  const double Fz = -m * (w[W_WDOT] + p * w[W_V] - q * w[W_U]);
  double *y = b->y[OUT_FW];
  y[0] = Fx, y[1] = Fy, y[2] = Fz;
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Fwind = {
    .name = "Fwind",
    .summary = "wind forces along the body axes from a non-steady wind",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
};
