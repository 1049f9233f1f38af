/*
 * Step: a step from one value to another at a given time.
 *
 *   y = initial   for t <  time
 *   y = final     for t >= time
 *
 * The switch is an event: the solver stops at `time` and restarts with
 * the new value, so the jump is exact.
 *
 * Ports
 *   output y   width = number of elements of initial (= of final)
 *
 * Parameters
 *   time      scalar, time of the step (default 1)           [s]
 *   initial   scalar or vector, value before the step (default 0)   [any unit]
 *   final     scalar or vector of the same length as initial,
 *             value from the step on (default 1)                    [any unit]
 */
#include <math.h>
#include <string.h>

#include "fdc/block.h"

enum { P_TIME, P_INITIAL, P_FINAL };

enum { OUT_Y };

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y",
               .width = 0,
               .doc = "initial before the step, final from it on"},
};

static const fdc_param_spec params[] = {
    [P_TIME] = {.name = "time",
                .kind = FDC_NUMBER,
                .rows = 1,
                .cols = 1,
                .default_value = "1",
                .unit = "s",
                .doc = "time of the step"},
    [P_INITIAL] = {.name = "initial",
                   .kind = FDC_NUMBER,
                   .rows = 1,
                   .cols = FDC_ANY_SIZE,
                   .default_value = "0",
                   .unit = "",
                   .doc = "value before the step"},
    [P_FINAL] = {.name = "final",
                 .kind = FDC_NUMBER,
                 .rows = 1,
                 .cols = FDC_ANY_SIZE,
                 .default_value = "1",
                 .unit = "",
                 .doc = "value from the step on"},
};

static int setup(fdc_block *b) {
  if (b->p[P_INITIAL].count != b->p[P_FINAL].count)
    return fdc_block_fail(b, "initial has %d values but final has %d; they must match",
                          b->p[P_INITIAL].count, b->p[P_FINAL].count);
  b->out_width[OUT_Y] = b->p[P_INITIAL].count;
  return 0;
}

static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  int stepped = *b->t_segment >= b->p[P_TIME].v[0];
  const double *v = b->p[stepped ? P_FINAL : P_INITIAL].v;
  memcpy(b->y[OUT_Y], v, (size_t)b->out_width[OUT_Y] * sizeof(double));
  return FDC_BLOCK_OK;
}

static double next_event(const fdc_block *b, double t) {
  double time = b->p[P_TIME].v[0];
  return t < time ? time : INFINITY;
}

const fdc_block_type fdc_block_Step = {
    .name = "Step",
    .summary = "step from initial to final at a given time",
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .setup = setup,
    .output = output,
    .next_event = next_event,
};
