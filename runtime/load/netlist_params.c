/* netlist_params.c: the text each parameter stands for (see xml_builder.h). */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "instance.h"
#include "suggest.h"
#include "value.h"
#include "xml_builder.h"

/* ---- parameters -------------------------------------------------------- */

/* The element's text on the heap; NULL after reporting (out of memory). */
char *nx_node_text(builder *bd, const xmlNode *n) {
  xmlChar *c = xmlNodeGetContent((xmlNode *)n);
  char *s = strdup(c ? (const char *)c : "");
  xmlFree(c);
  if (!s) nx_out_of_memory(bd);
  return s;
}

/* key is "path.name", "path.name[k]" or "path.name[r,c]" (path may be
   empty: a data entry's "aircraft.GM1"): 1 and the subscript (0, 0 when
   none) if it names path.name. Compared in place, whatever the lengths. */
static int override_names(const char *key, const char *path, const char *name, long *r,
                          long *c) {
  size_t n = strlen(path), m = strlen(name);
  if (n) {
    if (strncmp(key, path, n) != 0 || key[n] != '.') return 0;
    key += n + 1;
  }
  if (strncmp(key, name, m) != 0) return 0;
  key += m;
  *r = *c = 0;
  if (!*key) return 1;
  if (*key != '[') return 0;
  char *end;
  *r = strtol(key + 1, &end, 10);
  *c = -1;
  if (*end == ',') *c = strtol(end + 1, &end, 10);
  /* A malformed subscript still names it: the caller says what is wrong. */
  if (end[0] != ']' || end[1] || *r < 1 || *c == 0 || *c < -1) *r = -1;
  return 1;
}

/* text with element (r, c) (1-based; c -1: the k-th counting row by row)
   set to value; NULL with the reason in err. */
static char *with_element(const char *text, long r, long c, const char *value, char *err,
                          size_t len) {
  fdc_value cur, one;
  if (fdc_value_parse(text ? text : "", FDC_NUMBER, &cur, err, len) != 0) return NULL;
  long k = c < 0 ? r - 1 : (r - 1) * cur.cols + (c - 1);
  char *out = NULL;
  if (r < 1 || (c < 0 && r > cur.count) || (c > 0 && (r > cur.rows || c > cur.cols))) {
    char shape[64];
    fdc_shape_text(cur.rows, cur.cols, shape, sizeof shape);
    if (r < 1)
      snprintf(err, len, "write NAME[k] or NAME[row,col], counting from 1");
    else
      snprintf(err, len, "no such element: the value is %s", shape);
  } else if (fdc_value_parse(value, FDC_NUMBER, &one, err, len) == 0) {
    if (one.count != 1) {
      snprintf(err, len, "an element takes one number");
    } else {
      /* Every number with all its digits, rows by ';'. */
      size_t cap = (size_t)cur.count * 26 + 2, used = 0;
      out = malloc(cap);
      for (long i = 0; out && i < cur.count; i++)
        used += (size_t)snprintf(out + used, cap - used, "%s%.17g",
                                 i == 0 ? "" : (i % cur.cols == 0 ? "; " : " "),
                                 i == k ? one.v[0] : cur.v[i]);
      if (!out) snprintf(err, len, "out of memory");
    }
    fdc_value_free(&one);
  }
  fdc_value_free(&cur);
  return out;
}

fdc_override *nx_apply_overrides(builder *bd, const char *path, const char *name,
                                 char **text) {
  fdc_override *last = NULL;
  for (int i = 0; i < bd->noverrides; i++) {
    fdc_override *ov = &bd->overrides[i];
    long r, c;
    if (!override_names(ov->key, path, name, &r, &c)) continue;
    ov->used = 1;
    last = ov;
    char err[300];
    char *next = r == 0 ? strdup(ov->value)
                        : with_element(*text, r, c, ov->value, err, sizeof err);
    if (!next) {
      if (r == 0) snprintf(err, sizeof err, "out of memory");
      fdc_error_at(bd->diag, NULL, 0, "--set %s: %s", ov->key, err);
      free(*text);
      *text = NULL;
      return last;
    }
    free(*text);
    *text = next;
  }
  return last;
}

/*
 * The text of a ref= as seen from scope s: a parameter of s or an
 * enclosing instance, else a data file entry. *where gets the element the
 * text came from. NULL if nothing of that name is in scope (or, with
 * bd->oom set, out of memory).
 */
