/*
 * Engmod: propulsive force and moment coefficients, data-driven.
 *
 *   Cprop = EM [dpt, dpt^3, a dpt^2, a^2 dpt]      (a = alpha)
 * For the Beaver: CXp = CXdpt dpt + CXadpt2 a dpt^2, CYp = 0,
 * CZp = CZdpt dpt, Clp = Cla2dpt a^2 dpt, Cmp = Cmdpt dpt, Cnp = Cndpt3 dpt^3.
 *
 * Ports
 *   input  x      12  V alpha beta p q r psi theta phi xe ye H
 *                     (uses alpha [rad])
 *   input  ypow    2  dpt P   (uses dpt [-])
 *   output Cprop   6  CXp CYp CZp Clp Cmp Cnp [-]
 *
 * Parameters
 *   EM  6x4, required: rows CXp CYp CZp Clp Cmp Cnp over
 *       [dpt, dpt^3, a dpt^2, a^2 dpt] [-]
 */
#include <stddef.h>

#include "fdc/block.h"
#include "signals.h"

enum { P_EM };
enum { IN_X, IN_YPOW };
enum { POW_DPT = 0 };
enum { NCOEF = 6, NREG = 4 };

static const fdc_port_spec inputs[] = {
    [IN_X] = {.name = "x",
              .width = X_WIDTH,
              .elements = X_ELEMENTS,
              .direct = 1,
              .doc = "aircraft state (uses alpha)"},
    [IN_YPOW] = {.name = "ypow",
                 .width = 2,
                 .elements = "dpt P",
                 .direct = 1,
                 .doc = "engine output (uses dpt)"},
};

enum { OUT_CPROP };

static const fdc_port_spec outputs[] = {
    [OUT_CPROP] = {.name = "Cprop",
                   .width = 6,
                   .elements = "CXp CYp CZp Clp Cmp Cnp",
                   .doc = "propulsive force and moment coefficients"},
};

static const fdc_param_spec params[] = {
    [P_EM] = {.name = "EM",
              .kind = FDC_NUMBER,
              .rows = NCOEF,
              .cols = NREG,
              .unit = "",
              .doc = "engine model: rows CXp .. Cnp over [dpt, dpt^3, a dpt^2, a^2 dpt]"},
};

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double a = b->u[IN_X][X_ALPHA];
  const double dpt = b->u[IN_YPOW][POW_DPT];
  const double r[NREG] = {dpt, dpt * dpt * dpt, a * dpt * dpt, a * a * dpt};
  const double *em = b->p[P_EM].v;
  for (int i = 0; i < NCOEF; i++) {
    double sum = 0;
    for (int j = 0; j < NREG; j++)
      sum += em[i * NREG + j] * r[j];
    b->y[OUT_CPROP][i] = sum;
  }
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Engmod = {
    .name = "Engmod",
    .summary = "propulsive coefficients Cprop = EM * [dpt, dpt^3, a dpt^2, a^2 dpt]",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .output = output,
};
