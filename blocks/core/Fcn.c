/*
 * Fcn: outputs given as arithmetic expressions of the input elements and
 * the block's parameters (muparser, compiled once at init).
 *
 *   y = "tfac = 1 - 0.703e-5*H;  T = H >= 35000 ? 390 : 519*tfac;
 *        rho = 2.377e-3*tfac^4.14"
 *
 * y is a list of expressions separated by ';', each `name = expression`
 * or a bare expression (called y1, y2, ... by its place in the list).
 * They are worked out in order, and each may use the results before it,
 * so a long formula can be built in steps. The names an expression may use:
 *   - the input elements, named by the parameter inputs: one group of
 *     names per input port, the groups separated by ';', e.g.
 *     "V alpha beta; thtl el" makes input u1 of width 3 and u2 of width 2.
 *     Without inputs the block has one input u1 of any width. The elements
 *     of all inputs, one after another, are also u1, u2, ... unless a name
 *     given in inputs is one of those;
 *   - the numeric parameters p1 .. p8, and the names params gives them
 *     ("xcg xcgr" names p1 xcg and p2 xcgr), so that a value can come from
 *     a subsystem parameter or a data file by ref=;
 *   - the results of the expressions before it.
 * An expression reads names and does not assign them: '=' stands only
 * after its result's name (compare with ==), and ',' only between a
 * function's arguments.
 * Operators + - * / ^ (power), unary -, comparisons < <= > >= == != (1 or
 * 0), && ||, and c ? a : b; functions sin cos tan asin acos atan atan2(y,x)
 * sinh cosh tanh sqrt exp log (natural) log10 abs sign min max; constants
 * _pi and _e. In XML write < as &lt; (and & as &amp;).
 *
 * The outputs: one output port per group of the parameter outputs (names
 * of results or of input elements passed through, groups separated by
 * ';'); without it, one output y1 holding every result in order. A name
 * that is neither, an expression that does
 * not compile or uses an unknown name is refused at init, naming the
 * expression and the position in it. A result that is NaN or infinite
 * when the block runs makes the block return FDC_BLOCK_RETRY: the solver
 * retries a shorter step, and if the run fails in the end its message
 * names the block and the result.
 *
 * Each expression is compiled alone at init, for errors that name it; the
 * block then runs all of them as one muparser evaluation, its names
 * pointing straight at the input signals (nothing is copied in).
 *
 * Every input feeds through directly.
 *
 * Ports
 *   inputs  u1 .. uN   widths from inputs (or one input of any width)
 *   outputs y1 .. yM   widths from outputs (or one output of every result)
 *
 * Parameters
 *   y         the expressions, separated by ';'
 *   inputs    names of the input elements, ports separated by ';' (default none)
 *   outputs   names of the results (or inputs) on each output, ports separated by ';'
 *   params    names of p1, p2, ... (default none)
 *   p1 .. p8  numbers the expressions may use (default 0)
 */
#define _POSIX_C_SOURCE 200809L /* strdup */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <muParserDLL.h>

#include "fdc/block.h"
#include "namelist.h"

#define FCN_NPARAMS  8
#define FCN_NAME_MAX NAMELIST_NAME_MAX

enum { P_Y, P_INPUTS, P_OUTPUTS, P_PARAMS, P_P1, P_P8 = P_P1 + FCN_NPARAMS - 1, P_COUNT };
enum { IN_U };
enum { OUT_Y };

static const fdc_port_spec inputs[] = {
    [IN_U] = {.name = "u",
              .width = FDC_WIDTH_ANY,
              .direct = 1,
              .doc = "input elements, named by the parameter inputs"},
};

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y",
               .width = 1,
               .doc = "results, as the parameter outputs groups them"},
};

static const fdc_param_spec params[] = {
    [P_Y] = {.name = "y",
             .kind = FDC_TEXT,
             .rows = 1,
             .cols = 1,
             .doc = "expressions `name = expr` or `expr`, separated by ';'"},
    NAMELIST_NAME_SPECS(P_INPUTS, P_OUTPUTS, P_PARAMS),
    NAMELIST_P1_TO_P8(P_P1, "the expressions may use"),
};

