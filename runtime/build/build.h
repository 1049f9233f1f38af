/*
 * build.h: from a netlist to an ordered, allocated model.
 *
 * Takes a netlist (netlist.h; its instances are moved into the model).
 * Gives a model (model.h): one signal per output with its width and
 * names, the blocks in an evaluation order that respects their direct
 * feedthrough, the state vector with its names, every block initialised,
 * and the experiment, log and stop settings read from the netlist's
 * text. Every problem is reported located where it was written.
 */
#ifndef FDC_BUILD_H
#define FDC_BUILD_H

#include "model.h"
#include "netlist_xml.h"

typedef struct fdc_build_options {
  fdc_override *overrides;
  int noverrides;
  const char *const *extra_log; /* --log SIGNAL; replaces the diagram's log */
  int nextra_log;
  fdc_plan_kind plan;           /* the fast plan (0) or the reference plan */
  const fdc_run_overrides *run; /* the command line's run settings, or NULL */
} fdc_build_options;

/* NULL after reporting every error found to diag. The caller still frees
   nl (fdc_netlist_free). opt's overrides are the netlist reader's. */
fdc_model *fdc_build(fdc_netlist *nl, const fdc_build_options *opt, fdc_diag *diag);

/* Loads, reads the netlist and builds in one call (extra library dirs as
   for the loader). */
fdc_model *fdc_model_load(const char *path, const char *const *lib_dirs, int nlib_dirs,
                          const fdc_build_options *opt, fdc_diag *diag);

#endif
