/*
 * Aeromod: aerodynamic force and moment coefficients, data-driven.
 *
 *   Caero = AM r
 *   r = [1, a, a^2, a^3, b, b^2, b^3, p^, q^, r^, de, df, da, dr,
 *        a df, a dr, a da, de b^2, bdot^]
 * with a = alpha, b = beta and p^ = pb/2V, q^ = q cbar/V, r^ = rb/2V taken
 * from ydl. The block knows no aircraft: each row of AM is one coefficient
 * model over the regressor r (FDC's layout), so another aircraft is another
 * AM.
 *
 * bdot^ (element 19 of r) is taken as 0, so AM's column 19 is never read
 * and the block builds only the first 18 elements: a CYbdot bdot^ term
 * would make Caero depend on betadot, which itself depends on the forces, an
 * algebraic loop. FDC leaves the term out here and block xdotcorr puts its
 * effect back into betadot; keep CYbdot in AM(2,19) for xdotcorr.
 *
 * Ports
 *   input  x      12  V alpha beta p q r psi theta phi xe ye H
 *                     (uses alpha beta [rad])
 *   input  ydl     3  pb2V qcV rb2V   dimensionless rates [-]
 *   input  uaero   4  de da dr df     elevator, aileron, rudder, flap [rad]
 *   output Caero   6  CX CY CZ Cl Cm Cn [-]
 *
 * Parameters
 *   AM  6x19, required: rows CX CY CZ Cl Cm Cn over r above [-]
 *       (Beaver: Tjee and Mulder 1988, valid for V from 35 to 55 m/s)
 */
#include <stdlib.h>

#include "fdc/block.h"
#include "am.h"
#include "signals.h"

enum { P_AM };
enum { IN_X, IN_YDL, IN_UAERO };
enum { U_DE, U_DA, U_DR, U_DF };

static const fdc_port_spec inputs[] = {
    [IN_X] = {.name = "x",
              .width = X_WIDTH,
              .elements = X_ELEMENTS,
              .direct = 1,
              .doc = "aircraft state (uses alpha, beta)"},
    [IN_YDL] = {.name = "ydl",
                .width = 3,
                .elements = "pb2V qcV rb2V",
                .direct = 1,
                .doc = "dimensionless body rates"},
    [IN_UAERO] = {.name = "uaero",
                  .width = 4,
                  .elements = "de da dr df",
                  .direct = 1,
                  .doc = "control surface deflections"},
};

enum { OUT_CAERO };

static const fdc_port_spec outputs[] = {
    [OUT_CAERO] = {.name = "Caero",
                   .width = 6,
                   .elements = "CX CY CZ Cl Cm Cn",
                   .doc = "aerodynamic force and moment coefficients"},
};

static const fdc_param_spec params[] = {
    [P_AM] =
        {.name = "AM",
         .kind = FDC_NUMBER,
         .rows = AM_ROWS,
         .cols = AM_COLS,
         .unit = "",
         .doc =
             "aerodynamic model: rows CX CY CZ Cl Cm Cn over the 19-element regressor"},
};

/*
 * AM's columns that are not all zero, found once (an aircraft's model uses
 * only some of the regressor's terms), less bdot^'s, whose term is 0. Evaluation runs
 * over them column by column into six running sums, in two interleaved sets: the six rows
 * and the two sets are independent chains the processor overlaps, where a row-by-row sum
 * would wait on each addition in turn.
 */
typedef struct column_am {
  int ncols;
  int col[AM_COL_BDOT];
  double coef[AM_COL_BDOT][AM_ROWS]; /* coef[k][i] = AM(i, col[k]) */
} column_am;

static int init(fdc_block *b, double *x0) {
  (void)x0;
  column_am *w = malloc(sizeof *w);
  if (!w) return fdc_block_fail(b, "out of memory");
  const double *am = b->p[P_AM].v;
  w->ncols = 0;
  for (int j = 0; j < AM_COL_BDOT; j++) {
    int used = 0;
    for (int i = 0; i < AM_ROWS; i++)
      used |= am[i * AM_COLS + j] != 0.0;
    if (!used) continue;
    for (int i = 0; i < AM_ROWS; i++)
      w->coef[w->ncols][i] = am[i * AM_COLS + j];
    w->col[w->ncols++] = j;
  }
  b->work = w;
  return 0;
}

static void release(fdc_block *b) {
  free(b->work);
  b->work = NULL;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double a = b->u[IN_X][X_ALPHA], be = b->u[IN_X][X_BETA];
  const double *dl = b->u[IN_YDL];
  const double *c = b->u[IN_UAERO];
  /* Without bdot^ (see the header): init picks the columns before it only. */
  const double r[AM_COL_BDOT] = {1,
                                 a,
                                 a * a,
                                 a * a * a,
                                 be,
                                 be * be,
                                 be * be * be,
                                 dl[0],
                                 dl[1],
                                 dl[2],
                                 c[U_DE],
                                 c[U_DF],
                                 c[U_DA],
                                 c[U_DR],
                                 a * c[U_DF],
                                 a * c[U_DR],
                                 a * c[U_DA],
                                 c[U_DE] * be * be};
  const column_am *w = b->work;
  /* Written out over the six rows so that the sums stay in registers. */
  double e0 = 0, e1 = 0, e2 = 0, e3 = 0, e4 = 0, e5 = 0;
  double o0 = 0, o1 = 0, o2 = 0, o3 = 0, o4 = 0, o5 = 0;
  int k = 0;
  for (; k + 1 < w->ncols; k += 2) {
    const double re = r[w->col[k]], ro = r[w->col[k + 1]];
    const double *ae = w->coef[k], *ao = w->coef[k + 1];
    e0 += ae[0] * re, e1 += ae[1] * re, e2 += ae[2] * re;
    e3 += ae[3] * re, e4 += ae[4] * re, e5 += ae[5] * re;
    o0 += ao[0] * ro, o1 += ao[1] * ro, o2 += ao[2] * ro;
    o3 += ao[3] * ro, o4 += ao[4] * ro, o5 += ao[5] * ro;
  }
  if (k < w->ncols) {
    const double re = r[w->col[k]];
    const double *ae = w->coef[k];
    e0 += ae[0] * re, e1 += ae[1] * re, e2 += ae[2] * re;
    e3 += ae[3] * re, e4 += ae[4] * re, e5 += ae[5] * re;
  }
  double *y = b->y[OUT_CAERO];
  y[0] = e0 + o0, y[1] = e1 + o1, y[2] = e2 + o2;
  y[3] = e3 + o3, y[4] = e4 + o4, y[5] = e5 + o5;
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Aeromod = {
    .name = "Aeromod",
    .summary = "aerodynamic coefficients Caero = AM * regressor (data-driven)",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .init = init,
    .output = output,
    .release = release,
};