/* One expression: its result's name and the text after `name =`. */
typedef struct expression {
  char name[FCN_NAME_MAX];
  const char *text; /* into the copy of y */
  muParserHandle_t parser;
} expression;

typedef struct fcn {
  char *source; /* copy of y, cut into expressions */
  int nexpr;
  expression *expr;
  int nin;   /* input elements over all ports */
  int nouts; /* output elements over all ports */
  /*
   * What the block runs: one parser for all the expressions, written as
   * `name1 = expr1, name2 = expr2, ...` (muparser's assignment and list),
   * so that one call evaluates them all. Its input names point straight at
   * the input signals (nothing is copied in); when the runtime moves an
   * input (it re-points ports after init), the names are defined again.
   */
  muParserHandle_t all;
  char *all_text;
  char (*in_name)[FCN_NAME_MAX];      /* per input element: its name, or "" */
  const double *bound[FDC_MAX_PORTS]; /* the inputs the names point at */
  /* p1..p8, then the results (assigned by the expressions). */
  double *vars;
  double *results;
  int *out_index; /* per output element: 0..nin-1 an input, else vars + k - nin */
  const double **out_from; /* per output element: where its value is */
} fcn;

/*
 * Cuts the copy of y into expressions: each item is trimmed, and a leading
 * `name =` (not `==`) names its result. 0, or -1 with the message set.
 */
static int cut_expressions(fdc_block *b, char *src, expression *expr, int nexpr) {
  int k = 0;
  char *s = src;
  while (k < nexpr) {
    char *end = strchr(s, ';');
    if (end) *end = '\0';
    while (isspace((unsigned char)*s))
      s++;
    char *tail = s + strlen(s);
    while (tail > s && isspace((unsigned char)tail[-1]))
      *--tail = '\0';
    if (*s) {
      expression *e = &expr[k];
      const char *p = s;
      while (is_name_char((unsigned char)*p))
        p++;
      const char *q = p;
      while (isspace((unsigned char)*q))
        q++;
      if (p > s && is_name_start((unsigned char)*s) && q[0] == '=' && q[1] != '=') {
        size_t len = (size_t)(p - s);
        if (len >= FCN_NAME_MAX)
          return fdc_block_fail(b, "expression %d: the name '%.*s...' is too long", k + 1,
                                40, s);
        memcpy(e->name, s, len);
        e->name[len] = '\0';
        q++;
        while (isspace((unsigned char)*q))
          q++;
        e->text = q;
        if (!*q)
          return fdc_block_fail(b, "expression %d, '%s =': nothing after '='", k + 1,
                                e->name);
      } else {
        snprintf(e->name, sizeof e->name, "y%d", k + 1);
        e->text = s;
      }
      /* An assignment inside an expression would write into the inputs,
         which are the signals of other blocks. */
      for (const char *c = e->text; *c; c++)
        if (c[0] == '=' && c[1] != '=' && (c == e->text || !strchr("=<>!", c[-1])))
          return fdc_block_fail(b,
                                "expression %d ('%s'), at position %d: '=' inside an "
                                "expression (compare with ==)",
                                k + 1, e->name, (int)(c - e->text));
      for (int j = 0; j < k; j++)
        if (strcmp(expr[j].name, e->name) == 0)
          return fdc_block_fail(b,
                                "expression %d: '%s' is already the result of "
                                "expression %d",
                                k + 1, e->name, j + 1);
      k++;
    }
    if (!end) break;
    s = end + 1;
  }
  return 0;
}

static int find_name(const expression *expr, int n, const char *name) {
  for (int k = 0; k < n; k++)
    if (strcmp(expr[k].name, name) == 0) return k;
  return -1;
}

