/* plot_cmd.c: `fdcrun plot` (see plot.h). */
#define _POSIX_C_SOURCE 200809L
#include "plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fdc/status.h"
#include "build.h"
#include "loader.h"

void fdc_diagram_title(const char *path, char *buf, size_t len) {
  fdc_diag quiet;
  fdc_diag_init(&quiet, NULL);
  if (len) buf[0] = '\0';
  xmlDoc *doc = fdc_read_xml_file(path, "diagram", &quiet);
  if (!doc) return;
  char *name = fdc_attr(xmlDocGetRootElement(doc), "name");
  if (name) snprintf(buf, len, "%s", name);
  xmlFree(name);
  xmlFreeDoc(doc);
}

static const char plot_help[] =
    "usage: fdcrun plot RUN.csv [RUN2.csv ...] -o FILE.pdf|.svg|.png [options]\n"
    "\n"
    "Plots runs written by fdcrun. Without --signal: FDC's standard panels, found\n"
    "by element name (V; alpha, beta; p q r; psi theta phi; H; the ground track\n"
    "xe/ye; the control deflections and engine inputs; the load factors Ax Ay Az),\n"
    "those the runs logged. Several runs are overlaid, with a legend.\n"
    "\n"
    "  -o FILE            the picture; its extension chooses PDF, SVG or PNG\n"
    "  --signal A,B       these columns (or signals: beaver.x gives its elements),\n"
    "                     one panel each (repeatable)\n"
    "  --overlay          the signals of --signal in one panel\n"
    "  --from T --to T    the time range [s]\n"
    "  --rad              angles in rad and rates in rad/s (default degrees)\n"
    "  --title TEXT       the page's title (default the diagram's name, else the\n"
    "                     first file's name)\n"
    "  --diagram FILE     the diagram that wrote the runs: the axes get the units\n"
    "                     its ports declare (a CSV has none of its own; without\n"
    "                     it only angles and rates, in rad, are known)\n"
    "  -I DIR             add DIR to the library path of --diagram\n";

static int add_list(char ***list, int *n, const char *text) {
  const char *p = text;
  while (*p) {
    size_t k = strcspn(p, ",");
    if (k > 0) {
      char **g = realloc(*list, (size_t)(*n + 1) * sizeof *g);
      if (!g) return -1;
      *list = g;
      if (!(g[*n] = strndup(p, k))) return -1;
      (*n)++;
    }
    p += k;
    if (*p == ',') p++;
  }
  return 0;
}

/* The command line of `fdcrun plot`. */
typedef struct plot_args {
  fdc_plot_opts o;
  const char *output;
  const char **files;
  int nfiles;
  char **signals;
  int nsignals;
  const char *diagram;
  const char **lib_dirs;
  int nlib_dirs;
  char title[256];
} plot_args;

static void plot_args_free(plot_args *a) {
  for (int i = 0; i < a->nsignals; i++)
    free(a->signals[i]);
  free(a->signals);
  free(a->files);
  free(a->lib_dirs);
}

/* Option a (with its value next, NULL when none follows) into pa. The
   arguments it took (1 or 2), or -1 with the exit code in *status. */
static int plot_option(plot_args *pa, const char *a, const char *next, int *status) {
  int value = strcmp(a, "-o") == 0 || strcmp(a, "--signal") == 0 ||
              strcmp(a, "--from") == 0 || strcmp(a, "--to") == 0 ||
              strcmp(a, "--title") == 0 || strcmp(a, "--diagram") == 0 ||
              strcmp(a, "-I") == 0;
  *status = FDC_ERR_USAGE;
  if (value && !next) {
    fprintf(stderr, "fdcrun: plot: %s needs a value\n", a);
    return -1;
  }
  if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
    fputs(plot_help, stdout);
    *status = FDC_OK;
    return -1;
  } else if (strcmp(a, "-o") == 0) {
    pa->output = next;
  } else if (strcmp(a, "--signal") == 0) {
    if (add_list(&pa->signals, &pa->nsignals, next) != 0) {
      *status = FDC_ERR_MEMORY;
      return -1;
    }
  } else if (strcmp(a, "--from") == 0 || strcmp(a, "--to") == 0) {
    char *end;
    double d = strtod(next, &end);
    if (end == next || *end || !isfinite(d)) {
      fprintf(stderr, "fdcrun: plot: %s '%s': not a finite number\n", a, next);
      return -1;
    }
    if (a[2] == 'f')
      pa->o.from = d, pa->o.has_from = 1;
    else
      pa->o.to = d, pa->o.has_to = 1;
  } else if (strcmp(a, "--diagram") == 0) {
    pa->diagram = next;
  } else if (strcmp(a, "-I") == 0) {
    pa->lib_dirs[pa->nlib_dirs++] = next;
  } else if (strcmp(a, "--title") == 0) {
    pa->o.title = next;
  } else if (strcmp(a, "--overlay") == 0) {
    pa->o.overlay = 1;
  } else if (strcmp(a, "--rad") == 0) {
    pa->o.radians = 1;
  } else if (a[0] == '-' && a[1]) {
    fprintf(stderr, "fdcrun: plot: unknown option '%s' (see fdcrun plot --help)\n", a);
    return -1;
  } else {
    pa->files[pa->nfiles++] = a;
  }
  return 1 + value;
}

