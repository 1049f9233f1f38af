/* batch_runner.c: one thread's model, reset and run per case (see batch_runner.h). */
#define _POSIX_C_SOURCE 200809L
#include "batch_runner.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "batch_metrics.h"
#include "build.h"
#include "csvout.h"
#include "fdc/status.h"
#include "instance.h"
#include "oppoint.h"
#include "solver.h"
#include "trim.h"
#include "value.h"

#define DEG (3.14159265358979323846 / 180.0)

typedef enum target_kind {
  T_TRIM_V,
  T_TRIM_H,
  T_TRIM_PSI,
  T_TRIM_GAMMA,
  T_TRIM_CLIMB_RATE,
  T_TRIM_RATE,
  T_TRIM_PHI,
  T_STATE,
  T_INPUT,
  T_VALUE /* a block parameter or a data entry: the model is built again */
} target_kind;

/* A parameter or data entry some variable changes, with its values as
   the diagram gives them. */
typedef struct value_slot {
  char *key;     /* the --set path, or NULL for a data entry */
  xmlNode *node; /* the data entry's element in this runner's documents */
  char *original;
  int rows, cols, count;
  double *base, *now;
  char *text; /* room for the values written out */
} value_slot;

/* What one variable sets: a target written "NAME" takes the value, one
   written "NAME+=SCALE" (an element of a parameter or data entry) becomes
   its diagram value plus SCALE times the value. */
typedef struct target {
  int var; /* in the plan */
  target_kind kind;
  char *name; /* state or input name, or the value's path */
  int slot, element;
  int add;
  double scale;
} target;

typedef struct op_entry {
  char *name;
  double value;
  int is_state;
} op_entry;

struct fdc_batch_runner {
  const fdc_batch_plan *plan;
  fdc_loader loader;
  fdc_model *base;    /* built once, reused by cases that change no parameter */
  fdc_model *rebuilt; /* the current case's own build, or NULL */
  double *x0;         /* base's initial states, to put back */
  double **constants; /* base's Constant values (by block; NULL for others) */
  target *targets;    /* what each plan variable sets, in the plan's order */
  int ntargets;
  value_slot *slots;
  int nslots;
  fdc_override *overrides;
  op_entry *op;
  int nop;
  fdc_trim_spec spec;
  char **free_names, **fix_names, **drift_names;
  fdc_batch_summary summary;
  /* What a summary row of the base model evaluates (rows.call NULL: the
     case's log needs every output). */
  fdc_calls rows;
};

static const char *const trim_targets[] = {"trim.V",     "trim.H",          "trim.psi",
                                           "trim.gamma", "trim.climb-rate", "trim.rate",
                                           "trim.phi"};

/* Puts the operating point into a fresh model. */
static int prepare(fdc_batch_runner *r, fdc_model *m, fdc_diag *diag) {
  const fdc_batch_plan *p = r->plan;
  for (int i = 0; i < r->nop; i++) {
    if (r->op[i].is_state) {
      int k = fdc_model_find_state(m, r->op[i].name);
      if (k < 0) {
        fdc_error_at(diag, p->init, 0, "the diagram has no state '%s'", r->op[i].name);
        return -1;
      }
      m->x0[k] = r->op[i].value;
    } else {
      double *slot;
      char err[600];
      if (fdc_input_slot(m, r->op[i].name, &slot, err, sizeof err) != 0) {
        fdc_error_at(diag, p->init, 0, "%s", err);
        return -1;
      }
      *slot = r->op[i].value;
    }
  }
  return 0;
}

/* The operating point's entries, read once. */
static int read_op(fdc_batch_runner *r, fdc_diag *diag) {
  if (!r->plan->init) return 0;
  xmlDoc *doc = fdc_read_xml_file(r->plan->init, "operating-point", diag);
  if (!doc) return -1;
  int rc = 0;
  for (xmlNode *n = xmlDocGetRootElement(doc)->children; n && rc == 0; n = n->next) {
    if (n->type != XML_ELEMENT_NODE) continue;
    int is_state = xmlStrcmp(n->name, (const xmlChar *)"state") == 0;
    if (!is_state && xmlStrcmp(n->name, (const xmlChar *)"input") != 0) continue;
    op_entry *g = realloc(r->op, (size_t)(r->nop + 1) * sizeof *g);
    if (!g) {
      rc = -1;
      break;
    }
    r->op = g;
    char *name = fdc_attr(n, "name"), *value = fdc_attr(n, "value");
    g[r->nop].name = strdup(name);
    g[r->nop].value = strtod(value, NULL);
    g[r->nop].is_state = is_state;
    if (!g[r->nop++].name) rc = -1;
    xmlFree(name);
    xmlFree(value);
  }
  xmlFreeDoc(doc);
  if (rc != 0) fdc_error_at(diag, r->plan->init, 0, "out of memory");
  return rc;
}

