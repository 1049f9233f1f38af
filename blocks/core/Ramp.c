/*
 * Ramp: a signal that starts rising (or falling) at a given time.
 *
 *   y = initial                        for t <  start
 *   y = initial + slope * (t - start)  for t >= start
 *
 * The kink at `start` is an event, so the solver does not step across it.
 *
 * Ports
 *   output y   width 1
 *
 * Parameters
 *   slope     scalar, rate of change from start on (default 1)   [unit of y per s]
 *   start     scalar, time the ramp begins (default 0)           [s]
 *   initial   scalar, value before the ramp (default 0)          [any unit]
 */
#include <math.h>
#include <stddef.h>

#include "fdc/block.h"

enum { P_SLOPE, P_START, P_INITIAL };

enum { OUT_Y };

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y",
               .width = 1,
               .doc = "initial, then rising with slope from start on"},
};

static const fdc_param_spec params[] = {
    [P_SLOPE] = {.name = "slope",
                 .kind = FDC_NUMBER,
                 .rows = 1,
                 .cols = 1,
                 .default_value = "1",
                 .unit = "y/s",
                 .doc = "rate of change from start on"},
    [P_START] = {.name = "start",
                 .kind = FDC_NUMBER,
                 .rows = 1,
                 .cols = 1,
                 .default_value = "0",
                 .unit = "s",
                 .doc = "time the ramp begins"},
    [P_INITIAL] = {.name = "initial",
                   .kind = FDC_NUMBER,
                   .rows = 1,
                   .cols = 1,
                   .default_value = "0",
                   .unit = "",
                   .doc = "value before the ramp"},
};

static fdc_block_status output(fdc_block *b, double t) {
  double start = b->p[P_START].v[0];
  double y = b->p[P_INITIAL].v[0];
  if (*b->t_segment >= start) y += b->p[P_SLOPE].v[0] * (t - start);
  b->y[OUT_Y][0] = y;
  return FDC_BLOCK_OK;
}

static double next_event(const fdc_block *b, double t) {
  double start = b->p[P_START].v[0];
  return t < start ? start : INFINITY;
}

const fdc_block_type fdc_block_Ramp = {
    .name = "Ramp",
    .summary = "ramp y = initial + slope*(t - start) from start on",
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .output = output,
    .next_event = next_event,
};
