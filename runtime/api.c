/*
 * api.c: the public interface of fdc/fdc.h over the runtime.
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
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <libxml/tree.h>

#include "build.h"
#include "csvout.h"
#include "instance.h"
#include "lin.h"
#include "loader.h"
#include "netlist_xml.h"
#include "oppoint.h"
#include "solver.h"
#include "suggest.h"
#include "trim.h"
#include "value.h"

/* ---- the first API -------------------------------------------------------- */

fdc_model *fdc_open(const char *diagram_path, char *err, size_t errlen) {
  fdc_diag diag;
  fdc_diag_init(&diag, NULL);
  fdc_model *m = fdc_model_load(diagram_path, NULL, 0, NULL, &diag);
  if (!m && err && errlen) snprintf(err, errlen, "%s", diag.first);
  return m;
}

int fdc_num_states(const fdc_model *m) { return m->nx; }

const char *fdc_state_name(const fdc_model *m, int i) {
  return i >= 0 && i < m->nx ? m->state_names[i] : NULL;
}

void fdc_initial_state(const fdc_model *m, double *x0) {
  memcpy(x0, m->x0, (size_t)m->nx * sizeof *x0);
}

void fdc_rhs(fdc_model *m, double t, const double *x, double *dx) {
  fdc_model_derivatives(m, t, x, dx);
}

int fdc_run_csv(fdc_model *m, FILE *out, char *msg, size_t msglen) {
  fdc_csv csv;
  fdc_csv_init(&csv, out);
  fdc_sink sink = {fdc_csv_begin, fdc_csv_row, &csv};
  fdc_run_result res;
  int status = fdc_simulate(m, NULL, &sink, NULL, &res);
  if (fdc_csv_finish(&csv) != 0 && status == FDC_OK) status = FDC_ERR_IO;
  if (msg && msglen) snprintf(msg, msglen, "%s", res.message);
  return status;
}

void fdc_close(fdc_model *m) { fdc_model_free(m); }

/* ---- the simulation handle -------------------------------------------------- */

/* Loading and building touch libxml2's and the registry's shared state (a
   schema parsed once, the block list made once): one at a time. */
static pthread_mutex_t build_lock = PTHREAD_MUTEX_INITIALIZER;

typedef struct column {
  int signal, element;
  char *name;
} column;

struct fdc_sim {
  fdc_loader loader;
  fdc_diag diag; /* the loader keeps a pointer to it */
  fdc_model *m;
  char *string_file; /* the temporary file of a diagram given as a string */
  fdc_override *ovr; /* keys and values owned */
  int novr;
  fdc_plan_kind plan;
  fdc_run_overrides runovr; /* the experiment as set through here */
  char *method;             /* runovr.method's text */
  double t_now;
  double *x_now;
  double *base_x0; /* x0 as the last build made it */
  double *x0_user; /* x0 from an operating point or a trim, if has_x0_user */
  int has_x0_user;
  double *const_base; /* every Constant's values as the last build made them */
  char **params;      /* "path.NAME" of every block and subsystem parameter */
  int *param_block, *param_index, nparams;
  char **scope_path, **scope_type; /* the subsystem instances */
  int nscopes;
  fdc_input_list inputs;
  char **select; /* names the caller chose for runs; none: the log */
  int nselect;
  column *cols;
  int ncols;
  double *row;
  char element[600]; /* fdc_sim_signal_element's answer */
  char err[1600];
};

