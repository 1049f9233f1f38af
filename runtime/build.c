/*
 * build.c: flattening, wiring, widths and ordering (see build.h).
 *
 * The graph is kept as endpoints: every primitive input and output and
 * every subsystem inport and outport of every instance. A <connect> gives
 * its destination endpoint a source; following sources from a primitive
 * input through any number of subsystem ports ends at the primitive
 * output that drives it. Subsystem ports are aliases only: nothing of
 * them is left when the model runs.
 */
#define _POSIX_C_SOURCE 200809L
#include "build.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fdc/registry.h"
#include "instance.h"
#include "names.h"
#include "number.h"
#include "settings_check.h"
#include "solver.h"
#include "suggest.h"
#include "value.h"

#define MAX_DEPTH  64
#define MAX_BLOCKS 100000
/* Block and subsystem instances together: nesting multiplies them. */
#define MAX_INSTANCES MAX_BLOCKS
/* Parameter text taken in by all instances together (nesting multiplies
   it too), and the errors after which building stops. */
#define MAX_PARAM_TEXT (64L * 1024 * 1024)
#define MAX_ERRORS     50

enum { EP_PRIM_IN, EP_PRIM_OUT, EP_SUB_IN, EP_SUB_OUT };

typedef struct endpoint {
  int kind;
  int owner; /* block index (PRIM_*) or scope index (SUB_*) */
  int port;
  int src;             /* endpoint that drives this one, or -1 */
  const xmlNode *via;  /* the <connect> that set src */
  const xmlNode *decl; /* SUB_*: the <inport>/<outport> element */
  int width;           /* SUB_*: declared width, or 0 */
} endpoint;

typedef struct child {
  char *name;
  int is_sub;
  int index; /* block index or scope index */
  const xmlNode *el;
} child;

typedef struct sparam {
  char *name;
  char *text;           /* NULL when not set */
  const xmlNode *where; /* element the text came from */
} sparam;

typedef struct scope {
  int parent;
  const xmlNode *def; /* <subsystem> or the top <diagram> */
  const xmlNode *use; /* the <block> that instances it (NULL at the top) */
  char *path;         /* "" at the top */
  sparam *params;
  int nparams;
  char **in_names, **out_names;
  int nin, nout;
  int in_base, out_base; /* endpoint indices */
  child *children;
  int nchildren;
  fdc_name_index child_ix, in_ix, out_ix, param_ix; /* names -> indices */
} scope;

typedef struct builder {
  const fdc_loader *l;
  const fdc_build_options *opt;
  fdc_diag *diag;
  fdc_model *m;
  int cap_blocks;
  scope *scopes;
  int nscopes, cap_scopes;
  endpoint *eps;
  int neps, cap_eps;
  int *in_base, *out_base; /* per block: endpoint indices */
  int *block_scope;        /* per block: the scope it was made in */
  int *drv_memo;           /* per endpoint: its primitive driver, once traced */
  int full;                /* an instance or text limit was hit: stop instancing */
  int oom;                 /* memory ran out (said once) */
  long param_text;         /* bytes of parameter text taken in so far */
} builder;

static char *join_path(const char *a, const char *b) {
  size_t n = strlen(a) + strlen(b) + 2;
  char *p = malloc(n);
  if (!p) return NULL;
  if (*a)
    snprintf(p, n, "%s.%s", a, b);
  else
    snprintf(p, n, "%s", b);
  return p;
}

static int is_el(const xmlNode *n, const char *name) {
  return n->type == XML_ELEMENT_NODE && xmlStrcmp(n->name, (const xmlChar *)name) == 0;
}

#define ERR(node, ...)                                                                   \
  fdc_error_at(bd->diag, fdc_node_file(node), fdc_node_line(node), __VA_ARGS__)

/* Building stops at a limit or after many errors: a hostile file could
   otherwise keep it busy (and suggesting names) for hours. */
static int stop_building(const builder *bd) {
  return bd->full || bd->diag->errors > MAX_ERRORS;
}

/* Memory ran out: said once, and building stops as at a limit. -1. */
static int out_of_memory(builder *bd) {
  if (!bd->oom) fdc_error_at(bd->diag, bd->m->diagram_path, 0, "out of memory");
  bd->oom = bd->full = 1;
  return -1;
}

/* Counts the parameter text an instance takes in (each use of a subsystem
   copies what it holds); -1 past the limit, reported once. */
static int take_text(builder *bd, const xmlNode *at, const char *text) {
  bd->param_text += text ? (long)strlen(text) : 0;
  if (bd->param_text <= MAX_PARAM_TEXT) return 0;
  if (!bd->full)
    ERR(at,
        "the parameter values of all block instances add up to more than %ld MiB of "
        "text (each use of a subsystem copies its parameters)",
        MAX_PARAM_TEXT >> 20);
  bd->full = 1;
  return -1;
}

/* ---- growth ------------------------------------------------------------ */

/* Room for element n of an array that grows one element at a time: the
   size doubles at each power of two, so n additions cost O(n) whatever
   the allocator does (some, and the sanitizers, copy on every realloc).
   Only for arrays grown through this alone. */
static void *room_for(void *p, int n, size_t elem) {
  if (n > 0 && (n & (n - 1)) != 0) return p;
  return realloc(p, (size_t)(n ? 2 * n : 1) * elem);
}

static int new_endpoint(builder *bd, int kind, int owner, int port) {
  if (bd->neps == bd->cap_eps) {
    int cap = bd->cap_eps ? 2 * bd->cap_eps : 256;
    endpoint *e = realloc(bd->eps, (size_t)cap * sizeof *e);
    if (!e) return out_of_memory(bd);
    bd->eps = e;
    bd->cap_eps = cap;
  }
  endpoint *e = &bd->eps[bd->neps];
  memset(e, 0, sizeof *e);
  e->kind = kind;
  e->owner = owner;
  e->port = port;
  e->src = -1;
  return bd->neps++;
}

static int new_block(builder *bd) {
  fdc_model *m = bd->m;
  if (m->nblocks >= MAX_BLOCKS) return -1;
  if (m->nblocks == bd->cap_blocks) {
    int cap = bd->cap_blocks ? 2 * bd->cap_blocks : 64;
    fdc_model_block *b = realloc(m->blocks, (size_t)cap * sizeof *b);
    int *ib = realloc(bd->in_base, (size_t)cap * sizeof *ib);
    if (ib) bd->in_base = ib;
    int *ob = realloc(bd->out_base, (size_t)cap * sizeof *ob);
    if (ob) bd->out_base = ob;
    int *bs = realloc(bd->block_scope, (size_t)cap * sizeof *bs);
    if (bs) bd->block_scope = bs;
    if (!b || !ib || !ob || !bs) {
      if (b) m->blocks = b;
      return out_of_memory(bd);
    }
    m->blocks = b;
    bd->cap_blocks = cap;
  }
  memset(&m->blocks[m->nblocks], 0, sizeof m->blocks[0]);
  return m->nblocks++;
}

/*
 * After an error located in a subsystem's definition: which instance it
 * is, out to the diagram ("in 'beaver.eom', an instance of subsystem
 * EOM"), since one definition may be instanced many times.
 */
static void note_instances(builder *bd, int s) {
  for (; s >= 0 && bd->scopes[s].use; s = bd->scopes[s].parent) {
    const scope *sc = &bd->scopes[s];
    char *type = fdc_attr(sc->def, "type");
    fdc_note_at(bd->diag, fdc_node_file(sc->use), fdc_node_line(sc->use),
                "in '%s', an instance of subsystem %s", sc->path, type ? type : "?");
    xmlFree(type);
  }
}

static void note_block_instances(builder *bd, int b) {
  note_instances(bd, bd->block_scope[b]);
}

static int new_scope(builder *bd) {
  if (bd->nscopes == bd->cap_scopes) {
    int cap = bd->cap_scopes ? 2 * bd->cap_scopes : 16;
    scope *s = realloc(bd->scopes, (size_t)cap * sizeof *s);
    if (!s) return out_of_memory(bd);
    bd->scopes = s;
    bd->cap_scopes = cap;
  }
  memset(&bd->scopes[bd->nscopes], 0, sizeof bd->scopes[0]);
  return bd->nscopes++;
}

/* ---- parameters -------------------------------------------------------- */

/* The element's text on the heap; NULL after reporting (out of memory). */
static char *node_text(builder *bd, const xmlNode *n) {
  xmlChar *c = xmlNodeGetContent((xmlNode *)n);
  char *s = strdup(c ? (const char *)c : "");
  xmlFree(c);
  if (!s) out_of_memory(bd);
  return s;
}