/* "NAME[i]" or "NAME[i,j]": the name's length and the flat 0-based element
   (-1: the whole value; -2: written wrong). */
static size_t split_element(const char *t, int cols_hint, int *row, int *col) {
  const char *b = strchr(t, '[');
  *row = *col = -1;
  if (!b) return strlen(t);
  char *end;
  long i = strtol(b + 1, &end, 10), j = -1;
  if (*end == ',') j = strtol(end + 1, &end, 10);
  if (*end != ']' || end[1] || i < 1 || (j != -1 && j < 1)) {
    *row = -2;
  } else {
    *row = (int)i;
    *col = (int)j;
  }
  (void)cols_hint;
  return (size_t)(b - t);
}

static int add_slot(fdc_batch_runner *r, const char *key, xmlNode *node, const char *text,
                    char *err, size_t len) {
  for (int s = 0; s < r->nslots; s++)
    if ((key && r->slots[s].key && strcmp(r->slots[s].key, key) == 0) ||
        (node && r->slots[s].node == node))
      return s;
  value_slot *g = realloc(r->slots, (size_t)(r->nslots + 1) * sizeof *g);
  if (!g) return snprintf(err, len, "out of memory"), -1;
  r->slots = g;
  value_slot *s = &g[r->nslots];
  memset(s, 0, sizeof *s);
  fdc_value v;
  if (fdc_value_parse(text, FDC_NUMBER, &v, err, len) != 0) return -1;
  s->rows = v.rows;
  s->cols = v.cols;
  s->count = v.count;
  s->base = malloc((size_t)(v.count + 1) * sizeof(double));
  s->now = malloc((size_t)(v.count + 1) * sizeof(double));
  s->text = malloc((size_t)(v.count + 1) * 26 + 1);
  s->key = key ? strdup(key) : NULL;
  s->original = strdup(text);
  s->node = node;
  r->nslots++;
  if (!s->base || !s->now || !s->text || (key && !s->key) || !s->original) {
    fdc_value_free(&v);
    return snprintf(err, len, "out of memory"), -1;
  }
  memcpy(s->base, v.v, (size_t)v.count * sizeof(double));
  fdc_value_free(&v);
  return r->nslots - 1;
}

/* A target that is a block parameter ("block.param") or a data entry. */
static int value_target(fdc_batch_runner *r, target *t, char *err, size_t len) {
  int row, col;
  const char *text = t->name;
  size_t n = split_element(text, 0, &row, &col);
  if (row == -2)
    return snprintf(err, len, "'%s': write an element as NAME[i] or NAME[i,j] (from 1)",
                    text),
           -1;
  char *name = strndup(text, n);
  if (!name) return snprintf(err, len, "out of memory"), -1;
  int s = -1;
  xmlNode *data = fdc_loader_find_data(&r->loader, name);
  if (data) {
    xmlChar *c = xmlNodeGetContent(data);
    s = add_slot(r, NULL, data, c ? (const char *)c : "", err, len);
    xmlFree(c);
  } else {
    const char *dot = strrchr(name, '.');
    fdc_model_block *mb = NULL;
    int k = -1;
    if (dot) {
      char *path = strndup(name, (size_t)(dot - name));
      mb = path ? fdc_model_find_block(r->base, path) : NULL;
      free(path);
      if (mb) k = fdc_param_index(mb->b.type, dot + 1);
    }
    if (!mb || k < 0 || mb->b.type->params[k].kind != FDC_NUMBER) {
      snprintf(err, len,
               "'%s' is no block parameter, data entry, input, state or trim setting of "
               "the diagram",
               name);
    } else {
      s = add_slot(r, name, NULL, mb->values[k].text, err, len);
    }
  }
  free(name);
  if (s < 0) return -1;
  value_slot *sl = &r->slots[s];
  t->kind = T_VALUE;
  t->slot = s;
  t->element = -1;
  if (row > 0) {
    int flat = col < 0 ? row - 1 : (row - 1) * sl->cols + (col - 1);
    if ((col < 0 && row > sl->count) || (col > 0 && (row > sl->rows || col > sl->cols)))
      return snprintf(err, len, "'%s': the value is %dx%d; there is no such element",
                      text, sl->rows, sl->cols),
             -1;
    t->element = flat;
  } else if (sl->count != 1) {
    return snprintf(err, len, "'%s' holds %d numbers; name one, as %s[i]", text,
                    sl->count, text),
           -1;
  }
  return 0;
}

