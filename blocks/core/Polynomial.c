/*
 * Polynomial: results as sums of terms, each a coefficient times a product
 * of powers of named input elements, parameters and earlier results, the
 * shape of a coefficient build-up (C = C0 + Cq q c/2V + ...):
 *
 *   terms = "CX: CX0, 0.5 qcV CXq;
 *            CZ: CZ0, -1/3283.29 CZ0 bd^2, -0.19/25 el, 0.5 qcV CZq;
 *            Cm: Cm0, 0.5 qcV Cmq, xcgr CZ, -xcg CZ"
 *
 * terms is a list of results separated by ';', each `name: term, term,
 * ...`. A term is a coefficient followed by factors, separated by spaces:
 *   - the coefficient: a decimal number, or a/b of two (0.021/20); left
 *     out it is 1, and a leading '-' on the first factor makes it -1;
 *   - a factor: a name, with an optional whole power ^k (k from -4 to 4,
 *     not 0; bd^2 is bd bd, b^-1 divides by b).
 * The names: the input elements (named by inputs, one group per input
 * port, groups separated by ';', as in Fcn), the parameters p1 .. p8 (or
 * the names params gives them instead), and the results before this one.
 *
 * There are no operators: this is a list of monomials, worked out at run
 * time with no parser (a few multiplications a term), for models whose
 * formulas have this shape; Fcn takes any expression.
 *
 * The outputs: one port per group of outputs (names of results or of
 * input elements passed through); without outputs, one output holding
 * every result in order. A result that is NaN or infinite (a division by
 * an input that is 0) makes the block return FDC_BLOCK_RETRY, naming it.
 *
 * Every input feeds through directly.
 *
 * Ports
 *   inputs  u1 .. uN   widths from inputs
 *   outputs y1 .. yM   widths from outputs (or one output of every result)
 *
 * Parameters
 *   terms     the results and their terms, as above
 *   inputs    names of the input elements, ports separated by ';'
 *   outputs   names of the results (or inputs) on each output, ports separated by ';'
 *   params    names of p1, p2, ... (default none)
 *   p1 .. p8  numbers the terms may use (default 0)
 */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fdc/block.h"
#include "namelist.h"

#define POLY_NPARAMS   8
#define POLY_MAXPOWER  4
#define POLY_MAXFACTOR 8 /* factors of a term, each power counted */

enum {
  P_TERMS,
  P_INPUTS,
  P_OUTPUTS,
  P_PARAMS,
  P_P1,
  P_P8 = P_P1 + POLY_NPARAMS - 1,
  P_COUNT
};

static const fdc_port_spec inputs[] = {
    {.name = "u",
     .width = FDC_WIDTH_ANY,
     .direct = 1,
     .doc = "input elements, named by the parameter inputs"},
};

static const fdc_port_spec outputs[] = {
    {.name = "y", .width = 1, .doc = "results, as the parameter outputs groups them"},
};

static const fdc_param_spec params[] = {
    [P_TERMS] = {.name = "terms",
                 .kind = FDC_TEXT,
                 .rows = 1,
                 .cols = 1,
                 .doc = "results `name: term, term, ...` separated by ';', a term a "
                        "coefficient and factors name or name^k"},
    NAMELIST_NAME_SPECS(P_INPUTS, P_OUTPUTS, P_PARAMS),
    NAMELIST_P1_TO_P8(P_P1, "the terms may use"),
};

/* A value a factor or an output reads: an input element (0 .. nin-1), a
   parameter (nin .. nin+7) or a result (after those). */
typedef struct term {
  double coef;
  int nnum, nden;                   /* factors multiplied, then divided by */
  int source[POLY_MAXFACTOR];       /* numerators first */
  const double *at[POLY_MAXFACTOR]; /* where each is now */
} term;

typedef struct poly {
  int nin, nres, nterms, nouts;
  char (*name)[NAMELIST_NAME_MAX]; /* per source: inputs, params, results */
  term *terms;
  int *first_term; /* per result, and one past the last */
  double par[POLY_NPARAMS];
  double *res;
  int *out_source;
  const double **out_at;
  const double *bound[FDC_MAX_PORTS]; /* the inputs the pointers were made for */
} poly;

static int count_terms(const char *text) {
  int n = 0;
  for (const char *s = text; *s; s++)
    n += *s == ',' || *s == ';';
  return n + 1;
}

