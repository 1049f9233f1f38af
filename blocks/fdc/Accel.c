/*
 * Accel: accelerations in g along the body axes (FDC's Accel).
 *
 *   axk = Fx / (m g0),          ayk = Fy / (m g0),          azk = Fz / (m g0)
 *   Ax  = (Fx - Xgr) / (m g0),  Ay  = (Fy - Ygr) / (m g0),  Az  = (Fz - Zgr) / (m g0)
 *
 * axk, ayk, azk are the kinematic accelerations (udot + q w - r v)/g0, ...,
 * from the total force. Ax, Ay, Az are the specific forces, what
 * accelerometers at the centre of gravity read: gravity left out, so in
 * steady level flight Az is about -1.
 *
 * Ports
 *   input  Ftot  3  Fx Fy Fz      total force along the body axes [N]
 *   input  Fgr   3  Xgr Ygr Zgr   gravity force along the body axes [N]
 *   output yacc  6  Ax Ay Az axk ayk azk   [g]
 *
 * Parameters
 *   GM1   vector of 10: cbar b S Ix Iy Iz Jxy Jxz Jyz m
 *         [m, m, m^2, kg m^2 (six), kg]; only the mass m is used
 *   g0    the g the accelerations are measured in [m/s^2] (default 9.80665)
 */
#include <stddef.h>

#include "fdc/block.h"
#include "gm1.h"
#include "isa.h"
#include "param.h"

enum { P_GM1, P_G0 };

enum { IN_FTOT, IN_FGR };

static const fdc_port_spec inputs[] = {
    [IN_FTOT] = {.name = "Ftot",
                 .width = 3,
                 .elements = "Fx Fy Fz",
                 .direct = 1,
                 .doc = "total force along the body axes [N]"},
    [IN_FGR] = {.name = "Fgr",
                .width = 3,
                .elements = "Xgr Ygr Zgr",
                .direct = 1,
                .doc = "gravity force along the body axes [N]"},
};

enum { OUT_YACC };

static const fdc_port_spec outputs[] = {
    [OUT_YACC] = {.name = "yacc",
                  .width = 6,
                  .elements = "Ax Ay Az axk ayk azk",
                  .doc = "specific forces and kinematic accelerations [g]"},
};

static const fdc_param_spec params[] = {
    [P_GM1] = GM1_PARAM_SPEC,
    [P_G0] = ISA_G0_PARAM_SPEC("unit of the outputs"),
};

static int setup(fdc_block *b) {
  if (gm1_require_positive(b, P_GM1, GM1_M) != 0) return -1;
  return param_require_above(b, P_G0, 0);
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double *F = b->u[IN_FTOT], *Fgr = b->u[IN_FGR];
  double mg0 = b->p[P_GM1].v[GM1_M] * b->p[P_G0].v[0];
  double *y = b->y[OUT_YACC];
  for (int i = 0; i < 3; i++) {
    y[i] = (F[i] - Fgr[i]) / mg0;
    y[3 + i] = F[i] / mg0;
  }
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Accel = {
    .name = "Accel",
    .summary = "specific forces and kinematic accelerations along the body axes, in g",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
};
