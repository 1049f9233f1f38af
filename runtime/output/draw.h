/*
 * draw.h: a picture of a diagram with Graphviz's layout library (cgraph
 * and gvc): `fdcrun draw DIAGRAM.xml -o diagram.svg` (SVG, PDF, PNG, or
 * the Graphviz graph itself as .dot).
 *
 * Every block is a box with its input ports on the left and its outputs
 * on the right; every <connect> is an arrow from port to port labelled
 * with the signal it carries; a subsystem that is opened is a frame
 * (Graphviz cluster) around its own blocks, with its ports as small
 * arrow-shaped nodes on its edge, so FDC's Level 1 / Level 2 nesting
 * shows. --depth N opens subsystems N levels deep (0: the top level's
 * blocks only); --focus PATH draws one subsystem's inside.
 *
 * In SVG, nodes carry the class "block" or "port", frames "subsystem" and
 * arrows "connection", so a picture can be checked by reading it.
 */
#ifndef FDC_DRAW_H
#define FDC_DRAW_H

#include <stddef.h>

#include "loader.h"
#include "options.h"

typedef struct fdc_draw_opts {
  int depth;         /* subsystem levels to open; < 0: all */
  const char *focus; /* a subsystem's path, or NULL for the whole diagram */
  const char *title; /* the diagram's name */
  /* Counted while drawing. */
  int blocks, ports, connections, subsystems;
} fdc_draw_opts;

/* Draws the loaded diagram to path (the format by its extension), written
   whole or not at all. 0, or -1 with err. */
int fdc_draw(const fdc_loader *l, fdc_draw_opts *o, const char *path, char *err,
             size_t len);

/* `fdcrun draw ...`; argv[0] is "draw". Returns the exit code. */
int fdc_cmd_draw(int argc, char **argv);

/* draw's own options (besides fdc_cli_options). */
const fdc_option *fdc_draw_options(void);

#endif