static int setup(fdc_block *b) {
  name_list in = {0}, out = {0}, par = {0};
  if (split_named_params(b, P_INPUTS, &in, &out, &par, POLY_NPARAMS) != 0) return -1;
  if (in.ngroups == 0) return fdc_block_fail(b, "inputs names no input element");
  int nres = count_items(b->p[P_TERMS].text);
  if (nres == 0) return fdc_block_fail(b, "terms has no result");
  named_ports(b, &in, &out, nres);
  return 0;
}

static void release(fdc_block *b) {
  poly *w = b->work;
  if (!w) return;
  free(w->name);
  free(w->terms);
  free(w->first_term);
  free(w->res);
  free(w->out_source);
  free(w->out_at);
  free(w);
  b->work = NULL;
}

/* The source called name among the first n, or -1. */
static int find_source(const poly *w, int n, const char *name, size_t len) {
  for (int k = 0; k < n; k++)
    if (strlen(w->name[k]) == len && strncmp(w->name[k], name, len) == 0) return k;
  return -1;
}

/* Reads a coefficient a or a/b at s; 0 and *end past it, or -1. */
static int read_coefficient(const char *s, const char *stop, double *coef,
                            const char **end) {
  double value[2] = {1, 1};
  for (int k = 0; k < 2; k++) {
    const char *p = s;
    if (*p == '+' || *p == '-') p++;
    if (!(isdigit((unsigned char)*p) || (*p == '.' && isdigit((unsigned char)p[1]))))
      return -1;
    while (p < stop && (isdigit((unsigned char)*p) || *p == '.'))
      p++;
    if (p < stop && (*p == 'e' || *p == 'E')) {
      p++;
      if (*p == '+' || *p == '-') p++;
      while (p < stop && isdigit((unsigned char)*p))
        p++;
    }
    char buf[64];
    size_t len = (size_t)(p - s);
    if (len >= sizeof buf) return -1;
    memcpy(buf, s, len);
    buf[len] = '\0';
    char *e;
    value[k] = strtod(buf, &e);
    if (*e || !isfinite(value[k])) return -1;
    s = p;
    if (k == 0 && !(s < stop && *s == '/')) break;
    if (k == 0) s++;
  }
  if (value[1] == 0) return -1;
  *coef = value[0] / value[1];
  *end = s;
  return 0;
}

/* Parses one term (from s to stop) of result r. 0, or -1 (message set). */
static int parse_term(fdc_block *b, poly *w, int r, int t, const char *s,
                      const char *stop, term *out) {
  out->coef = 1;
  int num[POLY_MAXFACTOR], den[POLY_MAXFACTOR], nnum = 0, nden = 0, first = 1;
  const char *what = w->name[w->nin + POLY_NPARAMS + r];
  for (;;) {
    while (s < stop && isspace((unsigned char)*s))
      s++;
    if (s >= stop) break;
    const char *word = s;
    while (s < stop && !isspace((unsigned char)*s))
      s++;
    if (first && read_coefficient(word, s, &out->coef, &word) == 0 && word == s) {
      first = 0;
      continue;
    }
    if (first && *word == '-') out->coef = -1, word++;
    first = 0;
    const char *caret = memchr(word, '^', (size_t)(s - word));
    const char *name_end = caret ? caret : s;
    int power = 1;
    if (caret) {
      char *e;
      long k = strtol(caret + 1, &e, 10);
      if (e != s || caret + 1 == s || k == 0 || labs(k) > POLY_MAXPOWER)
        return fdc_block_fail(b,
                              "terms, result '%s', term %d: '%.*s' has no whole power "
                              "from -%d to %d (not 0)",
                              what, t + 1, (int)(s - word), word, POLY_MAXPOWER,
                              POLY_MAXPOWER);
      power = (int)k;
    }
    int k = find_source(w, w->nin + POLY_NPARAMS + r, word, (size_t)(name_end - word));
    if (k < 0)
      return fdc_block_fail(b,
                            "terms, result '%s', term %d: '%.*s' is neither an input, a "
                            "parameter nor a result before this one",
                            what, t + 1, (int)(s - word), word);
    for (int i = 0; i < abs(power); i++) {
      if (nnum + nden == POLY_MAXFACTOR)
        return fdc_block_fail(b, "terms, result '%s', term %d: more than %d factors",
                              what, t + 1, POLY_MAXFACTOR);
      if (power > 0)
        num[nnum++] = k;
      else
        den[nden++] = k;
    }
  }
  out->nnum = nnum;
  out->nden = nden;
  memcpy(out->source, num, (size_t)nnum * sizeof *num);
  memcpy(out->source + nnum, den, (size_t)nden * sizeof *den);
  return 0;
}

