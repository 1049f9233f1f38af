/*
 * widths.h: the `widths` parameter of Mux and Demux, a list of port widths.
 */
#ifndef FDC_BLOCKS_WIDTHS_H
#define FDC_BLOCKS_WIDTHS_H

#include "fdc/block.h"

/*
 * Checks w (one integer from 1 to FDC_MAX_WIDTH per port, at most
 * FDC_MAX_PORTS ports, FDC_MAX_WIDTH in all), writes them to ports[] and
 * returns their sum, or -1 with the block's message set. `kind` is
 * "inputs" or "outputs", for the message.
 */
static inline int widths_read(fdc_block *b, const fdc_value *w, int *ports,
                              const char *kind) {
  if (w->count > FDC_MAX_PORTS)
    return fdc_block_fail(b, "widths asks for %d %s; at most %d allowed", w->count, kind,
                          FDC_MAX_PORTS);
  int total = 0;
  for (int i = 0; i < w->count; i++) {
    double d = w->v[i];
    if (d < 1 || d > FDC_MAX_WIDTH || d != (int)d)
      return fdc_block_fail(
          b, "widths[%d] is %g; each width must be an integer from 1 to %d", i + 1, d,
          FDC_MAX_WIDTH);
    ports[i] = (int)d;
    total += (int)d;
  }
  if (total > FDC_MAX_WIDTH)
    return fdc_block_fail(b, "the widths add up to %d; at most %d allowed", total,
                          FDC_MAX_WIDTH);
  return total;
}

#endif
