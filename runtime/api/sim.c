/*
 * sim.c: the simulation handle of fdc/fdc.h (fdc_sim): opening, closing,
 * errors, the overrides made through it and the rebuild that applies them.
 *
 * An fdc_sim keeps the loaded documents (fdc_loader) and the overrides
 * made through it, and rebuilds the model from them whenever a parameter
 * or data entry changes, so a value set through the API is checked exactly
 * as the diagram's own are. What a rebuild would lose is carried over: the
 * experiment, the time and state reached, and initial states and inputs
 * set by an operating point or a trim (inputs are Constant parameters, so
 * they become overrides of those).
 */
#define _POSIX_C_SOURCE 200809L
#include "fdc/fdc.h"

#include <errno.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "build.h"
#include "loader.h"
#include "netlist_xml.h"
#include "oppoint.h"
#include "sim_internal.h"

/* Loading and building touch libxml2's and the registry's shared state (a
   schema parsed once, the block list made once): one at a time. */
pthread_mutex_t sim_build_lock = PTHREAD_MUTEX_INITIALIZER;

void sim_put_error(fdc_sim *s, const char *msg) {
  /* A diagram given as a string is "<string>" in messages, not its
     temporary file. */
  const char *at = s->string_file ? strstr(msg, s->string_file) : NULL;
  if (at)
    snprintf(s->err, sizeof s->err, "%.*s<string>%s", (int)(at - msg), msg,
             at + strlen(s->string_file));
  else
    snprintf(s->err, sizeof s->err, "%s", msg);
}

#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
int
sim_fail(fdc_sim *s, int status, const char *fmt, ...) {
  char msg[sizeof s->err];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  sim_put_error(s, msg);
  return status;
}

int sim_ok(fdc_sim *s) {
  s->err[0] = '\0';
  return FDC_OK;
}

/* Numbers as diagram text: 17 digits, rows by ';'. NULL: out of memory. */
char *sim_format_numbers(const double *v, int rows, int cols) {
  size_t cap = (size_t)rows * (size_t)cols * 26 + 2, n = 0;
  char *text = malloc(cap);
  if (!text) return NULL;
  text[0] = '\0';
  for (int r = 0; r < rows; r++)
    for (int c = 0; c < cols; c++)
      n += (size_t)snprintf(text + n, cap - n, "%s%.17g",
                            c   ? " "
                            : r ? "; "
                                : "",
                            v[(size_t)r * (size_t)cols + (size_t)c]);
  return text;
}

/* ---- overrides -------------------------------------------------------------- */

static int find_override(const fdc_sim *s, const char *key) {
  for (int i = 0; i < s->novr; i++)
    if (strcmp(s->ovr[i].key, key) == 0) return i;
  return -1;
}

/* Sets key to value (taking value, a malloc'd string); *old gets the value
   it replaces (NULL if new). -1: out of memory (value freed). */
int sim_put_override(fdc_sim *s, const char *key, char *value, char **old) {
  if (old) *old = NULL;
  int i = find_override(s, key);
  if (i >= 0) {
    if (old)
      *old = (char *)s->ovr[i].value;
    else
      free((char *)s->ovr[i].value);
    s->ovr[i].value = value;
    return 0;
  }
  fdc_override *g = realloc(s->ovr, (size_t)(s->novr + 1) * sizeof *g);
  char *k = g ? strdup(key) : NULL;
  if (g) s->ovr = g;
  if (!k) {
    free(value);
    return -1;
  }
  s->ovr[s->novr].key = k;
  s->ovr[s->novr].value = value;
  s->ovr[s->novr].used = 0;
  s->novr++;
  return 0;
}

/* Puts back what put_override replaced: old, or no override at all. */
void sim_restore_override(fdc_sim *s, const char *key, char *old) {
  int i = find_override(s, key);
  if (i < 0) return;
  free((char *)s->ovr[i].value);
  if (old) {
    s->ovr[i].value = old;
    return;
  }
  free((char *)s->ovr[i].key);
  s->ovr[i] = s->ovr[--s->novr];
}