/* Each name means one thing: an input element, a parameter or a result. */
static int check_unique(fdc_block *b, const fcn *w, const name_list *in,
                        const name_list *par) {
  int n = in->n + par->n + w->nexpr;
  for (int i = 0; i < n; i++) {
    const char *a = i < in->n            ? in->name[i]
                    : i < in->n + par->n ? par->name[i - in->n]
                                         : w->expr[i - in->n - par->n].name;
    for (int j = 0; j < i; j++) {
      const char *c = j < in->n            ? in->name[j]
                      : j < in->n + par->n ? par->name[j - in->n]
                                           : w->expr[j - in->n - par->n].name;
      if (strcmp(a, c) == 0)
        return fdc_block_fail(b,
                              "the name '%s' is given twice (inputs, params and the "
                              "results of y name different things)",
                              a);
    }
  }
  return 0;
}

/* The shapes: input widths from inputs, output widths from outputs. */
static int setup(fdc_block *b) {
  name_list in = {0}, out = {0}, par = {0};
  if (split_named_params(b, P_INPUTS, &in, &out, &par, FCN_NPARAMS) != 0) return -1;
  int nexpr = count_items(b->p[P_Y].text);
  if (nexpr == 0) return fdc_block_fail(b, "y has no expression");
  named_ports(b, &in, &out, nexpr);
  return 0;
}

static double fcn_atan2(double y, double x) { return atan2(y, x); }

static void release(fdc_block *b) {
  fcn *w = b->work;
  if (!w) return;
  for (int k = 0; k < w->nexpr; k++)
    if (w->expr[k].parser) mupRelease(w->expr[k].parser);
  if (w->all) mupRelease(w->all);
  free(w->all_text);
  free(w->in_name);
  free(w->out_from);
  free(w->expr);
  free(w->source);
  free(w->vars);
  free(w->out_index);
  free(w);
  b->work = NULL;
}

/* Defines name for the parser unless it is taken; 0 or -1 (message set). */
static int define(fdc_block *b, const expression *e, int k, const char *name,
                  double *where) {
  mupDefineVar(e->parser, name, where);
  if (mupError(e->parser))
    return fdc_block_fail(b, "expression %d ('%s'): the name '%s' cannot be used: %s",
                          k + 1, e->name, name, mupGetErrorMsg(e->parser));
  return 0;
}

/* Makes the parser of expression k, its names defined, and compiles it. */
static int compile(fdc_block *b, fcn *w, int k, const name_list *in,
                   const name_list *par) {
  expression *e = &w->expr[k];
  e->parser = mupCreate(muBASETYPE_FLOAT);
  if (!e->parser) return fdc_block_fail(b, "out of memory");
  mupDefineFun2(e->parser, "atan2", fcn_atan2, 1);
  char name[32];
  for (int i = 0; i < w->nin; i++) {
    snprintf(name, sizeof name, "u%d", i + 1);
    int shadowed = 0;
    for (int j = 0; j < in->n; j++)
      shadowed |= strcmp(in->name[j], name) == 0;
    if (!shadowed && define(b, e, k, name, &w->vars[i]) != 0) return -1;
  }
  for (int i = 0; i < in->n; i++)
    if (define(b, e, k, in->name[i], &w->vars[i]) != 0) return -1;
  double *pv = w->vars + w->nin;
  for (int i = 0; i < FCN_NPARAMS; i++) {
    snprintf(name, sizeof name, "p%d", i + 1);
    if (define(b, e, k, name, &pv[i]) != 0) return -1;
    if (i < par->n && define(b, e, k, par->name[i], &pv[i]) != 0) return -1;
  }
  for (int j = 0; j < k; j++)
    if (define(b, e, k, w->expr[j].name, &w->results[j]) != 0) return -1;
  mupSetExpr(e->parser, e->text);
  int nvalues = 0;
  (void)mupEvalMulti(e->parser, &nvalues); /* parses: the first evaluation compiles */
  if (mupError(e->parser))
    return fdc_block_fail(b, "expression %d ('%s'), in '%s': %s", k + 1, e->name, e->text,
                          mupGetErrorMsg(e->parser));
  if (nvalues != 1)
    return fdc_block_fail(b,
                          "expression %d ('%s'), in '%s': %d values (a ',' outside a "
                          "function's arguments; separate expressions with ';')",
                          k + 1, e->name, e->text, nvalues);
  return 0;
}

