/* netlist.c: the netlist's storage, and building one by calls (see netlist.h). */
#define _POSIX_C_SOURCE 200809L
#include "netlist.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fdc/registry.h"
#include "instance.h"
#include "number.h"
#include "value.h"

int fdc_netlist_init(fdc_netlist *nl, const char *name) {
  memset(nl, 0, sizeof *nl);
  nl->path = strdup(name ? name : "");
  return nl->path ? 0 : -1;
}

static void free_setting(fdc_net_setting *s) {
  free(s->at.file);
  for (int i = 0; i < s->nattrs; i++) {
    free(s->attrs[i].name);
    free(s->attrs[i].text);
  }
  free(s->attrs);
}

void fdc_netlist_free(fdc_netlist *nl) {
  for (int i = 0; i < nl->nblocks; i++) {
    fdc_net_block *nb = &nl->blocks[i];
    if (nb->b.type && nb->b.type->release) nb->b.type->release(&nb->b);
    if (nb->values)
      for (int k = 0; k < nb->b.type->nparams; k++)
        fdc_value_free(&nb->values[k]);
    free(nb->values);
    for (int k = 0; k < nb->norigins; k++) {
      free(nb->origins[k].at.file);
      free(nb->origins[k].name);
    }
    free(nb->origins);
    free(nb->path);
    free(nb->file);
    for (int k = 0; k < FDC_MAX_PORTS; k++)
      free(nb->in[k].via.file);
  }
  free(nl->blocks);
  for (int i = 0; i < nl->nscopes; i++) {
    free(nl->scopes[i].path);
    free(nl->scopes[i].type);
    free(nl->scopes[i].use.file);
  }
  free(nl->scopes);
  for (int i = 0; i < nl->naliases; i++) {
    free(nl->aliases[i].name);
    free(nl->aliases[i].elements);
    free(nl->aliases[i].decl.file);
    free(nl->aliases[i].via.file);
  }
  free(nl->aliases);
  for (int i = 0; i < nl->nexperiments; i++)
    free_setting(&nl->experiments[i]);
  free(nl->experiments);
  for (int i = 0; i < nl->nstops; i++)
    free_setting(&nl->stops[i]);
  free(nl->stops);
  for (int i = 0; i < nl->nlog; i++) {
    free(nl->log[i].ref);
    free(nl->log[i].at.file);
  }
  free(nl->log);
  free(nl->path);
  memset(nl, 0, sizeof *nl);
}

int fdc_netlist_new_block(fdc_netlist *nl) {
  if (nl->nblocks == nl->cap_blocks) {
    int cap = nl->cap_blocks ? 2 * nl->cap_blocks : 64;
    fdc_net_block *b = realloc(nl->blocks, (size_t)cap * sizeof *b);
    if (!b) return -1;
    nl->blocks = b;
    nl->cap_blocks = cap;
  }
  fdc_net_block *nb = &nl->blocks[nl->nblocks];
  memset(nb, 0, sizeof *nb);
  nb->scope = -1;
  for (int k = 0; k < FDC_MAX_PORTS; k++)
    nb->in[k].block = -1;
  return nl->nblocks++;
}

static char *dup_or_null(const char *s) { return s ? strdup(s) : NULL; }

fdc_net_setting *fdc_netlist_new_setting(fdc_net_setting **list, int *n, const char *file,
                                         long line) {
  fdc_net_setting *grown = realloc(*list, (size_t)(*n + 1) * sizeof *grown);
  if (!grown) return NULL;
  *list = grown;
  fdc_net_setting *s = &grown[*n];
  memset(s, 0, sizeof *s);
  s->at.file = dup_or_null(file);
  s->at.line = line;
  if (file && !s->at.file) return NULL;
  (*n)++;
  return s;
}

int fdc_net_setting_add(fdc_net_setting *s, const char *name, const char *text) {
  fdc_net_attr *grown = realloc(s->attrs, (size_t)(s->nattrs + 1) * sizeof *grown);
  if (!grown) return -1;
  s->attrs = grown;
  char *n = strdup(name), *t = strdup(text);
  if (!n || !t) {
    free(n);
    free(t);
    return -1;
  }
  grown[s->nattrs].name = n;
  grown[s->nattrs].text = t;
  s->nattrs++;
  return 0;
}

const char *fdc_net_setting_get(const fdc_net_setting *s, const char *name) {
  for (int i = s->nattrs - 1; i >= 0; i--)
    if (strcmp(s->attrs[i].name, name) == 0) return s->attrs[i].text;
  return NULL;
}

int fdc_net_setting_number(const fdc_net_setting *el, const char *name, double *out,
                           fdc_diag *diag) {
  const char *v = fdc_net_setting_get(el, name);
  if (!v) return 0;
  char err[300];
  if (fdc_number_parse(v, out, err, sizeof err) != 0) {
    fdc_error_at(diag, el->at.file, el->at.line, "%s=%s", name, err);
    return -1;
  }
  return 0;
}

int fdc_netlist_add_log(fdc_netlist *nl, const char *ref, const char *file, long line) {
  fdc_net_log *grown = realloc(nl->log, (size_t)(nl->nlog + 1) * sizeof *grown);
  if (!grown) return -1;
  nl->log = grown;
  fdc_net_log *g = &grown[nl->nlog];
  g->ref = strdup(ref ? ref : "");
  g->at.file = dup_or_null(file);
  g->at.line = line;
  if (!g->ref || (file && !g->at.file)) {
    free(g->ref);
    free(g->at.file);
    return -1;
  }
  nl->nlog++;
  nl->has_log = 1;
  return 0;
}

