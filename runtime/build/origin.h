/*
 * origin.h: which written parameter value set a signal's width, so that a
 * width error caused by a value (an x0 of 11 numbers for a 12-state
 * aircraft, "1800 21,3996" with a decimal comma) is reported where the
 * user wrote the value, naming it.
 */
#ifndef FDC_ORIGIN_H
#define FDC_ORIGIN_H

#include "model.h"
#include "netlist.h"

typedef struct fdc_width_source {
  const fdc_net_origin *origin; /* where the value was written */
  int block;                    /* the block whose parameter it is */
  const char *param;            /* that block's parameter name */
} fdc_width_source;

/*
 * The written value that gave output `port` of block `block` of m (whose
 * blocks are nl's, moved; nl keeps the origins) its
 * width (width numbers), followed back through outputs that keep an
 * input's width (a Gain, a Sum, ...). 1 and *src filled when one number
 * parameter of the source block holds exactly width numbers and was
 * written in a file; 0 when the width has another cause (a type's fixed
 * width, a matrix shape, a default, a --set).
 */
int fdc_width_source_find(const fdc_model *m, const fdc_netlist *nl, int block, int port,
                          int width, fdc_width_source *src);

#endif
