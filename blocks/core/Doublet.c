/*
 * Doublet: the FDC test input, a positive then a negative block of equal
 * duration.
 *
 *   y = +amplitude   for start         <= t < start + width
 *   y = -amplitude   for start + width <= t < start + 2 width
 *   y = 0            otherwise
 *
 * The three edges are events, so the solver stops exactly on them.
 *
 * Ports
 *   output y   width 1
 *
 * Parameters
 *   start       scalar, time the doublet begins (default 1)   [s]
 *   width       scalar > 0, duration of each half (default 1)   [s]
 *   amplitude   scalar, height of the halves (default 1)   [any unit]
 */
#include <math.h>
#include <stddef.h>

#include "fdc/block.h"
#include "param.h"

enum { P_START, P_WIDTH, P_AMPLITUDE };

enum { OUT_Y };

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y", .width = 1, .doc = "+amplitude, then -amplitude, else 0"},
};

static const fdc_param_spec params[] = {
    [P_START] = {.name = "start",
                 .kind = FDC_NUMBER,
                 .rows = 1,
                 .cols = 1,
                 .default_value = "1",
                 .unit = "s",
                 .doc = "time the doublet begins"},
    [P_WIDTH] = {.name = "width",
                 .kind = FDC_NUMBER,
                 .rows = 1,
                 .cols = 1,
                 .default_value = "1",
                 .unit = "s",
                 .doc = "duration of each half"},
    [P_AMPLITUDE] = {.name = "amplitude",
                     .kind = FDC_NUMBER,
                     .rows = 1,
                     .cols = 1,
                     .default_value = "1",
                     .unit = "",
                     .doc = "height of the halves"},
};

static int setup(fdc_block *b) { return param_require_above(b, P_WIDTH, 0); }

/* The edges, computed in one place so that output compares the segment
   start against exactly the times next_event handed to the solver. */
static void edges(const fdc_block *b, double e[3]) {
  double start = b->p[P_START].v[0], width = b->p[P_WIDTH].v[0];
  e[0] = start;
  e[1] = start + width;
  e[2] = start + 2.0 * width;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  double e[3], ts = *b->t_segment, a = b->p[P_AMPLITUDE].v[0];
  edges(b, e);
  b->y[OUT_Y][0] = ts < e[0] ? 0.0 : ts < e[1] ? a : ts < e[2] ? -a : 0.0;
  return FDC_BLOCK_OK;
}

static double next_event(const fdc_block *b, double t) {
  double e[3];
  edges(b, e);
  for (int i = 0; i < 3; i++)
    if (t < e[i]) return e[i];
  return INFINITY;
}

const fdc_block_type fdc_block_Doublet = {
    .name = "Doublet",
    .summary = "doublet: +amplitude then -amplitude, each for width seconds",
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
    .next_event = next_event,
};
