/* origin.c: the written value behind a signal's width (see origin.h). */
#include "origin.h"

#include <stddef.h>

/* The type's declaration of output port (variadic outputs share one). */
static const fdc_port_spec *output_spec(const fdc_block_type *t, int port) {
  if (port < t->noutputs) return &t->outputs[port];
  if ((t->flags & FDC_VARIADIC_OUTPUTS) && t->noutputs == 1) return &t->outputs[0];
  return NULL;
}

int fdc_width_source_find(const fdc_model *m, const fdc_netlist *nl, int block, int port,
                          int width, fdc_width_source *src) {
  /* A chain of same-width blocks is at most every block long. */
  for (int steps = 0;
       steps <= m->nblocks && block >= 0 && block < m->nblocks && block < nl->nblocks;
       steps++) {
    const fdc_model_block *mb = &m->blocks[block];
    const fdc_net_block *nb = &nl->blocks[block];
    const fdc_block_type *t = mb->b.type;
    const fdc_port_spec *spec = t ? output_spec(t, port) : NULL;
    if (!spec || spec->width > 0) return 0;
    if (FDC_IS_SAME_AS_INPUT(spec->width)) {
      int in = FDC_SAME_AS_INPUT_INDEX(spec->width);
      if (in >= mb->b.nin || mb->driver[in] < 0) return 0;
      const fdc_signal *sg = &m->signals[mb->driver[in]];
      port = sg->port;
      block = sg->block;
      continue;
    }
    int found = -1;
    for (int k = 0; k < nb->norigins && k < t->nparams; k++) {
      if (t->params[k].kind != FDC_NUMBER || mb->values[k].count != width) continue;
      if (found >= 0) return 0; /* two candidates: say nothing rather than guess */
      found = k;
    }
    if (found < 0 || !nb->origins[found].at.file) return 0;
    src->origin = &nb->origins[found];
    src->block = block;
    src->param = t->params[found].name;
    return 1;
  }
  return 0;
}
