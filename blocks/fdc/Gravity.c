/*
 * Gravity: the weight along the body axes.
 *
 *   Xgr = -W sin theta
 *   Ygr =  W cos theta sin phi
 *   Zgr =  W cos theta cos phi,      W = m g
 * with g the local gravity from Atmosph. The sines and cosines come from
 * yhlp, which Hlpfcn works out once per evaluation for all the blocks, not
 * from the angles in x.
 *
 * Ports
 *   input  yatm  5   rho ps T mu g   (uses g [m/s^2])
 *   input  x     12  V alpha beta p q r psi theta phi xe ye H
 *                    (not read: theta and phi enter through yhlp; no feedthrough)
 *   input  yhlp  11  cosa sina cosb sinb tanb sinpsi cospsi sintheta costheta
 *                    sinphi cosphi   from Hlpfcn (uses sintheta costheta sinphi
 *                    cosphi) [-]
 *   output Fgr   3   Xgr Ygr Zgr [N]
 *
 * Parameters
 *   GM1  vector of 10, required: cbar b S Ix Iy Iz Jxy Jxz Jyz m
 *        (m, m, m^2, kg m^2 x 6, kg); uses the mass m (> 0)
 */
#include <stddef.h>

#include "fdc/block.h"
#include "gm1.h"
#include "signals.h"
#include "yhlp.h"

enum { P_GM1 };
enum { IN_YATM, IN_X, IN_YHLP };

static const fdc_port_spec inputs[] = {
    [IN_YATM] = {.name = "yatm",
                 .width = YATM_WIDTH,
                 .elements = YATM_ELEMENTS,
                 .direct = 1,
                 .doc = "atmosphere (uses g)"},
    [IN_X] = {.name = "x",
              .width = X_WIDTH,
              .elements = X_ELEMENTS,
              .doc = "aircraft state (not read: the angles enter through yhlp)"},
    [IN_YHLP] =
        {.name = "yhlp",
         .width = YHLP_WIDTH,
         .elements = YHLP_ELEMENTS,
         .direct = 1,
         .doc =
             "sines and cosines from Hlpfcn (uses sintheta, costheta, sinphi, cosphi)"},
};

enum { OUT_FGR };

static const fdc_port_spec outputs[] = {
    [OUT_FGR] = {.name = "Fgr",
                 .width = 3,
                 .elements = "Xgr Ygr Zgr",
                 .doc = "gravity force along the body axes"},
};

static const fdc_param_spec params[] = {
    [P_GM1] = GM1_PARAM_SPEC,
};

static int setup(fdc_block *b) { return gm1_require_positive(b, P_GM1, GM1_M); }

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double W = b->p[P_GM1].v[GM1_M] * b->u[IN_YATM][YATM_G];
  const double *h = b->u[IN_YHLP];
  const double Wcos = W * h[YHLP_COSTHETA];
  const double X = -W * h[YHLP_SINTHETA], Y = Wcos * h[YHLP_SINPHI];
  const double Z = Wcos * h[YHLP_COSPHI];
  double *y = b->y[OUT_FGR];
  y[0] = X, y[1] = Y, y[2] = Z;
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Gravity = {
    .name = "Gravity",
    .summary = "gravity force along the body axes, W = m g",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
};
