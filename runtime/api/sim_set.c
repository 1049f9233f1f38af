/*
 * sim_set.c: setting values through an fdc_sim: parameters, data entries,
 * inputs (and single elements of them), the experiment, operating points.
 */
#define _POSIX_C_SOURCE 200809L
#include "fdc/fdc.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <libxml/tree.h>

#include "instance.h"
#include "loader.h"
#include "oppoint.h"
#include "sim_internal.h"
#include "suggest.h"
#include "value.h"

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
    return sim_fail(
        s, FDC_ERR_USAGE,
        "set '%s': no parameter, data entry or input of that name (did you mean "
        "'%s'?)",
        name, near);
  return sim_fail(s, FDC_ERR_USAGE,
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
    sim_fail(s, FDC_ERR_DIAGRAM, "set '%s': no such element: the value is %s", name,
             shape);
    return NULL;
  }
  fdc_value one;
  char err[300];
  if (fdc_value_parse(value, FDC_NUMBER, &one, err, sizeof err) != 0) {
    sim_fail(s, FDC_ERR_DIAGRAM, "set '%s': %s", name, err);
    return NULL;
  }
  if (one.count != 1) {
    fdc_value_free(&one);
    sim_fail(s, FDC_ERR_DIAGRAM, "set '%s': an element takes one number", name);
    return NULL;
  }
  size_t n = (size_t)rows * (size_t)cols;
  double *v = malloc((n + 1) * sizeof *v);
  char *text = NULL;
  if (v) {
    memcpy(v, current, n * sizeof *v);
    v[k] = one.v[0];
    text = sim_format_numbers(v, rows, cols);
  }
  free(v);
  fdc_value_free(&one);
  if (!text) sim_fail(s, FDC_ERR_MEMORY, "out of memory");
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
      return sim_fail(s, FDC_ERR_DIAGRAM, "set '%s': %s", name, err);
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
  int st = sim_rebuild(s);
  if (st != FDC_OK) xmlNodeSetContent(node, old);
  xmlFree(old);
  return st == FDC_OK ? sim_ok(s) : st;
}

static int set_input(fdc_sim *s, const char *name, const char *value) {
  double *slot;
  char err[700];
  if (fdc_input_slot(s->m, name, &slot, err, sizeof err) != 0)
    return sim_fail(s, FDC_ERR_USAGE, "set '%s': %s", name, err);
  fdc_value v;
  if (fdc_value_parse(value, FDC_NUMBER, &v, err, sizeof err) != 0)
    return sim_fail(s, FDC_ERR_DIAGRAM, "set '%s': %s", name, err);
  if (v.count != 1) {
    fdc_value_free(&v);
    return sim_fail(s, FDC_ERR_DIAGRAM, "set '%s': an input takes one number", name);
  }
  *slot = v.v[0];
  fdc_value_free(&v);
  if (sim_constants_record(s) != 0) return sim_fail(s, FDC_ERR_MEMORY, "out of memory");
  fdc_model_outputs(s->m, s->t_now, s->x_now);
  return sim_ok(s);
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
          return sim_fail(s, FDC_ERR_DIAGRAM,
                          "set '%s[...]': not a numeric parameter, or no block takes it",
                          name);
      return no_such_name(s, name);
    }
    text = with_element(s, name, v->v, v->rows, v->cols, r, c, value);
    if (!text) return FDC_ERR_DIAGRAM;
  } else {
    text = strdup(value);
    if (!text) return sim_fail(s, FDC_ERR_MEMORY, "out of memory");
  }
  char *old;
  if (sim_put_override(s, name, text, &old) != 0)
    return sim_fail(s, FDC_ERR_MEMORY, "out of memory");
  int st = sim_rebuild(s);
  if (st != FDC_OK) {
    char msg[sizeof s->err];
    snprintf(msg, sizeof msg, "%s", s->err);
    sim_restore_override(s, name, old);
    /* The builder words a name it does not know for the command line. */
    if (strstr(msg, "no block or subsystem parameter of that name"))
      return no_such_name(s, name);
    sim_put_error(s, msg);
    return st;
  }
  free(old);
  return sim_ok(s);
}

