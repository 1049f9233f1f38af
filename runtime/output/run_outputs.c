/* run_outputs.c: MAT file, plot and progress of a run (see run_outputs.h). */
#define _POSIX_C_SOURCE 200809L
#include "run_outputs.h"

#include <stdlib.h>
#include <string.h>

#include "fdc/status.h"
#include "outfile.h"
#include "results.h"

static int run_outputs_option(void *ctx, const char *opt, const char *arg) {
  fdc_run_outputs *r = ctx;
  if (strcmp(opt, "--quiet") == 0 || strcmp(opt, "-q") == 0) {
    r->quiet = 1;
    return 1;
  }
  if (strcmp(opt, "--mat73") == 0) {
    r->mat73 = 1;
    return 1;
  }
  if (strcmp(opt, "--plot") == 0) {
    if (!arg) {
      fprintf(stderr, "fdcrun: --plot needs a value\n");
      return -1;
    }
    if (!fdc_plot_format_ok(arg)) {
      fprintf(stderr,
              "fdcrun: --plot %s: cannot tell the format: give a name ending in .pdf, "
              ".svg or .png\n",
              arg);
      return -1;
    }
    r->plot = arg;
    return 2;
  }
  return 0;
}

const fdc_option fdc_run_outputs_options[] = {
    {"plot", 0, "FILE", "plot the run (FDC's standard panels) as PDF, SVG or PNG",
     run_outputs_option},
    {"quiet", 'q', NULL, "no progress line (shown on a terminal for runs over 1 s)",
     run_outputs_option},
    {"mat73", 0, NULL, "the MAT file as MAT 7.3 (HDF5), written as the run goes",
     run_outputs_option},
    {NULL, 0, NULL, NULL, NULL},
};

int fdc_run_outputs_claims(const char *output) {
  char ext[8];
  return output && strcmp(fdc_file_extension(output, ext, sizeof ext), "mat") == 0;
}

static int begin(void *ctx, const fdc_model *m) {
  fdc_run_outputs *r = ctx;
  if (r->inner && r->inner->begin(r->inner->ctx, m) != 0) return 1;
  if (r->to_mat && fdc_mat_begin(&r->mat, m) != 0) return 1;
  if (r->plot) {
    int n = 1;
    for (int i = 0; i < m->nlog; i++)
      n += m->log[i].element < 0 ? m->signals[m->log[i].signal].width : 1;
    char **names = calloc((size_t)n, sizeof *names);
    r->row = calloc((size_t)n, sizeof *r->row);
    int ok = names && r->row;
    if (ok) names[0] = "time";
    for (int i = 0, k = 1; ok && i < m->nlog; i++) {
      const fdc_signal *s = &m->signals[m->log[i].signal];
      int e0 = m->log[i].element < 0 ? 0 : m->log[i].element;
      int e1 = m->log[i].element < 0 ? s->width : e0 + 1;
      for (int e = e0; ok && e < e1; e++) {
        char buf[400];
        fdc_element_name_as(s, m->log[i].name, e, buf, sizeof buf);
        ok = (names[k++] = strdup(buf)) != NULL;
      }
    }
    ok = ok && fdc_table_init(&r->log, "", n, names) == 0;
    /* The plot labels the axes with the model's units. */
    for (int i = 0, k = 1; ok && i < m->nlog; i++) {
      const fdc_signal *s = &m->signals[m->log[i].signal];
      int e0 = m->log[i].element < 0 ? 0 : m->log[i].element;
      int e1 = m->log[i].element < 0 ? s->width : e0 + 1;
      for (int e = e0; ok && e < e1; e++, k++)
        ok = !s->units || fdc_table_set_unit(&r->log, k, s->units[e]) == 0;
    }
    for (int i = 1; names && i < n; i++)
      free(names[i]);
    free(names);
    /* Without memory for the plot's copy the run goes on; the plot says so. */
    r->recording = ok;
  }
  return 0;
}

static int row(void *ctx, const fdc_model *m, double t) {
  fdc_run_outputs *r = ctx;
  if (r->inner && r->inner->row(r->inner->ctx, m, t) != 0) return 1;
  if (r->to_mat && fdc_mat_row(&r->mat, m, t) != 0) return 1;
  if (r->recording) {
    double *v = r->row;
    *v++ = t;
    for (int i = 0; i < m->nlog; i++) {
      const fdc_signal *s = &m->signals[m->log[i].signal];
      if (m->log[i].element >= 0)
        *v++ = s->data[m->log[i].element];
      else
        for (int e = 0; e < s->width; e++)
          *v++ = s->data[e];
    }
    if (fdc_table_add_row(&r->log, r->row) != 0) r->recording = 0;
  }
  fdc_progress_update(&r->progress, t);
  return 0;
}