static int resolve_target(fdc_batch_runner *r, target *t, char *err, size_t len) {
  const char *text = t->name;
  for (int k = 0; k < (int)(sizeof trim_targets / sizeof *trim_targets); k++)
    if (strcmp(text, trim_targets[k]) == 0) {
      if (!r->plan->trim.enabled)
        return snprintf(err, len, "'%s' is a trim setting, but the plan has no <trim>",
                        text),
               -1;
      t->kind = (target_kind)k;
      return 0;
    }
  double *slot;
  char ierr[600];
  if (fdc_model_find_state(r->base, text) >= 0) {
    t->kind = T_STATE;
  } else if (fdc_input_slot(r->base, text, &slot, ierr, sizeof ierr) == 0) {
    t->kind = T_INPUT;
  } else {
    return value_target(r, t, err, len);
  }
  if (t->add)
    return snprintf(err, len, "'%s+=': only a parameter's or data entry's element adds",
                    text),
           -1;
  return 0;
}

/* Splits a variable's target text ("A B+=2.5 ...", white space between)
   into targets. */
static int add_targets(fdc_batch_runner *r, int var, char *err, size_t len) {
  const char *c = r->plan->vars[var].target;
  int rc = 0, n = 0;
  while (rc == 0) {
    c += strspn(c, " \t\r\n");
    size_t wlen = strcspn(c, " \t\r\n");
    if (wlen == 0) break;
    target *g = realloc(r->targets, (size_t)(r->ntargets + 1) * sizeof *g);
    char *word = g ? strndup(c, wlen) : NULL;
    if (g) r->targets = g;
    if (!word) return snprintf(err, len, "out of memory"), -1;
    c += wlen;
    n++;
    target *t = &g[r->ntargets++];
    memset(t, 0, sizeof *t);
    t->var = var;
    t->name = word;
    char *plus = strstr(word, "+=");
    if (plus) {
      char *end;
      t->add = 1;
      t->scale = strtod(plus + 2, &end);
      if (end == plus + 2 || *end || !isfinite(t->scale)) {
        snprintf(err, len, "'%s': write NAME+=SCALE with a finite number", word);
        return -1;
      }
      *plus = '\0';
    }
    rc = resolve_target(r, t, err, len);
  }
  if (rc == 0 && n == 0) return snprintf(err, len, "no target given"), -1;
  return rc;
}

static int trim_setup(fdc_batch_runner *r, fdc_diag *diag) {
  const fdc_batch_trim *pt = &r->plan->trim;
  fdc_trim_spec *s = &r->spec;
  fdc_trim_spec_init(s);
  if (!pt->enabled) return 0;
  if (pt->kind && fdc_trim_kind_parse(pt->kind, &s->kind) != 0) {
    fdc_error_at(diag, r->plan->path, pt->line,
                 "trim kind '%s': use level, climb, turn, pullup, roll or steady",
                 pt->kind);
    return -1;
  }
  s->states_prefix = pt->states;
  s->V = pt->V, s->has_V = pt->has_V;
  s->H = pt->H, s->has_H = pt->has_H;
  s->psi = pt->psi * DEG, s->has_psi = pt->has_psi;
  s->gamma = pt->gamma * DEG, s->has_gamma = pt->has_gamma;
  s->climb_rate = pt->climb_rate, s->has_climb_rate = pt->has_climb_rate;
  s->rate = pt->rate * DEG;
  s->phi = pt->phi * DEG, s->has_phi = pt->has_phi;
  if (pt->has_tol) s->tol = pt->tol;
  if (pt->max_iter > 0) s->max_iter = (int)pt->max_iter;
  if (pt->free) s->nfree = fdc_split_words(pt->free, &r->free_names);
  if (pt->fix) s->nfix = fdc_split_words(pt->fix, &r->fix_names);
  if (pt->drift) s->ndrift = fdc_split_words(pt->drift, &r->drift_names);
  if (s->nfree < 0 || s->nfix < 0 || s->ndrift < 0) {
    fdc_error_at(diag, r->plan->path, pt->line, "out of memory");
    return -1;
  }
  s->free_names = r->free_names;
  s->fix_names = r->fix_names;
  s->drift_names = r->drift_names;
  return 0;
}