/* ---- Constants (the inputs) -------------------------------------------------- */

static int is_constant(const fdc_model_block *mb) {
  return (mb->b.type->flags & FDC_OUTPUT_IS_PARAMETER) && mb->values[0].v;
}

static size_t constant_count(const fdc_model *m) {
  size_t n = 0;
  for (int i = 0; i < m->nblocks; i++)
    if (is_constant(&m->blocks[i])) n += (size_t)m->blocks[i].values[0].count;
  return n;
}

/* Copies every Constant's values into buf, or back from it (restore). */
static void constants_copy(fdc_model *m, double *buf, int restore) {
  size_t n = 0;
  for (int i = 0; i < m->nblocks; i++) {
    fdc_model_block *mb = &m->blocks[i];
    if (!is_constant(mb)) continue;
    size_t c = (size_t)mb->values[0].count;
    if (restore)
      memcpy((double *)mb->values[0].v, buf + n, c * sizeof *buf);
    else
      memcpy(buf + n, mb->values[0].v, c * sizeof *buf);
    n += c;
  }
}

/* Each Constant that differs from the build becomes an override, so that
   the values survive the next rebuild. 0, or -1 out of memory. */
int sim_constants_record(fdc_sim *s) {
  fdc_model *m = s->m;
  size_t n = 0;
  for (int i = 0; i < m->nblocks; i++) {
    const fdc_model_block *mb = &m->blocks[i];
    if (!is_constant(mb)) continue;
    const fdc_value *v = &mb->values[0];
    size_t c = (size_t)v->count;
    if (memcmp(v->v, s->const_base + n, c * sizeof(double)) != 0) {
      char key[700];
      snprintf(key, sizeof key, "%s.%s", mb->path, mb->b.type->params[0].name);
      char *text = sim_format_numbers(v->v, v->rows, v->cols);
      if (!text || sim_put_override(s, key, text, NULL) != 0) return -1;
      memcpy(s->const_base + n, v->v, c * sizeof(double));
    }
    n += c;
  }
  return 0;
}

/*
 * Builds the model from the documents and the overrides, carrying over
 * from the model it replaces what a build does not know. On failure the
 * old model stays and the status is returned with the message set.
 */
