/*
 * Pulse: a single rectangular pulse.
 *
 *   y = amplitude   for start <= t < start + width
 *   y = base        otherwise
 *
 * Both edges are events, so the solver stops exactly on them.
 *
 * Ports
 *   output y   width 1
 *
 * Parameters
 *   start       scalar, time the pulse begins (default 1)   [s]
 *   width       scalar > 0, duration of the pulse (default 1)   [s]
 *   amplitude   scalar, value during the pulse (default 1)   [any unit]
 *   base        scalar, value outside the pulse (default 0)   [unit of amplitude]
 */
#include <math.h>
#include <stddef.h>

#include "fdc/block.h"
#include "param.h"

enum { P_START, P_WIDTH, P_AMPLITUDE, P_BASE };

enum { OUT_Y };

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y",
               .width = 1,
               .doc = "amplitude during the pulse, base otherwise"},
};

static const fdc_param_spec params[] = {
    [P_START] = {.name = "start",
                 .kind = FDC_NUMBER,
                 .rows = 1,
                 .cols = 1,
                 .default_value = "1",
                 .unit = "s",
                 .doc = "time the pulse begins"},
    [P_WIDTH] = {.name = "width",
                 .kind = FDC_NUMBER,
                 .rows = 1,
                 .cols = 1,
                 .default_value = "1",
                 .unit = "s",
                 .doc = "duration of the pulse"},
    [P_AMPLITUDE] = {.name = "amplitude",
                     .kind = FDC_NUMBER,
                     .rows = 1,
                     .cols = 1,
                     .default_value = "1",
                     .unit = "",
                     .doc = "value during the pulse"},
    [P_BASE] = {.name = "base",
                .kind = FDC_NUMBER,
                .rows = 1,
                .cols = 1,
                .default_value = "0",
                .unit = "",
                .doc = "value outside the pulse"},
};

static int setup(fdc_block *b) { return param_require_above(b, P_WIDTH, 0); }

/* Output and next_event must compute the trailing edge identically, so the
   segment the solver starts there compares equal to it. */
static double end_time(const fdc_block *b) {
  return b->p[P_START].v[0] + b->p[P_WIDTH].v[0];
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  double ts = *b->t_segment;
  int on = ts >= b->p[P_START].v[0] && ts < end_time(b);
  b->y[OUT_Y][0] = b->p[on ? P_AMPLITUDE : P_BASE].v[0];
  return FDC_BLOCK_OK;
}

static double next_event(const fdc_block *b, double t) {
  if (t < b->p[P_START].v[0]) return b->p[P_START].v[0];
  if (t < end_time(b)) return end_time(b);
  return INFINITY;
}

const fdc_block_type fdc_block_Pulse = {
    .name = "Pulse",
    .summary = "rectangular pulse of given start, width and amplitude",
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
    .next_event = next_event,
};
