/*
 * windfield.h: what the wind-field blocks (Cwind, BLwind, DiscreteGust,
 * Microburst) give BodyWind, declared once.
 *
 * A wind field is the wind in Earth axes (x North, y East, z down) as a
 * function of the aircraft's position (xe, ye, H) and time, given with its
 * partial derivatives, so that BodyWind can form the rate of change along
 * the flight path, dW/dt = dW/dxe xedot + dW/dye yedot + dW/dH Hdot + dW/dt.
 * Fields add: sum their wind outputs and their grad outputs.
 *
 *   wind  3   wx wy wz                         [m/s]
 *   grad  12  dW/dxe, dW/dye, dW/dH (3 each)   [1/s]
 *             and dW/dt (3)                    [m/s^2]
 */
#ifndef FDC_BLOCKS_WINDFIELD_H
#define FDC_BLOCKS_WINDFIELD_H

#include <math.h>

#include "fdc/block.h"
#include "signals.h"

#define WIND_ELEMENTS "wx wy wz"
#define GRAD_ELEMENTS                                                                    \
  "dwx_dxe dwy_dxe dwz_dxe dwx_dye dwy_dye dwz_dye dwx_dH dwy_dH dwz_dH "                \
  "dwx_dt dwy_dt dwz_dt"

enum { WIND_WIDTH = 3 };
/* Offsets of the four 3-vectors in grad. */
enum { GRAD_XE = 0, GRAD_YE = 3, GRAD_H = 6, GRAD_T = 9, GRAD_WIDTH = 12 };

/* A field's input: the aircraft state, of which it reads the position. */
#define WIND_X_INPUT_SPEC(uses)                                                          \
  { .name = "x", .width = X_WIDTH, .elements = X_ELEMENTS, .direct = 1, .doc = uses }

#define WIND_OUTPUT_SPEC                                                                 \
  {                                                                                      \
    .name = "wind", .width = WIND_WIDTH, .elements = WIND_ELEMENTS,                      \
    .doc = "wind in Earth axes (North, East, down)"                                      \
  }
#define GRAD_OUTPUT_SPEC                                                                 \
  {                                                                                      \
    .name = "grad", .width = GRAD_WIDTH, .elements = GRAD_ELEMENTS,                      \
    .doc = "its derivatives w.r.t. xe, ye, H and t"                                      \
  }

/*
 * FDC's wind direction convention: speed Vw, psi_w the direction the wind
 * comes from (pi: blowing to the North), gamma_w > 0 for an upward wind.
 * The unit vector the wind blows along, in Earth axes:
 *   -[cos gamma_w cos psi_w, cos gamma_w sin psi_w, sin gamma_w].
 */
static inline void wind_direction(double psi_w, double gamma_w, double d[3]) {
  d[0] = -cos(gamma_w) * cos(psi_w);
  d[1] = -cos(gamma_w) * sin(psi_w);
  d[2] = -sin(gamma_w);
}

static inline void grad_zero(double *g) {
  for (int i = 0; i < GRAD_WIDTH; i++)
    g[i] = 0.0;
}

#endif