static fdc_override *find_override(builder *bd, const char *path, const char *name) {
  size_t n = strlen(path);
  for (int i = 0; i < bd->opt->noverrides; i++) {
    /* key is path.name: compared in place, whatever the lengths. */
    const char *key = bd->opt->overrides[i].key;
    if (strncmp(key, path, n) == 0 && key[n] == '.' && strcmp(key + n + 1, name) == 0)
      return &bd->opt->overrides[i];
  }
  return NULL;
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
        if (!text) out_of_memory(bd);
        return text;
      }
    }
  }
  xmlNode *d = fdc_loader_find_data(bd->l, ref);
  if (!d) return NULL;
  *where = d;
  return node_text(bd, d);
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
static char *param_text(builder *bd, int s, const xmlNode *p, const xmlNode **where) {
  char *ref = fdc_attr(p, "ref");
  *where = p;
  if (!ref) return node_text(bd, p);
  char *own = node_text(bd, p);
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
    char *path = join_path(bd->scopes[s].path, bname);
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
    if (!out && !bd->oom) {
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

static const char *spec_name_at(int i, const void *ctx) {
  const fdc_block_type *t = ctx;
  return t->params[i].name;
}

/* A file parameter (FDC_FILE): the block gets the checked real path.
   base_file: the file the text was written in; NULL for --set. */
static int resolve_file(builder *bd, const xmlNode *at, const char *block,
                        const char *pname, const char *base_file, fdc_value *v) {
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

/* ---- instancing -------------------------------------------------------- */

static int instantiate(builder *bd, int s, int depth);

static const char *type_candidate(int i, const void *ctx) {
  const builder *bd = ctx;
  int n;
  const fdc_block_type *const *types = fdc_block_types(&n);
  if (i < n) return types[i]->name;
  return bd->l->defs[i - n].name;
}

static int make_primitive(builder *bd, int s, const xmlNode *el,
                          const fdc_block_type *type, const char *name) {
  scope *sc = &bd->scopes[s];
  int bi = bd->m->nblocks + bd->nscopes < MAX_INSTANCES ? new_block(bd) : -1;
  if (bi < 0) {
    if (!bd->oom)
      ERR(el, "too many blocks (at most %d block and subsystem instances)",
          MAX_INSTANCES);
    bd->full = 1;
    return -1;
  }
  fdc_model_block *mb = &bd->m->blocks[bi];
  bd->block_scope[bi] = s;
  mb->path = join_path(sc->path, name);
  mb->file = strdup(fdc_node_file(el));
  mb->line = fdc_node_line(el);
  mb->values = calloc((size_t)type->nparams + 1, sizeof *mb->values);
  unsigned char *given = calloc((size_t)type->nparams + 1, 1);
  if (!mb->path || !mb->file || !mb->values || !given) {
    /* The model frees values through the block's type, not set yet. */
    free(mb->values);
    mb->values = NULL;
    free(given);
    return out_of_memory(bd);
  }
  int rc = 0;
  for (const xmlNode *p = el->children; p; p = p->next) {
    if (!is_el(p, "param")) continue;
    char *pname = fdc_attr(p, "name");
    int k = fdc_param_index(type, pname);
    if (k < 0) {
      const char *near = fdc_nearest_name(pname, type->nparams, spec_name_at, type);
      if (near)
        ERR(p, "block '%s': %s has no parameter '%s' (did you mean '%s'?)", mb->path,
            type->name, pname, near);
      else
        ERR(p, "block '%s': %s has no parameter '%s'", mb->path, type->name, pname);
      rc = -1;
    } else if (given[k]) {
      ERR(p, "block '%s': parameter '%s' is given twice", mb->path, pname);
      rc = -1;
    } else {
      const xmlNode *where;
      char *text = param_text(bd, s, p, &where);
      fdc_override *ov = find_override(bd, mb->path, pname);
      if (ov) {
        free(text);
        text = strdup(ov->value);
        if (!text) out_of_memory(bd);
        ov->used = 1;
        where = p;
      }
      char err[300];
      if (!text || take_text(bd, p, text) != 0) {
        rc = -1;
      } else if (fdc_value_parse(text, type->params[k].kind, &mb->values[k], err,
                                 sizeof err) != 0) {
        if (ov) {
          ERR(el, "block '%s': --set %s: %s", mb->path, ov->key, err);
          fdc_diag_blame_command_line(bd->diag);
        } else if (where != p)
          ERR(p, "block '%s': parameter '%s' (value from %s:%ld): %s", mb->path, pname,
              fdc_node_file(where), fdc_node_line(where), err);
        else
          ERR(p, "block '%s': parameter '%s': %s", mb->path, pname, err);
        rc = -1;
      } else if (type->params[k].kind == FDC_FILE &&
                 resolve_file(bd, p, mb->path, pname, ov ? NULL : fdc_node_file(where),
                              &mb->values[k]) != 0) {
        rc = -1;
      } else {
        given[k] = 1;
      }
      free(text);
    }
    xmlFree(pname);
  }
  /* --set may also give a parameter the diagram leaves at its default. */
  for (int k = 0; k < type->nparams && rc == 0; k++) {
    if (given[k]) continue;
    fdc_override *ov = find_override(bd, mb->path, type->params[k].name);
    if (!ov) continue;
    char err[300];
    ov->used = 1;
    if (fdc_value_parse(ov->value, type->params[k].kind, &mb->values[k], err,
                        sizeof err) != 0) {
      ERR(el, "block '%s': --set %s: %s", mb->path, ov->key, err);
      fdc_diag_blame_command_line(bd->diag);
      rc = -1;
    } else if (type->params[k].kind == FDC_FILE &&
               resolve_file(bd, el, mb->path, type->params[k].name, NULL,
                            &mb->values[k]) != 0) {
      rc = -1;
    } else {
      given[k] = 1;
    }
  }
  if (rc == 0) {
    char err[300];
    int bad = fdc_params_complete(type, mb->values, given, err, sizeof err);
    if (bad >= 0) {
      ERR(el, "block '%s': %s", mb->path, err);
      rc = -1;
    }
    /* A file named by a default is taken relative to the block's file. */
    for (int k = 0; k < type->nparams && rc == 0; k++)
      if (!given[k] && type->params[k].kind == FDC_FILE &&
          resolve_file(bd, el, mb->path, type->params[k].name, fdc_node_file(el),
                       &mb->values[k]) != 0)
        rc = -1;
  }
  /* Missing values stay zeroed so that freeing is uniform. */
  free(given);
  fdc_block_begin(&mb->b, type, mb->path);
  mb->b.p = mb->values;
  mb->b.t_segment = &bd->m->t_segment;
  if (rc == 0 && fdc_block_setup(&mb->b) != 0) {
    ERR(el, "block '%s' (%s): %s", mb->path, type->name, mb->b.message);
    rc = -1;
  }
  bd->in_base[bi] = bd->neps;
  for (int i = 0; rc == 0 && i < mb->b.nin; i++)
    if (new_endpoint(bd, EP_PRIM_IN, bi, i) < 0) rc = -1;
  bd->out_base[bi] = bd->neps;
  for (int i = 0; rc == 0 && i < mb->b.nout; i++)
    if (new_endpoint(bd, EP_PRIM_OUT, bi, i) < 0) rc = -1;
  if (rc != 0) {
    mb->b.nin = mb->b.nout = 0;
    note_instances(bd, s);
  }
  return rc == 0 ? bi : -1;
}

/* The <inport>s (out = 0) or <outport>s (out = 1) of a definition, in
   order: endpoints of one side are consecutive (base + k). */
static int add_side(builder *bd, int s, const xmlNode *def, int out) {
  const char *element = out ? "outport" : "inport";
  int rc = 0;
  for (const xmlNode *n = def->children; n; n = n->next) {
    if (!is_el(n, element)) continue;
    char *name = fdc_attr(n, "name");
    scope *sc = &bd->scopes[s];
    char ***names = out ? &sc->out_names : &sc->in_names;
    int *count = out ? &sc->nout : &sc->nin;
    char **grown = room_for(*names, *count, sizeof(char *));
    if (grown) *names = grown;
    char *copy = grown && name ? strdup(name) : NULL;
    int ep = copy ? new_endpoint(bd, out ? EP_SUB_OUT : EP_SUB_IN, s, *count) : -1;
    if (ep < 0) {
      free(copy);
      xmlFree(name);
      return out_of_memory(bd);
    }
    (*names)[*count] = copy;
    int dup = fdc_name_add(out ? &sc->out_ix : &sc->in_ix, copy, *count);
    if (dup == -2) {
      rc = out_of_memory(bd);
    } else if (dup >= 0) {
      ERR(n, "%s '%s' is declared twice", element, name);
      rc = -1;
    }
    if (*count == 0) *(out ? &sc->out_base : &sc->in_base) = ep;
    bd->eps[ep].decl = n;
    char *w = fdc_attr(n, "width");
    if (w) bd->eps[ep].width = atoi(w);
    xmlFree(w);
    (*count)++;
    xmlFree(name);
  }
  return rc;
}

/* Inports first, then outports, so that each kind's endpoints are
   consecutive: in_base + k and out_base + k. */
static int add_ports(builder *bd, int s, const xmlNode *def) {
  scope *sc = &bd->scopes[s];
  sc->nin = sc->nout = 0;
  /* Both sides, so that a duplicate inport does not hide the outports'
     errors. */
  int in = add_side(bd, s, def, 0), out = add_side(bd, s, def, 1);
  return in != 0 || out != 0 ? -1 : 0;
}

static const char *sparam_name_at(int i, const void *ctx) {
  const scope *sc = ctx;
  return sc->params[i].name;
}

static int make_subsystem(builder *bd, int s, const xmlNode *el, const xmlNode *def,
                          const char *name, int depth) {
  char *type = fdc_attr(def, "type");
  /* A definition that appears among its own ancestors contains itself. */
  for (int k = s; k >= 0; k = bd->scopes[k].parent) {
    if (bd->scopes[k].def == def) {
      char chain[900] = "";
      for (int j = s; j >= 0 && bd->scopes[j].use; j = bd->scopes[j].parent) {
        char piece[200];
        char *t = fdc_attr(bd->scopes[j].def, "type");
        snprintf(piece, sizeof piece, "%s%s", t, chain[0] ? " > " : "");
        xmlFree(t);
        memmove(chain + strlen(piece), chain, strlen(chain) + 1);
        memcpy(chain, piece, strlen(piece));
      }
      ERR(el, "subsystem '%s' contains itself: %s > %s", type, chain, type);
      xmlFree(type);
      return -1;
    }
  }
  if (depth >= MAX_DEPTH) {
    ERR(el, "subsystems nested more than %d deep", MAX_DEPTH);
    xmlFree(type);
    return -1;
  }
  if (bd->m->nblocks + bd->nscopes >= MAX_INSTANCES) {
    ERR(el, "too many blocks (at most %d block and subsystem instances)", MAX_INSTANCES);
    bd->full = 1;
    xmlFree(type);
    return -1;
  }
  int c = new_scope(bd);
  if (c < 0) {
    xmlFree(type);
    return -1;
  }
  scope *cs = &bd->scopes[c];
  cs->parent = s;
  cs->def = def;
  cs->use = el;
  cs->path = join_path(bd->scopes[s].path, name);
  if (!cs->path) {
    xmlFree(type);
    return out_of_memory(bd);
  }
  int rc = 0;
  /* Declared parameters with their defaults. */
  for (const xmlNode *p = def->children; p; p = p->next) {
    if (!is_el(p, "parameter")) continue;
    cs = &bd->scopes[c];
    sparam *params = room_for(cs->params, cs->nparams, sizeof *cs->params);
    if (!params) {
      xmlFree(type);
      return out_of_memory(bd);
    }
    cs->params = params;
    sparam *sp = &cs->params[cs->nparams++];
    sp->name = fdc_attr(p, "name");
    sp->text = NULL;
    int dup = fdc_name_add(&cs->param_ix, sp->name, cs->nparams - 1);
    char *text = dup == -2 ? NULL : node_text(bd, p);
    if (!text) {
      xmlFree(type);
      return out_of_memory(bd);
    }
    if (dup >= 0) {
      ERR(p, "subsystem %s declares parameter '%s' twice", type, sp->name);
      rc = -1;
    }
    char *ref = fdc_attr(p, "ref");
    int has_text = 0;
    for (const char *ch = text; *ch; ch++)
      if (*ch != ' ' && *ch != '\t' && *ch != '\n' && *ch != '\r') has_text = 1;
    sp->where = p;
    if (ref) {
      /* A default by reference is looked up where the subsystem is used. */
      const xmlNode *where;
      sp->text = param_text(bd, s, p, &where);
      sp->where = where;
      free(text);
      if (!sp->text) rc = -1;
    } else {
      sp->text = has_text ? text : NULL;
      if (!has_text) free(text);
    }
    xmlFree(ref);
  }
  /* Values given where it is used. */
  for (const xmlNode *p = el->children; p; p = p->next) {
    if (!is_el(p, "param")) continue;
    char *pname = fdc_attr(p, "name");
    cs = &bd->scopes[c];
    int k = fdc_name_find(&cs->param_ix, pname);
    if (k < 0) {
      const char *near = fdc_nearest_name(pname, cs->nparams, sparam_name_at, cs);
      if (near)
        ERR(p, "block '%s': subsystem %s has no parameter '%s' (did you mean '%s'?)",
            cs->path, type, pname, near);
      else
        ERR(p, "block '%s': subsystem %s has no parameter '%s'", cs->path, type, pname);
      rc = -1;
    } else {
      const xmlNode *where;
      char *text = param_text(bd, s, p, &where);
      if (!text) rc = -1;
      free(cs->params[k].text);
      cs->params[k].text = text;
      cs->params[k].where = where;
    }
    xmlFree(pname);
  }
  cs = &bd->scopes[c];
  for (int i = 0; i < cs->nparams; i++) {
    fdc_override *ov = find_override(bd, cs->path, cs->params[i].name);
    if (ov) {
      free(cs->params[i].text);
      cs->params[i].text = strdup(ov->value);
      cs->params[i].where = el;
      ov->used = 1;
      if (!cs->params[i].text) rc = out_of_memory(bd);
    }
    if (!cs->params[i].text && rc == 0) {
      ERR(el, "block '%s': subsystem %s needs parameter '%s'", cs->path, type,
          cs->params[i].name);
      rc = -1;
    }
    if (rc == 0 && take_text(bd, el, cs->params[i].text) != 0) rc = -1;
  }
  xmlFree(type);
  if (add_ports(bd, c, def) != 0) rc = -1;
  if (rc != 0) return -1;
  if (instantiate(bd, c, depth + 1) != 0) return -1;
  return c;
}

/* Finds child `name` of scope s, or -1. */
static int find_child(const scope *sc, const char *name) {
  return fdc_name_find(&sc->child_ix, name);
}

static const char *child_name_at(int i, const void *ctx) {
  const scope *sc = ctx;
  return sc->children[i].name;
}

typedef struct port_names {
  builder *bd;
  int block, inputs;
  char buf[64];
} port_names;

static const char *prim_port_at(int i, const void *ctx) {
  port_names *pn = (port_names *)ctx;
  const fdc_block *b = &pn->bd->m->blocks[pn->block].b;
  return pn->inputs ? fdc_input_name(b, i, pn->buf, sizeof pn->buf)
                    : fdc_output_name(b, i, pn->buf, sizeof pn->buf);
}

static const char *name_list_at(int i, const void *ctx) {
  char *const *list = ctx;
  return list[i];
}

/*
 * The endpoint a connect reference names. want_input: the `to` side.
 * -1 after reporting.
 */
static int endpoint_of(builder *bd, int s, const xmlNode *conn, const char *ref,
                       int want_input) {
  scope *sc = &bd->scopes[s];
  const char *attr = want_input ? "to" : "from";
  if (strchr(ref, '[')) {
    ERR(conn, "%s='%s': connections join whole ports; use a Selector for elements", attr,
        ref);
    return -1;
  }
  const char *dot = strchr(ref, '.');
  if (!dot) {
    /* The enclosing subsystem's own port. */
    char **names = want_input ? sc->out_names : sc->in_names;
    int n = want_input ? sc->nout : sc->nin;
    int i = fdc_name_find(want_input ? &sc->out_ix : &sc->in_ix, ref);
    if (i >= 0) return (want_input ? sc->out_base : sc->in_base) + i;
    if (!sc->use) {
      ERR(conn, "%s='%s': write block.port (the top level has no ports)", attr, ref);
      return -1;
    }
    const char *near = fdc_nearest_name(ref, n, name_list_at, names);
    ERR(conn, "%s='%s': subsystem '%s' has no %s '%s'%s%s%s", attr, ref, sc->path,
        want_input ? "outport" : "inport", ref, near ? " (did you mean '" : "",
        near ? near : "", near ? "'?)" : "");
    return -1;
  }
  if (strchr(dot + 1, '.')) {
    ERR(conn, "%s='%s': a connection names block.port of a block at this level", attr,
        ref);
    return -1;
  }
  char block[128];
  snprintf(block, sizeof block, "%.*s", (int)(dot - ref), ref);
  const char *port = dot + 1;
  int ci = find_child(sc, block);
  if (ci < 0) {
    const char *near = fdc_nearest_name(block, sc->nchildren, child_name_at, sc);
    if (near)
      ERR(conn, "%s='%s': no block '%s' here (did you mean '%s'?)", attr, ref, block,
          near);
    else
      ERR(conn, "%s='%s': no block '%s' here", attr, ref, block);
    return -1;
  }
  child *ch = &sc->children[ci];
  if (ch->index < 0) return -1; /* its own error was reported */
  if (!ch->is_sub) {
    fdc_model_block *mb = &bd->m->blocks[ch->index];
    int n = want_input ? mb->b.nin : mb->b.nout;
    char buf[64];
    for (int i = 0; i < n; i++) {
      const char *pn = want_input ? fdc_input_name(&mb->b, i, buf, sizeof buf)
                                  : fdc_output_name(&mb->b, i, buf, sizeof buf);
      if (strcmp(pn, port) == 0)
        return (want_input ? bd->in_base : bd->out_base)[ch->index] + i;
    }
    port_names ctx = {bd, ch->index, want_input, ""};
    const char *near = fdc_nearest_name(port, n, prim_port_at, &ctx);
    char suggestion[100] = "";
    if (near) snprintf(suggestion, sizeof suggestion, " (did you mean '%s'?)", near);
    ERR(conn, "%s='%s': %s block '%s' has no %s '%s'%s", attr, ref, mb->b.type->name,
        block, want_input ? "input" : "output", port, suggestion);
    return -1;
  }
  scope *cs = &bd->scopes[ch->index];
  char **names = want_input ? cs->in_names : cs->out_names;
  int n = want_input ? cs->nin : cs->nout;
  int i = fdc_name_find(want_input ? &cs->in_ix : &cs->out_ix, port);
  if (i >= 0) return (want_input ? cs->in_base : cs->out_base) + i;
  const char *near = fdc_nearest_name(port, n, name_list_at, names);
  char *type = fdc_attr(cs->def, "type");
  ERR(conn, "%s='%s': subsystem %s '%s' has no %s '%s'%s%s%s", attr, ref, type, block,
      want_input ? "inport" : "outport", port, near ? " (did you mean '" : "",
      near ? near : "", near ? "'?)" : "");
  xmlFree(type);
  return -1;
}

/* The dotted name of endpoint e ("ac.eom.x") on the heap, whatever its
   length: it names a signal (an alias), so it must not be cut short. */
static char *endpoint_name(builder *bd, int e) {
  endpoint *ep = &bd->eps[e];
  char pb[64];
  if (ep->kind == EP_PRIM_IN || ep->kind == EP_PRIM_OUT) {
    fdc_model_block *mb = &bd->m->blocks[ep->owner];
    const char *pn = ep->kind == EP_PRIM_IN
                         ? fdc_input_name(&mb->b, ep->port, pb, sizeof pb)
                         : fdc_output_name(&mb->b, ep->port, pb, sizeof pb);
    return join_path(mb->path, pn);
  }
  scope *sc = &bd->scopes[ep->owner];
  return join_path(sc->path, ep->kind == EP_SUB_IN ? sc->in_names[ep->port]
                                                   : sc->out_names[ep->port]);
}

/* The same for a message, cut to fit buf. */
static void describe_endpoint(builder *bd, int e, char *buf, size_t len) {
  char *name = endpoint_name(bd, e);
  snprintf(buf, len, "%s", name ? name : "?");
  free(name);
}

static int instantiate(builder *bd, int s, int depth) {
  int rc = 0;
  const xmlNode *def = bd->scopes[s].def;
  for (const xmlNode *el = def->children; el; el = el->next) {
    if (!is_el(el, "block")) continue;
    if (stop_building(bd)) return -1;
    char *name = fdc_attr(el, "name");
    char *type = fdc_attr(el, "type");
    scope *sc = &bd->scopes[s];
    int dup = find_child(sc, name);
    if (dup >= 0) {
      ERR(el, "two blocks are named '%s' here", name);
      fdc_note_at(bd->diag, fdc_node_file(sc->children[dup].el),
                  fdc_node_line(sc->children[dup].el), "the first '%s' is here", name);
      rc = -1;
    }
    const fdc_block_type *prim = fdc_find_block_type(type);
    const xmlNode *sub = prim ? NULL : fdc_loader_find_def(bd->l, type);
    int index = -1, is_sub = 0;
    if (prim) {
      index = make_primitive(bd, s, el, prim, name);
    } else if (sub) {
      is_sub = 1;
      index = make_subsystem(bd, s, el, sub, name, depth);
    } else {
      int n;
      fdc_block_types(&n);
      const char *near = fdc_nearest_name(type, n + bd->l->ndefs, type_candidate, bd);
      if (near)
        ERR(el, "block '%s': unknown block type '%s' (did you mean '%s'?)", name, type,
            near);
      else
        ERR(el, "block '%s': unknown block type '%s'", name, type);
    }
    if (index < 0) rc = -1;
    sc = &bd->scopes[s];
    child *children = room_for(sc->children, sc->nchildren, sizeof *sc->children);
    if (children) sc->children = children;
    char *copy = children && name ? strdup(name) : NULL;
    if (copy) {
      child *ch = &sc->children[sc->nchildren++];
      ch->name = copy;
      ch->is_sub = is_sub;
      ch->index = index;
      ch->el = el;
    }
    if (!copy || fdc_name_add(&sc->child_ix, copy, sc->nchildren - 1) == -2)
      rc = out_of_memory(bd);
    xmlFree(name);
    xmlFree(type);
  }
  for (const xmlNode *el = def->children; el; el = el->next) {
    if (!is_el(el, "connect")) continue;
    if (stop_building(bd)) return -1;
    char *from = fdc_attr(el, "from");
    char *to = fdc_attr(el, "to");
    int src = endpoint_of(bd, s, el, from, 0);
    int dst = endpoint_of(bd, s, el, to, 1);
    if (src >= 0 && dst >= 0) {
      endpoint *d = &bd->eps[dst];
      if (d->src >= 0) {
        char was[300], name[300];
        describe_endpoint(bd, d->src, was, sizeof was);
        describe_endpoint(bd, dst, name, sizeof name);
        ERR(el, "'%s' has two drivers: '%s' (line %ld) and '%s'", name, was,
            fdc_node_line(d->via), from);
        rc = -1;
      } else {
        d->src = src;
        d->via = el;
      }
    } else {
      rc = -1;
    }
    xmlFree(from);
    xmlFree(to);
  }
  return rc;
}

/* ---- wiring, widths, aliases ------------------------------------------ */

/*
 * The primitive output at the end of the chain from endpoint e; -1 when
 * the chain ends at an unconnected port, -2 when subsystem ports are wired
 * in a ring. *last receives the last endpoint reached.
 */
static int trace_driver(builder *bd, int e, int *last) {
  int steps = 0, result;
  int *memo = bd->drv_memo; /* per endpoint: result and last, -3 when not yet traced */
  int first = bd->eps[e].kind == EP_PRIM_OUT ? e : bd->eps[e].src;
  int cur = first;
  *last = e;
  for (;;) {
    if (cur < 0 || bd->eps[cur].kind == EP_PRIM_OUT) {
      result = cur < 0 ? -1 : cur;
      break;
    }
    if (memo && memo[2 * cur] != -3) {
      result = memo[2 * cur];
      if (result < 0) *last = memo[2 * cur + 1];
      break;
    }
    *last = cur;
    if (++steps > bd->neps) {
      result = -2;
      break;
    }
    cur = bd->eps[cur].src;
  }
  /* Every port on the way shares the outcome: remember it, so that a long
     chain of subsystem ports is followed once, not once per reader. */
  for (int k = first, n = 0; memo && k >= 0 && n < steps && memo[2 * k] == -3;
       k = bd->eps[k].src, n++) {
    memo[2 * k] = result;
    memo[2 * k + 1] = *last;
  }
  return result;
}

static int wire(builder *bd) {
  fdc_model *m = bd->m;
  int rc = 0;
  bd->drv_memo = malloc(((size_t)bd->neps + 1) * 2 * sizeof(int));
  for (int e = 0; bd->drv_memo && e < 2 * bd->neps; e++)
    bd->drv_memo[e] = -3;
  /* Signals: one per primitive output, in block order. */
  int nsig = 0;
  for (int b = 0; b < m->nblocks; b++)
    nsig += m->blocks[b].b.nout;
  m->signals = calloc((size_t)nsig + 1, sizeof *m->signals);
  if (!m->signals) return out_of_memory(bd);
  m->nsignals = nsig;
  int k = 0;
  for (int b = 0; b < m->nblocks; b++) {
    fdc_model_block *mb = &m->blocks[b];
    mb->signal0 = k;
    for (int o = 0; o < mb->b.nout; o++, k++) {
      char pb[64];
      m->signals[k].name = join_path(mb->path, fdc_output_name(&mb->b, o, pb, sizeof pb));
      if (!m->signals[k].name) return out_of_memory(bd);
      m->signals[k].block = b;
      m->signals[k].port = o;
    }
  }
  /* Drivers of every primitive input. */
  for (int b = 0; b < m->nblocks; b++) {
    fdc_model_block *mb = &m->blocks[b];
    for (int i = 0; i < mb->b.nin; i++) {
      int e = bd->in_base[b] + i, last;
      int drv = trace_driver(bd, e, &last);
      char name[300];
      describe_endpoint(bd, e, name, sizeof name);
      if (drv < 0) {
        if (last == e) {
          fdc_error_at(bd->diag, mb->file, mb->line, "input '%s' has no driver", name);
          note_block_instances(bd, b);
        } else if (drv == -2) {
          char port[300];
          describe_endpoint(bd, last, port, sizeof port);
          const xmlNode *at = bd->eps[last].via;
          fdc_error_at(bd->diag, fdc_node_file(at), fdc_node_line(at),
                       "input '%s' has no driver: subsystem ports are wired in a ring "
                       "(through '%s') that no block output feeds",
                       name, port);
        } else {
          char port[300];
          describe_endpoint(bd, last, port, sizeof port);
          const endpoint *lp = &bd->eps[last];
          /* An open inport is the using block's omission, so point there;
             an open outport is the definition's. */
          const xmlNode *use = lp->kind == EP_SUB_IN ? bd->scopes[lp->owner].use : NULL;
          const xmlNode *at = use ? use : lp->decl ? lp->decl : bd->eps[e].via;
          fdc_error_at(bd->diag, fdc_node_file(at), fdc_node_line(at),
                       "input '%s' has no driver: %s '%s' is not connected", name,
                       lp->kind == EP_SUB_IN ? "subsystem input" : "subsystem output",
                       port);
          if (use && lp->decl)
            fdc_note_at(bd->diag, fdc_node_file(lp->decl), fdc_node_line(lp->decl),
                        "inport '%s' is declared here",
                        bd->scopes[lp->owner].in_names[lp->port]);
        }
        rc = -1;
        mb->driver[i] = -1;
      } else {
        endpoint *dp = &bd->eps[drv];
        mb->driver[i] = m->blocks[dp->owner].signal0 + dp->port;
      }
    }
  }
  return rc;
}

static int resolve_widths(builder *bd) {
  fdc_model *m = bd->m;
  int rc = 0;
  /* An output "as wide as input k" follows that input to its driver, which
     may follow its own input, and so on. Each chain is walked once, from
     its start to a known width, and every width on it set on the way back:
     sweeping the blocks until nothing changes would take as many sweeps as
     the longest chain. state: 0 not seen, 1 on this walk, 2 done. */
  int *state = calloc((size_t)m->nsignals + 1, sizeof *state);
  int *path = malloc(((size_t)m->nsignals + 1) * sizeof *path);
  if (!state || !path) {
    free(state);
    free(path);
    return out_of_memory(bd);
  }
  for (int s0 = 0; s0 < m->nsignals; s0++) {
    int n = 0, s = s0, w = 0;
    for (;;) {
      if (state[s] == 1) break; /* a loop of "same as": no width */
      const fdc_signal *sg = &m->signals[s];
      fdc_block *blk = &m->blocks[sg->block].b;
      int ow = blk->out_width[sg->port];
      if (state[s] == 2 || !FDC_IS_SAME_AS_INPUT(ow)) {
        w = FDC_IS_SAME_AS_INPUT(ow) ? 0 : ow;
        break;
      }
      state[s] = 1;
      path[n++] = s;
      int in = FDC_SAME_AS_INPUT_INDEX(ow);
      if (blk->in_width[in] != FDC_WIDTH_ANY) {
        w = blk->in_width[in];
        break;
      }
      s = m->blocks[sg->block].driver[in];
      if (s < 0) break;
    }
    for (int k = n - 1; k >= 0; k--) {
      const fdc_signal *sg = &m->signals[path[k]];
      fdc_block *blk = &m->blocks[sg->block].b;
      state[path[k]] = 2;
      if (w <= 0) continue;
      int in = FDC_SAME_AS_INPUT_INDEX(blk->out_width[sg->port]);
      if (blk->in_width[in] == FDC_WIDTH_ANY) blk->in_width[in] = w;
      w = blk->out_width[sg->port] = blk->in_width[in];
    }
  }
  free(state);
  free(path);
  for (int b = 0; b < m->nblocks; b++) {
    fdc_block *blk = &m->blocks[b].b;
    for (int i = 0; i < blk->nin; i++) {
      int s = m->blocks[b].driver[i];
      if (blk->in_width[i] != FDC_WIDTH_ANY || s < 0) continue;
      int w = m->blocks[m->signals[s].block].b.out_width[m->signals[s].port];
      if (w > 0) blk->in_width[i] = w;
    }
  }
  for (int b = 0; b < m->nblocks; b++) {
    fdc_model_block *mb = &m->blocks[b];
    fdc_block *blk = &mb->b;
    char pb[64];
    for (int o = 0; o < blk->nout; o++) {
      if (blk->out_width[o] <= 0) {
        fdc_error_at(
            bd->diag, mb->file, mb->line,
            "block '%s': the width of output '%s' cannot be determined (it follows an "
            "input whose width follows it in a loop)",
            mb->path, fdc_output_name(blk, o, pb, sizeof pb));
        note_block_instances(bd, b);
        rc = -1;
      }
      m->signals[mb->signal0 + o].width = blk->out_width[o];
    }
  }
  return rc;
}

/*
 * After a width mismatch at an input whose width the block set from its
 * parameters (a Gain's K, a StateSpace's B): the shapes of those
 * parameters, where the block is, so the user sees what to change.
 */
static void note_width_from_params(builder *bd, const fdc_model_block *mb, int input) {
  const fdc_block_type *type = mb->b.type;
  if (input >= type->ninputs && !(type->flags & FDC_VARIADIC_INPUTS)) return;
  const fdc_port_spec *spec = &type->inputs[input < type->ninputs ? input : 0];
  if (spec->width > 0) return; /* fixed by the type, not by the parameters */
  char shapes[400] = "";
  size_t n = 0;
  for (int k = 0; k < type->nparams && n < sizeof shapes; k++) {
    const fdc_value *v = &mb->values[k];
    if (type->params[k].kind != FDC_NUMBER || v->count <= 1) continue;
    n += (size_t)snprintf(shapes + n, sizeof shapes - n, "%s%s is %dx%d", n ? ", " : "",
                          type->params[k].name, v->rows, v->cols);
  }
  if (n == 0) return;
  fdc_note_at(bd->diag, mb->file, mb->line,
              "'%s' (%s) takes its widths from its parameters: %s", mb->path, type->name,
              shapes);
}

/*
 * Every primitive input against the width of its driver. This runs after
 * the declared subsystem port widths are checked (make_aliases), so that a
 * wrong signal fed to a subsystem is reported where the user connected it,
 * not at a connection inside a library it passes through.
 */
static int check_input_widths(builder *bd) {
  fdc_model *m = bd->m;
  int rc = 0;
  for (int b = 0; b < m->nblocks; b++) {
    fdc_model_block *mb = &m->blocks[b];
    fdc_block *blk = &mb->b;
    for (int i = 0; i < blk->nin; i++) {
      int s = mb->driver[i];
      if (s < 0) continue;
      int have = m->signals[s].width;
      /* Every driven input has its width: resolve_widths gave each
         FDC_WIDTH_ANY input its driver's, and refused any output without
         one. */
      if (blk->in_width[i] != have) {
        char name[300];
        describe_endpoint(bd, bd->in_base[b] + i, name, sizeof name);
        const xmlNode *at = bd->eps[bd->in_base[b] + i].via;
        fdc_error_at(bd->diag, at ? fdc_node_file(at) : mb->file,
                     at ? fdc_node_line(at) : mb->line,
                     "width mismatch: '%s' has width %d but '%s' takes width %d",
                     m->signals[s].name, have, name, blk->in_width[i]);
        note_width_from_params(bd, mb, i);
        rc = -1;
      }
    }
  }
  return rc;
}

static int count_dots(const char *s) {
  int n = 0;
  for (; *s; s++)
    n += *s == '.';
  return n;
}

static void free_list(char **list, int n) {
  for (int i = 0; i < n; i++)
    free(list[i]);
  free(list);
}

/* The words of text in *out (caller frees); their number, or -1 when out
   of memory. */
static int split_elements(const char *text, char ***out) {
  int n = 0, cap = 8;
  char **list = malloc((size_t)cap * sizeof *list);
  const char *c = text;
  *out = NULL;
  if (!list) return -1;
  while (*c) {
    while (*c == ' ' || *c == '\t' || *c == '\n' || *c == '\r')
      c++;
    if (!*c) break;
    const char *start = c;
    while (*c && *c != ' ' && *c != '\t' && *c != '\n' && *c != '\r')
      c++;
    if (n == cap) {
      char **grown = realloc(list, (size_t)(2 * cap) * sizeof *list);
      if (!grown) {
        free_list(list, n);
        return -1;
      }
      list = grown;
      cap *= 2;
    }
    list[n] = malloc((size_t)(c - start) + 1);
    if (!list[n]) {
      free_list(list, n);
      return -1;
    }
    memcpy(list[n], start, (size_t)(c - start));
    list[n][c - start] = '\0';
    n++;
  }
  *out = list;
  return n;
}

/* Subsystem ports become aliases of the signals they carry. */
static int make_aliases(builder *bd) {
  fdc_model *m = bd->m;
  int rc = 0;
  /* Element names from the block types first. */
  for (int s = 0; s < m->nsignals; s++) {
    fdc_signal *sg = &m->signals[s];
    const char *el = fdc_output_elements(&m->blocks[sg->block].b, sg->port);
    if (!el) continue;
    char **names;
    int n = split_elements(el, &names);
    if (n < 0) return out_of_memory(bd);
    if (n == sg->width) {
      sg->elements = names;
    } else {
      free_list(names, n);
    }
  }
  m->aliases = calloc((size_t)bd->neps + 1, sizeof *m->aliases);
  if (!m->aliases) return out_of_memory(bd);
  for (int e = 0; e < bd->neps; e++) {
    endpoint *ep = &bd->eps[e];
    if (ep->kind != EP_SUB_IN && ep->kind != EP_SUB_OUT) continue;
    int last;
    int drv = trace_driver(bd, e, &last);
    if (drv < 0) continue;
    const endpoint *dp = &bd->eps[drv];
    int s = m->blocks[dp->owner].signal0 + dp->port;
    fdc_signal *sg = &m->signals[s];
    char *name = endpoint_name(bd, e);
    if (!name) return out_of_memory(bd);
    if (ep->width > 0 && ep->width != sg->width) {
      /* An inport is given the wrong width by the connection that feeds it
         (where the subsystem is used); an outport by its definition. */
      const xmlNode *at = ep->kind == EP_SUB_IN && ep->via ? ep->via : ep->decl;
      fdc_error_at(
          bd->diag, fdc_node_file(at), fdc_node_line(at),
          "width mismatch: port '%s' is declared with width %d but carries '%s' of "
          "width %d",
          name, ep->width, sg->name, sg->width);
      if (at != ep->decl)
        fdc_note_at(bd->diag, fdc_node_file(ep->decl), fdc_node_line(ep->decl),
                    "'%s' is declared here", name);
      free(name);
      rc = -1;
      continue;
    }
    char *el = fdc_attr(ep->decl, "elements");
    if (el) {
      char **names;
      int n = split_elements(el, &names);
      if (n < 0) {
        xmlFree(el);
        free(name);
        return out_of_memory(bd);
      }
      if (n != sg->width) {
        fdc_error_at(bd->diag, fdc_node_file(ep->decl), fdc_node_line(ep->decl),
                     "port '%s' names %d elements but carries width %d", name, n,
                     sg->width);
        free_list(names, n);
        rc = -1;
      } else if (!sg->elements) {
        sg->elements = names;
      } else {
        free_list(names, n);
      }
      xmlFree(el);
    }
    m->aliases[m->naliases].name = name;
    m->aliases[m->naliases].signal = s;
    m->naliases++;
  }
  /* Display name: the top-most alias (fewest dots, then shortest). */
  for (int a = 0; a < m->naliases; a++) {
    fdc_signal *sg = &m->signals[m->aliases[a].signal];
    const char *cand = m->aliases[a].name;
    int dc = count_dots(cand), ds = count_dots(sg->name);
    if (dc < ds || (dc == ds && strlen(cand) < strlen(sg->name))) {
      /* Keep the block-port name reachable as an alias. */
      char *old = sg->name, *copy = strdup(cand);
      if (!copy) return out_of_memory(bd);
      sg->name = copy;
      free(m->aliases[a].name);
      m->aliases[a].name = old;
    }
  }
  return rc;
}

/* ---- order --------------------------------------------------------------- */

/* A binary min-heap of block indices, for sort_blocks. */
static void heap_push(int *h, int *n, int v) {
  int i = (*n)++;
  while (i > 0 && h[(i - 1) / 2] > v) {
    h[i] = h[(i - 1) / 2];
    i = (i - 1) / 2;
  }
  h[i] = v;
}

static int heap_pop(int *h, int *n) {
  int top = h[0], v = h[--(*n)], i = 0;
  for (;;) {
    int c = 2 * i + 1;
    if (c >= *n) break;
    if (c + 1 < *n && h[c + 1] < h[c]) c++;
    if (h[c] >= v) break;
    h[i] = h[c];
    i = c;
  }
  h[i] = v;
  return top;
}

static int sort_blocks(builder *bd) {
  fdc_model *m = bd->m;
  int n = m->nblocks;
  int *indeg = calloc((size_t)n + 1, sizeof *indeg);
  /* Edges driver -> reader for direct-feedthrough inputs; kept as counts
     and re-derived by scanning readers (diagrams are small). */
  int *first_reader = malloc(((size_t)n + 1) * sizeof(int));
  int nedges = 0;
  for (int b = 0; b < n; b++)
    for (int i = 0; i < m->blocks[b].b.nin; i++)
      if (m->blocks[b].b.direct[i] && m->blocks[b].driver[i] >= 0) nedges++;
  int *edge_to = malloc(((size_t)nedges + 1) * sizeof(int));
  int *edge_next = malloc(((size_t)nedges + 1) * sizeof(int));
  m->order = malloc(((size_t)n + 1) * sizeof(int));
  int *heap = malloc(((size_t)n + 1) * sizeof *heap), nheap = 0, tail = 0;
  if (!indeg || !first_reader || !edge_to || !edge_next || !m->order || !heap) {
    free(indeg);
    free(first_reader);
    free(edge_to);
    free(edge_next);
    free(heap);
    return out_of_memory(bd);
  }
  for (int b = 0; b < n; b++)
    first_reader[b] = -1;
  int e = 0;
  for (int b = 0; b < n; b++) {
    for (int i = 0; i < m->blocks[b].b.nin; i++) {
      if (!m->blocks[b].b.direct[i] || m->blocks[b].driver[i] < 0) continue;
      int from = m->signals[m->blocks[b].driver[i]].block;
      edge_to[e] = b;
      edge_next[e] = first_reader[from];
      first_reader[from] = e;
      indeg[b]++;
      e++;
    }
  }
  /* Of the blocks whose inputs are ready, the one declared first goes
     next (a min-heap on the block index, which follows the diagram's
     order, depth first through subsystems): the order is the diagram's
     wherever the data flow leaves it free, as FDC's groups expect. */
  for (int b = 0; b < n; b++)
    if (indeg[b] == 0) heap_push(heap, &nheap, b);
  while (nheap > 0) {
    int b = heap_pop(heap, &nheap);
    m->order[tail++] = b;
    for (int k = first_reader[b]; k >= 0; k = edge_next[k])
      if (--indeg[edge_to[k]] == 0) heap_push(heap, &nheap, edge_to[k]);
  }
  free(heap);
  int rc = 0;
  int *seen = tail < n ? calloc((size_t)n + 1, sizeof *seen) : NULL;
  int *path = tail < n ? malloc(((size_t)n + 1) * sizeof *path) : NULL;
  if (tail < n && (!seen || !path)) {
    rc = out_of_memory(bd);
  } else if (tail < n) {
    /* What is left holds at least one cycle: walk back along unsorted
       drivers until a block repeats. */
    int start = -1;
    for (int b = 0; b < n && start < 0; b++)
      if (indeg[b] > 0) start = b;
    int len = 0, cur = start;
    while (!seen[cur]) {
      seen[cur] = len + 1;
      path[len++] = cur;
      int next = -1;
      fdc_model_block *mb = &m->blocks[cur];
      for (int i = 0; i < mb->b.nin && next < 0; i++) {
        if (!mb->b.direct[i] || mb->driver[i] < 0) continue;
        int from = m->signals[mb->driver[i]].block;
        if (indeg[from] > 0) next = from;
      }
      cur = next;
    }
    int begin = seen[cur] - 1;
    char text[2000] = "";
    /* path runs reader -> driver; print it in the direction signals flow. */
    for (int i = len - 1; i >= begin; i--) {
      strncat(text, m->blocks[path[i]].path, sizeof text - strlen(text) - 1);
      strncat(text, " -> ", sizeof text - strlen(text) - 1);
    }
    strncat(text, m->blocks[path[len - 1]].path, sizeof text - strlen(text) - 1);
    fdc_model_block *at = &m->blocks[path[len - 1]];
    fdc_error_at(bd->diag, at->file, at->line,
                 "algebraic loop (every block on it has direct feedthrough): %s", text);
    for (int i = len - 1; i >= begin; i--)
      fdc_note_at(bd->diag, m->blocks[path[i]].file, m->blocks[path[i]].line,
                  "'%s' (%s) is on the loop", m->blocks[path[i]].path,
                  m->blocks[path[i]].b.type->name);
    rc = -1;
  }
  free(seen);
  free(path);
  free(indeg);
  free(first_reader);
  free(edge_to);
  free(edge_next);
  return rc;
}

/* ---- allocation and init ------------------------------------------------ */

/* A block whose output already holds what output() would write: a Constant
   pointed at its parameter, a Mux whose drivers write into it. */
static int output_in_place(const fdc_model *m, const fdc_model_block *mb) {
  if (mb->b.nout != 1) return 0;
  const double *out = m->signals[mb->signal0].data;
  if (mb->b.type->flags & FDC_OUTPUT_IS_PARAMETER) return out == mb->values[0].v;
  if (!(mb->b.type->flags & FDC_OUTPUT_IS_INPUTS)) return 0;
  long off = 0;
  for (int i = 0; i < mb->b.nin; i++) {
    if (m->signals[mb->driver[i]].data != out + off) return 0;
    off += mb->b.in_width[i];
  }
  return 1;
}

/*
 * Has each Mux's drivers write straight into the Mux's output, where every
 * driver is a distinct signal of its own buffer (not a Constant's
 * parameter, not already placed in another Mux). Outer Muxes go first (in
 * reverse evaluation order), so an inner Mux moved into an outer one then
 * places its own drivers at its new place.
 */
static void place_mux_inputs(fdc_model *m) {
  unsigned char *placed = calloc((size_t)m->nsignals + 1, 1);
  if (!placed) return;
  for (int k = m->nblocks - 1; k >= 0; k--) {
    fdc_model_block *mb = &m->blocks[m->order[k]];
    if (!(mb->b.type->flags & FDC_OUTPUT_IS_INPUTS) || mb->b.nout != 1) continue;
    int ok = 1;
    for (int i = 0; i < mb->b.nin && ok; i++) {
      int s = mb->driver[i];
      const fdc_signal *sg = &m->signals[s];
      ok = !placed[s] && s != mb->signal0 && sg->data >= m->sig &&
           sg->data < m->sig + m->nsig && sg->width == mb->b.in_width[i];
      for (int j = 0; j < i && ok; j++)
        ok = mb->driver[j] != s;
    }
    if (!ok) continue;
    double *out = m->signals[mb->signal0].data;
    long off = 0;
    for (int i = 0; i < mb->b.nin; i++) {
      m->signals[mb->driver[i]].data = out + off;
      placed[mb->driver[i]] = 1;
      off += mb->b.in_width[i];
    }
  }
  free(placed);
}

/* Every block's port pointers at its signals' values, where they are now. */
static void bind_ports(fdc_model *m) {
  for (int b = 0; b < m->nblocks; b++) {
    fdc_model_block *mb = &m->blocks[b];
    for (int o = 0; o < mb->b.nout; o++)
      mb->b.y[o] = m->signals[mb->signal0 + o].data;
    for (int i = 0; i < mb->b.nin; i++)
      mb->b.u[i] = m->signals[mb->driver[i]].data;
  }
}

/*
 * A block whose init found output 0 to be input 0 unchanged reads as its
 * driver: its output points at the driver's values and it is not called.
 * In evaluation order, so that a pass-through fed by another one points at
 * the values themselves. Then every block's port pointers again.
 */
static void alias_pass_throughs(fdc_model *m) {
  int any = 0;
  for (int k = 0; k < m->nblocks; k++) {
    fdc_model_block *mb = &m->blocks[m->order[k]];
    if (!mb->b.output_is_input) continue;
    if (mb->b.nin < 1 || mb->b.nout != 1 || mb->b.in_width[0] != mb->b.out_width[0]) {
      mb->b.output_is_input = 0;
      continue;
    }
    m->signals[mb->signal0].data = m->signals[mb->driver[0]].data;
    any = 1;
  }
  if (any) bind_ports(m);
}

/* The integrator-like blocks whose output and derivative the runtime
   copies itself (FDC_STATES_ARE_OUTPUT, FDC_DERIVATIVE_IS_INPUT). A block
   whose states are its output also names its states and is logged by
   default by that output. */
static int states_copied_out(const fdc_model_block *mb) {
  return (mb->b.type->flags & FDC_STATES_ARE_OUTPUT) && mb->b.nout == 1 &&
         mb->b.out_width[0] == mb->b.nx;
}

static int derivative_copied_in(const fdc_model_block *mb) {
  return (mb->b.type->flags & FDC_DERIVATIVE_IS_INPUT) && mb->b.nin >= 1 &&
         mb->b.in_width[0] == mb->b.nx;
}

static int overlaps(const double *p, int n, const double *q, int nq) {
  return p < q + nq && q < p + n;
}

/*
 * The output slot of the one block that writes an integrator's input,
 * when that block is evaluated for the derivatives and no other block
 * evaluated for them, and no other integrator, reads or writes those
 * values: the output may then point into dx during the evaluation
 * (fdc_model_derivatives). NULL otherwise, and the derivatives are copied.
 */
static double **sole_writer(fdc_model *m, const fdc_derivative_copy *d) {
  double **writer = NULL;
  for (int k = 0; k < m->nderivative_ins; k++) {
    const fdc_derivative_copy *e = &m->derivative_ins[k];
    if (e != d && overlaps(e->in, e->n, d->in, d->n)) return NULL;
  }
  for (int k = 0; k < m->nrhs_calls; k++) {
    fdc_block *b = m->rhs_calls[k].b;
    for (int i = 0; i < b->nin; i++)
      if (overlaps(b->u[i], b->in_width[i], d->in, d->n)) return NULL;
    /* A derivative() call writes dx, not its outputs. */
    if (m->rhs_calls[k].fn != b->type->output) continue;
    for (int o = 0; o < b->nout; o++) {
      if (!overlaps(b->y[o], b->out_width[o], d->in, d->n)) continue;
      if (writer || b->y[o] != d->in || b->out_width[o] != d->n) return NULL;
      writer = &b->y[o];
    }
  }
  return writer;
}

/* Nothing to call for the block's output: it is in place already (a
   Constant, a Mux), its input (a pass-through), or the runtime's copy of
   its states. */
static int output_not_called(const fdc_model *m, const fdc_model_block *mb) {
  return output_in_place(m, mb) || mb->b.output_is_input || states_copied_out(mb);
}

/* The most signal values (doubles, 400 MB) and states one model holds. */
#define FDC_MAX_SIGNAL_VALUES 50000000L
#define FDC_MAX_STATES        10000000L

static int allocate(builder *bd) {
  fdc_model *m = bd->m;
  long nsig = 0, nx = 0;
  for (int s = 0; s < m->nsignals; s++)
    nsig += m->signals[s].width;
  for (int b = 0; b < m->nblocks; b++) {
    m->blocks[b].x_offset = (int)nx;
    nx += m->blocks[b].b.nx;
  }
  if (nsig > FDC_MAX_SIGNAL_VALUES || nx > FDC_MAX_STATES) {
    /* Located at the block that holds the most. */
    int widest = 0;
    long most = -1;
    for (int b = 0; b < m->nblocks; b++) {
      long held = nsig > FDC_MAX_SIGNAL_VALUES ? 0 : m->blocks[b].b.nx;
      for (int o = 0; nsig > FDC_MAX_SIGNAL_VALUES && o < m->blocks[b].b.nout; o++)
        held += m->signals[m->blocks[b].signal0 + o].width;
      if (held > most) most = held, widest = b;
    }
    const fdc_model_block *w = &m->blocks[widest];
    fdc_error_at(bd->diag, w->file, w->line,
                 "the diagram is too large: %ld %s, more than the %ld fdcrun allows "
                 "(block '%s' alone has %ld)",
                 nsig > FDC_MAX_SIGNAL_VALUES ? nsig : nx,
                 nsig > FDC_MAX_SIGNAL_VALUES ? "signal values" : "states",
                 nsig > FDC_MAX_SIGNAL_VALUES ? FDC_MAX_SIGNAL_VALUES : FDC_MAX_STATES,
                 w->path, most);
    return -1;
  }
  m->nsig = (int)nsig;
  m->nx = (int)nx;
  m->sig = calloc((size_t)nsig + 1, sizeof(double));
  m->x0 = calloc((size_t)nx + 1, sizeof(double));
  m->work_x = calloc((size_t)nx + 1, sizeof(double));
  m->work_dx = calloc((size_t)nx + 1, sizeof(double));
  m->state_names = calloc((size_t)nx + 1, sizeof(char *));
  if (!m->sig || !m->x0 || !m->work_x || !m->work_dx || !m->state_names)
    return out_of_memory(bd);
  long off = 0;
  for (int s = 0; s < m->nsignals; s++) {
    m->signals[s].data = m->sig + off;
    off += m->signals[s].width;
    /* A Constant's output is its parameter: readers see the value itself,
       and an operating point that changes the value changes the signal. */
    fdc_model_block *owner = &m->blocks[m->signals[s].block];
    if ((owner->b.type->flags & FDC_OUTPUT_IS_PARAMETER) && m->signals[s].port == 0 &&
        owner->b.type->nparams > 0 && owner->values[0].v &&
        owner->values[0].count == m->signals[s].width)
      m->signals[s].data = (double *)owner->values[0].v;
  }
  place_mux_inputs(m);
  bind_ports(m);
  for (int b = 0; b < m->nblocks; b++) {
    fdc_model_block *mb = &m->blocks[b];
    mb->b.x = m->x0 + mb->x_offset;
    mb->b.dx = m->work_dx + mb->x_offset;
  }
  int rc = 0;
  int nstateful = 0, nevented = 0;
  m->stateful = malloc(((size_t)m->nblocks + 1) * sizeof(int));
  m->evented = malloc(((size_t)m->nblocks + 1) * sizeof(int));
  if (!m->stateful || !m->evented) return out_of_memory(bd);
  for (int k = 0; k < m->nblocks; k++) {
    int b = m->order[k];
    fdc_model_block *mb = &m->blocks[b];
    if (mb->b.type->init && mb->b.type->init(&mb->b, m->x0 + mb->x_offset) != 0) {
      fdc_error_at(bd->diag, mb->file, mb->line, "block '%s' (%s): %s", mb->path,
                   mb->b.type->name,
                   mb->b.message[0] ? mb->b.message : "refused to start");
      note_block_instances(bd, b);
      rc = -1;
    }
    if (mb->b.nx > 0) m->stateful[nstateful++] = b;
    if (mb->b.type->next_event) m->evented[nevented++] = b;
    for (int i = 0; i < mb->b.nx; i++) {
      char *name;
      if (states_copied_out(mb)) {
        name = fdc_element_name_dup(&m->signals[mb->signal0], i);
      } else {
        size_t len = strlen(mb->path) + 16; /* ".x[k]" */
        name = malloc(len);
        if (name) snprintf(name, len, "%s.x[%d]", mb->path, i + 1);
      }
      if (!name) return out_of_memory(bd);
      m->state_names[mb->x_offset + i] = name;
    }
  }
  m->nstateful = nstateful;
  m->nevented = nevented;
  alias_pass_throughs(m);

  /* The derivatives need the blocks upstream of every stateful block;
     the rest (additional outputs) is evaluated only when logged. */
  unsigned char *needed = calloc((size_t)m->nblocks + 1, 1);
  int *stack = malloc(((size_t)m->nblocks + 1) * sizeof *stack);
  if (!needed || !stack) {
    free(needed);
    free(stack);
    return out_of_memory(bd);
  }
  int top = 0;
  m->nrhs = nstateful;
  for (int k = 0; k < nstateful; k++) {
    needed[m->stateful[k]] = 1;
    stack[top++] = m->stateful[k];
  }
  while (top > 0) {
    fdc_model_block *mb = &m->blocks[stack[--top]];
    for (int i = 0; i < mb->b.nin; i++) {
      int from = m->signals[mb->driver[i]].block;
      if (!needed[from]) {
        needed[from] = 1;
        m->nrhs++;
        stack[top++] = from;
      }
    }
  }
  free(stack);

  /* The call lists the evaluations run through: every output called, in
     evaluation order, for the outputs; those the derivatives need, then
     the derivatives, for the derivatives. */
  m->out_calls = malloc(((size_t)m->nblocks + 1) * sizeof *m->out_calls);
  m->rhs_calls = malloc(((size_t)m->nrhs + (size_t)nstateful + 1) * sizeof *m->rhs_calls);
  m->state_outs = malloc(((size_t)nstateful + 1) * sizeof *m->state_outs);
  m->derivative_ins = malloc(((size_t)nstateful + 1) * sizeof *m->derivative_ins);
  m->writers = malloc(((size_t)nstateful + 1) * sizeof *m->writers);
  if (!m->out_calls || !m->rhs_calls || !m->state_outs || !m->derivative_ins ||
      !m->writers) {
    free(needed);
    return out_of_memory(bd);
  }
  m->nout_calls = m->nrhs_calls = m->nstate_outs = m->nderivative_ins = m->nwriters = 0;
  for (int k = 0; k < m->nblocks; k++) {
    fdc_model_block *mb = &m->blocks[m->order[k]];
    if (output_not_called(m, mb)) continue;
    fdc_call call = {mb->b.type->output, &mb->b};
    m->out_calls[m->nout_calls++] = call;
    if (needed[m->order[k]]) m->rhs_calls[m->nrhs_calls++] = call;
  }
  free(needed);
  for (int k = 0; k < nstateful; k++) {
    fdc_model_block *mb = &m->blocks[m->stateful[k]];
    if (states_copied_out(mb))
      m->state_outs[m->nstate_outs++] =
          (fdc_state_copy){mb->b.y[0], mb->x_offset, mb->b.nx};
    if (derivative_copied_in(mb))
      m->derivative_ins[m->nderivative_ins++] =
          (fdc_derivative_copy){mb->b.u[0], mb->x_offset, mb->b.nx};
    else
      m->rhs_calls[m->nrhs_calls++] = (fdc_call){mb->b.type->derivative, &mb->b};
  }
  /* A copy with one writer becomes that writer, pointed into dx. Each is
     judged against every copy, so the lists are split only after (in
     place: neither list's end passes the copy being moved). */
  for (int k = 0; k < m->nderivative_ins; k++)
    m->writers[k].slot = sole_writer(m, &m->derivative_ins[k]);
  int ncopies = 0;
  for (int k = 0; k < m->nderivative_ins; k++) {
    double **slot = m->writers[k].slot;
    const fdc_derivative_copy d = m->derivative_ins[k];
    if (slot)
      m->writers[m->nwriters++] = (fdc_writer){slot, *slot, d.x_offset};
    else
      m->derivative_ins[ncopies++] = d;
  }
  m->nderivative_ins = ncopies;
  return rc;
}

/* ---- experiment, log, stop conditions ------------------------------------ */

static int number_attr(builder *bd, const xmlNode *el, const char *name, double *out) {
  char *v = fdc_attr(el, name);
  if (!v) return 0;
  char err[300];
  int rc = fdc_number_parse(v, out, err, sizeof err);
  if (rc != 0) ERR(el, "%s=%s", name, err);
  xmlFree(v);
  return rc;
}

int fdc_experiment_check(fdc_experiment *x, fdc_diag *diag, const char *file, long line) {
  double span = x->stop - x->start;
  if (!(x->stop > x->start)) {
    fdc_error_at(diag, file, line, "stop (%g) must be after start (%g)", x->stop,
                 x->start);
    return -1;
  }
  if (!isfinite(span)) {
    fdc_error_at(diag, file, line,
                 "the time span from start (%g) to stop (%g) is not a finite number",
                 x->start, x->stop);
    return -1;
  }
  if (!x->dt_out_given) x->dt_out = span / 100.0;
  if (span / x->dt_out > 1e8) {
    /* A run that could never finish writing is refused up front. */
    fdc_error_at(diag, file, line, "dt-out='%g' asks for %.3g output rows; at most 1e8",
                 x->dt_out, span / x->dt_out);
    return -1;
  }
  char err[400];
  if (fdc_settings_check(x, err, sizeof err) != 0) {
    fdc_error_at(diag, file, line, "%s", err);
    return -1;
  }
  return 0;
}

static int read_experiment(builder *bd, const xmlNode *top) {
  fdc_experiment *x = &bd->m->exp;
  x->start = 0;
  x->stop = 10;
  x->method = FDC_METHOD_ERK;
  x->rtol = 1e-6;
  x->atol = 1e-8;
  x->max_steps = 100000;
  x->dt_out = 0;
  int rc = 0;
  const xmlNode *at = NULL; /* the last <experiment>: where its times are checked */
  for (const xmlNode *el = top->children; el; el = el->next) {
    if (!is_el(el, "experiment")) continue;
    at = el;
    double order = 0, max_steps = (double)x->max_steps;
    rc |= number_attr(bd, el, "start", &x->start);
    rc |= number_attr(bd, el, "stop", &x->stop);
    rc |= number_attr(bd, el, "rtol", &x->rtol);
    rc |= number_attr(bd, el, "atol", &x->atol);
    rc |= number_attr(bd, el, "step", &x->step);
    rc |= number_attr(bd, el, "max-step", &x->max_step);
    rc |= number_attr(bd, el, "dt-out", &x->dt_out);
    rc |= number_attr(bd, el, "order", &order);
    rc |= number_attr(bd, el, "max-steps", &max_steps);
    /* Converting an out-of-range double to an integer is undefined. */
    if (order > 100) {
      ERR(el, "order='%g': ARKODE's methods go up to order 8 or so", order);
      rc = -1;
    } else if (max_steps > 1e15) {
      ERR(el, "max-steps='%g' is above 1e15", max_steps);
      rc = -1;
    } else {
      x->order = (int)order;
      x->max_steps = (long)max_steps;
    }
    char *method = fdc_attr(el, "method");
    if (method) {
      char err[300];
      if (fdc_method_parse(method, x, err, sizeof err) != 0) {
        ERR(el, "method='%s': %s", method, err);
        rc = -1;
      }
      xmlFree(method);
    }
  }
  if (rc != 0) return -1;
  x->dt_out_given = x->dt_out > 0;
  return fdc_experiment_check(x, bd->diag, at ? fdc_node_file(at) : bd->m->diagram_path,
                              at ? fdc_node_line(at) : 0);
}

static int add_log(builder *bd, const char *ref, const xmlNode *where) {
  fdc_model *m = bd->m;
  int s, e;
  char err[600];
  if (fdc_model_find_signal(m, ref, &s, &e, err, sizeof err) != 0) {
    if (where)
      ERR(where, "log: %s", err);
    else
      fdc_error_at(bd->diag, NULL, 0, "--log %s: %s", ref, err);
    return -1;
  }
  /* The header names the signal as written: "q.y" stays "q.y" even where
     the signal's own display name is another alias of it. */
  char whole[600];
  snprintf(whole, sizeof whole, "%s", ref);
  if (e >= 0) {
    char *cut = strchr(whole, '[');
    if (!cut) cut = strrchr(whole, '.');
    if (cut) *cut = '\0';
  }
  int ws, we;
  int known = fdc_model_find_signal(m, whole, &ws, &we, err, sizeof err) == 0;
  fdc_log_item *log = realloc(m->log, (size_t)(m->nlog + 1) * sizeof *log);
  if (!log) return out_of_memory(bd);
  m->log = log;
  log[m->nlog].signal = s;
  log[m->nlog].element = e;
  log[m->nlog].name = strdup(known ? whole : m->signals[s].name);
  if (!log[m->nlog].name) return out_of_memory(bd);
  m->nlog++;
  return 0;
}

static int read_log(builder *bd, const xmlNode *top) {
  int rc = 0;
  fdc_model *m = bd->m;
  if (bd->opt->nextra_log > 0) {
    for (int i = 0; i < bd->opt->nextra_log; i++)
      rc |= add_log(bd, bd->opt->extra_log[i], NULL);
    return rc ? -1 : 0;
  }
  int any = 0;
  for (const xmlNode *el = top->children; el; el = el->next) {
    if (!is_el(el, "log")) continue;
    any = 1;
    for (const xmlNode *s = el->children; s; s = s->next) {
      if (!is_el(s, "signal")) continue;
      char *ref = fdc_attr(s, "ref");
      rc |= stop_building(bd) ? -1 : add_log(bd, ref, s);
      xmlFree(ref);
    }
  }
  if (!any) {
    /* Without a log section: every state, by its signal. */
    for (int k = 0; k < m->nstateful; k++) {
      fdc_model_block *mb = &m->blocks[m->stateful[k]];
      if (states_copied_out(mb)) {
        fdc_log_item *log = realloc(m->log, (size_t)(m->nlog + 1) * sizeof *log);
        if (!log) return out_of_memory(bd);
        m->log = log;
        log[m->nlog].signal = mb->signal0;
        log[m->nlog].element = -1;
        log[m->nlog].name = strdup(m->signals[mb->signal0].name);
        if (!log[m->nlog].name) return out_of_memory(bd);
        m->nlog++;
      }
    }
  }
  return rc ? -1 : 0;
}

static int read_stops(builder *bd, const xmlNode *top) {
  fdc_model *m = bd->m;
  int rc = 0;
  for (const xmlNode *el = top->children; el; el = el->next) {
    if (!is_el(el, "stop")) continue;
    if (stop_building(bd)) return -1;
    char *ref = fdc_attr(el, "signal");
    char err[600];
    int s, e;
    double below = NAN, above = NAN, code = 0;
    int bad = number_attr(bd, el, "below", &below) |
              number_attr(bd, el, "above", &above) | number_attr(bd, el, "exit", &code);
    if (bad) {
      rc = -1;
    } else if (fdc_model_find_signal(m, ref, &s, &e, err, sizeof err) != 0) {
      ERR(el, "stop: %s", err);
      rc = -1;
    } else if (e < 0 && m->signals[s].width != 1) {
      ERR(el, "stop: '%s' has %d elements; name one (signal.element or signal[k])", ref,
          m->signals[s].width);
      rc = -1;
    } else if (isnan(below) == isnan(above)) {
      ERR(el, "stop: give exactly one of below= or above=");
      rc = -1;
    } else if (fdc_settings_check_stop_exit(code, err, sizeof err) != 0) {
      ERR(el, "stop: %s", err);
      rc = -1;
    } else {
      fdc_stop_condition *stops =
          realloc(m->stops, (size_t)(m->nstops + 1) * sizeof *stops);
      if (!stops) {
        xmlFree(ref);
        return out_of_memory(bd);
      }
      m->stops = stops;
      fdc_stop_condition *c = &m->stops[m->nstops++];
      c->signal = s;
      c->element = e < 0 ? 0 : e;
      c->above = !isnan(above);
      c->threshold = c->above ? above : below;
      c->exit_code = (int)code;
      char text[600];
      snprintf(text, sizeof text, "%s %s %g", ref, c->above ? "above" : "below",
               c->threshold);
      c->text = strdup(text);
      if (!c->text) rc = out_of_memory(bd);
    }
    xmlFree(ref);
  }
  return rc;
}

/* ---- entry ----------------------------------------------------------------- */

static void free_builder(builder *bd) {
  for (int s = 0; s < bd->nscopes; s++) {
    scope *sc = &bd->scopes[s];
    free(sc->path);
    for (int i = 0; i < sc->nparams; i++) {
      xmlFree(sc->params[i].name);
      free(sc->params[i].text);
    }
    free(sc->params);
    for (int i = 0; i < sc->nin; i++)
      free(sc->in_names[i]);
    free(sc->in_names);
    for (int i = 0; i < sc->nout; i++)
      free(sc->out_names[i]);
    free(sc->out_names);
    for (int i = 0; i < sc->nchildren; i++)
      free(sc->children[i].name);
    free(sc->children);
    fdc_name_index_free(&sc->child_ix);
    fdc_name_index_free(&sc->in_ix);
    fdc_name_index_free(&sc->out_ix);
    fdc_name_index_free(&sc->param_ix);
  }
  free(bd->scopes);
  free(bd->eps);
  free(bd->in_base);
  free(bd->out_base);
  free(bd->block_scope);
  free(bd->drv_memo);
}

fdc_model *fdc_build(const fdc_loader *l, const fdc_build_options *opt, fdc_diag *diag) {
  static const fdc_build_options none = {0};
  builder bdv;
  builder *bd = &bdv;
  memset(bd, 0, sizeof *bd);
  bd->l = l;
  bd->opt = opt ? opt : &none;
  bd->diag = diag;
  bd->m = calloc(1, sizeof *bd->m);
  fdc_model *m = bd->m;
  if (!m) {
    fdc_error_at(diag, fdc_node_file(l->top), 0, "out of memory");
    return NULL;
  }
  m->diagram_path = strdup(fdc_node_file(l->top));
  int top = m->diagram_path ? new_scope(bd) : out_of_memory(bd);
  int rc = top;
  if (top >= 0) {
    bd->scopes[top].parent = -1;
    bd->scopes[top].def = l->top;
    bd->scopes[top].path = strdup("");
    rc = bd->scopes[top].path ? instantiate(bd, top, 0) : out_of_memory(bd);
  }
  for (int i = 0; rc == 0 && i < bd->opt->noverrides; i++) {
    if (!bd->opt->overrides[i].used) {
      fdc_error_at(diag, NULL, 0,
                   "--set %s: no block or subsystem parameter of that name",
                   bd->opt->overrides[i].key);
      rc = -1;
    }
  }
  if (rc == 0) rc = wire(bd);
  if (rc == 0) rc = resolve_widths(bd);
  if (rc == 0) rc = make_aliases(bd);
  if (rc == 0) rc = check_input_widths(bd);
  if (rc == 0) rc = sort_blocks(bd);
  if (rc == 0) rc = allocate(bd);
  if (rc == 0 && fdc_model_index_names(m) != 0) rc = out_of_memory(bd);
  if (rc == 0) rc = read_experiment(bd, l->top);
  if (rc == 0) rc = read_log(bd, l->top);
  if (rc == 0) rc = read_stops(bd, l->top);
  free_builder(bd);
  if (rc != 0 || diag->errors) {
    fdc_model_free(m);
    return NULL;
  }
  return m;
}

fdc_model *fdc_model_load(const char *path, const char *const *lib_dirs, int nlib_dirs,
                          const fdc_build_options *opt, fdc_diag *diag) {
  fdc_loader l;
  fdc_model *m = NULL;
  if (fdc_loader_load(&l, path, lib_dirs, nlib_dirs, diag) == 0)
    m = fdc_build(&l, opt, diag);
  fdc_loader_free(&l);
  return m;
}