static char *resolve_ref(builder *bd, int s, const char *ref, const xmlNode **where) {
  if (!strchr(ref, '.')) {
    for (int k = s; k >= 0; k = bd->scopes[k].parent) {
      scope *sc = &bd->scopes[k];
      int i = fdc_name_find(&sc->param_ix, ref);
      if (i >= 0 && sc->params[i].text) {
        *where = sc->params[i].where;
        char *text = strdup(sc->params[i].text);
        if (!text) nx_out_of_memory(bd);
        return text;
      }
    }
  }
  xmlNode *d = fdc_loader_find_data(bd->l, ref);
  if (!d) return NULL;
  *where = d;
  char *text = nx_node_text(bd, d);
  /* --set aircraft.GM1=... or aircraft.GM1[3]=...: every reader sees it. */
  if (text && nx_apply_overrides(bd, "", ref, &text) && !text) bd->set_failed = 1;
  return text;
}

typedef struct ref_names {
  const char **names;
  int n;
} ref_names;

static const char *ref_name_at(int i, const void *ctx) {
  const ref_names *r = ctx;
  return r->names[i];
}

/* The name in scope nearest to a ref= that names nothing. */
static const char *nearest_ref(builder *bd, int s, const char *ref) {
  int cap = bd->l->ndata;
  for (int k = s; k >= 0; k = bd->scopes[k].parent)
    cap += bd->scopes[k].nparams;
  ref_names r = {malloc(((size_t)cap + 1) * sizeof(char *)), 0};
  if (!r.names) return NULL;
  for (int k = s; k >= 0; k = bd->scopes[k].parent)
    for (int i = 0; i < bd->scopes[k].nparams; i++)
      r.names[r.n++] = bd->scopes[k].params[i].name;
  for (int i = 0; i < bd->l->ndata; i++)
    r.names[r.n++] = bd->l->data[i].name;
  const char *best = fdc_nearest_name(ref, r.n, ref_name_at, &r);
  free(r.names);
  return best;
}

/* The text a <param> element stands for, in scope s (caller frees); NULL
   after reporting. */
char *nx_param_text(builder *bd, int s, const xmlNode *p, const xmlNode **where) {
  char *ref = fdc_attr(p, "ref");
  *where = p;
  if (!ref) return nx_node_text(bd, p);
  char *own = nx_node_text(bd, p);
  if (!own) {
    xmlFree(ref);
    return NULL;
  }
  int has_text = 0;
  for (const char *c = own; *c; c++)
    if (*c != ' ' && *c != '\t' && *c != '\n' && *c != '\r') has_text = 1;
  free(own);
  char *name = fdc_attr(p, "name");
  char *out = NULL;
  /* Who the parameter belongs to, for the message. */
  char owner[400] = "";
  char *bname = p->parent ? fdc_attr(p->parent, "name") : NULL;
  char *btype = p->parent ? fdc_attr(p->parent, "type") : NULL;
  if (bname) {
    char *path = nx_join_path(bd->scopes[s].path, bname);
    snprintf(owner, sizeof owner, "block '%s': ", path ? path : bname);
    free(path);
  } else if (btype) {
    snprintf(owner, sizeof owner, "subsystem %s: ", btype);
  }
  xmlFree(bname);
  xmlFree(btype);
  if (has_text) {
    ERR(p, "%sparameter '%s' has both ref='%s' and a value; give one", owner, name, ref);
  } else {
    out = resolve_ref(bd, s, ref, where);
    if (!out && !bd->oom && !bd->set_failed) {
      char near[200] = "";
      const char *best = nearest_ref(bd, s, ref);
      if (best) snprintf(near, sizeof near, " (did you mean '%s'?)", best);
      if (bd->scopes[s].use)
        ERR(p,
            "%sparameter '%s': ref '%s' names no parameter of subsystem '%s' (or above) "
            "and "
            "no data entry%s",
            owner, name, ref, bd->scopes[s].path, near);
      else
        ERR(p, "%sparameter '%s': ref '%s' names no data entry%s", owner, name, ref,
            near[0] ? near : " (is the <data> file included?)");
    }
  }
  xmlFree(ref);
  xmlFree(name);
  return out;
}

/* A file parameter (FDC_FILE): the block gets the checked real path.
   base_file: the file the text was written in; NULL for --set. */
int nx_resolve_file(builder *bd, const xmlNode *at, const char *block, const char *pname,
                    const char *base_file, fdc_value *v) {
  if (!v->text || !v->text[0]) return 0;
  char err[1400];
  char *real = fdc_loader_file_path(bd->l, base_file, v->text, err, sizeof err);
  if (!real) {
    ERR(at, "block '%s': parameter '%s': %s", block, pname, err);
    return -1;
  }
  free((void *)v->text);
  v->text = real;
  return 0;
}
