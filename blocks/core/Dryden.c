/*
 * Dryden: the three Dryden gust filters of UDRYD2, VDRYD2 and WDRYD2 in
 * one block, with the intensities and scale lengths as inputs, so that
 * MIL8785C can set them from the height as the aircraft climbs.
 *
 *   H_ug(s) = K / (1 + tau s),   K = sigma_u sqrt(2 L_u / V),  tau = L_u / V
 *   H_vg(s) = (b1 s + b0) / (s^2 + a1 s + a0),  a0 = (V/L_v)^2, a1 = 2 V/L_v,
 *             b0 = sigma_v sqrt(L_v/V) (V/L_v)^2,  b1 = sigma_v sqrt(3 L_v/V) (V/L_v)
 *   H_wg(s)   the same with L_w, sigma_w
 *
 * Each filter is driven by its own element of w, white noise of unit
 * two-sided power spectral density (a WhiteNoise of width 3 with PSD 1).
 * The output is the vector that adds to the Beaver's uwind: the gusts
 * along the body axes and their rates (the rates at the present V, sigma
 * and L, each with a direct term in w). V < 0 is taken as 0; L must stay
 * positive (a nonpositive L stops the run with an error).
 *
 * Ports
 *   input  w      3  unit white noise, one element per axis [-]
 *   input  V      1  airspeed [m/s]
 *   input  sigma  3  sigma_u sigma_v sigma_w [m/s]
 *   input  L      3  L_u L_v L_w [m]
 *   output gust   6  ug vg wg [m/s], ugdot vgdot wgdot [m/s^2]
 */
#include "dryden.h"

enum { IN_W, IN_V, IN_SIGMA, IN_L };
enum { OUT_GUST };
enum { X_U = 0, X_V = 1, X_W = 3, NX = 5 };

static const fdc_port_spec inputs[] = {
    [IN_W] = {.name = "w", .width = 3, .direct = 1, .doc = "unit white noise per axis"},
    [IN_V] = {.name = "V", .width = 1, .direct = 1, .doc = "airspeed"},
    [IN_SIGMA] = {.name = "sigma",
                  .width = 3,
                  .elements = "sigma_u sigma_v sigma_w",
                  .direct = 1,
                  .doc = "RMS gust intensities"},
    [IN_L] = {.name = "L",
              .width = 3,
              .elements = "L_u L_v L_w",
              .direct = 1,
              .doc = "scale lengths"},
};

static const fdc_port_spec outputs[] = {
    [OUT_GUST] = {.name = "gust",
                  .width = 6,
                  .elements = "ug vg wg ugdot vgdot wgdot",
                  .doc = "gusts along the body axes and their rates"},
};

/* g[0..2] the gusts, g[3..5] their rates; dx the state derivatives. */
static void eval(fdc_block *b, double g[6], double dx[NX]) {
  const double *w = b->u[IN_W], *s = b->u[IN_SIGMA], *L = b->u[IN_L];
  double V = b->u[IN_V][0];
  dryden_u_eval(V, L[0], s[0], b->x + X_U, w[0], &g[0], &g[3]);
  dx[X_U] = g[3];
  dryden_vw_eval(V, L[1], s[1], b->x + X_V, w[1], &g[1], &g[4], &dx[X_V + 1]);
  dx[X_V] = b->x[X_V + 1];
  dryden_vw_eval(V, L[2], s[2], b->x + X_W, w[2], &g[2], &g[5], &dx[X_W + 1]);
  dx[X_W] = b->x[X_W + 1];
}

/* A scale length that is not positive has no filter. */
static fdc_block_status check_lengths(fdc_block *b) {
  const double *L = b->u[IN_L];
  for (int a = 0; a < 3; a++)
    if (!(L[a] > 0.0))
      return fdc_block_fail(b, "scale length %s is %g m; it must be positive",
                            a == 0   ? "L_u"
                            : a == 1 ? "L_v"
                                     : "L_w",
                            L[a]);
  return FDC_BLOCK_OK;
}

static fdc_block_status output(fdc_block *b, double t) {
  if (check_lengths(b) != FDC_BLOCK_OK) return FDC_BLOCK_FAIL;
  (void)t;
  double dx[NX];
  eval(b, b->y[OUT_GUST], dx);
  return FDC_BLOCK_OK;
}

static fdc_block_status derivative(fdc_block *b, double t) {
  if (check_lengths(b) != FDC_BLOCK_OK) return FDC_BLOCK_FAIL;
  (void)t;
  double g[6];
  eval(b, g, b->dx);
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Dryden = {
    .name = "Dryden",
    .summary = "Dryden gust filters for three axes, intensities and lengths as inputs",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .nstates = NX,
    .init = dryden_zero_init,
    .output = output,
    .derivative = derivative,
};