/* Cuts terms into results and their terms. 0, or -1 (message set). */
static int parse_terms(fdc_block *b, poly *w, const char *text) {
  const char *s = text;
  int r = 0, t = 0;
  while (r < w->nres) {
    const char *end = strchr(s, ';');
    if (!end) end = s + strlen(s);
    while (s < end && isspace((unsigned char)*s))
      s++;
    if (s < end) {
      const char *colon = memchr(s, ':', (size_t)(end - s));
      const char *name_end = colon ? colon : s;
      while (name_end > s && isspace((unsigned char)name_end[-1]))
        name_end--;
      size_t len = (size_t)(name_end - s);
      int ok = colon && len > 0 && len < NAMELIST_NAME_MAX && is_name_start(*s);
      for (size_t i = 1; ok && i < len; i++)
        ok = is_name_char((unsigned char)s[i]);
      if (!ok)
        return fdc_block_fail(b, "terms, result %d: '%.*s' does not start `name:`", r + 1,
                              (int)(end - s > 40 ? 40 : end - s), s);
      int self = w->nin + POLY_NPARAMS + r;
      if (find_source(w, self, s, len) >= 0)
        return fdc_block_fail(b,
                              "terms, result %d: the name '%.*s' is taken (an input, a "
                              "parameter or a result before it)",
                              r + 1, (int)len, s);
      memcpy(w->name[self], s, len);
      w->name[self][len] = '\0';
      w->first_term[r] = t;
      const char *p = colon + 1;
      int k = 0;
      for (;;) {
        const char *comma = memchr(p, ',', (size_t)(end - p));
        const char *stop = comma ? comma : end;
        if (parse_term(b, w, r, k, p, stop, &w->terms[t]) != 0) return -1;
        if (w->terms[t].nnum + w->terms[t].nden == 0 && stop == p + strspn(p, " \t\r\n"))
          return fdc_block_fail(b, "terms, result '%s', term %d is empty", w->name[self],
                                k + 1);
        t++, k++;
        if (!comma) break;
        p = comma + 1;
      }
      r++;
    }
    if (!*end) break;
    s = end + 1;
  }
  w->first_term[r] = t;
  w->nterms = t;
  return 0;
}

/* The address of source k now. */
static const double *source_at(const fdc_block *b, const poly *w, int k) {
  if (k >= w->nin)
    return k < w->nin + POLY_NPARAMS ? &w->par[k - w->nin]
                                     : &w->res[k - w->nin - POLY_NPARAMS];
  int p = 0;
  while (k >= b->in_width[p])
    k -= b->in_width[p++];
  return &b->u[p][k];
}

/* Points every factor and output at its value, for the inputs as they are
   now (the runtime re-points ports after init). */
static void bind(fdc_block *b, poly *w) {
  for (int t = 0; t < w->nterms; t++)
    for (int i = 0; i < w->terms[t].nnum + w->terms[t].nden; i++)
      w->terms[t].at[i] = source_at(b, w, w->terms[t].source[i]);
  for (int o = 0; o < w->nouts; o++)
    w->out_at[o] = source_at(b, w, w->out_source[o]);
  for (int p = 0; p < b->nin; p++)
    w->bound[p] = b->u[p];
}

