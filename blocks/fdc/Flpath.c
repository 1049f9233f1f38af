/*
 * Flpath: flight-path variables (FDC's Flpath), with ground-referenced
 * alternatives as a second output.
 *
 * yfp, FDC's definitions:
 *   gamma = asin(Hdot / V)            flight-path angle (w.r.t. the air speed)
 *   fpa   = Vdot / g0                 flight-path acceleration [g]
 *   chi   = psi + beta                azimuth angle, FDC's approximation
 *   Phi   = phi cos(theta - alpha0)   bank angle, FDC's approximation
 * ygnd, exact and referenced to the ground:
 *   gammag = asin(Hdot / Vg)          flight-path angle over the ground
 *   chig   = atan2(yedot, xedot)      track angle, in [-pi, pi] rad
 *   Vg     = sqrt(xedot^2 + yedot^2 + Hdot^2)   ground speed
 * In still air gammag equals gamma; chi is not wrapped (it follows psi),
 * chig is. The asin arguments are clamped to [-1, 1] against rounding, and
 * gammag = 0 when Vg = 0 (no direction to speak of).
 *
 * Ports
 *   input  x     12  V alpha beta p q r psi theta phi xe ye H   state
 *   input  xdot  12  Vdot alphadot betadot pdot qdot rdot psidot thetadot phidot
 *                    xedot yedot Hdot   state derivative
 *   output yfp   4   gamma fpa chi Phi   [rad, g, rad, rad]
 *   output ygnd  3   gammag chig Vg      [rad, rad, m/s]
 *
 * Parameters
 *   alpha0   angle of attack of the initial condition, as the diagram gives
 *            it [rad] (default 0)
 *   g0       the g of fpa [m/s^2] (default 9.80665)
 */
#include <math.h>
#include <stddef.h>

#include "fdc/block.h"
#include "isa.h"
#include "param.h"
#include "signals.h"

enum { P_ALPHA0, P_G0 };

enum { IN_X, IN_XDOT };

static const fdc_port_spec inputs[] = {
    [IN_X] = {.name = "x",
              .width = X_WIDTH,
              .elements = X_ELEMENTS,
              .direct = 1,
              .doc = "aircraft state"},
    [IN_XDOT] = {.name = "xdot",
                 .width = XDOT_WIDTH,
                 .elements = XDOT_ELEMENTS,
                 .direct = 1,
                 .doc = "state derivative"},
};

enum { OUT_YFP, OUT_YGND };

static const fdc_port_spec outputs[] = {
    [OUT_YFP] = {.name = "yfp",
                 .width = 4,
                 .elements = "gamma fpa chi Phi",
                 .doc = "flight-path variables, FDC's definitions"},
    [OUT_YGND] = {.name = "ygnd",
                  .width = 3,
                  .elements = "gammag chig Vg",
                  .doc = "flight-path angle, track and speed over the ground"},
};

static const fdc_param_spec params[] = {
    [P_ALPHA0] = {.name = "alpha0",
                  .kind = FDC_NUMBER,
                  .rows = 1,
                  .cols = 1,
                  .default_value = "0",
                  .unit = "rad",
                  .doc = "initial angle of attack"},
    [P_G0] = ISA_G0_PARAM_SPEC("unit of fpa"),
};

static int setup(fdc_block *b) { return param_require_above(b, P_G0, 0); }

/* |Hdot| can exceed the speed by a rounding error in a vertical climb; a NaN
   (from a NaN input) is passed on, not hidden. */
static double asin_clamped(double s) {
  if (s > 1.0) return asin(1.0);
  if (s < -1.0) return asin(-1.0);
  return asin(s);
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double *x = b->u[IN_X], *xd = b->u[IN_XDOT];
  double alpha0 = b->p[P_ALPHA0].v[0], g0 = b->p[P_G0].v[0];
  double xedot = xd[XDOT_XEDOT], yedot = xd[XDOT_YEDOT], hdot = xd[XDOT_HDOT];
  double *fp = b->y[OUT_YFP], *gnd = b->y[OUT_YGND];
  fp[0] = asin_clamped(hdot / x[X_V]);
  fp[1] = xd[XDOT_VDOT] / g0;
  fp[2] = x[X_PSI] + x[X_BETA];
  fp[3] = x[X_PHI] * cos(x[X_THETA] - alpha0);
  double vg = sqrt(xedot * xedot + yedot * yedot + hdot * hdot);
  /* vg == 0, not !(vg > 0): a NaN Vg must give a NaN gammag, not a level
     path. */
  gnd[0] = vg == 0.0 ? 0.0 : asin_clamped(hdot / vg);
  gnd[1] = atan2(yedot, xedot);
  gnd[2] = vg;
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Flpath = {
    .name = "Flpath",
    .summary = "flight-path angle, acceleration, azimuth and bank; track over the ground",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
};