static void put_error(fdc_sim *s, const char *msg) {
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
static int
fail(fdc_sim *s, int status, const char *fmt, ...) {
  char msg[sizeof s->err];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(msg, sizeof msg, fmt, ap);
  va_end(ap);
  put_error(s, msg);
  return status;
}

static int ok(fdc_sim *s) {
  s->err[0] = '\0';
  return FDC_OK;
}

/* Numbers as diagram text: 17 digits, rows by ';'. NULL: out of memory. */
static char *format_numbers(const double *v, int rows, int cols) {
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
static int put_override(fdc_sim *s, const char *key, char *value, char **old) {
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
static void restore_override(fdc_sim *s, const char *key, char *old) {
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
static int constants_record(fdc_sim *s) {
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
      char *text = format_numbers(v->v, v->rows, v->cols);
      if (!text || put_override(s, key, text, NULL) != 0) return -1;
      memcpy(s->const_base + n, v->v, c * sizeof(double));
    }
    n += c;
  }
  return 0;
}

/* ---- building ---------------------------------------------------------------- */

static void free_names(fdc_sim *s) {
  for (int i = 0; i < s->nparams; i++)
    free(s->params[i]);
  free(s->params), free(s->param_block), free(s->param_index);
  s->params = NULL, s->param_block = s->param_index = NULL, s->nparams = 0;
  for (int i = 0; i < s->nscopes; i++)
    free(s->scope_path[i]), free(s->scope_type[i]);
  free(s->scope_path), free(s->scope_type);
  s->scope_path = s->scope_type = NULL, s->nscopes = 0;
  fdc_input_list_free(&s->inputs);
  for (int i = 0; i < s->ncols; i++)
    free(s->cols[i].name);
  free(s->cols), free(s->row);
  s->cols = NULL, s->row = NULL, s->ncols = 0;
}

static int add_column(fdc_sim *s, int signal, int element, char *name) {
  column *g = realloc(s->cols, (size_t)(s->ncols + 1) * sizeof *g);
  if (!g || !name) {
    free(name);
    return -1;
  }
  s->cols = g;
  s->cols[s->ncols++] = (column){signal, element, name};
  return 0;
}

/* The columns for the names selected (or the log) in model m. 0; -1 out of
   memory; -2 a name the diagram does not have (message set). */
static int make_columns(fdc_sim *s, fdc_model *m) {
  for (int i = 0; i < (s->nselect ? s->nselect : m->nlog); i++) {
    int sig, el;
    const char *as;
    if (s->nselect) {
      char err[700];
      if (fdc_model_find_signal(m, s->select[i], &sig, &el, err, sizeof err) != 0) {
        fail(s, FDC_ERR_USAGE, "fdc_sim_select: %s", err);
        return -2;
      }
      as = s->select[i];
    } else {
      sig = m->log[i].signal, el = m->log[i].element, as = m->log[i].name;
    }
    const fdc_signal *sg = &m->signals[sig];
    if (el >= 0) {
      if (add_column(s, sig, el, strdup(as)) != 0) return -1;
      continue;
    }
    for (int k = 0; k < sg->width; k++) {
      char name[600];
      fdc_element_name_as(sg, as, k, name, sizeof name);
      if (add_column(s, sig, k, strdup(name)) != 0) return -1;
    }
  }
  s->row = calloc((size_t)s->ncols + 1, sizeof *s->row);
  return s->row ? 0 : -1;
}

static int add_param(fdc_sim *s, const char *path, const char *pname, int block,
                     int index) {
  size_t len = strlen(path) + strlen(pname) + 2;
  char *name = malloc(len);
  if (!name) return -1;
  snprintf(name, len, "%s.%s", path, pname);
  s->params[s->nparams] = name;
  s->param_block[s->nparams] = block;
  s->param_index[s->nparams++] = index;
  return 0;
}

/* The <parameter> elements of subsystem definition def, or their count. */
static int subsystem_params(fdc_sim *s, const xmlNode *def, const char *path) {
  int n = 0;
  for (const xmlNode *c = def ? def->children : NULL; c; c = c->next) {
    if (c->type != XML_ELEMENT_NODE || xmlStrcmp(c->name, (const xmlChar *)"parameter"))
      continue;
    n++;
    if (!path) continue;
    char *pname = fdc_attr(c, "name");
    int rc = pname ? add_param(s, path, pname, -1, -1) : 0;
    xmlFree(pname);
    if (rc != 0) return -1;
  }
  return n;
}

/* Names of the parameters (the blocks', then the subsystems' from the
   netlist's instances) and inputs, the columns. 0, -1 (out of memory), -2
   (a selected name is gone; message set). */
static int make_names(fdc_sim *s, fdc_model *m, const fdc_loader *l,
                      const fdc_netlist *nl) {
  int n = 0;
  for (int i = 0; i < m->nblocks; i++)
    n += m->blocks[i].b.type->nparams;
  for (int i = 0; nl && i < nl->nscopes; i++)
    n += subsystem_params(s, fdc_loader_find_def(l, nl->scopes[i].type), NULL);
  s->params = calloc((size_t)n + 1, sizeof *s->params);
  s->param_block = calloc((size_t)n + 1, sizeof *s->param_block);
  s->param_index = calloc((size_t)n + 1, sizeof *s->param_index);
  if (!s->params || !s->param_block || !s->param_index) return -1;
  for (int i = 0; i < m->nblocks; i++) {
    const fdc_model_block *mb = &m->blocks[i];
    for (int k = 0; k < mb->b.type->nparams; k++)
      if (add_param(s, mb->path, mb->b.type->params[k].name, i, k) != 0) return -1;
  }
  int ns = nl ? nl->nscopes : 0;
  s->scope_path = calloc((size_t)ns + 1, sizeof *s->scope_path);
  s->scope_type = calloc((size_t)ns + 1, sizeof *s->scope_type);
  if (!s->scope_path || !s->scope_type) return -1;
  for (int i = 0; i < ns; i++) {
    if (subsystem_params(s, fdc_loader_find_def(l, nl->scopes[i].type),
                         nl->scopes[i].path) < 0)
      return -1;
    s->scope_path[i] = strdup(nl->scopes[i].path);
    s->scope_type[i] = strdup(nl->scopes[i].type);
    s->nscopes = i + 1;
    if (!s->scope_path[i] || !s->scope_type[i]) return -1;
  }
  if (fdc_top_inputs(m, &s->inputs) != 0) return -1;
  return make_columns(s, m);
}

/*
 * Builds the model from the documents and the overrides, carrying over
 * from the model it replaces what a build does not know. On failure the
 * old model stays and the status is returned with the message set.
 */
static int rebuild(fdc_sim *s) {
  for (int i = 0; i < s->novr; i++)
    s->ovr[i].used = 0;
  fdc_build_options bo = {s->ovr, s->novr, NULL, 0, s->plan, &s->runovr};
  fdc_diag_init(&s->diag, NULL);
  fdc_netlist nl;
  memset(&nl, 0, sizeof nl);
  pthread_mutex_lock(&build_lock);
  fdc_model *m = fdc_netlist_from_xml(&nl, &s->loader, s->ovr, s->novr, &s->diag) == 0
                     ? fdc_build(&nl, &bo, &s->diag)
                     : NULL;
  pthread_mutex_unlock(&build_lock);
  if (!m) {
    fdc_netlist_free(&nl);
    put_error(s, s->diag.first);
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
      base && x_now && x0_user && cbase ? make_names(&names, m, &s->loader, &nl) : -1;
  fdc_netlist_free(&nl);
  if (rc != 0) {
    free_names(&names);
    free(base), free(x_now), free(x0_user), free(cbase);
    fdc_model_free(m);
    return rc == -2 ? (put_error(s, names.err), FDC_ERR_USAGE)
                    : fail(s, FDC_ERR_MEMORY, "out of memory");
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
  free_names(s);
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
static int keep_point(fdc_sim *s) {
  fdc_model *m = s->m;
  memcpy(s->x0_user, m->x0, (size_t)m->nx * sizeof *m->x0);
  s->has_x0_user = 1;
  if (constants_record(s) != 0) return fail(s, FDC_ERR_MEMORY, "out of memory");
  return fdc_sim_reset(s);
}

/* Saved x0 and Constants, to undo a change that failed part way. */
typedef struct saved_point {
  double *x0, *constants;
} saved_point;

static int save_point(fdc_model *m, saved_point *p) {
  p->x0 = malloc(((size_t)m->nx + 1) * sizeof *p->x0);
  p->constants = malloc((constant_count(m) + 1) * sizeof *p->constants);
  if (!p->x0 || !p->constants) return -1;
  memcpy(p->x0, m->x0, (size_t)m->nx * sizeof *p->x0);
  constants_copy(m, p->constants, 0);
  return 0;
}

static void end_point(fdc_model *m, saved_point *p, int restore) {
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
    return fail(s, FDC_ERR_USAGE, "set '%s': write PATH.PARAM=VALUE", text);
  char key[600];
  snprintf(key, sizeof key, "%.*s", (int)(eq - text), text);
  char *value = strdup(eq + 1);
  if (!value || put_override(s, key, value, NULL) != 0)
    return fail(s, FDC_ERR_MEMORY, "out of memory");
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
    st = fail(s, FDC_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
    goto fail;
  }
  pthread_mutex_lock(&build_lock);
  int rc = fdc_loader_load(&s->loader, path, opt->lib_dirs, opt->nlib_dirs, &s->diag);
  pthread_mutex_unlock(&build_lock);
  if (rc != 0) {
    put_error(s, s->diag.first);
    st = FDC_ERR_DIAGRAM;
    goto fail;
  }
  if (opt->plan && fdc_plan_parse(opt->plan, &s->plan) != 0) {
    st = fail(s, FDC_ERR_USAGE, "plan '%s': use fast or reference", opt->plan);
    goto fail;
  }
  for (int i = 0; i < opt->nsets && st == FDC_OK; i++)
    st = add_set(s, opt->sets[i]);
  if (st == FDC_OK) st = rebuild(s);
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
  free_names(s);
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

/* ---- names -------------------------------------------------------------------- */

int fdc_sim_num_signals(const fdc_sim *s) { return s->m->nsignals; }

const char *fdc_sim_signal_name(const fdc_sim *s, int i) {
  return i >= 0 && i < s->m->nsignals ? s->m->signals[i].name : NULL;
}

int fdc_sim_signal_width(const fdc_sim *s, int i) {
  return i >= 0 && i < s->m->nsignals ? s->m->signals[i].width : 0;
}

const char *fdc_sim_signal_element(fdc_sim *s, int i, int k) {
  if (i < 0 || i >= s->m->nsignals || k < 0 || k >= s->m->signals[i].width) return NULL;
  fdc_element_name(&s->m->signals[i], k, s->element, sizeof s->element);
  return s->element;
}

int fdc_sim_num_states(const fdc_sim *s) { return s->m->nx; }

const char *fdc_sim_state_name(const fdc_sim *s, int i) {
  return fdc_state_name(s->m, i);
}

int fdc_sim_num_params(const fdc_sim *s) { return s->nparams; }

const char *fdc_sim_param_name(const fdc_sim *s, int i) {
  return i >= 0 && i < s->nparams ? s->params[i] : NULL;
}

void fdc_sim_param_shape(const fdc_sim *s, int i, int *rows, int *cols) {
  int r = 0, c = 0;
  if (i >= 0 && i < s->nparams && s->param_block[i] >= 0) {
    const fdc_value *v = &s->m->blocks[s->param_block[i]].values[s->param_index[i]];
    if (v->v) r = v->rows, c = v->cols;
  }
  if (rows) *rows = r;
  if (cols) *cols = c;
}

int fdc_sim_num_data(const fdc_sim *s) { return s->loader.ndata; }

const char *fdc_sim_data_name(const fdc_sim *s, int i) {
  return i >= 0 && i < s->loader.ndata ? s->loader.data[i].name : NULL;
}

int fdc_sim_num_inputs(const fdc_sim *s) { return s->inputs.n; }

const char *fdc_sim_input_name(const fdc_sim *s, int i) {
  return i >= 0 && i < s->inputs.n ? s->inputs.name[i] : NULL;
}

/* ---- setting values ------------------------------------------------------------- */

static const char *settable_at(int i, const void *ctx) {
  const fdc_sim *s = ctx;
  if (i < s->nparams) return s->params[i];
  i -= s->nparams;
  if (i < s->loader.ndata) return s->loader.data[i].name;
  return s->inputs.name[i - s->loader.ndata];
}

static int no_such_name(fdc_sim *s, const char *name) {
  const char *near =
      fdc_nearest_name(name, s->nparams + s->loader.ndata + s->inputs.n, settable_at, s);
  if (near)
    return fail(s, FDC_ERR_USAGE,
                "set '%s': no parameter, data entry or input of that name (did you mean "
                "'%s'?)",
                name, near);
  return fail(s, FDC_ERR_USAGE,
              "set '%s': no parameter, data entry or input of that name", name);
}

/* "NAME[k]" or "NAME[r,c]" (1-based): base name and the subscripts (0 when
   absent). -1 for a malformed subscript. */
static int split_subscript(const char *name, char *base, size_t len, long *r, long *c) {
  const char *open = strchr(name, '[');
  *r = *c = 0;
  if (!open) {
    snprintf(base, len, "%s", name);
    return 0;
  }
  snprintf(base, len, "%.*s", (int)(open - name), name);
  char *end;
  *r = strtol(open + 1, &end, 10);
  if (*end == ',')
    *c = strtol(end + 1, &end, 10);
  else
    *c = -1;
  if (end[0] != ']' || end[1] || *r < 1 || *c == 0 || *c < -1) return -1;
  return 0;
}

/*
 * The whole value text with one element replaced: current holds rows x
 * cols numbers. NULL with the message set.
 */
static char *with_element(fdc_sim *s, const char *name, const double *current, int rows,
                          int cols, long r, long c, const char *value) {
  long k = c < 0 ? r - 1 : (r - 1) * cols + (c - 1);
  if ((c < 0 && r > (long)rows * cols) || (c > 0 && (r > rows || c > cols))) {
    char shape[64];
    fdc_shape_text(rows, cols, shape, sizeof shape);
    fail(s, FDC_ERR_DIAGRAM, "set '%s': no such element: the value is %s", name, shape);
    return NULL;
  }
  fdc_value one;
  char err[300];
  if (fdc_value_parse(value, FDC_NUMBER, &one, err, sizeof err) != 0) {
    fail(s, FDC_ERR_DIAGRAM, "set '%s': %s", name, err);
    return NULL;
  }
  if (one.count != 1) {
    fdc_value_free(&one);
    fail(s, FDC_ERR_DIAGRAM, "set '%s': an element takes one number", name);
    return NULL;
  }
  size_t n = (size_t)rows * (size_t)cols;
  double *v = malloc((n + 1) * sizeof *v);
  char *text = NULL;
  if (v) {
    memcpy(v, current, n * sizeof *v);
    v[k] = one.v[0];
    text = format_numbers(v, rows, cols);
  }
  free(v);
  fdc_value_free(&one);
  if (!text) fail(s, FDC_ERR_MEMORY, "out of memory");
  return text;
}

static int set_data(fdc_sim *s, xmlNode *node, const char *name, long r, long c,
                    const char *value) {
  xmlChar *old = xmlNodeGetContent(node);
  char *text = NULL;
  if (r) {
    fdc_value cur;
    char err[300];
    if (fdc_value_parse(old ? (const char *)old : "", FDC_NUMBER, &cur, err,
                        sizeof err) != 0) {
      xmlFree(old);
      return fail(s, FDC_ERR_DIAGRAM, "set '%s': %s", name, err);
    }
    text = with_element(s, name, cur.v, cur.rows, cur.cols, r, c, value);
    fdc_value_free(&cur);
    if (!text) {
      xmlFree(old);
      return FDC_ERR_DIAGRAM;
    }
  }
  xmlNodeSetContent(node, (const xmlChar *)(text ? text : value));
  free(text);
  int st = rebuild(s);
  if (st != FDC_OK) xmlNodeSetContent(node, old);
  xmlFree(old);
  return st == FDC_OK ? ok(s) : st;
}

static int set_input(fdc_sim *s, const char *name, const char *value) {
  double *slot;
  char err[700];
  if (fdc_input_slot(s->m, name, &slot, err, sizeof err) != 0)
    return fail(s, FDC_ERR_USAGE, "set '%s': %s", name, err);
  fdc_value v;
  if (fdc_value_parse(value, FDC_NUMBER, &v, err, sizeof err) != 0)
    return fail(s, FDC_ERR_DIAGRAM, "set '%s': %s", name, err);
  if (v.count != 1) {
    fdc_value_free(&v);
    return fail(s, FDC_ERR_DIAGRAM, "set '%s': an input takes one number", name);
  }
  *slot = v.v[0];
  fdc_value_free(&v);
  if (constants_record(s) != 0) return fail(s, FDC_ERR_MEMORY, "out of memory");
  fdc_model_outputs(s->m, s->t_now, s->x_now);
  return ok(s);
}

static int is_element(const xmlNode *n, const char *name) {
  return n->type == XML_ELEMENT_NODE && xmlStrcmp(n->name, (const xmlChar *)name) == 0;
}

/*
 * The numbers a parameter has in the model: a block's as built; a
 * subsystem's as the first block inside that takes it by ref= (through
 * any depth of subsystems) was given them. NULL when it has none.
 */
static const fdc_value *param_value(const fdc_sim *s, const char *name, int depth) {
  const char *dot = strrchr(name, '.');
  if (!dot || depth > 64) return NULL;
  char path[700];
  snprintf(path, sizeof path, "%.*s", (int)(dot - name), name);
  const char *pname = dot + 1;
  const fdc_model_block *mb = fdc_model_find_block(s->m, path);
  if (mb) {
    int k = fdc_param_index(mb->b.type, pname);
    return k >= 0 && mb->values[k].v ? &mb->values[k] : NULL;
  }
  const xmlNode *def = NULL;
  for (int i = 0; i < s->nscopes && !def; i++)
    if (strcmp(s->scope_path[i], path) == 0)
      def = fdc_loader_find_def(&s->loader, s->scope_type[i]);
  const fdc_value *v = NULL;
  for (const xmlNode *b = def ? def->children : NULL; b && !v; b = b->next) {
    if (!is_element(b, "block")) continue;
    char *bname = fdc_attr(b, "name");
    for (const xmlNode *p = b->children; p && !v && bname; p = p->next) {
      if (!is_element(p, "param")) continue;
      char *ref = fdc_attr(p, "ref"), *taker = fdc_attr(p, "name");
      if (ref && taker && strcmp(ref, pname) == 0) {
        char inner[1400];
        snprintf(inner, sizeof inner, "%s.%s.%s", path, bname, taker);
        v = param_value(s, inner, depth + 1);
      }
      xmlFree(ref);
      xmlFree(taker);
    }
    xmlFree(bname);
  }
  return v;
}

static int set_param(fdc_sim *s, const char *name, long r, long c, const char *value) {
  char *text = NULL;
  if (r) {
    /* One element of the value the parameter has now. */
    const fdc_value *v = param_value(s, name, 0);
    if (!v) {
      for (int i = 0; i < s->nparams; i++)
        if (strcmp(s->params[i], name) == 0)
          return fail(s, FDC_ERR_DIAGRAM,
                      "set '%s[...]': not a numeric parameter, or no block takes it",
                      name);
      return no_such_name(s, name);
    }
    text = with_element(s, name, v->v, v->rows, v->cols, r, c, value);
    if (!text) return FDC_ERR_DIAGRAM;
  } else {
    text = strdup(value);
    if (!text) return fail(s, FDC_ERR_MEMORY, "out of memory");
  }
  char *old;
  if (put_override(s, name, text, &old) != 0)
    return fail(s, FDC_ERR_MEMORY, "out of memory");
  int st = rebuild(s);
  if (st != FDC_OK) {
    char msg[sizeof s->err];
    snprintf(msg, sizeof msg, "%s", s->err);
    restore_override(s, name, old);
    /* The builder words a name it does not know for the command line. */
    if (strstr(msg, "no block or subsystem parameter of that name"))
      return no_such_name(s, name);
    put_error(s, msg);
    return st;
  }
  free(old);
  return ok(s);
}

int fdc_sim_set(fdc_sim *s, const char *name, const char *value) {
  if (!name || !value) return fail(s, FDC_ERR_USAGE, "set: no name or no value");
  char base[600];
  long r, c;
  if (split_subscript(name, base, sizeof base, &r, &c) != 0)
    return fail(s, FDC_ERR_USAGE,
                "set '%s': write NAME[k] or NAME[row,col], counting from 1", name);
  xmlNode *data = fdc_loader_find_data(&s->loader, base);
  if (data) return set_data(s, data, base, r, c, value);
  int sig, el;
  char err[700];
  if (!r && fdc_model_find_signal(s->m, name, &sig, &el, err, sizeof err) == 0)
    return set_input(s, name, value);
  if (!strchr(base, '.')) return no_such_name(s, name);
  return set_param(s, base, r, c, value);
}

int fdc_sim_set_values(fdc_sim *s, const char *name, const double *values, int rows,
                       int cols) {
  if (rows < 1 || cols < 1 || !values)
    return fail(s, FDC_ERR_USAGE, "set '%s': no values", name ? name : "");
  char *text = format_numbers(values, rows, cols);
  if (!text) return fail(s, FDC_ERR_MEMORY, "out of memory");
  int st = fdc_sim_set(s, name, text);
  free(text);
  return st;
}

int fdc_sim_set_experiment(fdc_sim *s, const char *key, const char *value) {
  if (!key || !value) return fail(s, FDC_ERR_USAGE, "set_experiment: no key or value");
  /* As fdcrun's options: run overrides, merged over the diagram's
     <experiment> and checked by the build. */
  fdc_run_overrides saved = s->runovr;
  char *method = NULL;
  fdc_run_overrides *o = &s->runovr;
  if (strcmp(key, "method") == 0) {
    method = strdup(value);
    if (!method) return fail(s, FDC_ERR_MEMORY, "out of memory");
    o->method = method;
  } else {
    char *end;
    double d = strtod(value, &end);
    if (end == value || *end || !isfinite(d))
      return fail(s, FDC_ERR_USAGE, "%s '%s': not a finite number", key, value);
    /* As fdcrun's parser: every setting but the times is positive. */
    if (strcmp(key, "start") != 0 && strcmp(key, "stop") != 0 && !(d > 0))
      return fail(s, FDC_ERR_USAGE, "%s must be positive, got %s", key, value);
    if (strcmp(key, "start") == 0)
      o->start = d, o->has_start = 1;
    else if (strcmp(key, "stop") == 0)
      o->stop = d, o->has_stop = 1;
    else if (strcmp(key, "dt-out") == 0)
      o->dt_out = d, o->has_dt_out = 1;
    else if (strcmp(key, "rtol") == 0)
      o->rtol = d, o->has_rtol = 1;
    else if (strcmp(key, "atol") == 0)
      o->atol = d, o->has_atol = 1;
    else if (strcmp(key, "step") == 0)
      o->step = d, o->has_step = 1;
    else
      return fail(s, FDC_ERR_USAGE,
                  "no experiment setting '%s' (start, stop, dt-out, rtol, atol, step, "
                  "method)",
                  key);
  }
  double start = s->m->run.start;
  int st = rebuild(s);
  if (st != FDC_OK) {
    s->runovr = saved;
    free(method);
    return st == FDC_ERR_DIAGRAM ? (s->err[0] ? FDC_ERR_USAGE : st) : st;
  }
  if (method) {
    free(s->method);
    s->method = method;
  }
  if (s->m->run.start != start) return fdc_sim_reset(s);
  return ok(s);
}

void fdc_sim_times(const fdc_sim *s, double *start, double *stop, double *dt_out) {
  if (start) *start = s->m->run.start;
  if (stop) *stop = s->m->run.stop;
  if (dt_out) *dt_out = s->m->run.dt_out;
}

int fdc_sim_apply_oppoint(fdc_sim *s, const char *path) {
  if (access(path, R_OK) != 0)
    return fail(s, FDC_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
  saved_point p;
  if (save_point(s->m, &p) != 0) {
    end_point(s->m, &p, 0);
    return fail(s, FDC_ERR_MEMORY, "out of memory");
  }
  fdc_diag_init(&s->diag, NULL);
  pthread_mutex_lock(&build_lock); /* libxml2's schema, once */
  int rc = fdc_oppoint_apply(s->m, path, &s->diag);
  pthread_mutex_unlock(&build_lock);
  end_point(s->m, &p, rc != 0);
  if (rc != 0) return fail(s, FDC_ERR_DIAGRAM, "%s", s->diag.first);
  return keep_point(s);
}

int fdc_sim_write_oppoint(fdc_sim *s, const char *path) {
  const char *notes[] = {"made_by", "fdc_sim_write_oppoint", NULL};
  if (fdc_oppoint_write(s->m, path, s->m->diagram_path, NULL, notes) != 0)
    return fail(s, FDC_ERR_IO, "%s: cannot write: %s", path, strerror(errno));
  return ok(s);
}

/* ---- stepping -------------------------------------------------------------------- */

int fdc_sim_reset(fdc_sim *s) {
  fdc_model *m = s->m;
  s->t_now = m->run.start;
  memcpy(s->x_now, m->x0, (size_t)m->nx * sizeof *s->x_now);
  m->t_segment = s->t_now;
  fdc_model_outputs(m, s->t_now, s->x_now);
  return ok(s);
}

double fdc_sim_time(const fdc_sim *s) { return s->t_now; }

void fdc_sim_state(const fdc_sim *s, double *x) {
  memcpy(x, s->x_now, (size_t)s->m->nx * sizeof *x);
}

/* After a run: where it ended. */
static int ended(fdc_sim *s, const fdc_run_result *res) {
  fdc_model *m = s->m;
  if (res->rows > 0) {
    /* fdc_simulate leaves the state of its last row in work_x. */
    s->t_now = res->t_end;
    memcpy(s->x_now, m->work_x, (size_t)m->nx * sizeof *s->x_now);
  }
  m->t_segment = s->t_now;
  fdc_model_outputs(m, s->t_now, s->x_now);
  if (res->status != FDC_OK) return fail(s, res->status, "%s", res->message);
  if (res->message[0])
    fail(s, FDC_OK, "%s", res->message);
  else
    ok(s);
  return FDC_OK;
}

int fdc_sim_advance(fdc_sim *s, double t) {
  if (!isfinite(t) || t < s->t_now)
    return fail(s, FDC_ERR_USAGE, "advance to t = %g: the time reached is %.17g", t,
                s->t_now);
  if (t == s->t_now) return ok(s);
  fdc_model *m = s->m;
  /* A run restarts the sampled blocks' states and hits at its start: from
     the middle of a flight that would lose them. */
  if (m->nsampled > 0 && s->t_now != m->run.start)
    return fail(s, FDC_ERR_USAGE,
                "advance: the diagram has sampled blocks, which can be stepped from the "
                "start only (fdc_sim_reset), not from t = %.17g",
                s->t_now);
  /* The run's configuration for one span from the time reached (no output
     times in between), put back after. */
  fdc_run_config saved = m->run;
  m->run.start = s->t_now;
  m->run.stop = t;
  /* Sampled blocks are hit as a run hits them, on the run's own output
     times (the solver takes a hit due by an output time at that time). */
  if (m->nsampled == 0) m->run.dt_out = t - s->t_now;
  fdc_run_result res;
  fdc_simulate(m, s->x_now, NULL, NULL, &res);
  m->run = saved;
  return ended(s, &res);
}

int fdc_sim_get(fdc_sim *s, const char *name, double *values, int max, int *n) {
  fdc_model *m = s->m;
  int sig, el;
  char err[700];
  const double *v;
  int w;
  if (fdc_model_find_signal(m, name, &sig, &el, err, sizeof err) == 0) {
    v = m->signals[sig].data + (el < 0 ? 0 : el);
    w = el < 0 ? m->signals[sig].width : 1;
  } else {
    int k = fdc_model_find_state(m, name);
    if (k < 0) return fail(s, FDC_ERR_USAGE, "get '%s': %s", name, err);
    v = s->x_now + k;
    w = 1;
  }
  if (n) *n = w;
  if (w > max)
    return fail(s, FDC_ERR_USAGE, "get '%s': %d values, room for %d", name, w, max);
  memcpy(values, v, (size_t)w * sizeof *values);
  return ok(s);
}

/* ---- runs ---------------------------------------------------------------------------
 */

int fdc_sim_select(fdc_sim *s, const char *const *names, int n) {
  char **copy = calloc((size_t)n + 1, sizeof *copy);
  if (!copy) return fail(s, FDC_ERR_MEMORY, "out of memory");
  for (int i = 0; i < n; i++)
    if (!(copy[i] = strdup(names[i]))) {
      fdc_words_free(copy, i);
      return fail(s, FDC_ERR_MEMORY, "out of memory");
    }
  fdc_sim trial = {0};
  trial.select = copy, trial.nselect = n;
  int rc = make_columns(&trial, s->m);
  if (rc != 0) {
    free_names(&trial);
    fdc_words_free(copy, n);
    return rc == -2 ? (put_error(s, trial.err), FDC_ERR_USAGE)
                    : fail(s, FDC_ERR_MEMORY, "out of memory");
  }
  for (int i = 0; i < s->ncols; i++)
    free(s->cols[i].name);
  free(s->cols), free(s->row);
  fdc_words_free(s->select, s->nselect);
  s->select = copy, s->nselect = n;
  s->cols = trial.cols, s->ncols = trial.ncols, s->row = trial.row;
  return ok(s);
}

int fdc_sim_num_columns(const fdc_sim *s) { return s->ncols; }

const char *fdc_sim_column_name(const fdc_sim *s, int j) {
  return j >= 0 && j < s->ncols ? s->cols[j].name : NULL;
}

typedef struct row_sink {
  fdc_sim *s;
  fdc_row_fn fn;
  void *ctx;
} row_sink;

static int sink_row(void *ctx, const fdc_model *m, double t) {
  row_sink *r = ctx;
  fdc_sim *s = r->s;
  for (int j = 0; j < s->ncols; j++)
    s->row[j] = m->signals[s->cols[j].signal].data[s->cols[j].element];
  return r->fn ? r->fn(r->ctx, t, s->row, s->ncols) : 0;
}

int fdc_sim_run(fdc_sim *s, fdc_row_fn row, void *ctx) {
  fdc_sim_reset(s);
  row_sink r = {s, row, ctx};
  fdc_sink sink = {NULL, sink_row, &r};
  fdc_run_result res;
  fdc_simulate(s->m, s->x_now, &sink, NULL, &res);
  return ended(s, &res);
}

long fdc_sim_max_rows(const fdc_sim *s) {
  const fdc_run_config *x = &s->m->run;
  /* A row at the start, one per output interval (the last at the stop
     time), and one at a stop condition. */
  return (long)ceil((x->stop - x->start) / x->dt_out) + 2;
}

typedef struct arrays {
  double *t, *values;
  long max, n;
} arrays;

static int array_row(void *ctx, double t, const double *values, int ncols) {
  arrays *a = ctx;
  if (a->n >= a->max) return 1;
  a->t[a->n] = t;
  memcpy(a->values + (size_t)a->n * (size_t)ncols, values,
         (size_t)ncols * sizeof *values);
  a->n++;
  return 0;
}

int fdc_sim_run_arrays(fdc_sim *s, double *t, double *values, long max_rows,
                       long *nrows) {
  arrays a = {t, values, max_rows, 0};
  int st = fdc_sim_run(s, array_row, &a);
  if (nrows) *nrows = a.n;
  if (st == FDC_ERR_IO)
    return fail(s, st, "run: more rows than the %ld the arrays hold (fdc_sim_max_rows)",
                max_rows);
  return st;
}

/* ---- trim ----------------------------------------------------------------------------
 */

void fdc_trim_request_init(fdc_trim_request *r) {
  memset(r, 0, sizeof *r);
  r->V = r->H = r->psi = r->gamma = r->climb_rate = NAN;
  r->turn_rate = r->pitch_rate = r->roll_rate = r->phi = NAN;
  r->tol = r->g0 = NAN;
}

/* The request as the trim's specification; words and ranges are allocated
   into spec (free_spec). FDC_OK or FDC_ERR_USAGE with the message set. */
static int make_spec(fdc_sim *s, const fdc_trim_request *r, fdc_trim_spec *spec,
                     fdc_trim_range **ranges) {
  fdc_trim_spec_init(spec);
  *ranges = NULL;
  static const struct {
    const char *name;
    fdc_trim_kind kind;
  } kinds[] = {{"level", FDC_TRIM_LEVEL}, {"climb", FDC_TRIM_LEVEL},
               {"turn", FDC_TRIM_TURN},   {"pullup", FDC_TRIM_PULLUP},
               {"roll", FDC_TRIM_ROLL},   {"steady", FDC_TRIM_STEADY}};
  int nrates = !isnan(r->turn_rate) + !isnan(r->pitch_rate) + !isnan(r->roll_rate);
  if (nrates > 1)
    return fail(s, FDC_ERR_USAGE, "trim: give one of turn_rate, pitch_rate, roll_rate");
  fdc_trim_kind implied = !isnan(r->turn_rate)    ? FDC_TRIM_TURN
                          : !isnan(r->pitch_rate) ? FDC_TRIM_PULLUP
                          : !isnan(r->roll_rate)  ? FDC_TRIM_ROLL
                                                  : FDC_TRIM_DEFAULT;
  spec->kind = implied;
  if (r->kind) {
    int found = 0;
    for (size_t i = 0; i < sizeof kinds / sizeof kinds[0]; i++)
      if (strcmp(r->kind, kinds[i].name) == 0) spec->kind = kinds[i].kind, found = 1;
    if (!found)
      return fail(s, FDC_ERR_USAGE,
                  "trim: kind '%s': use level, climb, turn, pullup, roll or steady",
                  r->kind);
    if (implied != FDC_TRIM_DEFAULT && implied != spec->kind)
      return fail(s, FDC_ERR_USAGE, "trim: kind %s does not go with the rate given",
                  r->kind);
    if (spec->kind != FDC_TRIM_LEVEL && spec->kind != FDC_TRIM_STEADY &&
        implied == FDC_TRIM_DEFAULT)
      return fail(s, FDC_ERR_USAGE, "trim: kind %s needs its rate", r->kind);
  }
  spec->rate = !isnan(r->turn_rate)    ? r->turn_rate
               : !isnan(r->pitch_rate) ? r->pitch_rate
               : !isnan(r->roll_rate)  ? r->roll_rate
                                       : 0.0;
  if (!isnan(r->gamma) && !isnan(r->climb_rate))
    return fail(s, FDC_ERR_USAGE, "trim: give gamma or climb_rate, not both");
  if (!isnan(r->phi) && spec->kind != FDC_TRIM_TURN && spec->kind != FDC_TRIM_ROLL)
    return fail(s, FDC_ERR_USAGE, "trim: phi is for a turn (uncoordinated) or a roll");
  if (spec->kind == FDC_TRIM_STEADY && (!isnan(r->V) || !isnan(r->H) || !isnan(r->psi) ||
                                        !isnan(r->gamma) || !isnan(r->climb_rate)))
    return fail(s, FDC_ERR_USAGE, "trim: kind steady takes no flight condition");
#define GIVEN(field)                                                                     \
  if (!isnan(r->field)) spec->field = r->field, spec->has_##field = 1
  GIVEN(V);
  GIVEN(H);
  GIVEN(psi);
  GIVEN(gamma);
  GIVEN(climb_rate);
  GIVEN(phi);
#undef GIVEN
  if (!isnan(r->tol)) spec->tol = r->tol;
  if (!isnan(r->g0)) spec->g0 = r->g0;
  if (r->max_iter > 0) spec->max_iter = r->max_iter;
  spec->body_axis_roll = r->body_axis_roll;
  spec->states_prefix = r->states;
  spec->nfree = r->free ? fdc_split_words(r->free, &spec->free_names) : 0;
  spec->nfix = r->fix ? fdc_split_words(r->fix, &spec->fix_names) : 0;
  spec->ndrift = r->drift ? fdc_split_words(r->drift, &spec->drift_names) : 0;
  if (spec->nfree < 0 || spec->nfix < 0 || spec->ndrift < 0)
    return fail(s, FDC_ERR_MEMORY, "out of memory");
  if (r->nranges > 0) {
    *ranges = calloc((size_t)r->nranges, sizeof **ranges);
    if (!*ranges) return fail(s, FDC_ERR_MEMORY, "out of memory");
    for (int i = 0; i < r->nranges; i++)
      (*ranges)[i] =
          (fdc_trim_range){r->ranges[i].name, r->ranges[i].lo, r->ranges[i].hi, 0};
    spec->ranges = *ranges;
    spec->nranges = r->nranges;
  }
  return FDC_OK;
}

static void free_spec(fdc_trim_spec *spec, fdc_trim_range *ranges) {
  fdc_words_free(spec->free_names, spec->nfree > 0 ? spec->nfree : 0);
  fdc_words_free(spec->fix_names, spec->nfix > 0 ? spec->nfix : 0);
  fdc_words_free(spec->drift_names, spec->ndrift > 0 ? spec->ndrift : 0);
  free(ranges);
}

static char **dup_names(char *const *names, int n) {
  char **d = calloc((size_t)n + 1, sizeof *d);
  for (int i = 0; d && i < n; i++)
    if (!(d[i] = strdup(names[i]))) {
      fdc_words_free(d, i);
      return NULL;
    }
  return d;
}

static double *dup_numbers(const double *v, int n) {
  double *d = malloc(((size_t)n + 1) * sizeof *d);
  if (d && n) memcpy(d, v, (size_t)n * sizeof *d);
  return d;
}

/* The point the model now starts from: its states, the top-level inputs and
   the free ones, and the trim's account of it. NULL: out of memory. */
static fdc_operating_point *make_point(fdc_model *m, const fdc_trim_spec *spec,
                                       const fdc_trim_result *res) {
  fdc_operating_point *p = calloc(1, sizeof *p);
  if (!p) return NULL;
  fdc_input_list in = {0};
  char err[700];
  int rc = fdc_top_inputs(m, &in);
  for (int i = 0; rc == 0 && i < spec->nfree; i++)
    if (strcmp(spec->free_names[i], "gamma") != 0)
      fdc_resolve_inputs(m, spec->free_names[i], &in, err, sizeof err);
  p->status = res->status;
  p->nx = m->nx;
  p->state_name = dup_names(m->state_names, m->nx);
  p->x = dup_numbers(m->x0, m->nx);
  p->nu = in.n;
  p->input_name = dup_names(in.name, in.n);
  p->u = malloc(((size_t)in.n + 1) * sizeof *p->u);
  for (int i = 0; p->u && i < in.n; i++)
    p->u[i] = *in.slot[i];
  fdc_input_list_free(&in);
  p->nvar = res->nvar;
  p->var_name = calloc((size_t)res->nvar + 1, sizeof *p->var_name);
  p->var_value = malloc(((size_t)res->nvar + 1) * sizeof *p->var_value);
  for (int i = 0; p->var_name && p->var_value && i < res->nvar; i++) {
    p->var_name[i] = strdup(res->var[i].name);
    p->var_value[i] = res->var[i].value;
    if (!p->var_name[i]) rc = -1;
  }
  p->neq = res->neq;
  p->eq_name = dup_names(res->eq_name, res->neq);
  p->residual = dup_numbers(res->residual, res->neq);
  p->max_residual = res->max_residual;
  p->flight = res->flight;
  p->gamma = res->gamma, p->theta = res->theta, p->phi = res->phi;
  p->psidot = res->psidot, p->thetadot = res->thetadot, p->phidot = res->phidot;
  p->iterations = res->iterations, p->evaluations = res->evaluations;
  snprintf(p->message, sizeof p->message, "%s",
           res->status == FDC_OK ? "" : res->message);
  if (rc != 0 || !p->state_name || !p->x || !p->input_name || !p->u || !p->var_name ||
      !p->var_value || !p->eq_name || !p->residual) {
    fdc_operating_point_free(p);
    return NULL;
  }
  return p;
}

void fdc_operating_point_free(fdc_operating_point *p) {
  if (!p) return;
  fdc_words_free(p->state_name, p->state_name ? p->nx : 0);
  fdc_words_free(p->input_name, p->input_name ? p->nu : 0);
  fdc_words_free(p->var_name, p->var_name ? p->nvar : 0);
  fdc_words_free(p->eq_name, p->eq_name ? p->neq : 0);
  free(p->x), free(p->u), free(p->var_value), free(p->residual);
  free(p);
}

int fdc_sim_trim(fdc_sim *s, const fdc_trim_request *r, fdc_operating_point **point) {
  *point = NULL;
  fdc_trim_request defaults;
  if (!r) {
    fdc_trim_request_init(&defaults);
    r = &defaults;
  }
  fdc_trim_spec spec;
  fdc_trim_range *ranges;
  int st = make_spec(s, r, &spec, &ranges);
  saved_point saved = {0};
  if (st == FDC_OK && save_point(s->m, &saved) != 0)
    st = fail(s, FDC_ERR_MEMORY, "out of memory");
  if (st != FDC_OK) {
    end_point(s->m, &saved, 0);
    free_spec(&spec, ranges);
    return st;
  }
  fdc_trim_result res;
  st = fdc_trim(s->m, &spec, &res);
  int has_point = st == FDC_OK || st == FDC_ERR_NO_TRIM;
  end_point(s->m, &saved, !has_point);
  if (has_point) {
    *point = make_point(s->m, &spec, &res);
    int kept = keep_point(s);
    if (!*point || kept != FDC_OK) {
      fdc_operating_point_free(*point);
      *point = NULL;
      st = fail(s, FDC_ERR_MEMORY, "out of memory");
    } else if (st == FDC_OK) {
      ok(s);
    } else {
      fail(s, st, "trim: %s", res.message);
    }
  } else {
    fail(s, st, "trim: %s", res.message);
  }
  fdc_trim_result_free(&res);
  free_spec(&spec, ranges);
  return st;
}

int fdc_sim_apply_point(fdc_sim *s, const fdc_operating_point *p) {
  fdc_model *m = s->m;
  saved_point saved;
  if (save_point(m, &saved) != 0) {
    end_point(m, &saved, 0);
    return fail(s, FDC_ERR_MEMORY, "out of memory");
  }
  int st = FDC_OK;
  for (int i = 0; i < p->nx && st == FDC_OK; i++) {
    int k = fdc_model_find_state(m, p->state_name[i]);
    if (k < 0)
      st = fail(s, FDC_ERR_DIAGRAM, "operating point: the diagram has no state '%s'",
                p->state_name[i]);
    else
      m->x0[k] = p->x[i];
  }
  for (int i = 0; i < p->nu && st == FDC_OK; i++) {
    double *slot;
    char err[700];
    if (fdc_input_slot(m, p->input_name[i], &slot, err, sizeof err) != 0)
      st = fail(s, FDC_ERR_DIAGRAM, "operating point: %s", err);
    else
      *slot = p->u[i];
  }
  end_point(m, &saved, st != FDC_OK);
  return st == FDC_OK ? keep_point(s) : st;
}

/* ---- linear models ----------------------------------------------------------------- */

/* The states a request names: indices into *states (malloc'd). */
static int lin_states(fdc_sim *s, const fdc_lin_request *r, const fdc_flight *fl,
                      int **states, int *n) {
  fdc_model *m = s->m;
  *n = 0;
  *states = malloc(((size_t)m->nx + 1) * sizeof **states);
  if (!*states) return fail(s, FDC_ERR_MEMORY, "out of memory");
  const char *subset = r ? r->subset : NULL;
  int preset = subset && strcmp(subset, "long") == 0  ? 1
               : subset && strcmp(subset, "lat") == 0 ? 2
                                                      : 0;
  if (preset) {
    if (!fl->found)
      return fail(
          s, FDC_ERR_USAGE,
          "lin: subset %s needs flight states (V alpha beta p q r psi theta phi); "
          "this diagram has none (states names them)",
          subset);
    static const int lng[] = {FDC_FL_V, FDC_FL_ALPHA, FDC_FL_Q, FDC_FL_THETA};
    static const int lat[] = {FDC_FL_BETA, FDC_FL_P, FDC_FL_R, FDC_FL_PHI};
    for (int k = 0; k < 4; k++)
      (*states)[(*n)++] = fl->idx[preset == 1 ? lng[k] : lat[k]];
    return FDC_OK;
  }
  if (!subset) {
    for (int i = 0; i < m->nx; i++)
      (*states)[(*n)++] = i;
    return FDC_OK;
  }
  char **words;
  int nw = fdc_split_words(subset, &words);
  int st = nw < 0 ? fail(s, FDC_ERR_MEMORY, "out of memory") : FDC_OK;
  for (int k = 0; k < nw && st == FDC_OK; k++) {
    char err[700];
    int i = fdc_resolve_state(m, fl, words[k], err, sizeof err);
    if (i < 0) {
      st = fail(s, FDC_ERR_USAGE, "lin: subset: %s", err);
      break;
    }
    int dup = 0;
    for (int j = 0; j < *n; j++)
      dup |= (*states)[j] == i;
    if (!dup) (*states)[(*n)++] = i;
  }
  if (nw > 0) fdc_words_free(words, nw);
  return st;
}

static int lin_inputs(fdc_sim *s, const char *names, fdc_input_list *in) {
  if (!names)
    return fdc_top_inputs(s->m, in) == 0 ? FDC_OK
                                         : fail(s, FDC_ERR_MEMORY, "out of memory");
  char **words;
  int nw = fdc_split_words(names, &words);
  int st = nw < 0 ? fail(s, FDC_ERR_MEMORY, "out of memory") : FDC_OK;
  for (int k = 0; k < nw && st == FDC_OK; k++) {
    char err[700];
    if (fdc_resolve_inputs(s->m, words[k], in, err, sizeof err) != 0)
      st = fail(s, FDC_ERR_USAGE, "lin: inputs: %s", err);
  }
  if (nw > 0) fdc_words_free(words, nw);
  return st;
}

static int lin_outputs(fdc_sim *s, const char *names, const fdc_flight *fl,
                       const int *states, int nstates, fdc_lin_output **out, int *n) {
  char **words = NULL;
  int nw = names ? fdc_split_words(names, &words) : nstates;
  int st = nw < 0 ? fail(s, FDC_ERR_MEMORY, "out of memory") : FDC_OK;
  for (int k = 0; k < nw && st == FDC_OK; k++) {
    char err[700];
    const char *ref = names ? words[k] : s->m->state_names[states[k]];
    if (fdc_lin_resolve_output(s->m, fl, ref, out, n, err, sizeof err) != 0)
      st = fail(s, FDC_ERR_USAGE, "lin: outputs: %s", err);
  }
  if (names && nw > 0) fdc_words_free(words, nw);
  return st;
}

void fdc_linear_model_free(fdc_linear_model *p) {
  if (!p) return;
  fdc_linear lin = {p->nx,      p->nu, p->ny,     p->A,      p->B,
                    p->C,       p->D,  p->x_name, p->u_name, p->y_name,
                    p->x_index, p->x0, p->u0,     p->y0,     p->f0};
  fdc_linear_free(&lin);
  free(p->modes);
  free(p);
}

int fdc_sim_lin(fdc_sim *s, const fdc_lin_request *r, fdc_linear_model **result) {
  *result = NULL;
  fdc_model *m = s->m;
  fdc_flight fl;
  char err[800];
  if (fdc_flight_find(m, r ? r->states : NULL, &fl, err, sizeof err) != 0)
    return fail(s, FDC_ERR_USAGE, "lin: %s", err);
  int *states = NULL, nstates = 0, nout = 0;
  fdc_input_list in = {0};
  fdc_lin_output *out = NULL;
  fdc_linear lin;
  memset(&lin, 0, sizeof lin);
  fdc_mode *md = NULL;
  int st = lin_states(s, r, &fl, &states, &nstates);
  if (st == FDC_OK) st = lin_inputs(s, r ? r->inputs : NULL, &in);
  if (st == FDC_OK)
    st = lin_outputs(s, r ? r->outputs : NULL, &fl, states, nstates, &out, &nout);
  double rel = r && r->perturb > 0 ? r->perturb : fdc_lin_default_step();
  if (st == FDC_OK && !(rel < 0.1))
    st = fail(s, FDC_ERR_USAGE, "lin: perturb must be between 0 and 0.1");
  if (st == FDC_OK &&
      fdc_linearise(m, states, nstates, &in, out, nout, rel, &lin, err, sizeof err) != 0)
    st = fail(s, FDC_ERR_SOLVER, "lin: %s", err);
  int nm = 0;
  if (st == FDC_OK) {
    double V0 = fl.found ? m->x0[fl.idx[FDC_FL_V]] : 0.0;
    nm = fdc_lin_modes(&lin, &fl, V0, &md, err, sizeof err);
    if (nm < 0) st = fail(s, FDC_ERR_SOLVER, "lin: %s", err);
  }
  fdc_linear_model *p = st == FDC_OK ? calloc(1, sizeof *p) : NULL;
  if (st == FDC_OK && p) p->modes = calloc((size_t)nm + 1, sizeof *p->modes);
  if (st == FDC_OK && (!p || !p->modes)) {
    if (p) free(p);
    p = NULL;
    st = fail(s, FDC_ERR_MEMORY, "out of memory");
  }
  if (st == FDC_OK) {
    p->nx = lin.nx, p->nu = lin.nu, p->ny = lin.ny;
    p->A = lin.A, p->B = lin.B, p->C = lin.C, p->D = lin.D;
    p->x_name = lin.xname, p->u_name = lin.uname, p->y_name = lin.yname;
    p->x_index = lin.xstate;
    p->x0 = lin.x0, p->u0 = lin.u0, p->y0 = lin.y0, p->f0 = lin.f0;
    memset(&lin, 0, sizeof lin);
    p->nmodes = nm;
    for (int k = 0; k < nm; k++) {
      fdc_lin_mode *o = &p->modes[k];
      o->re = md[k].re, o->im = md[k].im, o->wn = md[k].wn, o->zeta = md[k].zeta;
      o->period = md[k].period, o->t_half = md[k].t_half;
      snprintf(o->name, sizeof o->name, "%s", md[k].name);
    }
    *result = p;
    ok(s);
  }
  fdc_linear_free(&lin);
  free(md);
  free(out);
  free(states);
  fdc_input_list_free(&in);
  return st;
}
