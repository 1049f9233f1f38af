/*
 * pqrdot: time derivatives of the body rates p, q, r (FDC's pqrdot, one of
 * the 12 ODEs), Euler's equations in FDC's inertia-coefficient form:
 *
 *   pdot = Ppp p^2 + Ppq pq + Ppr pr + Pqq q^2 + Pqr qr + Prr r^2 + Pl L + Pm M + Pn N
 *   qdot = the same with the Q coefficients, rdot with the R coefficients
 *
 * The coefficients (FDC's GM2) follow from GM1 in the general form, products
 * of inertia Jxy, Jxz, Jyz all allowed:
 *   detI = Ix Iy Iz - 2 Jxy Jxz Jyz - Ix Jyz^2 - Iy Jxz^2 - Iz Jxy^2
 *   I1 = Iy Iz - Jyz^2   I2 = Jxy Iz + Jyz Jxz   I3 = Jxy Jyz + Iy Jxz
 *   I4 = Ix Iz - Jxz^2   I5 = Ix Jyz + Jxy Jxz   I6 = Ix Iy - Jxy^2
 *   for (K, a, b, c) = (P, I1, I2, I3), (Q, I2, I4, I5), (R, I3, I5, I6):
 *   Kl = a/detI   Km = b/detI   Kn = c/detI
 *   Kpp = -(Jxz b - Jxy c)/detI               Kpq = (Jxz a - Jyz b - (Iy - Ix) c)/detI
 *   Kpr = -(Jxy a + (Ix - Iz) b - Jyz c)/detI  Kqq = (Jyz a - Jxy c)/detI
 *   Kqr = -((Iz - Iy) a - Jxy b + Jxz c)/detI  Krr = -(Jyz a - Jxz b)/detI
 * which is I wdot = Mtot - w x (I w) solved for wdot, with the inertia matrix
 * I = [Ix -Jxy -Jxz; -Jxy Iy -Jyz; -Jxz -Jyz Iz]; it must be positive definite.
 *
 * Ports
 *   input  x       12  V alpha beta p q r psi theta phi xe ye H   state
 *                      (uses p q r [rad/s])
 *   input  Mtot     3  L M N   total moment about the body axes [N m]
 *   output pqrdot   3  pdot qdot rdot   [rad/s^2]
 *
 * Parameters
 *   GM1   vector of 10: cbar b S Ix Iy Iz Jxy Jxz Jyz m
 *         [m, m, m^2, kg m^2 (six), kg]; the inertias are used here.
 *   GM2   the coefficients given directly instead: a 3x9 matrix, rows P Q R,
 *         columns l m n pp pq pr qq qr rr (Pl Pm Pn Ppp Ppq Ppr Pqq Pqr Prr
 *         in row 1), [1/(kg m^2), -]. The default, a single 0, works them
 *         out from GM1 as above. Given, GM1's inertias are not used (nor
 *         checked): so an aircraft's data can carry a published rounded set,
 *         e.g. Stevens and Lewis's c1 .. c9.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fdc/block.h"
#include "gm1.h"
#include "signals.h"

enum { P_GM1, P_GM2 };
/* Column order of one coefficient row (FDC's GM2 order within P, Q, R). */
enum { K_L, K_M, K_N, K_PP, K_PQ, K_PR, K_QQ, K_QR, K_RR, K_COUNT };

typedef struct gm2 {
  double k[3][K_COUNT]; /* rows P, Q, R */
} gm2;

enum { IN_X, IN_MTOT };

static const fdc_port_spec inputs[] = {
    [IN_X] = {.name = "x",
              .width = X_WIDTH,
              .elements = X_ELEMENTS,
              .direct = 1,
              .doc = "aircraft state"},
    [IN_MTOT] = {.name = "Mtot",
                 .width = 3,
                 .elements = "L M N",
                 .direct = 1,
                 .doc = "total moment about the body axes [N m]"},
};

enum { OUT_PQRDOT };

static const fdc_port_spec outputs[] = {
    [OUT_PQRDOT] = {.name = "pqrdot",
                    .width = 3,
                    .elements = "pdot qdot rdot",
                    .doc = "angular accelerations"},
};

static const fdc_param_spec params[] = {
    [P_GM1] = GM1_PARAM_SPEC,
    [P_GM2] = {.name = "GM2",
               .kind = FDC_NUMBER,
               .rows = FDC_ANY_SIZE,
               .cols = FDC_ANY_SIZE,
               .default_value = "0",
               .unit = "1/(kg m^2), -",
               .doc = "3x9 coefficients, rows P Q R, columns l m n pp pq pr qq qr rr; "
                      "0: from GM1"},
};

/* Whether GM2 is given (anything but the single 0 of its default). */
static int gm2_given(const fdc_block *b) {
  const fdc_value *g = &b->p[P_GM2];
  return !(g->count == 1 && g->v[0] == 0.0);
}

