/* batch_plan.c: reading a batch plan and drawing its cases (see batch_plan.h). */
#define _POSIX_C_SOURCE 200809L
#include "batch_plan.h"

#include <errno.h>
#include <gsl/gsl_cdf.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "loader.h"

uint64_t fdc_batch_hash(const void *data, size_t n, uint64_t h) {
  const unsigned char *c = data;
  for (size_t i = 0; i < n; i++) {
    h ^= c[i];
    h *= 1099511628211ull;
  }
  return h;
}

/* SplitMix64's finaliser: a bijection that mixes every input bit into
   every output bit. */
static uint64_t mix(uint64_t z) {
  z += 0x9e3779b97f4a7c15ull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

double fdc_batch_uniform(uint64_t seed, long long index, int stream) {
  uint64_t z = mix(mix(mix(seed) ^ (uint64_t)index) ^ (uint64_t)(unsigned)stream);
  /* 53 bits, centred in their interval: never 0, never 1. */
  return ((double)(z >> 11) + 0.5) * (1.0 / 9007199254740992.0);
}

/* x = mean + sd * z, z standard normal truncated to the plan's bounds,
   by inverting the CDF on the side of the smaller tail (accurate far out). */
static double truncated_normal(const fdc_batch_var *v, double u) {
  double lo = v->cdf_lo, hi = v->cdf_hi;
  if (lo > 0) {
    double qlo = gsl_cdf_ugaussian_Q(lo), qhi = gsl_cdf_ugaussian_Q(hi);
    return gsl_cdf_ugaussian_Qinv(qlo - u * (qlo - qhi));
  }
  double plo = gsl_cdf_ugaussian_P(lo), phi = gsl_cdf_ugaussian_P(hi);
  double z = gsl_cdf_ugaussian_Pinv(plo + u * (phi - plo));
  return z < lo ? lo : z > hi ? hi : z;
}

void fdc_batch_case_values(const fdc_batch_plan *p, long long index, double *out) {
  long long point = index / p->draws;
  for (int k = p->ngrid - 1; k >= 0; k--) {
    const fdc_batch_var *v = &p->vars[k];
    out[k] = v->values[point % v->nvalues];
    point /= v->nvalues;
  }
  for (int k = p->ngrid; k < p->nvars; k++) {
    const fdc_batch_var *v = &p->vars[k];
    double u = fdc_batch_uniform(p->seed, index, k);
    switch (v->dist) {
    case FDC_BATCH_UNIFORM:
      out[k] = v->lo + u * (v->hi - v->lo);
      break;
    case FDC_BATCH_NORMAL:
      out[k] = v->a + v->b * truncated_normal(v, u);
      break;
    case FDC_BATCH_LOGNORMAL:
      out[k] = exp(v->a + v->b * truncated_normal(v, u));
      break;
    case FDC_BATCH_SEED:
      out[k] = 1 + floor(u * 2147483646.0);
      break;
    default:
      out[k] = 0;
      break;
    }
  }
}

/* ---- reading ---------------------------------------------------------------- */

typedef struct reader {
  fdc_batch_plan *p;
  fdc_diag *diag;
} reader;

static int is_el(const xmlNode *n, const char *name) {
  return n->type == XML_ELEMENT_NODE && xmlStrcmp(n->name, (const xmlChar *)name) == 0;
}

static char *attr_dup(const xmlNode *n, const char *name) {
  char *a = fdc_attr(n, name);
  char *s = a ? strdup(a) : NULL;
  xmlFree(a);
  return s;
}

/* A number attribute (the schema has checked its form); 1 if present. */
static int number(const xmlNode *n, const char *name, double *out) {
  char *a = fdc_attr(n, name);
  if (!a) return 0;
  *out = strtod(a, NULL);
  xmlFree(a);
  return 1;
}

/* Reports an error at element n of the plan; the value is -1. */
#define FAIL(n, ...)                                                                     \
  (fdc_error_at(r->diag, r->p->path, fdc_node_line(n), __VA_ARGS__), -1)

static int parse_list(reader *r, const xmlNode *n, fdc_batch_var *v) {
  char *text = fdc_attr(n, "list");
  long cap = 8;
  v->values = malloc((size_t)cap * sizeof(double));
  const char *c = text;
  int rc = v->values ? 0 : -1;
  while (rc == 0 && *c) {
    while (*c == ' ' || *c == ',' || *c == '\t' || *c == '\n')
      c++;
    if (!*c) break;
    char *end;
    double d = strtod(c, &end);
    if (end == c || !isfinite(d)) {
      rc = FAIL(n, "'%s': list=: '%.40s' is not a finite number", v->name, c);
      break;
    }
    if (v->nvalues == cap) {
      double *g = realloc(v->values, (size_t)(cap *= 2) * sizeof(double));
      if (!g) {
        rc = -1;
        break;
      }
      v->values = g;
    }
    v->values[v->nvalues++] = d;
    c = end;
  }
  if (rc == 0 && v->nvalues == 0) rc = FAIL(n, "'%s': the list is empty", v->name);
  xmlFree(text);
  return rc;
}

/* Standard-normal bounds of a (log-)normal's truncation; checks they hold
   probability. */
static int normal_bounds(reader *r, const xmlNode *n, fdc_batch_var *v, int has_lo,
                         int has_hi) {
  const char *what = v->dist == FDC_BATCH_NORMAL ? "sd" : "sigma";
  if (!(v->b > 0)) {
    return FAIL(n, "'%s': %s must be positive, got %g", v->name, what, v->b);
  }
  if (has_lo && has_hi && !(v->lo < v->hi))
    return FAIL(n, "'%s': lo %g must be below hi %g", v->name, v->lo, v->hi);
  if (v->dist == FDC_BATCH_LOGNORMAL) {
    if (has_lo && v->lo < 0)
      return FAIL(n, "'%s': a log-normal value is positive; lo %g is below 0", v->name,
                  v->lo);
    if (has_hi && v->hi <= 0)
      return FAIL(n, "'%s': a log-normal value is positive; hi %g is not", v->name,
                  v->hi);
  }
  double lo = -INFINITY, hi = INFINITY;
  if (v->dist == FDC_BATCH_NORMAL) {
    if (has_lo) lo = (v->lo - v->a) / v->b;
    if (has_hi) hi = (v->hi - v->a) / v->b;
  } else {
    if (has_lo && v->lo > 0) lo = (log(v->lo) - v->a) / v->b;
    if (has_hi) hi = (log(v->hi) - v->a) / v->b;
  }
  v->cdf_lo = lo;
  v->cdf_hi = hi;
  double mass = lo > 0 ? gsl_cdf_ugaussian_Q(lo) - gsl_cdf_ugaussian_Q(hi)
                       : gsl_cdf_ugaussian_P(hi) - gsl_cdf_ugaussian_P(lo);
  if (!(mass > 1e-300))
    return FAIL(n,
                "'%s': the bounds hold no probability (they lie %g to %g standard "
                "deviations from the mean)",
                v->name, lo, hi);
  return 0;
}

static int read_var(reader *r, const xmlNode *n, fdc_batch_var *v) {
  v->line = fdc_node_line(n);
  v->target = attr_dup(n, "target");
  v->name = attr_dup(n, "name");
  if (!v->name && v->target) v->name = strdup(v->target);
  if (!v->target || !v->name) return -1;
  int has_lo = number(n, "lo", &v->lo), has_hi = number(n, "hi", &v->hi);
  if (is_el(n, "values")) {
    v->dist = FDC_BATCH_LIST;
    return parse_list(r, n, v);
  }
  if (is_el(n, "range")) {
    double from = 0, to = 0, count = 0;
    number(n, "from", &from);
    number(n, "to", &to);
    number(n, "count", &count);
    if (count > 10000000)
      return FAIL(n, "'%s': count %g is more than 10^7", v->name, count);
    v->dist = FDC_BATCH_LIST;
    v->nvalues = (long)count;
    v->values = malloc((size_t)v->nvalues * sizeof(double));
    if (!v->values) return -1;
    for (long i = 0; i < v->nvalues; i++)
      v->values[i] = v->nvalues == 1
                         ? from
                         : from + (to - from) * (double)i / (double)(v->nvalues - 1);
    if (v->nvalues > 1) v->values[v->nvalues - 1] = to;
    return 0;
  }
  if (is_el(n, "uniform")) {
    v->dist = FDC_BATCH_UNIFORM;
    if (!(v->lo < v->hi))
      return FAIL(n, "'%s': lo %g must be below hi %g", v->name, v->lo, v->hi);
    return 0;
  }
  if (is_el(n, "normal") || is_el(n, "lognormal")) {
    int normal = is_el(n, "normal");
    v->dist = normal ? FDC_BATCH_NORMAL : FDC_BATCH_LOGNORMAL;
    number(n, normal ? "mean" : "mu", &v->a);
    number(n, normal ? "sd" : "sigma", &v->b);
    return normal_bounds(r, n, v, has_lo, has_hi);
  }
  v->dist = FDC_BATCH_SEED;
  return 0;
}

static int read_vars(reader *r, const xmlNode *parent) {
  fdc_batch_plan *p = r->p;
  int rc = 0;
  for (const xmlNode *n = parent->children; n; n = n->next) {
    if (n->type != XML_ELEMENT_NODE) continue;
    fdc_batch_var *g = realloc(p->vars, (size_t)(p->nvars + 1) * sizeof *g);
    if (!g) return -1;
    p->vars = g;
    fdc_batch_var *v = &p->vars[p->nvars++];
    memset(v, 0, sizeof *v);
    if (read_var(r, n, v) != 0) rc = -1;
    for (int k = 0; k < p->nvars - 1 && rc == 0; k++)
      if (strcmp(p->vars[k].name, v->name) == 0)
        rc = FAIL(n, "two variables are called '%s'", v->name);
  }
  return rc;
}

static int read_trim(reader *r, const xmlNode *n) {
  fdc_batch_trim *t = &r->p->trim;
  t->enabled = 1;
  t->fly = 1;
  t->line = fdc_node_line(n);
  t->kind = attr_dup(n, "kind");
  t->free = attr_dup(n, "free");
  t->fix = attr_dup(n, "fix");
  t->drift = attr_dup(n, "drift");
  t->states = attr_dup(n, "states");
  t->has_V = number(n, "V", &t->V);
  t->has_H = number(n, "H", &t->H);
  t->has_psi = number(n, "psi", &t->psi);
  t->has_gamma = number(n, "gamma", &t->gamma);
  t->has_climb_rate = number(n, "climb-rate", &t->climb_rate);
  t->has_rate = number(n, "rate", &t->rate);
  t->has_phi = number(n, "phi", &t->phi);
  t->has_tol = number(n, "tol", &t->tol);
  double it = 0;
  t->max_iter = number(n, "max-iter", &it) ? (long)it : 0;
  char *fly = fdc_attr(n, "fly");
  if (fly && (strcmp(fly, "false") == 0 || strcmp(fly, "0") == 0)) t->fly = 0;
  xmlFree(fly);
  return 0;
}

static int read_metric(reader *r, const xmlNode *n) {
  static const char *const kinds[] = {"final", "min", "max", "rms", "stop-time", "trim"};
  fdc_batch_plan *p = r->p;
  fdc_batch_metric *g = realloc(p->metrics, (size_t)(p->nmetrics + 1) * sizeof *g);
  if (!g) return -1;
  p->metrics = g;
  fdc_batch_metric *mt = &p->metrics[p->nmetrics++];
  memset(mt, 0, sizeof *mt);
  mt->line = fdc_node_line(n);
  char *of = fdc_attr(n, "of");
  for (int k = 0; k < 6; k++)
    if (of && strcmp(of, kinds[k]) == 0) mt->kind = (fdc_batch_metric_kind)k;
  xmlFree(of);
  mt->ref = attr_dup(n, mt->kind == FDC_METRIC_TRIM ? "var" : "signal");
  mt->name = attr_dup(n, "name");
  if (mt->kind == FDC_METRIC_STOP_TIME) {
    if (!mt->name) mt->name = strdup("stop_time");
    return mt->name ? 0 : -1;
  }
  if (!mt->ref)
    return FAIL(n, "metric of=\"%s\" needs %s=", kinds[mt->kind],
                mt->kind == FDC_METRIC_TRIM ? "var" : "signal");
  if (mt->kind == FDC_METRIC_TRIM && !p->trim.enabled)
    return FAIL(n, "metric '%s' of a trim, but the plan has no <trim> before it",
                mt->ref);
  if (!mt->name) {
    size_t len = strlen(mt->ref) + 8;
    mt->name = malloc(len);
    if (!mt->name) return -1;
    snprintf(mt->name, len, "%s:%s", kinds[mt->kind], mt->ref);
  }
  return 0;
}

/* The file's bytes, hashed; 0, or -1 after an error. */
static int hash_file(reader *r) {
  FILE *f = fopen(r->p->path, "rb");
  if (!f) {
    fdc_error_at(r->diag, r->p->path, 0, "cannot read: %s", strerror(errno));
    return -1;
  }
  uint64_t h = 14695981039346656037ull;
  char buf[8192];
  size_t got;
  while ((got = fread(buf, 1, sizeof buf, f)) > 0)
    h = fdc_batch_hash(buf, got, h);
  fclose(f);
  r->p->hash = h;
  return 0;
}

/* name relative to the plan's directory (unless absolute). */
static char *beside_plan(const char *plan, const char *name) {
  const char *slash = strrchr(plan, '/');
  if (name[0] == '/' || !slash) return strdup(name);
  size_t dir = (size_t)(slash - plan) + 1, len = dir + strlen(name) + 1;
  char *s = malloc(len);
  if (s) {
    memcpy(s, plan, dir);
    strcpy(s + dir, name);
  }
  return s;
}

static char *path_attr(const xmlNode *n, const char *plan, const char *name) {
  char *a = fdc_attr(n, name);
  char *s = a ? beside_plan(plan, a) : NULL;
  xmlFree(a);
  return s;
}

/* FAIL for the top-level reader. */
#define FAIL_AT(n, ...) (fdc_error_at(diag, path, fdc_node_line(n), __VA_ARGS__), -1)

int fdc_batch_plan_load(fdc_batch_plan *p, const char *path, fdc_diag *diag) {
  memset(p, 0, sizeof *p);
  p->path = strdup(path);
  p->draws = 1;
  reader r = {p, diag};
  if (!p->path) return -1;
  xmlDoc *doc = fdc_read_xml_file(path, "batch", diag);
  if (!doc || hash_file(&r) != 0) {
    if (doc) xmlFreeDoc(doc);
    return -1;
  }
  xmlNode *top = xmlDocGetRootElement(doc);
  int rc = 0;
  p->diagram = path_attr(top, path, "diagram");
  p->init = path_attr(top, path, "init");
  char *s = fdc_attr(top, "seed");
  if (s) p->seed = strtoull(s, NULL, 10);
  xmlFree(s);
  p->has_start = number(top, "start", &p->start);
  p->has_stop = number(top, "stop", &p->stop);
  p->has_dt_out = number(top, "dt-out", &p->dt_out);
  if (p->has_dt_out && !(p->dt_out > 0))
    rc = (fdc_error_at(diag, path, fdc_node_line(top), "dt-out must be positive, got %g",
                       p->dt_out),
          -1);
  for (xmlNode *n = top->children; n && rc == 0; n = n->next) {
    if (is_el(n, "grid")) {
      rc = read_vars(&r, n);
      p->ngrid = p->nvars;
    } else if (is_el(n, "random")) {
      double d = 1;
      number(n, "draws", &d);
      p->draws = (long long)d;
      rc = read_vars(&r, n);
    } else if (is_el(n, "trim")) {
      rc = read_trim(&r, n);
    } else if (is_el(n, "metric")) {
      rc = read_metric(&r, n);
    } else if (is_el(n, "case-log")) {
      p->case_log_dir = path_attr(n, path, "dir");
      struct stat st;
      if (p->case_log_dir && (stat(p->case_log_dir, &st) != 0 || !S_ISDIR(st.st_mode)))
        rc = FAIL_AT(n, "case-log: '%s' is not a directory", p->case_log_dir);
    }
  }
  p->ncases = p->draws;
  for (int k = 0; k < p->ngrid && rc == 0; k++) {
    if (p->ncases > FDC_BATCH_MAX_CASES / p->vars[k].nvalues) {
      fdc_error_at(diag, path, fdc_node_line(top), "the plan has more than 10^12 cases");
      rc = -1;
    }
    p->ncases *= p->vars[k].nvalues;
  }
  if (rc == 0 && p->draws > FDC_BATCH_MAX_CASES) {
    fdc_error_at(diag, path, fdc_node_line(top), "the plan has more than 10^12 cases");
    rc = -1;
  }
  if (rc == 0 && !p->diagram) rc = -1;
  xmlFreeDoc(doc);
  if (rc != 0 && diag->errors == 0) fdc_error_at(diag, path, 0, "out of memory");
  return rc;
}

void fdc_batch_plan_free(fdc_batch_plan *p) {
  for (int k = 0; k < p->nvars; k++) {
    free(p->vars[k].name);
    free(p->vars[k].target);
    free(p->vars[k].values);
  }
  free(p->vars);
  for (int k = 0; k < p->nmetrics; k++) {
    free(p->metrics[k].name);
    free(p->metrics[k].ref);
  }
  free(p->metrics);
  fdc_batch_trim *t = &p->trim;
  free(t->kind);
  free(t->free);
  free(t->fix);
  free(t->drift);
  free(t->states);
  free(p->path);
  free(p->diagram);
  free(p->init);
  free(p->case_log_dir);
  memset(p, 0, sizeof *p);
}