/* The address of input element i (counted over all ports). */
static double *input_at(const fdc_block *b, int i) {
  int p = 0;
  while (i >= b->in_width[p])
    i -= b->in_width[p++];
  return (double *)&b->u[p][i]; /* read only: no expression assigns (cut_expressions) */
}

/* Points the running parser's input names at the inputs as they are now,
   and the outputs that pass an input through. 0, or -1 (message set). */
static int bind_inputs(fdc_block *b, fcn *w) {
  char name[32];
  for (int i = 0; i < w->nin; i++) {
    double *at = input_at(b, i);
    snprintf(name, sizeof name, "u%d", i + 1);
    int shadowed = 0;
    for (int j = 0; j < w->nin; j++)
      shadowed |= strcmp(w->in_name[j], name) == 0;
    if (!shadowed) mupDefineVar(w->all, name, at);
    if (w->in_name[i][0]) mupDefineVar(w->all, w->in_name[i], at);
  }
  if (mupError(w->all))
    return fdc_block_fail(b, "the inputs cannot be named: %s", mupGetErrorMsg(w->all));
  for (int p = 0; p < b->nin; p++)
    w->bound[p] = b->u[p];
  for (int o = 0; o < w->nouts; o++) {
    int k = w->out_index[o];
    w->out_from[o] = k < w->nin ? input_at(b, k) : &w->vars[k];
  }
  return 0;
}

/*
 * Makes the parser the block runs: every expression in one list of
 * assignments, each result a name of its own, the parameters and inputs
 * defined. The expressions have each been compiled alone already (for
 * errors that name the expression), so a failure here is not the user's.
 */
static int build_all(fdc_block *b, fcn *w, const name_list *par) {
  size_t len = 1;
  for (int k = 0; k < w->nexpr; k++)
    len += strlen(w->expr[k].name) + strlen(w->expr[k].text) + 8;
  w->all_text = malloc(len);
  w->all = mupCreate(muBASETYPE_FLOAT);
  if (!w->all_text || !w->all) return fdc_block_fail(b, "out of memory");
  char *t = w->all_text;
  for (int k = 0; k < w->nexpr; k++)
    t += sprintf(t, "%s%s = (%s)", k ? ", " : "", w->expr[k].name, w->expr[k].text);
  mupDefineFun2(w->all, "atan2", fcn_atan2, 1);
  char name[32];
  double *pv = w->vars + w->nin;
  for (int i = 0; i < FCN_NPARAMS; i++) {
    snprintf(name, sizeof name, "p%d", i + 1);
    mupDefineVar(w->all, name, &pv[i]);
    if (i < par->n) mupDefineVar(w->all, par->name[i], &pv[i]);
  }
  for (int k = 0; k < w->nexpr; k++)
    mupDefineVar(w->all, w->expr[k].name, &w->results[k]);
  if (bind_inputs(b, w) != 0) return -1;
  mupSetExpr(w->all, w->all_text);
  (void)mupEval(w->all);
  if (mupError(w->all))
    return fdc_block_fail(b, "the expressions together do not compile: %s",
                          mupGetErrorMsg(w->all));
  return 0;
}

