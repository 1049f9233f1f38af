/*
 * builder.h: what the files of the model build (build.c, order.c,
 * log_stops.c) share: the builder's state while fdc_build runs and its
 * steps. Not part of build.h's contract.
 */
#ifndef FDC_BUILDER_H
#define FDC_BUILDER_H

#include "build.h"

/* Errors after which reading the log and stop settings stops. */
#define MAX_ERRORS 50

typedef struct builder {
  fdc_netlist *nl;
  const fdc_build_options *opt;
  fdc_diag *diag;
  fdc_model *m;
  int oom; /* memory ran out (said once) */
} builder;

#define ERR(place, ...) fdc_error_at(bd->diag, (place)->file, (place)->line, __VA_ARGS__)

/* 1 when so many errors were found that building stops. */
int builder_stop(const builder *bd);
/* Memory ran out: said once. -1. */
int builder_out_of_memory(builder *bd);

/* The blocks' evaluation order into bd->m (order.c). 0, or -1 after an
   error (an algebraic loop, memory). */
int builder_sort_blocks(builder *bd);
/* The log: --log's signals, else the netlist's <log>, else every state by
   its signal (log_stops.c). 0, or -1 after an error. */
int builder_read_log(builder *bd);
/* The netlist's <stop> conditions (log_stops.c). 0, or -1 after an error. */
int builder_read_stops(builder *bd);

#endif
