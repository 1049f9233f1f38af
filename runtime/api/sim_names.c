/*
 * sim_names.c: what an fdc_sim can name (signals, states, parameters, data
 * entries, inputs) and the columns its runs give.
 */
#define _POSIX_C_SOURCE 200809L
#include "fdc/fdc.h"

#include <stdlib.h>
#include <string.h>

#include <libxml/tree.h>

#include "loader.h"
#include "netlist_xml.h"
#include "sim_internal.h"
#include "value.h"

/* ---- building ---------------------------------------------------------------- */

void sim_free_names(fdc_sim *s) {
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
        sim_fail(s, FDC_ERR_USAGE, "fdc_sim_select: %s", err);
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
int sim_make_names(fdc_sim *s, fdc_model *m, const fdc_loader *l, const fdc_netlist *nl) {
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

/* ---- runs ---------------------------------------------------------------------------
 */

int fdc_sim_select(fdc_sim *s, const char *const *names, int n) {
  char **copy = calloc((size_t)n + 1, sizeof *copy);
  if (!copy) return sim_fail(s, FDC_ERR_MEMORY, "out of memory");
  for (int i = 0; i < n; i++)
    if (!(copy[i] = strdup(names[i]))) {
      fdc_words_free(copy, i);
      return sim_fail(s, FDC_ERR_MEMORY, "out of memory");
    }
  fdc_sim trial = {0};
  trial.select = copy, trial.nselect = n;
  int rc = make_columns(&trial, s->m);
  if (rc != 0) {
    sim_free_names(&trial);
    fdc_words_free(copy, n);
    return rc == -2 ? (sim_put_error(s, trial.err), FDC_ERR_USAGE)
                    : sim_fail(s, FDC_ERR_MEMORY, "out of memory");
  }
  for (int i = 0; i < s->ncols; i++)
    free(s->cols[i].name);
  free(s->cols), free(s->row);
  fdc_words_free(s->select, s->nselect);
  s->select = copy, s->nselect = n;
  s->cols = trial.cols, s->ncols = trial.ncols, s->row = trial.row;
  return sim_ok(s);
}

int fdc_sim_num_columns(const fdc_sim *s) { return s->ncols; }

const char *fdc_sim_column_name(const fdc_sim *s, int j) {
  return j >= 0 && j < s->ncols ? s->cols[j].name : NULL;
}