int fdc_sim_set(fdc_sim *s, const char *name, const char *value) {
  if (!name || !value) return sim_fail(s, FDC_ERR_USAGE, "set: no name or no value");
  char base[600];
  long r, c;
  if (split_subscript(name, base, sizeof base, &r, &c) != 0)
    return sim_fail(s, FDC_ERR_USAGE,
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
    return sim_fail(s, FDC_ERR_USAGE, "set '%s': no values", name ? name : "");
  char *text = sim_format_numbers(values, rows, cols);
  if (!text) return sim_fail(s, FDC_ERR_MEMORY, "out of memory");
  int st = fdc_sim_set(s, name, text);
  free(text);
  return st;
}

int fdc_sim_set_experiment(fdc_sim *s, const char *key, const char *value) {
  if (!key || !value)
    return sim_fail(s, FDC_ERR_USAGE, "set_experiment: no key or value");
  /* As fdcrun's options: run overrides, merged over the diagram's
     <experiment> and checked by the build. */
  fdc_run_overrides saved = s->runovr;
  char *method = NULL;
  fdc_run_overrides *o = &s->runovr;
  if (strcmp(key, "method") == 0) {
    method = strdup(value);
    if (!method) return sim_fail(s, FDC_ERR_MEMORY, "out of memory");
    o->method = method;
  } else {
    char *end;
    double d = strtod(value, &end);
    if (end == value || *end || !isfinite(d))
      return sim_fail(s, FDC_ERR_USAGE, "%s '%s': not a finite number", key, value);
    /* As fdcrun's parser: every setting but the times is positive. */
    if (strcmp(key, "start") != 0 && strcmp(key, "stop") != 0 && !(d > 0))
      return sim_fail(s, FDC_ERR_USAGE, "%s must be positive, got %s", key, value);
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
      return sim_fail(
          s, FDC_ERR_USAGE,
          "no experiment setting '%s' (start, stop, dt-out, rtol, atol, step, "
          "method)",
          key);
  }
  double start = s->m->run.start;
  int st = sim_rebuild(s);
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
  return sim_ok(s);
}

void fdc_sim_times(const fdc_sim *s, double *start, double *stop, double *dt_out) {
  if (start) *start = s->m->run.start;
  if (stop) *stop = s->m->run.stop;
  if (dt_out) *dt_out = s->m->run.dt_out;
}

int fdc_sim_apply_oppoint(fdc_sim *s, const char *path) {
  if (access(path, R_OK) != 0)
    return sim_fail(s, FDC_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
  saved_point p;
  if (sim_save_point(s->m, &p) != 0) {
    sim_end_point(s->m, &p, 0);
    return sim_fail(s, FDC_ERR_MEMORY, "out of memory");
  }
  fdc_diag_init(&s->diag, NULL);
  pthread_mutex_lock(&sim_build_lock); /* libxml2's schema, once */
  int rc = fdc_oppoint_apply(s->m, path, &s->diag);
  pthread_mutex_unlock(&sim_build_lock);
  sim_end_point(s->m, &p, rc != 0);
  if (rc != 0) return sim_fail(s, FDC_ERR_DIAGRAM, "%s", s->diag.first);
  return sim_keep_point(s);
}

int fdc_sim_write_oppoint(fdc_sim *s, const char *path) {
  const char *notes[] = {"made_by", "fdc_sim_write_oppoint", NULL};
  if (fdc_oppoint_write(s->m, path, s->m->diagram_path, NULL, notes) != 0)
    return sim_fail(s, FDC_ERR_IO, "%s: cannot write: %s", path, strerror(errno));
  return sim_ok(s);
}
