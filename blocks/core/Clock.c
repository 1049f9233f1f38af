/*
 * Clock: the simulation time as a signal.
 *
 *   y = t
 *
 * Ports
 *   output y   width 1 (element t)   [s]
 *
 * Parameters
 *   none
 */
#include "fdc/block.h"

enum { OUT_Y };

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y",
               .width = 1,
               .elements = "t",
               .doc = "the simulation time [s]"},
};

static fdc_block_status output(fdc_block *b, double t) {
  b->y[OUT_Y][0] = t;
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Clock = {
    .name = "Clock",
    .summary = "simulation time y = t",
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .output = output,
};
