/*
 * fuzz_entries.c: what the fuzz targets run (see fuzz_entries.h).
 *
 * Inputs go through the same doors as a user's files: written to a private
 * temporary directory and read back by the loader, so the size limit, the
 * allowed roots and the schema all take part. Only names from the diagram
 * itself are reachable: the directory holds nothing else.
 */
#define _DEFAULT_SOURCE
#include "fuzz_entries.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "build.h"
#include "fdc/status.h"
#include "oppoint.h"
#include "solver.h"
#include "value.h"

static char fuzz_dir[64];
static const char *const part_names[] = {"main.xml", "lib.xml", "data.xml", "data.csv"};
enum { NPARTS = 4 };

static fdc_model *op_model;

void fdc_fuzz_cleanup(void) {
  if (!fuzz_dir[0]) return;
  char path[128];
  for (int i = 0; i < NPARTS; i++) {
    snprintf(path, sizeof path, "%s/%s", fuzz_dir, part_names[i]);
    unlink(path);
  }
  snprintf(path, sizeof path, "%s/op.xml", fuzz_dir);
  unlink(path);
  snprintf(path, sizeof path, "%s/op_diagram.xml", fuzz_dir);
  unlink(path);
  rmdir(fuzz_dir);
  fuzz_dir[0] = '\0';
  fdc_model_free(op_model);
  op_model = NULL;
}

static const char *dir(void) {
  if (!fuzz_dir[0]) {
    snprintf(fuzz_dir, sizeof fuzz_dir, "/tmp/fdc-fuzz-XXXXXX");
    if (!mkdtemp(fuzz_dir)) {
      perror("fdc fuzz: mkdtemp");
      abort();
    }
    atexit(fdc_fuzz_cleanup);
  }
  return fuzz_dir;
}

static void write_file(const char *name, const uint8_t *data, size_t size) {
  char path[128];
  snprintf(path, sizeof path, "%s/%s", dir(), name);
  FILE *f = fopen(path, "wb");
  if (!f || (size && fwrite(data, 1, size, f) != size) || fclose(f) != 0) {
    perror("fdc fuzz: writing the input");
    abort();
  }
}

/* A failure must say what is wrong and in which file (the diagram's, or
   a library's from the library path). */
static void check_reported(const fdc_diag *d) {
  if (d->errors == 0 || !d->first[0]) {
    fprintf(stderr, "fdc fuzz: refused without a message\n");
    abort();
  }
  if (strncmp(d->first, "fdcrun: ", 8) == 0 || !strstr(d->first, ": error: ")) {
    fprintf(stderr, "fdc fuzz: message without its file: %s\n", d->first);
    abort();
  }
  for (const char *c = d->first; *c; c++) {
    if ((unsigned char)*c < 0x20 || *c == 0x7f) {
      fprintf(stderr, "fdc fuzz: a control character in a message\n");
      abort();
    }
  }
}

static int count_begin(void *ctx, const fdc_model *m) {
  (void)ctx, (void)m;
  return 0;
}

/* Reads every logged value, as the CSV writer would. */
static int count_row(void *ctx, const fdc_model *m, double t) {
  (void)ctx;
  volatile double sum = t;
  for (int i = 0; i < m->nlog; i++) {
    const fdc_signal *s = &m->signals[m->log[i].signal];
    int first = m->log[i].element < 0 ? 0 : m->log[i].element;
    int last = m->log[i].element < 0 ? s->width : m->log[i].element + 1;
    for (int k = first; k < last; k++)
      sum += s->data[k];
  }
  (void)sum;
  return 0;
}

int fdc_fuzz_diagram(const uint8_t *data, size_t size) {
  const char *d = dir();
  char path[128];
  for (int i = 0; i < NPARTS; i++) {
    snprintf(path, sizeof path, "%s/%s", d, part_names[i]);
    unlink(path);
  }
  size_t start = 0;
  for (int part = 0; part < NPARTS && start <= size; part++) {
    const uint8_t *nul = memchr(data + start, 0, size - start);
    size_t end = nul ? (size_t)(nul - data) : size;
    write_file(part_names[part], data + start, end - start);
    if (!nul) break;
    start = end + 1;
  }
  snprintf(path, sizeof path, "%s/main.xml", d);
  fdc_diag diag;
  fdc_diag_init(&diag, NULL);
  fdc_model *m = fdc_model_load(path, NULL, 0, NULL, &diag);
  if (!m) {
    check_reported(&diag);
    return 0;
  }
  if (diag.errors) {
    fprintf(stderr, "fdc fuzz: a model was built despite an error: %s\n", diag.first);
    abort();
  }
  fdc_model_derivatives(m, m->run.start, m->x0, m->work_dx);
  fdc_model_outputs(m, m->run.start, m->x0);
  /* A short stretch of the run itself (events, stop conditions, the
     solver's failure paths), kept small so that the fuzzer stays fast. */
  if (m->nx <= 64 && m->nblocks <= 2000) {
    fdc_run_config *x = &m->run;
    double span = x->stop - x->start;
    if (span > 1.0) x->stop = x->start + 1.0;
    x->dt_out = (x->stop - x->start) / 4;
    if (x->max_steps > 2000) x->max_steps = 2000;
    fdc_sink sink = {count_begin, count_row, NULL};
    fdc_run_result res;
    int status = fdc_simulate(m, NULL, &sink, NULL, &res);
    if (status != FDC_OK && !res.message[0]) {
      fprintf(stderr, "fdc fuzz: a run failed (%d) without saying why\n", status);
      abort();
    }
  }
  fdc_model_free(m);
  return 0;
}