/* Keeps what a case may change in the base model, to put it back. */
static int save_base(fdc_batch_runner *r) {
  fdc_model *m = r->base;
  r->x0 = malloc(((size_t)m->nx + 1) * sizeof(double));
  r->constants = calloc((size_t)m->nblocks + 1, sizeof *r->constants);
  if (!r->x0 || !r->constants) return -1;
  memcpy(r->x0, m->x0, (size_t)m->nx * sizeof(double));
  for (int b = 0; b < m->nblocks; b++) {
    const fdc_model_block *mb = &m->blocks[b];
    if (!(mb->b.type->flags & FDC_OUTPUT_IS_PARAMETER) || mb->b.type->nparams < 1)
      continue;
    size_t n = (size_t)mb->values[0].count;
    r->constants[b] = malloc((n + 1) * sizeof(double));
    if (!r->constants[b]) return -1;
    memcpy(r->constants[b], mb->values[0].v, n * sizeof(double));
  }
  return 0;
}

static void restore_base(fdc_batch_runner *r) {
  fdc_model *m = r->base;
  memcpy(m->x0, r->x0, (size_t)m->nx * sizeof(double));
  for (int b = 0; b < m->nblocks; b++)
    if (r->constants[b])
      memcpy((double *)m->blocks[b].values[0].v, r->constants[b],
             (size_t)m->blocks[b].values[0].count * sizeof(double));
}

/* A model from this runner's parsed documents, with overrides; NULL after
   reporting. */
static fdc_model *build_model(fdc_batch_runner *r, fdc_override *overrides, int n,
                              fdc_diag *diag) {
  fdc_netlist nl;
  memset(&nl, 0, sizeof nl);
  /* The plan's times are the run configuration's overrides, checked with
     the diagram's experiment as the command line's are. */
  const fdc_batch_plan *p = r->plan;
  fdc_run_overrides times = {.start = p->start,
                             .stop = p->stop,
                             .dt_out = p->dt_out,
                             .has_start = p->has_start,
                             .has_stop = p->has_stop,
                             .has_dt_out = p->has_dt_out};
  fdc_build_options opt = {.overrides = overrides, .noverrides = n, .run = &times};
  fdc_model *m = NULL;
  if (fdc_netlist_from_xml(&nl, &r->loader, overrides, n, diag) == 0)
    m = fdc_build(&nl, &opt, diag);
  fdc_netlist_free(&nl);
  return m;
}

fdc_batch_runner *fdc_batch_runner_new(const fdc_batch_plan *plan,
                                       const char *const *lib_dirs, int nlib_dirs,
                                       fdc_diag *diag) {
  fdc_batch_runner *r = calloc(1, sizeof *r);
  if (!r) {
    fdc_error_at(diag, plan->path, 0, "out of memory");
    return NULL;
  }
  r->plan = plan;
  int rc = fdc_loader_load(&r->loader, plan->diagram, lib_dirs, nlib_dirs, diag);
  if (rc == 0) {
    r->base = build_model(r, NULL, 0, diag);
    rc = r->base ? 0 : -1;
  }
  if (rc == 0) rc = read_op(r, diag);
  if (rc == 0) rc = prepare(r, r->base, diag);
  if (rc == 0) rc = trim_setup(r, diag);
  if (rc == 0) {
    r->overrides = calloc((size_t)plan->nvars + 1, sizeof *r->overrides);
    rc = r->overrides ? 0 : -1;
    if (rc != 0) fdc_error_at(diag, plan->path, 0, "out of memory");
  }
  for (int k = 0; rc == 0 && k < plan->nvars; k++) {
    char err[700];
    if (add_targets(r, k, err, sizeof err) != 0) {
      fdc_error_at(diag, plan->path, plan->vars[k].line, "%s", err);
      rc = -1;
    }
  }
  if (rc == 0 && fdc_batch_summary_init(&r->summary, plan, r->base, diag) != 0) rc = -1;
  if (rc == 0 && !plan->case_log_dir &&
      fdc_batch_summary_calls(&r->summary, r->base, &r->rows) != 0) {
    fdc_error_at(diag, plan->path, 0, "out of memory");
    rc = -1;
  }
  if (rc == 0 && save_base(r) != 0) {
    fdc_error_at(diag, plan->path, 0, "out of memory");
    rc = -1;
  }
  if (rc != 0) {
    fdc_batch_runner_free(r);
    return NULL;
  }
  return r;
}

