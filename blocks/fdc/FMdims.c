/*
 * FMdims: forces and moments from their dimensionless coefficients.
 *
 *   X = CX qdyn S,   Y = CY qdyn S,      Z = CZ qdyn S
 *   L = Cl qdyn S b, M = Cm qdyn S cbar, N = Cn qdyn S b
 * (the full span b, not b/2, for L and N). The Beaver diagram has one
 * instance for Caero and one for Cprop.
 *
 * Ports
 *   input  yad1  3  a M qdyn             (uses qdyn [Pa])
 *   input  C     6  CX CY CZ Cl Cm Cn    coefficients [-]
 *   output FM    6  X Y Z [N], L M N [N m]
 *
 * Parameters
 *   GM1  vector of 10, required: cbar b S Ix Iy Iz Jxy Jxz Jyz m
 *        (m, m, m^2, kg m^2 x 6, kg); uses cbar, b and S (> 0)
 */
#include <stddef.h>

#include "fdc/block.h"
#include "gm1.h"
#include "signals.h"

enum { P_GM1 };
enum { IN_YAD1, IN_C };

static const fdc_port_spec inputs[] = {
    [IN_YAD1] = {.name = "yad1",
                 .width = YAD1_WIDTH,
                 .elements = YAD1_ELEMENTS,
                 .direct = 1,
                 .doc = "air data 1 (uses qdyn)"},
    [IN_C] = {.name = "C",
              .width = 6,
              .elements = "CX CY CZ Cl Cm Cn",
              .direct = 1,
              .doc = "force and moment coefficients"},
};

enum { OUT_FM };

static const fdc_port_spec outputs[] = {
    [OUT_FM] = {.name = "FM",
                .width = 6,
                .elements = "X Y Z L M N",
                .doc = "body-axis forces [N] and moments [N m]"},
};

static const fdc_param_spec params[] = {
    [P_GM1] = GM1_PARAM_SPEC,
};

static int setup(fdc_block *b) {
  for (int k = GM1_CBAR; k <= GM1_S; k++)
    if (gm1_require_positive(b, P_GM1, k) != 0) return -1;
  return 0;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double *gm1 = b->p[P_GM1].v;
  const double *C = b->u[IN_C];
  const double qS = b->u[IN_YAD1][YAD1_QDYN] * gm1[GM1_S];
  /* Inputs into locals before the first store: y may alias them as far as
     the compiler knows, and would otherwise reload each one. */
  const double X = C[0] * qS, Y = C[1] * qS, Z = C[2] * qS;
  const double L = C[3] * qS * gm1[GM1_B], M = C[4] * qS * gm1[GM1_CBAR];
  const double N = C[5] * qS * gm1[GM1_B];
  double *y = b->y[OUT_FM];
  y[0] = X, y[1] = Y, y[2] = Z, y[3] = L, y[4] = M, y[5] = N;
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_FMdims = {
    .name = "FMdims",
    .summary = "forces and moments from coefficients: qdyn S (b, cbar)",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
};