static int init(fdc_block *b, double *x0) {
  (void)x0;
  name_list in = {0}, out = {0}, par = {0};
  split_names(b, "inputs", b->p[P_INPUTS].text, &in);
  split_names(b, "outputs", b->p[P_OUTPUTS].text, &out);
  split_names(b, "params", b->p[P_PARAMS].text, &par);
  poly *w = calloc(1, sizeof *w);
  if (!w) return fdc_block_fail(b, "out of memory");
  b->work = w;
  w->nin = in.n;
  w->nres = count_items(b->p[P_TERMS].text);
  for (int i = 0; i < b->nout; i++)
    w->nouts += b->out_width[i];
  int nsources = w->nin + POLY_NPARAMS + w->nres;
  int maxterms = count_terms(b->p[P_TERMS].text);
  w->name = calloc((size_t)nsources, sizeof *w->name);
  w->terms = calloc((size_t)maxterms, sizeof *w->terms);
  w->first_term = calloc((size_t)w->nres + 1, sizeof *w->first_term);
  w->res = calloc((size_t)w->nres, sizeof *w->res);
  w->out_source = calloc((size_t)w->nouts + 1, sizeof *w->out_source);
  w->out_at = calloc((size_t)w->nouts + 1, sizeof *w->out_at);
  out.name = calloc((size_t)out.n + 1, sizeof *out.name);
  if (!w->name || !w->terms || !w->first_term || !w->res || !w->out_source ||
      !w->out_at || !out.name) {
    free(out.name);
    release(b);
    return fdc_block_fail(b, "out of memory");
  }
  in.name = w->name;
  split_names(b, "inputs", b->p[P_INPUTS].text, &in);
  for (int i = 0; i < POLY_NPARAMS; i++) {
    w->par[i] = b->p[P_P1 + i].v[0];
    snprintf(w->name[w->nin + i], NAMELIST_NAME_MAX, "p%d", i + 1);
  }
  par.name = calloc((size_t)par.n + 1, sizeof *par.name);
  int rc = par.name ? 0 : fdc_block_fail(b, "out of memory");
  if (rc == 0) {
    split_names(b, "params", b->p[P_PARAMS].text, &par);
    for (int i = 0; i < par.n && rc == 0; i++) {
      if (find_source(w, w->nin + i, par.name[i], strlen(par.name[i])) >= 0)
        rc = fdc_block_fail(b, "params: the name '%s' is taken (an input or a parameter)",
                            par.name[i]);
      memcpy(w->name[w->nin + i], par.name[i], sizeof par.name[i]);
    }
  }
  for (int i = 0; i < w->nin && rc == 0; i++)
    if (find_source(w, i, w->name[i], strlen(w->name[i])) >= 0)
      rc = fdc_block_fail(b, "inputs: the name '%s' is given twice", w->name[i]);
  if (rc == 0) rc = parse_terms(b, w, b->p[P_TERMS].text);
  if (rc == 0) split_names(b, "outputs", b->p[P_OUTPUTS].text, &out);
  for (int o = 0; o < w->nouts && rc == 0; o++) {
    if (out.ngroups == 0) {
      w->out_source[o] = w->nin + POLY_NPARAMS + o;
      continue;
    }
    int k = find_source(w, nsources, out.name[o], strlen(out.name[o]));
    if (k < 0 || (k >= w->nin && k < w->nin + POLY_NPARAMS))
      rc = fdc_block_fail(b, "outputs names '%s', which is neither a result nor an input",
                          out.name[o]);
    w->out_source[o] = k;
  }
  free(par.name);
  free(out.name);
  if (rc != 0) {
    release(b);
    return -1;
  }
  bind(b, w);
  return 0;
}

static fdc_block_status output(fdc_block *b, double t) {
  poly *w = b->work;
  for (int p = 0; p < b->nin; p++)
    if (b->u[p] != w->bound[p]) {
      bind(b, w);
      break;
    }
  const term *tm = w->terms;
  int bad = -1;
  for (int r = 0; r < w->nres; r++) {
    double sum = 0.0;
    for (const term *end = w->terms + w->first_term[r + 1]; tm < end; tm++) {
      double v = tm->coef;
      int i = 0;
      for (; i < tm->nnum; i++)
        v *= *tm->at[i];
      for (; i < tm->nnum + tm->nden; i++)
        v /= *tm->at[i];
      sum += v;
    }
    w->res[r] = sum;
    if (!isfinite(sum) && bad < 0) bad = r;
  }
  const double *const *from = w->out_at;
  for (int o = 0; o < b->nout; o++)
    for (int j = 0; j < b->out_width[o]; j++)
      b->y[o][j] = **from++;
  if (bad >= 0)
    return fdc_block_retry(b, "result '%s' is %g at t = %g",
                           w->name[w->nin + POLY_NPARAMS + bad], w->res[bad], t);
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Polynomial = {
    .name = "Polynomial",
    .summary = "outputs as sums of coefficients times products of powers of named inputs",
    .inputs = inputs,
    .ninputs = FDC_COUNT(inputs),
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .flags = FDC_VARIADIC_INPUTS | FDC_VARIADIC_OUTPUTS,
    .setup = setup,
    .init = init,
    .output = output,
    .release = release,
};