/* Reads argv into pa and checks it. 0, or -1 with the exit code in *status. */
static int plot_parse(plot_args *pa, int argc, char **argv, int *status) {
  memset(pa, 0, sizeof *pa);
  pa->files = calloc((size_t)argc + 1, sizeof *pa->files);
  pa->lib_dirs = calloc((size_t)argc + 1, sizeof *pa->lib_dirs);
  if (!pa->files || !pa->lib_dirs) {
    *status = FDC_ERR_MEMORY;
    return -1;
  }
  for (int i = 1; i < argc;) {
    int took = plot_option(pa, argv[i], i + 1 < argc ? argv[i + 1] : NULL, status);
    if (took < 0) return -1;
    i += took;
  }
  *status = FDC_ERR_USAGE;
  if (pa->nfiles == 0 || !pa->output) {
    fprintf(stderr,
            "fdcrun: plot: give the run%s to plot and -o FILE (see fdcrun plot "
            "--help)\n",
            pa->nfiles ? "" : "s");
    return -1;
  }
  if (!fdc_plot_format_ok(pa->output)) {
    fprintf(stderr,
            "fdcrun: plot: %s: cannot tell the format: give a name ending in "
            ".pdf, .svg or .png\n",
            pa->output);
    return -1;
  }
  if (pa->o.has_from && pa->o.has_to && !(pa->o.to > pa->o.from)) {
    fprintf(stderr, "fdcrun: plot: --to must be after --from\n");
    return -1;
  }
  pa->o.signals = pa->signals;
  pa->o.nsignals = pa->nsignals;
  return 0;
}

/* The units of the runs' columns from pa->diagram, and its name as the
   default title. 0, or the exit code after the loader's messages. */
static int units_from_diagram(plot_args *pa, fdc_table *runs) {
  if (!pa->diagram) return FDC_OK;
  fdc_diag diag;
  fdc_diag_init(&diag, stderr);
  fdc_model *m = fdc_model_load(pa->diagram, pa->lib_dirs, pa->nlib_dirs, NULL, &diag);
  if (!m) return fdc_diag_status(&diag);
  for (int i = 0; i < pa->nfiles; i++)
    fdc_table_units_from_model(&runs[i], m);
  fdc_model_free(m);
  fdc_diagram_title(pa->diagram, pa->title, sizeof pa->title);
  if (!pa->o.title && pa->title[0]) pa->o.title = pa->title;
  return FDC_OK;
}

int fdc_cmd_plot(int argc, char **argv) {
  plot_args pa;
  int status;
  if (plot_parse(&pa, argc, argv, &status) != 0) {
    plot_args_free(&pa);
    return status;
  }
  char err[1200];
  fdc_table *runs = calloc((size_t)pa.nfiles, sizeof *runs);
  status = runs ? FDC_OK : FDC_ERR_MEMORY;
  for (int i = 0; status == FDC_OK && i < pa.nfiles; i++)
    if (fdc_table_read_csv(&runs[i], pa.files[i], err, sizeof err) != 0) {
      fprintf(stderr, "fdcrun: %s\n", err);
      status = FDC_ERR_IO;
    }
  if (status == FDC_OK) status = units_from_diagram(&pa, runs);
  if (status == FDC_OK &&
      fdc_plot_runs(runs, pa.nfiles, &pa.o, pa.output, err, sizeof err) != 0) {
    fprintf(stderr, "fdcrun: plot: %s\n", err);
    /* A signal the runs lack is the command line's mistake. */
    status = strstr(err, "cannot write") || strstr(err, "write failed") ? FDC_ERR_IO
                                                                        : FDC_ERR_USAGE;
  }
  for (int i = 0; runs && i < pa.nfiles; i++)
    fdc_table_free(&runs[i]);
  free(runs);
  plot_args_free(&pa);
  return status;
}
