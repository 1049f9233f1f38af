/*
 * netlist_xml.c: a loaded diagram's XML into a netlist (see netlist_xml.h).
 *
 * Flattens the subsystem hierarchy (any depth) into primitive block
 * instances, resolves parameters (inline text, ref= to a subsystem
 * parameter or a data file entry, --set) and follows connections.
 *
 * The graph is kept as endpoints: every primitive input and output and
 * every subsystem inport and outport of every instance. A <connect> gives
 * its destination endpoint a source; following sources from a primitive
 * input through any number of subsystem ports ends at the primitive
 * output that drives it. Subsystem ports are aliases only: nothing of
 * them is left when the model runs.
 */
#define _POSIX_C_SOURCE 200809L
#include "netlist_xml.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fdc/registry.h"
#include "instance.h"
#include "names.h"
#include "suggest.h"
#include "value.h"
#include "xml_builder.h"

char *nx_join_path(const char *a, const char *b) {
  size_t n = strlen(a) + strlen(b) + 2;
  char *p = malloc(n);
  if (!p) return NULL;
  if (*a)
    snprintf(p, n, "%s.%s", a, b);
  else
    snprintf(p, n, "%s", b);
  return p;
}

int nx_is_el(const xmlNode *n, const char *name) {
  return n->type == XML_ELEMENT_NODE && xmlStrcmp(n->name, (const xmlChar *)name) == 0;
}

/* Building stops at a limit or after many errors: a hostile file could
   otherwise keep it busy (and suggesting names) for hours. */
static int stop_building(const builder *bd) {
  return bd->full || bd->diag->errors > MAX_ERRORS;
}

/* Memory ran out: said once, and building stops as at a limit. -1. */
int nx_out_of_memory(builder *bd) {
  if (!bd->oom) fdc_error_at(bd->diag, bd->nl->path, 0, "out of memory");
  bd->oom = bd->full = 1;
  return -1;
}

/* Counts the parameter text an instance takes in (each use of a subsystem
   copies what it holds); -1 past the limit, reported once. */