const fdc_sink *fdc_run_outputs_begin(fdc_run_outputs *r, fdc_model *m,
                                      const char *diagram, const char *output,
                                      const fdc_sink *csv) {
  r->inner = csv;
  r->diagram = diagram;
  r->to_mat = fdc_run_outputs_claims(output);
  if (r->to_mat && fdc_mat_init(&r->mat, output, r->mat73) != 0) {
    fprintf(stderr, "fdcrun: %s\n", r->mat.message);
    fdc_mat_abandon(&r->mat);
    return NULL;
  }
  fdc_progress_init(&r->progress, stderr, m->run.start, m->run.stop, r->quiet);
  r->sink.begin = begin;
  r->sink.row = row;
  r->sink.ctx = r;
  return &r->sink;
}

int fdc_run_outputs_finish(fdc_run_outputs *r, fdc_model *m, int code) {
  fdc_progress_done(&r->progress);
  if (r->to_mat) {
    if (fdc_mat_finish(&r->mat, m) != 0) {
      fprintf(stderr, "fdcrun: %s\n", r->mat.message);
      code = FDC_ERR_IO;
    } else if (!r->quiet && code != FDC_OK) {
      fprintf(stderr, "fdcrun: %ld rows written to %s\n", r->mat.rows, r->mat.file.path);
    }
  }
  if (r->plot) {
    char err[1200], title[400];
    fdc_diagram_title(r->diagram, title, sizeof title);
    fdc_plot_opts o;
    memset(&o, 0, sizeof o);
    o.title = title[0] ? title : r->diagram;
    free(r->log.label);
    r->log.label = strdup(r->diagram);
    if (!r->recording) {
      fprintf(stderr, "fdcrun: --plot %s: out of memory for the run's rows\n", r->plot);
      code = code == FDC_OK ? FDC_ERR_MEMORY : code;
    } else if (r->log.rows == 0) {
      fprintf(stderr, "fdcrun: --plot %s: the run made no rows\n", r->plot);
      code = code == FDC_OK ? FDC_ERR_IO : code;
    } else if (fdc_plot_runs(&r->log, 1, &o, r->plot, err, sizeof err) != 0) {
      fprintf(stderr, "fdcrun: --plot: %s\n", err);
      code = code == FDC_OK ? FDC_ERR_IO : code;
    }
  }
  fdc_table_free(&r->log);
  free(r->row);
  r->row = NULL;
  return code;
}

int fdc_lin_mat_output(const char *output) { return fdc_run_outputs_claims(output); }

int fdc_lin_results(const fdc_linear *lin, const fdc_mode *modes, int nmodes,
                    const char *output, const char *plot, const char *diagram,
                    const char *point) {
  char err[1200];
  if (fdc_lin_mat_output(output)) {
    if (fdc_lin_write_mat(lin, modes, nmodes, output, err, sizeof err) != 0) {
      fprintf(stderr, "fdcrun: lin: %s\n", err);
      return -1;
    }
    printf("written to %s\n", output);
  }
  if (plot) {
    char title[600];
    fdc_diagram_title(diagram, title, sizeof title);
    const char *base = point ? strrchr(point, '/') : NULL;
    snprintf(title + strlen(title), sizeof title - strlen(title), "%spoles about %s",
             title[0] ? ": " : "",
             base    ? base + 1
             : point ? point
                     : "the initial state");
    if (fdc_plot_poles(modes, nmodes, title, plot, NULL, err, sizeof err) != 0) {
      fprintf(stderr, "fdcrun: lin: --plot: %s\n", err);
      return -1;
    }
    printf("poles plotted in %s\n", plot);
  }
  return 0;
}

int fdc_results_help(const char *command) {
  char help[] = "--help";
  char *args[] = {(char *)command, help, NULL};
  if (strcmp(command, "plot") == 0) return fdc_cmd_plot(2, args) == 0;
  if (strcmp(command, "draw") == 0) return fdc_cmd_draw(2, args) == 0;
  if (strcmp(command, "signals") == 0) return fdc_cmd_signals(2, args) == 0;
  return 0;
}