/* Writes a slot's current numbers as parameter text. */
static const char *slot_text(value_slot *s) {
  char *o = s->text;
  for (int i = 0; i < s->count; i++) {
    if (i > 0) *o++ = (i % s->cols == 0) ? ';' : ' ';
    o += sprintf(o, "%.17g", s->now[i]);
  }
  *o = '\0';
  return s->text;
}

/* The model for a case that changes parameters: built again from the
   parsed documents, with the case's values. NULL with out->message. */
static fdc_model *rebuild(fdc_batch_runner *r, const double *values,
                          fdc_batch_outcome *out) {
  for (int s = 0; s < r->nslots; s++)
    memcpy(r->slots[s].now, r->slots[s].base, (size_t)r->slots[s].count * sizeof(double));
  for (int k = 0; k < r->ntargets; k++) {
    const target *t = &r->targets[k];
    if (t->kind != T_VALUE) continue;
    value_slot *s = &r->slots[t->slot];
    int e = t->element < 0 ? 0 : t->element;
    s->now[e] = t->add ? s->now[e] + t->scale * values[t->var] : values[t->var];
  }
  int nover = 0;
  for (int s = 0; s < r->nslots; s++) {
    const char *text = slot_text(&r->slots[s]);
    if (r->slots[s].node) {
      xmlNodeSetContent(r->slots[s].node, (const xmlChar *)text);
    } else {
      r->overrides[nover].key = r->slots[s].key;
      r->overrides[nover].value = text;
      r->overrides[nover++].used = 0;
    }
  }
  fdc_diag diag;
  fdc_diag_init(&diag, NULL);
  fdc_model *m = build_model(r, r->overrides, nover, &diag);
  for (int s = 0; s < r->nslots; s++)
    if (r->slots[s].node)
      xmlNodeSetContent(r->slots[s].node, (const xmlChar *)r->slots[s].original);
  if (m && prepare(r, m, &diag) != 0) {
    fdc_model_free(m);
    m = NULL;
  }
  if (!m) snprintf(out->message, sizeof out->message, "%s", diag.first);
  return m;
}

static int fail_case(fdc_batch_outcome *out, int status, const char *msg) {
  out->status = status;
  if (msg != out->message) snprintf(out->message, sizeof out->message, "%s", msg);
  return status;
}