void fdc_netlist_note_scope(const fdc_netlist *nl, fdc_diag *diag, int scope) {
  for (; scope >= 0; scope = nl->scopes[scope].parent) {
    const fdc_net_scope *sc = &nl->scopes[scope];
    fdc_note_at(diag, sc->use.file, sc->use.line, "in '%s', an instance of subsystem %s",
                sc->path, sc->type ? sc->type : "?");
  }
}

int fdc_net_input_index(const fdc_block *b, const char *name) {
  char buf[64];
  for (int i = 0; i < b->nin; i++)
    if (strcmp(fdc_input_name(b, i, buf, sizeof buf), name) == 0) return i;
  return -1;
}

int fdc_net_output_index(const fdc_block *b, const char *name) {
  char buf[64];
  for (int i = 0; i < b->nout; i++)
    if (strcmp(fdc_output_name(b, i, buf, sizeof buf), name) == 0) return i;
  return -1;
}

/* ---- building one by calls ------------------------------------------------ */

#define API_ERR(diag, ...) fdc_error_at(diag, NULL, 0, __VA_ARGS__)

/* The parameters of a new instance: the texts given, then the defaults. */
static int api_params(fdc_net_block *nb, const char *const *names,
                      const char *const *texts, int n, fdc_diag *diag) {
  const fdc_block_type *type = nb->b.type;
  unsigned char *given = calloc((size_t)type->nparams + 1, 1);
  if (!given) {
    API_ERR(diag, "out of memory");
    return -1;
  }
  int rc = 0;
  char err[300];
  for (int k = 0; k < n && rc == 0; k++) {
    int i = fdc_param_index(type, names[k]);
    if (i < 0) {
      API_ERR(diag, "block '%s': %s has no parameter '%s'", nb->path, type->name,
              names[k]);
      rc = -1;
    } else if (given[i]) {
      API_ERR(diag, "block '%s': parameter '%s' is given twice", nb->path, names[k]);
      rc = -1;
    } else if (fdc_value_parse(texts[k], type->params[i].kind, &nb->values[i], err,
                               sizeof err) != 0) {
      API_ERR(diag, "block '%s': parameter '%s': %s", nb->path, names[k], err);
      rc = -1;
    } else {
      given[i] = 1;
    }
  }
  if (rc == 0 && fdc_params_complete(type, nb->values, given, err, sizeof err) >= 0) {
    API_ERR(diag, "block '%s': %s", nb->path, err);
    rc = -1;
  }
  free(given);
  return rc;
}

int fdc_netlist_add_block(fdc_netlist *nl, const char *type, const char *path,
                          const char *const *names, const char *const *texts, int n,
                          fdc_diag *diag) {
  const fdc_block_type *t = fdc_find_block_type(type);
  if (!t) {
    API_ERR(diag, "block '%s': unknown block type '%s'", path, type);
    return -1;
  }
  int bi = fdc_netlist_new_block(nl);
  fdc_net_block *nb = bi >= 0 ? &nl->blocks[bi] : NULL;
  if (nb) {
    nb->path = strdup(path);
    nb->values = calloc((size_t)t->nparams + 1, sizeof *nb->values);
  }
  if (!nb || !nb->path || !nb->values) {
    if (nb) free(nb->values), nb->values = NULL;
    API_ERR(diag, "out of memory");
    return -1;
  }
  nb->b.type = t; /* so that the values are freed by their count */
  int rc = api_params(nb, names, texts, n, diag);
  fdc_block_begin(&nb->b, t, nb->path);
  nb->b.p = nb->values;
  if (rc == 0 && fdc_block_setup(&nb->b) != 0) {
    API_ERR(diag, "block '%s' (%s): %s", nb->path, t->name, nb->b.message);
    rc = -1;
  }
  if (rc != 0) nb->b.nin = nb->b.nout = 0;
  return rc == 0 ? bi : -1;
}

int fdc_netlist_connect(fdc_netlist *nl, int from, const char *out, int to,
                        const char *in, fdc_diag *diag) {
  if (from < 0 || from >= nl->nblocks || to < 0 || to >= nl->nblocks) {
    API_ERR(diag, "connect: no such block");
    return -1;
  }
  fdc_net_block *src = &nl->blocks[from], *dst = &nl->blocks[to];
  int o = fdc_net_output_index(&src->b, out);
  int i = fdc_net_input_index(&dst->b, in);
  if (o < 0 || i < 0) {
    API_ERR(diag, "connect '%s.%s' to '%s.%s': no such %s", src->path, out, dst->path, in,
            o < 0 ? "output" : "input");
    return -1;
  }
  if (dst->in[i].block >= 0) {
    API_ERR(diag, "'%s.%s' has two drivers", dst->path, in);
    return -1;
  }
  dst->in[i].block = from;
  dst->in[i].port = o;
  return 0;
}

int fdc_netlist_set(fdc_netlist *nl, const char *name, const char *text) {
  fdc_net_setting *s = nl->nexperiments ? &nl->experiments[nl->nexperiments - 1] : NULL;
  if (!s) s = fdc_netlist_new_setting(&nl->experiments, &nl->nexperiments, NULL, 0);
  return s ? fdc_net_setting_add(s, name, text) : -1;
}

int fdc_netlist_log(fdc_netlist *nl, const char *ref) {
  return fdc_netlist_add_log(nl, ref, NULL, 0);
}

void fdc_net_origin_note_comma(const fdc_net_origin *o, fdc_diag *diag) {
  if (o->comma)
    fdc_note_at(diag, o->at.file, o->at.line,
                "',' separates values, as a space does; a decimal point is '.'");
}
