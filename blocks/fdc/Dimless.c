/*
 * Dimless: dimensionless body rates for the aerodynamic model.
 *
 *   pb2V = p b / (2 V)
 *   qcV  = q cbar / V          (q cbar / V, not q cbar / 2V, as in FDC)
 *   rb2V = r b / (2 V)
 *
 * Ports
 *   input  x    12  V alpha beta p q r psi theta phi xe ye H
 *                   (uses V [m/s], p q r [rad/s]; V must be nonzero)
 *   output ydl   3  pb2V qcV rb2V [-]
 *
 * Parameters
 *   GM1  vector of 10, required: cbar b S Ix Iy Iz Jxy Jxz Jyz m
 *        (m, m, m^2, kg m^2 x 6, kg); uses cbar and b (> 0)
 */
#include <stddef.h>

#include "fdc/block.h"
#include "gm1.h"
#include "signals.h"

enum { P_GM1 };

enum { IN_X };

static const fdc_port_spec inputs[] = {
    [IN_X] = {.name = "x",
              .width = X_WIDTH,
              .elements = X_ELEMENTS,
              .direct = 1,
              .doc = "aircraft state (uses V, p, q, r)"},
};

enum { OUT_YDL };

static const fdc_port_spec outputs[] = {
    [OUT_YDL] = {.name = "ydl",
                 .width = 3,
                 .elements = "pb2V qcV rb2V",
                 .doc = "dimensionless roll, pitch and yaw rates"},
};

static const fdc_param_spec params[] = {
    [P_GM1] = GM1_PARAM_SPEC,
};

static int setup(fdc_block *b) {
  if (gm1_require_positive(b, P_GM1, GM1_CBAR) != 0) return -1;
  return gm1_require_positive(b, P_GM1, GM1_B);
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double *x = b->u[IN_X];
  const double *gm1 = b->p[P_GM1].v;
  if (x[X_V] == 0)
    return fdc_block_retry(b, "airspeed V is 0: the rates divided by V are undefined");
  const double half_span_over_V = gm1[GM1_B] / (2 * x[X_V]);
  double *y = b->y[OUT_YDL];
  y[0] = x[X_P] * half_span_over_V;
  y[1] = x[X_Q] * gm1[GM1_CBAR] / x[X_V];
  y[2] = x[X_R] * half_span_over_V;
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Dimless = {
    .name = "Dimless",
    .summary = "dimensionless body rates pb/2V, q cbar/V, rb/2V",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
};
