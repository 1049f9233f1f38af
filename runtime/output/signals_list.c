/* signals_list.c: the catalogue of loggable signals (see signals_list.h). */
#define _POSIX_C_SOURCE 200809L
#include "signals_list.h"

#include <stdlib.h>
#include <string.h>

#include "build.h"
#include "cli.h"
#include "fdc/status.h"

void fdc_print_signals(const fdc_model *m, FILE *out) {
  fprintf(out, "%d signals (log one with --log NAME, an element with NAME.ELEMENT):\n",
          m->nsignals);
  for (int i = 0; i < m->nsignals; i++) {
    const fdc_signal *s = &m->signals[i];
    const fdc_model_block *mb = &m->blocks[s->block];
    fprintf(out, "\n%s  width %d  from %s (%s)\n", s->name, s->width, mb->path,
            mb->b.type->name);
    int shown = 0;
    for (int a = 0; a < m->naliases; a++)
      if (m->aliases[a].signal == i && strcmp(m->aliases[a].name, s->name) != 0)
        fprintf(out, "%s%s", shown++ ? ", " : "  also: ", m->aliases[a].name);
    if (shown) fputc('\n', out);
    char(*units)[FDC_UNIT_LEN] = s->units;
    int have_units = units != NULL;
    int named = 0;
    for (int k = 0; k < s->width; k++)
      named |= s->elements && s->elements[k] != NULL;
    if (!named && !have_units) continue;
    fprintf(out, "  elements:");
    for (int k = 0; k < s->width; k++) {
      const char *el = s->elements && s->elements[k] ? s->elements[k] : NULL;
      if (el)
        fprintf(out, " %s", el);
      else
        fprintf(out, " [%d]", k + 1);
      if (have_units && units[k][0]) fprintf(out, " (%s)", units[k]);
      if (k + 1 < s->width) fputc(',', out);
    }
    fputc('\n', out);
  }
}

static const char signals_help[] =
    "usage: fdcrun signals DIAGRAM.xml [-I DIR] [--set PATH.PARAM=VALUE]\n"
    "\n"
    "Lists every signal the diagram can log: its name (and the other names it\n"
    "has through subsystem ports), width, element names with their units where\n"
    "the ports declare them, and the block that drives it.\n";

int fdc_cmd_signals(int argc, char **argv) {
  fdc_cli cli;
  int rc = fdc_cli_parse(&cli, argc, argv);
  if (rc != 0) {
    if (rc > 0) fputs(signals_help, stdout);
    fdc_cli_free(&cli);
    return rc > 0 ? FDC_OK : FDC_ERR_USAGE;
  }
  fdc_diag diag;
  fdc_diag_init(&diag, stderr);
  fdc_loader l;
  int status = FDC_ERR_DIAGRAM;
  if (fdc_loader_load(&l, cli.diagram, cli.lib_dirs, cli.nlib_dirs, &diag) == 0) {
    fdc_build_options bo = {.overrides = cli.sets, .noverrides = cli.nsets};
    fdc_netlist nl;
    memset(&nl, 0, sizeof nl);
    fdc_model *m = NULL;
    if (fdc_netlist_from_xml(&nl, &l, cli.sets, cli.nsets, &diag) == 0)
      m = fdc_build(&nl, &bo, &diag);
    fdc_netlist_free(&nl);
    if (m) {
      fdc_print_signals(m, stdout);
      status = fflush(stdout) == 0 ? FDC_OK : FDC_ERR_IO;
      fdc_model_free(m);
    }
  }
  fdc_loader_free(&l);
  fdc_cli_free(&cli);
  return status;
}
