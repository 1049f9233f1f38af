/*
 * Vabdot: time derivatives of airspeed, angle of attack and sideslip
 * (FDC's Vabdot, one of the 12 ODEs of the equations of motion).
 *
 *   Vdot     = (Fx cos a cos b + Fy sin b + Fz sin a cos b) / m
 *   alphadot = (-Fx sin a + Fz cos a) / (m V cos b) + q - (p cos a + r sin a) tan b
 *   betadot* = (-Fx cos a sin b + Fy cos b - Fz sin a sin b) / (m V) + p sin a - r cos a
 *
 * (a = alpha, b = beta.) The sines, cosines and tan b come from yhlp,
 * which Hlpfcn works out once per evaluation for all the blocks, not from
 * the angles in x. betadot* is the sideslip rate without the CYbdot
 * side-force term, which Aeromod leaves out; xdotcorr corrects it. V must
 * stay positive and |beta| below 90 deg.
 *
 * Ports
 *   input  x       12  V alpha beta p q r psi theta phi xe ye H   state
 *                      (uses V [m/s], p q r [rad/s])
 *   input  yhlp    11  cosa sina cosb sinb tanb sinpsi cospsi sintheta costheta
 *                      sinphi cosphi   from Hlpfcn (uses cosa sina cosb sinb tanb) [-]
 *   input  Ftot     3  Fx Fy Fz   total force along the body axes [N]
 *   output Vabdot   3  Vdot alphadot betadot   [m/s^2, rad/s, rad/s]
 *
 * Parameters
 *   GM1   vector of 10: cbar b S Ix Iy Iz Jxy Jxz Jyz m
 *         [m, m, m^2, kg m^2 (six), kg]; only the mass m is used here.
 */

#include <stddef.h>

#include "fdc/block.h"
#include "gm1.h"
#include "signals.h"
#include "yhlp.h"

enum { P_GM1 };
enum { IN_X, IN_YHLP, IN_FTOT };

static const fdc_port_spec inputs[] = {
    [IN_X] = {.name = "x",
              .width = X_WIDTH,
              .elements = X_ELEMENTS,
              .direct = 1,
              .doc = "aircraft state (uses V, p, q, r)"},
    [IN_YHLP] = {.name = "yhlp",
                 .width = YHLP_WIDTH,
                 .elements = YHLP_ELEMENTS,
                 .direct = 1,
                 .doc =
                     "sines and cosines from Hlpfcn (uses cosa, sina, cosb, sinb, tanb)"},
    [IN_FTOT] = {.name = "Ftot",
                 .width = 3,
                 .elements = "Fx Fy Fz",
                 .direct = 1,
                 .doc = "total force along the body axes [N]"},
};

enum { OUT_VABDOT };

static const fdc_port_spec outputs[] = {
    [OUT_VABDOT] = {.name = "Vabdot",
                    .width = 3,
                    .elements = "Vdot alphadot betadot",
                    .doc = "rates of V, alpha and (uncorrected) beta"},
};

static const fdc_param_spec params[] = {
    [P_GM1] = GM1_PARAM_SPEC,
};

static int setup(fdc_block *b) { return gm1_require_positive(b, P_GM1, GM1_M); }

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double *x = b->u[IN_X], *h = b->u[IN_YHLP], *F = b->u[IN_FTOT];
  double m = b->p[P_GM1].v[GM1_M];
  double V = x[X_V], p = x[X_P], q = x[X_Q], r = x[X_R];
  double ca = h[YHLP_COSA], sa = h[YHLP_SINA];
  double cb = h[YHLP_COSB], sb = h[YHLP_SINB], tb = h[YHLP_TANB];
  double *y = b->y[OUT_VABDOT];
  y[0] = (F[0] * ca * cb + F[1] * sb + F[2] * sa * cb) / m;
  y[1] = (-F[0] * sa + F[2] * ca) / (m * V * cb) + q - (p * ca + r * sa) * tb;
  y[2] = (-F[0] * ca * sb + F[1] * cb - F[2] * sa * sb) / (m * V) + p * sa - r * ca;
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Vabdot = {
    .name = "Vabdot",
    .summary = "rates of airspeed, angle of attack and sideslip (uncorrected betadot)",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
};
