/*
 * xdotcorr: puts the sideslip-rate term CYbdot of the side force back into
 * the state derivative (FDC's xdotcorr for the Beaver).
 *
 *   betadot = betadot* / (1 - (rho S b / (4 m)) CYbdot cos beta)
 *   all other elements of xdot are passed through unchanged.
 *
 * cos beta comes from yhlp, which Hlpfcn works out once per evaluation for
 * all the blocks, not from beta in x.
 *
 * Why a separate block: the side force has a term CYbdot bdot^ with
 * bdot^ = betadot b / (2V), but betadot is an output of the equations of
 * motion (Vabdot), which take the forces as their input. Keeping the term in
 * Aeromod would close an algebraic loop betadot -> Fy -> betadot. The term is
 * linear in betadot, so the loop has a closed-form solution instead: the force
 *   dFy = CYbdot (betadot b / (2V)) (rho V^2 / 2) S = rho V S b CYbdot betadot / 4
 * adds dFy cos beta / (m V) to betadot, so
 *   betadot = betadot* + (rho S b / (4 m)) CYbdot cos beta betadot,
 * which gives the formula above (V cancels). As in FDC, the much smaller
 * effect of dFy on Vdot (dFy sin beta / m) is neglected, and only the side
 * force has a bdot^ term: the bdot^ column of AM must be zero in every other
 * row, which setup checks.
 *
 * Ports
 *   input  xdot  12  Vdot alphadot betadot pdot qdot rdot psidot thetadot phidot
 *                    xedot yedot Hdot   uncorrected (betadot = betadot*)
 *   input  yatm  5   rho ps T mu g   atmosphere [kg/m^3, Pa, K, kg/(m s), m/s^2];
 *                    only rho is used
 *   input  x     12  V alpha beta p q r psi theta phi xe ye H   state
 *                    (not read: beta enters through yhlp; no feedthrough)
 *   input  yhlp  11  cosa sina cosb sinb tanb sinpsi cospsi sintheta costheta
 *                    sinphi cosphi   from Hlpfcn (uses cosb) [-]
 *   output xdot  12  Vdot alphadot betadot pdot qdot rdot psidot thetadot phidot
 *                    xedot yedot Hdot   corrected
 *
 * Parameters
 *   GM1   vector of 10: cbar b S Ix Iy Iz Jxy Jxz Jyz m
 *         [m, m, m^2, kg m^2 (six), kg]; b, S and m are used
 *   AM    6x19 aerodynamic model, rows CX CY CZ Cl Cm Cn over the regressor
 *         [1 a a^2 a^3 b b^2 b^3 p^ q^ r^ de df da dr a.df a.dr a.da de.b^2 bdot^]
 *         [-]; CYbdot = AM(2, 19) is used
 */
#include <stddef.h>
#include <string.h>

#include "fdc/block.h"
#include "am.h"
#include "gm1.h"
#include "signals.h"
#include "yhlp.h"

enum { P_GM1, P_AM };
enum { IN_XDOT, IN_YATM, IN_X, IN_YHLP };

static const fdc_port_spec inputs[] = {
    [IN_XDOT] = {.name = "xdot",
                 .width = XDOT_WIDTH,
                 .elements = XDOT_ELEMENTS,
                 .direct = 1,
                 .doc = "state derivative with the uncorrected betadot*"},
    [IN_YATM] = {.name = "yatm",
                 .width = YATM_WIDTH,
                 .elements = YATM_ELEMENTS,
                 .direct = 1,
                 .doc = "atmosphere; rho is used"},
    [IN_X] = {.name = "x",
              .width = X_WIDTH,
              .elements = X_ELEMENTS,
              .doc = "aircraft state (not read: beta enters through yhlp)"},
    [IN_YHLP] = {.name = "yhlp",
                 .width = YHLP_WIDTH,
                 .elements = YHLP_ELEMENTS,
                 .direct = 1,
                 .doc = "sines and cosines from Hlpfcn (uses cosb)"},
};

enum { OUT_XDOT };

static const fdc_port_spec outputs[] = {
    [OUT_XDOT] = {.name = "xdot",
                  .width = XDOT_WIDTH,
                  .elements = XDOT_ELEMENTS,
                  .doc = "state derivative with betadot corrected"},
};

static const fdc_param_spec params[] = {
    [P_GM1] = GM1_PARAM_SPEC,
    [P_AM] = {.name = "AM",
              .kind = FDC_NUMBER,
              .rows = AM_ROWS,
              .cols = AM_COLS,
              .unit = "-",
              .doc = "aerodynamic model, rows CX CY CZ Cl Cm Cn; CYbdot = AM(2, 19)"},
};

static int setup(fdc_block *b) {
  static const char *const row_names[AM_ROWS] = {"CX", "CY", "CZ", "Cl", "Cm", "Cn"};
  /* b, S and m make k = rho S b / (4 m): a zero or negative one would
     silently flip or void the correction. */
  if (gm1_require_positive(b, P_GM1, GM1_B) != 0 ||
      gm1_require_positive(b, P_GM1, GM1_S) != 0 ||
      gm1_require_positive(b, P_GM1, GM1_M) != 0)
    return -1;
  const double *am = b->p[P_AM].v;
  for (int i = 0; i < AM_ROWS; i++) {
    double c = am[i * AM_COLS + AM_COL_BDOT];
    if (i != AM_ROW_CY && c != 0.0)
      return fdc_block_fail(
          b,
          "AM: xdotcorr restores only the side-force term CYbdot (row 2, "
          "column 19); the bdot^ coefficient of %s (row %d, column 19) "
          "must be 0, got %g",
          row_names[i], i + 1, c);
  }
  return 0;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double *xdot = b->u[IN_XDOT], *yatm = b->u[IN_YATM], *h = b->u[IN_YHLP];
  const double *gm1 = b->p[P_GM1].v;
  double cybdot = b->p[P_AM].v[AM_ROW_CY * AM_COLS + AM_COL_BDOT];
  double k = yatm[YATM_RHO] * gm1[GM1_S] * gm1[GM1_B] / (4.0 * gm1[GM1_M]);
  double *y = b->y[OUT_XDOT];
  const double betadot = xdot[XDOT_BETADOT] / (1.0 - k * cybdot * h[YHLP_COSB]);
  /* Element by element, not memcpy: the 12 ODEs have just written xdot one
     value at a time, and wider loads of them would wait for the stores. */
  for (int i = 0; i < XDOT_WIDTH; i++)
    y[i] = xdot[i];
  y[XDOT_BETADOT] = betadot;
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_xdotcorr = {
    .name = "xdotcorr",
    .summary = "corrects betadot for the side-force term CYbdot (closes the bdot loop)",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
};
