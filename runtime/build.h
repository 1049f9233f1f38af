/*
 * build.h: from loaded XML to an ordered, allocated model.
 *
 * Flattens the subsystem hierarchy (any depth) into primitive block
 * instances, resolves parameters (inline text, or ref= to a subsystem
 * parameter or a data file entry), follows connections through subsystem
 * ports to each input's one driver, resolves widths, and orders the
 * blocks by their direct-feedthrough dependencies. Every problem is
 * reported located at the element that causes it.
 */
#ifndef FDC_BUILD_H
#define FDC_BUILD_H

#include "loader.h"
#include "model.h"

/* A --set PATH.PARAM=VALUE from the command line. */
typedef struct fdc_override {
  const char *key;   /* "ac.aero.AM" */
  const char *value; /* the text */
  int used;
} fdc_override;

typedef struct fdc_build_options {
  fdc_override *overrides;
  int noverrides;
  const char *const *extra_log; /* --log SIGNAL; replaces the diagram's log */
  int nextra_log;
} fdc_build_options;

/* NULL after reporting every error found to diag. */
fdc_model *fdc_build(const fdc_loader *l, const fdc_build_options *opt, fdc_diag *diag);

/*
 * Checks an experiment's times once they are final (after the diagram is
 * read, and again after the command line's --start, --stop, --dt-out) and
 * sets dt_out to its default unless dt_out_given. 0, or -1 after an error
 * located at file:line (file NULL: the command line).
 */
int fdc_experiment_check(fdc_experiment *x, fdc_diag *diag, const char *file, long line);

/* Loads and builds in one call (extra library dirs as for the loader). */
fdc_model *fdc_model_load(const char *path, const char *const *lib_dirs, int nlib_dirs,
                          const fdc_build_options *opt, fdc_diag *diag);

#endif
