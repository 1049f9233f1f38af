/*
 * DiscreteGust: the 1-cosine discrete gust of MIL-F-8785C, as an Earth-
 * fixed wind field for BodyWind: the aircraft flies into it.
 *
 * With x the distance from the gust's start along the horizontal direction
 * psi_g, x = (xe - xe0) cos psi_g + (ye - ye0) sin psi_g, and d the gust
 * length:
 *   v(x) = 0                              x < 0
 *   v(x) = (Vm/2) (1 - cos(pi x / d))     0 <= x <= d
 *   v(x) = Vm                             x > d          (shape "ramp")
 * shape "bump" returns to zero over the next d, two such ramps back to
 * back: v(x) = Vm - ramp(x - d) for x > d (0 beyond 2d).
 * Vm is a vector in Earth axes (North, East, down), so one gust may be
 * head-on, lateral or vertical (an updraft has Vm = [0 0 -5], say). The
 * derivative dv/dx = (Vm/2)(pi/d) sin(pi x/d) is continuous, as is the
 * force the gust makes; dW/dxe = dv/dx cos psi_g, dW/dye = dv/dx sin psi_g.
 * Flying along psi_g at ground speed Vg, the gust builds up over d/Vg s.
 *
 * Ports
 *   input  x     12  V alpha beta p q r psi theta phi xe ye H (uses xe, ye [m])
 *   output wind   3  wx wy wz, the wind in Earth axes [m/s]
 *   output grad  12  its derivatives (w.r.t. xe and ye)
 *
 * Parameters
 *   start  xe0 ye0, where the gust begins (default 0 0)          [m]
 *   psi_g  horizontal direction it builds along (default 0: North) [rad]
 *   d      gust length d_m, > 0 (default 50)                       [m]
 *   Vm     amplitude, 3 values in Earth axes (default 0 0 -5)      [m/s]
 *   shape  text: ramp (stays at Vm) or bump (back to 0) (default bump)
 */
#include <string.h>

#include "param.h"
#include "signals.h"
#include "windfield.h"

enum { IN_X };
enum { OUT_WIND, OUT_GRAD };
enum { P_START, P_PSI, P_D, P_VM, P_SHAPE };

static const fdc_port_spec inputs[] = {
    [IN_X] = WIND_X_INPUT_SPEC("aircraft state (uses xe, ye)"),
};

static const fdc_port_spec outputs[] = {
    [OUT_WIND] = WIND_OUTPUT_SPEC,
    [OUT_GRAD] = GRAD_OUTPUT_SPEC,
};

static const fdc_param_spec params[] = {
    [P_START] = {.name = "start",
                 .kind = FDC_NUMBER,
                 .rows = 1,
                 .cols = 2,
                 .default_value = "0 0",
                 .unit = "m",
                 .doc = "xe0 ye0"},
    [P_PSI] = {.name = "psi_g",
               .kind = FDC_NUMBER,
               .rows = 1,
               .cols = 1,
               .default_value = "0",
               .unit = "rad",
               .doc = "horizontal direction the gust builds along"},
    [P_D] = {.name = "d",
             .kind = FDC_NUMBER,
             .rows = 1,
             .cols = 1,
             .default_value = "50",
             .unit = "m",
             .doc = "gust length"},
    [P_VM] = {.name = "Vm",
              .kind = FDC_NUMBER,
              .rows = 1,
              .cols = 3,
              .default_value = "0 0 -5",
              .unit = "m/s",
              .doc = "amplitude in Earth axes"},
    [P_SHAPE] = {.name = "shape",
                 .kind = FDC_TEXT,
                 .rows = 1,
                 .cols = 1,
                 .default_value = "bump",
                 .unit = "",
                 .doc = "ramp or bump"},
};

static int is_bump(const fdc_block *b) { return strcmp(b->p[P_SHAPE].text, "bump") == 0; }

static int setup(fdc_block *b) {
  const char *shape = b->p[P_SHAPE].text;
  if (strcmp(shape, "ramp") != 0 && strcmp(shape, "bump") != 0)
    return fdc_block_fail(b, "shape '%s' is not ramp or bump", shape);
  return param_require_above(b, P_D, 0.0);
}

/* The fraction of Vm at distance x and its slope (per m). */
static void one_minus_cosine(double x, double d, int bump, double *f, double *df) {
  const double pi = 3.141592653589793;
  if (bump && x > d) {
    one_minus_cosine(x - d, d, 0, f, df);
    *f = 1.0 - *f, *df = -*df;
    return;
  }
  if (!(x > 0.0)) {
    *f = 0.0, *df = 0.0;
  } else if (x >= d) {
    *f = 1.0, *df = 0.0;
  } else {
    *f = 0.5 * (1.0 - cos(pi * x / d));
    *df = 0.5 * pi / d * sin(pi * x / d);
  }
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  const double *xs = b->u[IN_X], *start = b->p[P_START].v, *Vm = b->p[P_VM].v;
  double psi = b->p[P_PSI].v[0], c = cos(psi), s = sin(psi);
  double x = (xs[X_XE] - start[0]) * c + (xs[X_YE] - start[1]) * s;
  double f, df;
  one_minus_cosine(x, b->p[P_D].v[0], is_bump(b), &f, &df);
  double *w = b->y[OUT_WIND], *g = b->y[OUT_GRAD];
  grad_zero(g);
  for (int i = 0; i < 3; i++) {
    w[i] = f * Vm[i];
    g[GRAD_XE + i] = df * c * Vm[i];
    g[GRAD_YE + i] = df * s * Vm[i];
  }
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_DiscreteGust = {
    .name = "DiscreteGust",
    .summary = "MIL-F-8785C 1-cosine discrete gust, fixed in the Earth frame",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
};