int sim_rebuild(fdc_sim *s) {
  for (int i = 0; i < s->novr; i++)
    s->ovr[i].used = 0;
  fdc_build_options bo = {s->ovr, s->novr, NULL, 0, s->plan, &s->runovr};
  fdc_diag_init(&s->diag, NULL);
  fdc_netlist nl;
  memset(&nl, 0, sizeof nl);
  pthread_mutex_lock(&sim_build_lock);
  fdc_model *m = fdc_netlist_from_xml(&nl, &s->loader, s->ovr, s->novr, &s->diag) == 0
                     ? fdc_build(&nl, &bo, &s->diag)
                     : NULL;
  pthread_mutex_unlock(&sim_build_lock);
  if (!m) {
    fdc_netlist_free(&nl);
    sim_put_error(s, s->diag.first);
    return s->diag.first[0] && strstr(s->diag.first, "out of memory") ? FDC_ERR_MEMORY
                                                                      : FDC_ERR_DIAGRAM;
  }
  fdc_model *old = s->m;
  size_t nx = (size_t)m->nx, nc = constant_count(m);
  double *base = malloc((nx + 1) * sizeof *base);
  double *x_now = malloc((nx + 1) * sizeof *x_now);
  double *x0_user = malloc((nx + 1) * sizeof *x0_user);
  double *cbase = malloc((nc + 1) * sizeof *cbase);
  /* The new names are made aside, so that a failure keeps the old ones. */
  fdc_sim names = {0};
  names.select = s->select, names.nselect = s->nselect;
  int rc =
      base && x_now && x0_user && cbase ? sim_make_names(&names, m, &s->loader, &nl) : -1;
  fdc_netlist_free(&nl);
  if (rc != 0) {
    sim_free_names(&names);
    free(base), free(x_now), free(x0_user), free(cbase);
    fdc_model_free(m);
    return rc == -2 ? (sim_put_error(s, names.err), FDC_ERR_USAGE)
                    : sim_fail(s, FDC_ERR_MEMORY, "out of memory");
  }
  memcpy(base, m->x0, nx * sizeof *base);
  constants_copy(m, cbase, 0);
  int same_states = old && old->nx == m->nx;
  /* An operating point's states stay unless this change gave the states
     new initial values of its own. */
  if (s->has_x0_user && same_states && memcmp(s->base_x0, base, nx * sizeof *base) == 0)
    memcpy(m->x0, s->x0_user, nx * sizeof *base);
  else
    s->has_x0_user = 0;
  if (same_states) {
    memcpy(x_now, s->x_now, nx * sizeof *x_now);
    memcpy(x0_user, s->x0_user, nx * sizeof *x0_user);
  } else {
    memcpy(x_now, m->x0, nx * sizeof *x_now);
    s->t_now = m->run.start;
  }
  sim_free_names(s);
  s->params = names.params, s->param_block = names.param_block;
  s->param_index = names.param_index, s->nparams = names.nparams;
  s->inputs = names.inputs;
  s->scope_path = names.scope_path, s->scope_type = names.scope_type;
  s->nscopes = names.nscopes;
  s->cols = names.cols, s->ncols = names.ncols, s->row = names.row;
  free(s->base_x0), free(s->x_now), free(s->x0_user), free(s->const_base);
  s->base_x0 = base, s->x_now = x_now, s->x0_user = x0_user, s->const_base = cbase;
  fdc_model_free(old);
  s->m = m;
  m->t_segment = s->t_now;
  fdc_model_outputs(m, s->t_now, s->x_now);
  return FDC_OK;
}

/* After an operating point or a trim changed x0 and the Constants in place:
   both kept across rebuilds, and the run starts there. */
int sim_keep_point(fdc_sim *s) {
  fdc_model *m = s->m;
  memcpy(s->x0_user, m->x0, (size_t)m->nx * sizeof *m->x0);
  s->has_x0_user = 1;
  if (sim_constants_record(s) != 0) return sim_fail(s, FDC_ERR_MEMORY, "out of memory");
  return fdc_sim_reset(s);
}

int sim_save_point(fdc_model *m, saved_point *p) {
  p->x0 = malloc(((size_t)m->nx + 1) * sizeof *p->x0);
  p->constants = malloc((constant_count(m) + 1) * sizeof *p->constants);
  if (!p->x0 || !p->constants) return -1;
  memcpy(p->x0, m->x0, (size_t)m->nx * sizeof *p->x0);
  constants_copy(m, p->constants, 0);
  return 0;
}

void sim_end_point(fdc_model *m, saved_point *p, int restore) {
  if (restore && p->x0 && p->constants) {
    memcpy(m->x0, p->x0, (size_t)m->nx * sizeof *p->x0);
    constants_copy(m, p->constants, 1);
  }
  free(p->x0), free(p->constants);
}

/* "PATH.PARAM=VALUE" as fdcrun --set takes it. */
static int add_set(fdc_sim *s, const char *text) {
  const char *eq = strchr(text, '=');
  const char *dot = eq ? memchr(text, '.', (size_t)(eq - text)) : NULL;
  if (!eq || !dot || eq == text)
    return sim_fail(s, FDC_ERR_USAGE, "set '%s': write PATH.PARAM=VALUE", text);
  char key[600];
  snprintf(key, sizeof key, "%.*s", (int)(eq - text), text);
  char *value = strdup(eq + 1);
  if (!value || sim_put_override(s, key, value, NULL) != 0)
    return sim_fail(s, FDC_ERR_MEMORY, "out of memory");
  return FDC_OK;
}