int nx_take_text(builder *bd, const xmlNode *at, const char *text) {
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

int nx_new_endpoint(builder *bd, int kind, int owner, int port) {
  if (bd->neps == bd->cap_eps) {
    int cap = bd->cap_eps ? 2 * bd->cap_eps : 256;
    endpoint *e = realloc(bd->eps, (size_t)cap * sizeof *e);
    if (!e) return nx_out_of_memory(bd);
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

static int new_scope(builder *bd) {
  if (bd->nscopes == bd->cap_scopes) {
    int cap = bd->cap_scopes ? 2 * bd->cap_scopes : 16;
    scope *s = realloc(bd->scopes, (size_t)cap * sizeof *s);
    if (s) bd->scopes = s;
    int *ns = realloc(bd->net_scope, (size_t)cap * sizeof *ns);
    if (ns) bd->net_scope = ns;
    if (!s || !ns) return nx_out_of_memory(bd);
    bd->cap_scopes = cap;
  }
  bd->net_scope[bd->nscopes] = -1;
  memset(&bd->scopes[bd->nscopes], 0, sizeof bd->scopes[0]);
  return bd->nscopes++;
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

/* The <inport>s (out = 0) or <outport>s (out = 1) of a definition, in
   order: endpoints of one side are consecutive (base + k). */
static int add_side(builder *bd, int s, const xmlNode *def, int out) {
  const char *element = out ? "outport" : "inport";
  int rc = 0;
  for (const xmlNode *n = def->children; n; n = n->next) {
    if (!nx_is_el(n, element)) continue;
    char *name = fdc_attr(n, "name");
    scope *sc = &bd->scopes[s];
    char ***names = out ? &sc->out_names : &sc->in_names;
    int *count = out ? &sc->nout : &sc->nin;
    char **grown = room_for(*names, *count, sizeof(char *));
    if (grown) *names = grown;
    char *copy = grown && name ? strdup(name) : NULL;
    int ep = copy ? nx_new_endpoint(bd, out ? EP_SUB_OUT : EP_SUB_IN, s, *count) : -1;
    if (ep < 0) {
      free(copy);
      xmlFree(name);
      return nx_out_of_memory(bd);
    }
    (*names)[*count] = copy;
    int dup = fdc_name_add(out ? &sc->out_ix : &sc->in_ix, copy, *count);
    if (dup == -2) {
      rc = nx_out_of_memory(bd);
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

/* Scope c in the netlist, for notes on the instances. 0, or -1. */
static int net_scope(builder *bd, int c, const char *type) {
  fdc_netlist *nl = bd->nl;
  fdc_net_scope *grown = room_for(nl->scopes, nl->nscopes, sizeof *grown);
  if (!grown) return -1;
  nl->scopes = grown;
  fdc_net_scope *ns = &grown[nl->nscopes];
  memset(ns, 0, sizeof *ns);
  ns->parent = bd->net_scope[bd->scopes[c].parent];
  ns->path = strdup(bd->scopes[c].path);
  ns->type = type ? strdup(type) : NULL;
  ns->use.file = strdup(fdc_node_file(bd->scopes[c].use));
  ns->use.line = fdc_node_line(bd->scopes[c].use);
  bd->net_scope[c] = nl->nscopes++;
  return ns->path && (ns->type || !type) && ns->use.file ? 0 : -1;
}

/* The parameters subsystem definition def declares, with their defaults,
   into scope c (used in scope s). 0; -1 after an error (the others are still
   read); -2 out of memory (said). */
static int declared_params(builder *bd, int s, int c, const xmlNode *def,
                           const char *type) {
  scope *cs;
  int rc = 0;
  for (const xmlNode *p = def->children; p; p = p->next) {
    if (!nx_is_el(p, "parameter")) continue;
    cs = &bd->scopes[c];
    sparam *params = room_for(cs->params, cs->nparams, sizeof *cs->params);
    if (!params) {
      nx_out_of_memory(bd);
      return -2;
    }
    cs->params = params;
    sparam *sp = &cs->params[cs->nparams++];
    sp->name = fdc_attr(p, "name");
    sp->text = NULL;
    int dup = fdc_name_add(&cs->param_ix, sp->name, cs->nparams - 1);
    char *text = dup == -2 ? NULL : nx_node_text(bd, p);
    if (!text) {
      nx_out_of_memory(bd);
      return -2;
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
      sp->text = nx_param_text(bd, s, p, &where);
      sp->where = where;
      free(text);
      if (!sp->text) rc = -1;
    } else {
      sp->text = has_text ? text : NULL;
      if (!has_text) free(text);
    }
    xmlFree(ref);
  }
  return rc;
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
  if (bd->nl->nblocks + bd->nscopes >= MAX_INSTANCES) {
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
  cs->path = nx_join_path(bd->scopes[s].path, name);
  if (!cs->path || net_scope(bd, c, type) != 0) {
    xmlFree(type);
    return nx_out_of_memory(bd);
  }
  int rc = declared_params(bd, s, c, def, type);
  if (rc == -2) {
    xmlFree(type);
    return -1;
  }
  /* Values given where it is used. */
  for (const xmlNode *p = el->children; p; p = p->next) {
    if (!nx_is_el(p, "param")) continue;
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
      char *text = nx_param_text(bd, s, p, &where);
      if (!text) rc = -1;
      free(cs->params[k].text);
      cs->params[k].text = text;
      cs->params[k].where = where;
    }
    xmlFree(pname);
  }
  cs = &bd->scopes[c];
  for (int i = 0; i < cs->nparams; i++) {
    fdc_override *ov =
        nx_apply_overrides(bd, cs->path, cs->params[i].name, &cs->params[i].text);
    if (ov) {
      cs->params[i].where = el;
      if (!cs->params[i].text) rc = -1;
    }
    if (!cs->params[i].text && rc == 0) {
      ERR(el, "block '%s': subsystem %s needs parameter '%s'", cs->path, type,
          cs->params[i].name);
      rc = -1;
    }
    if (rc == 0 && nx_take_text(bd, el, cs->params[i].text) != 0) rc = -1;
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
  const fdc_block *b = &pn->bd->nl->blocks[pn->block].b;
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
    fdc_net_block *mb = &bd->nl->blocks[ch->index];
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
static int instantiate(builder *bd, int s, int depth) {
  int rc = 0;
  const xmlNode *def = bd->scopes[s].def;
  for (const xmlNode *el = def->children; el; el = el->next) {
    if (!nx_is_el(el, "block")) continue;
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
      index = nx_make_primitive(bd, s, el, prim, name);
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
      rc = nx_out_of_memory(bd);
    xmlFree(name);
    xmlFree(type);
  }
  for (const xmlNode *el = def->children; el; el = el->next) {
    if (!nx_is_el(el, "connect")) continue;
    if (stop_building(bd)) return -1;
    char *from = fdc_attr(el, "from");
    char *to = fdc_attr(el, "to");
    int src = endpoint_of(bd, s, el, from, 0);
    int dst = endpoint_of(bd, s, el, to, 1);
    if (src >= 0 && dst >= 0) {
      endpoint *d = &bd->eps[dst];
      if (d->src >= 0) {
        char was[300], name[300];
        nx_describe_endpoint(bd, d->src, was, sizeof was);
        nx_describe_endpoint(bd, dst, name, sizeof name);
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
  free(bd->net_scope);
  free(bd->drv_memo);
}

/* Every name --set could take: block and subsystem parameters, data. */
typedef struct settable_names {
  char **names;
  int n;
} settable_names;

static const char *settable_at(int i, const void *ctx) {
  return ((const settable_names *)ctx)->names[i];
}

static int add_settable(settable_names *sn, const char *path, const char *name) {
  size_t len = strlen(path) + strlen(name) + 2;
  char *full = malloc(len);
  if (!full) return -1;
  snprintf(full, len, "%s%s%s", path, path[0] ? "." : "", name);
  sn->names[sn->n++] = full;
  return 0;
}

/* The settable name nearest to key (its subscript left out); NULL when
   none is near, or memory ran out. Kept in bd->near_set until freed. */
static const char *nearest_settable(builder *bd, const char *key) {
  int cap = bd->l->ndata;
  for (int b = 0; b < bd->nl->nblocks; b++)
    cap += bd->nl->blocks[b].b.type ? bd->nl->blocks[b].b.type->nparams : 0;
  for (int k = 0; k < bd->nscopes; k++)
    cap += bd->scopes[k].nparams;
  settable_names sn = {malloc(((size_t)cap + 1) * sizeof(char *)), 0};
  if (!sn.names) return NULL;
  int ok = 0;
  for (int b = 0; b < bd->nl->nblocks && ok == 0; b++) {
    const fdc_net_block *nb = &bd->nl->blocks[b];
    for (int k = 0; nb->b.type && k < nb->b.type->nparams && ok == 0; k++)
      ok = add_settable(&sn, nb->path, nb->b.type->params[k].name);
  }
  for (int k = 0; k < bd->nscopes && ok == 0; k++)
    for (int i = 0; i < bd->scopes[k].nparams && ok == 0; i++)
      ok = add_settable(&sn, bd->scopes[k].path, bd->scopes[k].params[i].name);
  for (int i = 0; i < bd->l->ndata && ok == 0; i++)
    ok = add_settable(&sn, "", bd->l->data[i].name);
  char base[600];
  snprintf(base, sizeof base, "%s", key);
  char *open = strchr(base, '[');
  if (open) *open = '\0';
  const char *best = ok == 0 ? fdc_nearest_name(base, sn.n, settable_at, &sn) : NULL;
  if (best) snprintf(bd->near_set, sizeof bd->near_set, "%s", best);
  for (int i = 0; i < sn.n; i++)
    free(sn.names[i]);
  free(sn.names);
  return best ? bd->near_set : NULL;
}

int fdc_netlist_from_xml(fdc_netlist *nl, const fdc_loader *l, fdc_override *overrides,
                         int noverrides, fdc_diag *diag) {
  builder bdv;
  builder *bd = &bdv;
  memset(bd, 0, sizeof *bd);
  bd->l = l;
  bd->overrides = overrides;
  bd->noverrides = noverrides;
  bd->diag = diag;
  bd->nl = nl;
  if (fdc_netlist_init(nl, fdc_node_file(l->top)) != 0) {
    fdc_error_at(diag, fdc_node_file(l->top), 0, "out of memory");
    return -1;
  }
  int top = new_scope(bd);
  int rc = top;
  if (top >= 0) {
    bd->scopes[top].parent = -1;
    bd->scopes[top].def = l->top;
    bd->scopes[top].path = strdup("");
    rc = bd->scopes[top].path ? instantiate(bd, top, 0) : nx_out_of_memory(bd);
  }
  for (int i = 0; rc == 0 && i < noverrides; i++) {
    if (!overrides[i].used) {
      const char *near = nearest_settable(bd, overrides[i].key);
      fdc_error_at(diag, NULL, 0,
                   "--set %s: no block or subsystem parameter of that name, nor a data "
                   "entry%s%s%s",
                   overrides[i].key, near ? " (did you mean '" : "", near ? near : "",
                   near ? "'?)" : "");
      rc = -1;
    }
  }
  if (rc == 0) rc = nx_wire(bd);
  if (rc == 0) rc = nx_collect_aliases(bd);
  if (rc == 0) rc = nx_read_settings(bd, l->top);
  free_builder(bd);
  return rc != 0 || diag->errors ? -1 : 0;
}