int fdc_fuzz_value(const uint8_t *data, size_t size) {
  if (size == 0) return 0;
  fdc_param_kind kind = (data[0] & 1) ? FDC_TEXT : FDC_NUMBER;
  char *text = malloc(size);
  memcpy(text, data + 1, size - 1);
  text[size - 1] = '\0';
  fdc_value v;
  char err[300];
  err[0] = '\0';
  if (fdc_value_parse(text, kind, &v, err, sizeof err) != 0) {
    if (!err[0] && kind == FDC_NUMBER) {
      fprintf(stderr, "fdc fuzz: a value was refused without a message\n");
      abort();
    }
    free(text);
    return 0;
  }
  if (!v.text || strcmp(v.text, text) != 0 || v.count != v.rows * v.cols) abort();
  if (kind == FDC_NUMBER) {
    if (v.count < 1 || v.count > FDC_MAX_VALUE_COUNT || !v.v) abort();
    for (int i = 0; i < v.count; i++)
      if (!isfinite(v.v[i])) abort();
  }
  static const fdc_param_spec specs[] = {
      {"s", FDC_NUMBER, 1, 1, NULL, "", ""},
      {"v3", FDC_NUMBER, 1, 3, NULL, "", ""},
      {"row", FDC_NUMBER, 1, FDC_ANY_SIZE, NULL, "", ""},
      {"m", FDC_NUMBER, FDC_ANY_SIZE, FDC_ANY_SIZE, NULL, "", ""},
      {"m33", FDC_NUMBER, 3, 3, NULL, "", ""},
      {"t", FDC_TEXT, 1, 1, NULL, "", ""},
  };
  for (size_t i = 0; i < sizeof specs / sizeof specs[0]; i++) {
    err[0] = '\0';
    if (fdc_value_check_shape(&specs[i], &v, err, sizeof err) != 0 && !err[0]) abort();
  }
  fdc_value copy;
  if (fdc_value_copy(&v, &copy) == 0) {
    if (copy.count != v.count || (v.v && memcmp(copy.v, v.v, (size_t)v.count * 8) != 0))
      abort();
    fdc_value_free(&copy);
  }
  fdc_value_free(&v);
  free(text);
  return 0;
}

/* States ac.x.V, ac.x.alpha, ac.x.H and z.y; inputs uaero.y[1..3] (also
   reachable as ac.u.de, ...) and k.y. */
static const char op_diagram[] =
    "<diagram name='operating-point fuzz target'>\n"
    "  <subsystem type='Plant'>\n"
    "    <inport name='u' width='3' elements='de dt dr'/>\n"
    "    <outport name='x' width='3' elements='V alpha H'/>\n"
    "    <block type='Integrator' name='int'><param name='x0'>35 0.1 "
    "600</param></block>\n"
    "    <connect from='u' to='int.u'/>\n"
    "    <connect from='int.y' to='x'/>\n"
    "  </subsystem>\n"
    "  <block type='Constant' name='uaero'><param name='value'>0 0 0</param></block>\n"
    "  <block type='Constant' name='k'><param name='value'>2</param></block>\n"
    "  <block type='Integrator' name='z'><param name='x0'>1</param></block>\n"
    "  <block type='Plant' name='ac'/>\n"
    "  <connect from='uaero.y' to='ac.u'/>\n"
    "  <connect from='k.y' to='z.u'/>\n"
    "</diagram>\n";

int fdc_fuzz_oppoint(const uint8_t *data, size_t size) {
  const char *d = dir();
  char path[128];
  if (!op_model) {
    write_file("op_diagram.xml", (const uint8_t *)op_diagram, sizeof op_diagram - 1);
    snprintf(path, sizeof path, "%s/op_diagram.xml", d);
    fdc_diag diag;
    fdc_diag_init(&diag, stderr);
    op_model = fdc_model_load(path, NULL, 0, NULL, &diag);
    if (!op_model) {
      fprintf(stderr,
              "fdc fuzz: the operating-point target's own diagram does not build\n");
      abort();
    }
  }
  write_file("op.xml", data, size);
  snprintf(path, sizeof path, "%s/op.xml", d);
  fdc_diag diag;
  fdc_diag_init(&diag, NULL);
  if (fdc_oppoint_apply(op_model, path, &diag) != 0) check_reported(&diag);
  for (int i = 0; i < op_model->nx; i++)
    if (!isfinite(op_model->x0[i])) abort();
  return 0;
}
