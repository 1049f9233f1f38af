/*
 * Sine: a sine wave.
 *
 *   y = bias + amplitude * sin(frequency * t + phase)
 *
 * Ports
 *   output y   width 1
 *
 * Parameters
 *   amplitude   scalar (default 1)                   [any unit]
 *   frequency   scalar, angular frequency (default 1)   [rad/s]
 *   phase       scalar, phase at t = 0 (default 0)      [rad]
 *   bias        scalar, offset (default 0)              [unit of amplitude]
 */
#include <math.h>
#include <stddef.h>

#include "fdc/block.h"

enum { P_AMPLITUDE, P_FREQUENCY, P_PHASE, P_BIAS };

enum { OUT_Y };

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y",
               .width = 1,
               .doc = "bias + amplitude*sin(frequency*t + phase)"},
};

static const fdc_param_spec params[] = {
    [P_AMPLITUDE] = {.name = "amplitude",
                     .kind = FDC_NUMBER,
                     .rows = 1,
                     .cols = 1,
                     .default_value = "1",
                     .unit = "",
                     .doc = "amplitude"},
    [P_FREQUENCY] = {.name = "frequency",
                     .kind = FDC_NUMBER,
                     .rows = 1,
                     .cols = 1,
                     .default_value = "1",
                     .unit = "rad/s",
                     .doc = "angular frequency"},
    [P_PHASE] = {.name = "phase",
                 .kind = FDC_NUMBER,
                 .rows = 1,
                 .cols = 1,
                 .default_value = "0",
                 .unit = "rad",
                 .doc = "phase at t = 0"},
    [P_BIAS] = {.name = "bias",
                .kind = FDC_NUMBER,
                .rows = 1,
                .cols = 1,
                .default_value = "0",
                .unit = "",
                .doc = "offset"},
};

static fdc_block_status output(fdc_block *b, double t) {
  const fdc_value *p = b->p;
  b->y[OUT_Y][0] = p[P_BIAS].v[0] +
                   p[P_AMPLITUDE].v[0] * sin(p[P_FREQUENCY].v[0] * t + p[P_PHASE].v[0]);
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Sine = {
    .name = "Sine",
    .summary = "sine wave y = bias + amplitude*sin(frequency*t + phase)",
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .output = output,
};