static int init(fdc_block *b, double *x0) {
  (void)x0;
  name_list in = {0}, out = {0}, par = {0};
  split_names(b, "inputs", b->p[P_INPUTS].text, &in);
  split_names(b, "outputs", b->p[P_OUTPUTS].text, &out);
  split_names(b, "params", b->p[P_PARAMS].text, &par);
  fcn *w = calloc(1, sizeof *w);
  if (!w) return fdc_block_fail(b, "out of memory");
  b->work = w;
  w->nexpr = count_items(b->p[P_Y].text);
  w->nin = 0;
  for (int i = 0; i < b->nin; i++)
    w->nin += b->in_width[i];
  int nouts = 0;
  for (int i = 0; i < b->nout; i++)
    nouts += b->out_width[i];
  w->nouts = nouts;
  w->in_name = calloc((size_t)w->nin + 1, sizeof *w->in_name);
  w->out_from = calloc((size_t)nouts + 1, sizeof *w->out_from);
  in.name = calloc((size_t)in.n + 1, sizeof *in.name);
  out.name = calloc((size_t)out.n + 1, sizeof *out.name);
  par.name = calloc((size_t)par.n + 1, sizeof *par.name);
  w->source = strdup(b->p[P_Y].text);
  w->expr = calloc((size_t)w->nexpr, sizeof *w->expr);
  w->vars = calloc((size_t)(w->nin + FCN_NPARAMS + w->nexpr), sizeof *w->vars);
  w->out_index = calloc((size_t)nouts, sizeof *w->out_index);
  int rc = -1;
  if (!in.name || !out.name || !par.name || !w->source || !w->expr || !w->vars ||
      !w->out_index || !w->in_name || !w->out_from) {
    fdc_block_fail(b, "out of memory");
    goto done;
  }
  split_names(b, "inputs", b->p[P_INPUTS].text, &in);
  split_names(b, "outputs", b->p[P_OUTPUTS].text, &out);
  split_names(b, "params", b->p[P_PARAMS].text, &par);
  if (in.n > 0 && in.n != w->nin) {
    fdc_block_fail(b, "inputs names %d elements but the inputs have %d", in.n, w->nin);
    goto done;
  }
  w->results = w->vars + w->nin + FCN_NPARAMS;
  for (int i = 0; i < FCN_NPARAMS; i++)
    w->vars[w->nin + i] = b->p[P_P1 + i].v[0];
  if (cut_expressions(b, w->source, w->expr, w->nexpr) != 0 ||
      check_unique(b, w, &in, &par) != 0)
    goto done;
  for (int k = 0; k < w->nexpr; k++)
    if (compile(b, w, k, &in, &par) != 0) goto done;
  if (out.ngroups == 0) {
    for (int k = 0; k < w->nexpr; k++)
      w->out_index[k] = w->nin + FCN_NPARAMS + k;
  } else {
    for (int i = 0; i < out.n; i++) {
      int k = find_name(w->expr, w->nexpr, out.name[i]);
      if (k >= 0) {
        w->out_index[i] = w->nin + FCN_NPARAMS + k;
        continue;
      }
      for (int j = 0; j < in.n && k < 0; j++)
        if (strcmp(in.name[j], out.name[i]) == 0) k = j;
      if (k < 0) {
        fdc_block_fail(b,
                       "outputs names '%s', which is neither a result of y nor an input",
                       out.name[i]);
        goto done;
      }
      w->out_index[i] = k;
    }
  }
  for (int i = 0; i < in.n; i++)
    memcpy(w->in_name[i], in.name[i], sizeof w->in_name[i]);
  if (build_all(b, w, &par) != 0) goto done;
  for (int k = 0; k < w->nexpr; k++) { /* they served for the errors */
    mupRelease(w->expr[k].parser);
    w->expr[k].parser = NULL;
  }
  rc = 0;
done:
  free(in.name);
  free(out.name);
  free(par.name);
  if (rc != 0) release(b);
  return rc;
}

static fdc_block_status output(fdc_block *b, double t) {
  fcn *w = b->work;
  for (int p = 0; p < b->nin; p++)
    if (b->u[p] != w->bound[p]) {
      if (bind_inputs(b, w) != 0) return FDC_BLOCK_FAIL;
      break;
    }
  (void)mupEval(w->all); /* the results are assigned into w->results */
  int bad = -1;
  for (int k = 0; k < w->nexpr; k++)
    if (!isfinite(w->results[k])) {
      bad = k;
      break;
    }
  const double *const *from = w->out_from;
  for (int o = 0; o < b->nout; o++)
    for (int j = 0; j < b->out_width[o]; j++)
      b->y[o][j] = **from++;
  if (bad >= 0)
    return fdc_block_retry(b, "result '%s' (expression %d, '%s') is %g at t = %g",
                           w->expr[bad].name, bad + 1, w->expr[bad].text, w->results[bad],
                           t);
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_Fcn = {
    .name = "Fcn",
    .summary = "outputs as expressions of the input elements and parameters (muparser)",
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