static double det_inertia(const double *g) {
  double Ix = g[GM1_IX], Iy = g[GM1_IY], Iz = g[GM1_IZ];
  double Jxy = g[GM1_JXY], Jxz = g[GM1_JXZ], Jyz = g[GM1_JYZ];
  return Ix * Iy * Iz - 2 * Jxy * Jxz * Jyz - Ix * Jyz * Jyz - Iy * Jxz * Jxz -
         Iz * Jxy * Jxy;
}

static void gm2_from_gm1(const double *g, gm2 *out) {
  double Ix = g[GM1_IX], Iy = g[GM1_IY], Iz = g[GM1_IZ];
  double Jxy = g[GM1_JXY], Jxz = g[GM1_JXZ], Jyz = g[GM1_JYZ];
  double detI = det_inertia(g);
  double I1 = Iy * Iz - Jyz * Jyz, I2 = Jxy * Iz + Jyz * Jxz, I3 = Jxy * Jyz + Iy * Jxz;
  double I4 = Ix * Iz - Jxz * Jxz, I5 = Ix * Jyz + Jxy * Jxz, I6 = Ix * Iy - Jxy * Jxy;
  /* (a, b, c): the row of the inverse inertia matrix (times detI) for P, Q, R. */
  const double abc[3][3] = {{I1, I2, I3}, {I2, I4, I5}, {I3, I5, I6}};
  for (int i = 0; i < 3; i++) {
    double a = abc[i][0], b = abc[i][1], c = abc[i][2];
    double *k = out->k[i];
    k[K_L] = a / detI;
    k[K_M] = b / detI;
    k[K_N] = c / detI;
    k[K_PP] = -(Jxz * b - Jxy * c) / detI;
    k[K_PQ] = (Jxz * a - Jyz * b - (Iy - Ix) * c) / detI;
    k[K_PR] = -(Jxy * a + (Ix - Iz) * b - Jyz * c) / detI;
    k[K_QQ] = (Jyz * a - Jxy * c) / detI;
    k[K_QR] = -((Iz - Iy) * a - Jxy * b + Jxz * c) / detI;
    k[K_RR] = -(Jyz * a - Jxz * b) / detI;
  }
}

static int setup(fdc_block *b) {
  if (gm2_given(b)) {
    const fdc_value *g2 = &b->p[P_GM2];
    if (g2->rows != 3 || g2->cols != K_COUNT)
      return fdc_block_fail(
          b,
          "GM2 is %dx%d; give the 3x9 coefficients (rows P Q R, columns "
          "l m n pp pq pr qq qr rr) or 0 to work them out from GM1",
          g2->rows, g2->cols);
    return 0;
  }
  const double *g = b->p[P_GM1].v;
  /* Leading principal minors: a singular or indefinite inertia matrix is a
     data error, and would only show up later as a diverging simulation. */
  double m1 = g[GM1_IX];
  double m2 = g[GM1_IX] * g[GM1_IY] - g[GM1_JXY] * g[GM1_JXY];
  double m3 = det_inertia(g);
  if (!(m1 > 0.0 && m2 > 0.0 && m3 > 0.0))
    return fdc_block_fail(
        b,
        "GM1: the inertia matrix from Ix Iy Iz Jxy Jxz Jyz (elements "
        "4 to 9) is not positive definite (Ix = %g, Ix Iy - Jxy^2 = %g, "
        "det = %g)",
        m1, m2, m3);
  return 0;
}

static int init(fdc_block *b, double *x0) {
  (void)x0;
  gm2 *w = malloc(sizeof *w);
  if (!w) return fdc_block_fail(b, "out of memory");
  if (gm2_given(b))
    memcpy(w->k, b->p[P_GM2].v, sizeof w->k);
  else
    gm2_from_gm1(b->p[P_GM1].v, w);
  b->work = w;
  return 0;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const gm2 *w = b->work;
  const double *x = b->u[IN_X], *M = b->u[IN_MTOT];
  double p = x[X_P], q = x[X_Q], r = x[X_R];
  for (int i = 0; i < 3; i++) {
    const double *k = w->k[i];
    b->y[OUT_PQRDOT][i] = k[K_PP] * p * p + k[K_PQ] * p * q + k[K_PR] * p * r +
                          k[K_QQ] * q * q + k[K_QR] * q * r + k[K_RR] * r * r +
                          k[K_L] * M[0] + k[K_M] * M[1] + k[K_N] * M[2];
  }
  return FDC_BLOCK_OK;
}

static void release(fdc_block *b) {
  free(b->work);
  b->work = NULL;
}

const fdc_block_type fdc_block_pqrdot = {
    .name = "pqrdot",
    .summary =
        "rates of the body rates p, q, r (Euler's equations; GM2 from GM1 or given)",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .init = init,
    .output = output,
    .release = release,
};