int fdc_batch_runner_run(fdc_batch_runner *r, long long index, const double *values,
                         fdc_batch_outcome *out) {
  const fdc_batch_plan *p = r->plan;
  out->status = FDC_OK;
  out->message[0] = '\0';
  for (int k = 0; k < p->nmetrics; k++)
    out->metrics[k] = NAN;
  if (r->rebuilt) {
    fdc_model_free(r->rebuilt);
    r->rebuilt = NULL;
  }
  fdc_model *m = r->base;
  if (r->nslots > 0) {
    m = r->rebuilt = rebuild(r, values, out);
    if (!m) return fail_case(out, FDC_ERR_DIAGRAM, out->message);
  } else {
    restore_base(r);
  }
  fdc_trim_spec spec = r->spec;
  char err[600];
  for (int k = 0; k < r->ntargets; k++) {
    const target *t = &r->targets[k];
    double v = values[t->var];
    double *slot;
    switch (t->kind) {
    case T_TRIM_V:
      spec.V = v, spec.has_V = 1;
      break;
    case T_TRIM_H:
      spec.H = v, spec.has_H = 1;
      break;
    case T_TRIM_PSI:
      spec.psi = v * DEG, spec.has_psi = 1;
      break;
    case T_TRIM_GAMMA:
      spec.gamma = v * DEG, spec.has_gamma = 1;
      break;
    case T_TRIM_CLIMB_RATE:
      spec.climb_rate = v, spec.has_climb_rate = 1;
      break;
    case T_TRIM_RATE:
      spec.rate = v * DEG;
      break;
    case T_TRIM_PHI:
      spec.phi = v * DEG, spec.has_phi = 1;
      break;
    case T_STATE: {
      /* A model built again for the case has its own state list. */
      int i = fdc_model_find_state(m, t->name);
      if (i < 0) return fail_case(out, FDC_ERR_DIAGRAM, "the case's model lacks a state");
      m->x0[i] = v;
      break;
    }
    case T_INPUT:
      if (fdc_input_slot(m, t->name, &slot, err, sizeof err) != 0)
        return fail_case(out, FDC_ERR_DIAGRAM, err);
      *slot = v;
      break;
    case T_VALUE:
      break;
    }
  }
  if (p->trim.enabled) {
    fdc_trim_result tr;
    int st = fdc_trim(m, &spec, &tr);
    /* A failed trim's closest point is in its message, not among the
       metrics, where it would pass for a steady state. */
    if (st == FDC_OK) fdc_batch_summary_trim(&r->summary, &tr, out->metrics);
    if (st != FDC_OK) snprintf(out->message, sizeof out->message, "%s", tr.message);
    fdc_trim_result_free(&tr);
    if (st != FDC_OK) return fail_case(out, st, out->message);
    if (!p->trim.fly) return FDC_OK;
  }
  if (fdc_batch_summary_bind(&r->summary, m, err, sizeof err) != 0)
    return fail_case(out, FDC_ERR_DIAGRAM, err);
  fdc_run_result res;
  FILE *log = NULL;
  char path[4200], tmp[4300];
  fdc_csv csv;
  if (p->case_log_dir) {
    snprintf(path, sizeof path, "%s/case-%06lld.csv", p->case_log_dir, index);
    snprintf(tmp, sizeof tmp, "%s.part", path);
    log = fopen(tmp, "w");
    if (!log) return fail_case(out, FDC_ERR_IO, "cannot write the case's log");
    fdc_csv_init(&csv, log);
  }
  r->summary.log = log ? &csv : NULL;
  fdc_sink sink = {fdc_batch_summary_begin, fdc_batch_summary_row, &r->summary};
  /* A summary row evaluates only what its metrics read; a model built
     for the case has its own calls. */
  fdc_calls own = {NULL, 0};
  const fdc_calls *rows = log ? NULL : &r->rows;
  if (!log && m != r->base) {
    if (fdc_batch_summary_calls(&r->summary, m, &own) != 0)
      return fail_case(out, FDC_ERR_MEMORY, "out of memory");
    rows = &own;
  }
  fdc_simulate_rows(m, NULL, &sink, rows, NULL, &res);
  fdc_calls_free(&own);
  fdc_batch_summary_finish(&r->summary, &res, out->metrics);
  if (log) {
    int bad = fdc_csv_finish(&csv);
    if (fclose(log) != 0 || bad || rename(tmp, path) != 0) {
      remove(tmp);
      return fail_case(out, FDC_ERR_IO, "the case's log could not be written");
    }
  }
  if (res.status != FDC_OK) return fail_case(out, res.status, res.message);
  return FDC_OK;
}

void fdc_batch_runner_free(fdc_batch_runner *r) {
  if (!r) return;
  if (r->rebuilt) fdc_model_free(r->rebuilt);
  if (r->constants && r->base)
    for (int b = 0; b < r->base->nblocks; b++)
      free(r->constants[b]);
  free(r->constants);
  free(r->x0);
  if (r->base) fdc_model_free(r->base);
  for (int s = 0; s < r->nslots; s++) {
    free(r->slots[s].key);
    free(r->slots[s].original);
    free(r->slots[s].base);
    free(r->slots[s].now);
    free(r->slots[s].text);
  }
  free(r->slots);
  for (int k = 0; k < r->ntargets; k++)
    free(r->targets[k].name);
  free(r->targets);
  free(r->overrides);
  for (int i = 0; i < r->nop; i++)
    free(r->op[i].name);
  free(r->op);
  if (r->free_names) fdc_words_free(r->free_names, r->spec.nfree);
  if (r->fix_names) fdc_words_free(r->fix_names, r->spec.nfix);
  if (r->drift_names) fdc_words_free(r->drift_names, r->spec.ndrift);
  fdc_batch_summary_free(&r->summary);
  fdc_calls_free(&r->rows);
  fdc_loader_free(&r->loader);
  free(r);
}