static fdc_sim *open_path(const char *path, const fdc_open_options *opt, int *status,
                          char *err, size_t errlen, const char *string_file) {
  fdc_open_options none = {0};
  if (!opt) opt = &none;
  fdc_sim *s = calloc(1, sizeof *s);
  int st = FDC_OK;
  if (!s) {
    st = FDC_ERR_MEMORY;
    if (err && errlen) snprintf(err, errlen, "out of memory");
    goto out;
  }
  if (string_file) s->string_file = strdup(string_file);
  fdc_diag_init(&s->diag, NULL);
  if (access(path, R_OK) != 0) {
    st = sim_fail(s, FDC_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
    goto fail;
  }
  pthread_mutex_lock(&sim_build_lock);
  int rc = fdc_loader_load(&s->loader, path, opt->lib_dirs, opt->nlib_dirs, &s->diag);
  pthread_mutex_unlock(&sim_build_lock);
  if (rc != 0) {
    sim_put_error(s, s->diag.first);
    st = FDC_ERR_DIAGRAM;
    goto fail;
  }
  if (opt->plan && fdc_plan_parse(opt->plan, &s->plan) != 0) {
    st = sim_fail(s, FDC_ERR_USAGE, "plan '%s': use fast or reference", opt->plan);
    goto fail;
  }
  for (int i = 0; i < opt->nsets && st == FDC_OK; i++)
    st = add_set(s, opt->sets[i]);
  if (st == FDC_OK) st = sim_rebuild(s);
  if (st == FDC_OK && opt->init) st = fdc_sim_apply_oppoint(s, opt->init);
  if (st == FDC_OK) goto out;
fail:
  if (err && errlen) snprintf(err, errlen, "%s", s->err);
  fdc_sim_close(s);
  s = NULL;
out:
  if (status) *status = st;
  return s;
}

fdc_sim *fdc_sim_open(const char *path, const fdc_open_options *opt, int *status,
                      char *err, size_t errlen) {
  return open_path(path, opt, status, err, errlen, NULL);
}

fdc_sim *fdc_sim_open_string(const char *xml, const fdc_open_options *opt, int *status,
                             char *err, size_t errlen) {
  /* The loader reads files (with its limits and checks): the text goes to
     a private temporary directory, read once; the documents stay in
     memory. */
  const char *tmp = getenv("TMPDIR");
  char dir[512], file[600];
  snprintf(dir, sizeof dir, "%s/fdc-XXXXXX", tmp && *tmp ? tmp : "/tmp");
  int st = FDC_ERR_IO;
  if (!mkdtemp(dir)) {
    if (err && errlen) snprintf(err, errlen, "%s: cannot make: %s", dir, strerror(errno));
    if (status) *status = st;
    return NULL;
  }
  snprintf(file, sizeof file, "%s/diagram.xml", dir);
  FILE *f = fopen(file, "w");
  size_t n = strlen(xml);
  int written = f && fwrite(xml, 1, n, f) == n;
  if (f && fclose(f) != 0) written = 0;
  fdc_sim *s = NULL;
  if (written)
    s = open_path(file, opt, &st, err, errlen, file);
  else if (err && errlen)
    snprintf(err, errlen, "%s: cannot write: %s", file, strerror(errno));
  remove(file);
  rmdir(dir);
  if (status) *status = st;
  return s;
}

void fdc_sim_close(fdc_sim *s) {
  if (!s) return;
  sim_free_names(s);
  fdc_model_free(s->m);
  fdc_loader_free(&s->loader);
  for (int i = 0; i < s->novr; i++) {
    free((char *)s->ovr[i].key);
    free((char *)s->ovr[i].value);
  }
  free(s->ovr);
  fdc_words_free(s->select, s->nselect);
  free(s->x_now), free(s->base_x0), free(s->x0_user), free(s->const_base);
  free(s->string_file);
  free(s->method);
  free(s);
}

const char *fdc_sim_error(const fdc_sim *s) { return s->err; }

fdc_model *fdc_sim_model(fdc_sim *s) { return s->m; }
