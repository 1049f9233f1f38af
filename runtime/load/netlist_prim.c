/* netlist_prim.c: one primitive block instance of a diagram: its parameters
   (from the diagram, a subsystem's parameters, a data file, --set), its setup
   and its endpoints (see xml_builder.h). */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fdc/registry.h"
#include "instance.h"
#include "suggest.h"
#include "value.h"
#include "xml_builder.h"

/* Per parameter of the block being made: whether it has a value yet, its
   <param> element here, and the element its text came from (the same, or
   the end of a ref= chain). */
typedef struct param_marks {
  unsigned char *given;
  const xmlNode **written;
  const xmlNode **from;
} param_marks;

static int new_block(builder *bd) {
  fdc_netlist *nl = bd->nl;
  if (nl->nblocks >= MAX_BLOCKS) return -1;
  if (nl->nblocks == bd->cap_blocks) {
    int cap = bd->cap_blocks ? 2 * bd->cap_blocks : 64;
    int *ib = realloc(bd->in_base, (size_t)cap * sizeof *ib);
    if (ib) bd->in_base = ib;
    int *ob = realloc(bd->out_base, (size_t)cap * sizeof *ob);
    if (ob) bd->out_base = ob;
    int *bs = realloc(bd->block_scope, (size_t)cap * sizeof *bs);
    if (bs) bd->block_scope = bs;
    if (!ib || !ob || !bs) return nx_out_of_memory(bd);
    bd->cap_blocks = cap;
  }
  int b = fdc_netlist_new_block(nl);
  return b >= 0 ? b : nx_out_of_memory(bd);
}

/*
 * After an error located in a subsystem's definition: which instance it
 * is, out to the diagram ("in 'beaver.eom', an instance of subsystem
 * EOM"), since one definition may be instanced many times.
 */
static void note_instances(builder *bd, int s) {
  fdc_netlist_note_scope(bd->nl, bd->diag, bd->net_scope[s]);
}

void nx_note_block_instances(builder *bd, int b) {
  note_instances(bd, bd->block_scope[b]);
}

static const char *spec_name_at(int i, const void *ctx) {
  const fdc_block_type *t = ctx;
  return t->params[i].name;
}

/* --set may also give a parameter the diagram leaves at its default.
   0, or -1 after reporting. */
static int overrides_of_defaults(builder *bd, const xmlNode *el, fdc_net_block *mb,
                                 const fdc_block_type *type, unsigned char *given) {
  int rc = 0;
  for (int k = 0; k < type->nparams && rc == 0; k++) {
    if (given[k]) continue;
    const char *def = type->params[k].default_value;
    char *text = def ? strdup(def) : NULL;
    if (def && !text) return nx_out_of_memory(bd);
    fdc_override *ov = nx_apply_overrides(bd, mb->path, type->params[k].name, &text);
    if (!ov) {
      free(text);
      continue;
    }
    char err[300];
    if (!text) {
      rc = -1;
    } else if (fdc_value_parse(text, type->params[k].kind, &mb->values[k], err,
                               sizeof err) != 0) {
      ERR(el, "block '%s': --set %s: %s", mb->path, ov->key, err);
      fdc_diag_blame_command_line(bd->diag);
      rc = -1;
    } else if (type->params[k].kind == FDC_FILE &&
               nx_resolve_file(bd, el, mb->path, type->params[k].name, NULL,
                               &mb->values[k]) != 0) {
      rc = -1;
    } else {
      given[k] = 1;
    }
    free(text);
  }
  return rc;
}

/* Remembers where a parameter's text was written (see fdc_net_origin).
   0, or -1 after reporting. */
static int note_origin(builder *bd, fdc_net_origin *o, const xmlNode *where,
                       const char *text) {
  o->at.file = strdup(fdc_node_file(where));
  o->at.line = fdc_node_line(where);
  char *name = fdc_attr(where, "name");
  o->name = strdup(name ? name : "");
  xmlFree(name);
  o->comma = strchr(text, ',') != NULL;
  return o->at.file && o->name ? 0 : nx_out_of_memory(bd);
}

/* A value's fault, located where the value was written; what (a message
   that names the block's parameter) is kept word for word so that every
   block that reads the value says the same, and is shown once. */
static void report_at_origin(builder *bd, const fdc_net_origin *o, const char *pname,
                             const char *what) {
  if (strcmp(o->name, pname) != 0)
    fdc_error_at(bd->diag, o->at.file, o->at.line, "'%s': %s", o->name, what);
  else
    fdc_error_at(bd->diag, o->at.file, o->at.line, "%s", what);
  fdc_net_origin_note_comma(o, bd->diag);
}

static void free_marks(param_marks *pm) {
  free(pm->given);
  free(pm->written);
  free(pm->from);
}

/* A new block in scope s, named and located, with room for its parameter
   values and their origins, and pm for their marks. The block's index, or
   -1 after reporting. */
static int claim_block(builder *bd, int s, const xmlNode *el, const fdc_block_type *type,
                       const char *name, param_marks *pm) {
  scope *sc = &bd->scopes[s];
  int bi = bd->nl->nblocks + bd->nscopes < MAX_INSTANCES ? new_block(bd) : -1;
  if (bi < 0) {
    if (!bd->oom)
      ERR(el, "too many blocks (at most %d block and subsystem instances)",
          MAX_INSTANCES);
    bd->full = 1;
    return -1;
  }
  fdc_net_block *mb = &bd->nl->blocks[bi];
  bd->block_scope[bi] = s;
  mb->scope = bd->net_scope[s];
  mb->path = nx_join_path(sc->path, name);
  mb->file = strdup(fdc_node_file(el));
  mb->line = fdc_node_line(el);
  mb->values = calloc((size_t)type->nparams + 1, sizeof *mb->values);
  mb->origins = calloc((size_t)type->nparams + 1, sizeof *mb->origins);
  mb->norigins = mb->origins ? type->nparams : 0;
  pm->given = calloc((size_t)type->nparams + 1, 1);
  pm->written = calloc((size_t)type->nparams + 1, sizeof *pm->written);
  pm->from = calloc((size_t)type->nparams + 1, sizeof *pm->from);
  if (!mb->path || !mb->file || !mb->values || !mb->origins || !pm->given ||
      !pm->written || !pm->from) {
    /* The model frees values through the block's type, not set yet. */
    free(mb->values);
    mb->values = NULL;
    free_marks(pm);
    return nx_out_of_memory(bd);
  }
  return bi;
}

/* Parameter k of block mb from its <param> element p (used in scope s):
   its text, any --set of it, its value. 0, or -1 after reporting. */
static int read_param(builder *bd, int s, const xmlNode *el, const xmlNode *p,
                      fdc_net_block *mb, const fdc_block_type *type, int k,
                      const char *pname, param_marks *pm) {
  int rc = 0;
  const xmlNode *where;
  char *text = nx_param_text(bd, s, p, &where);
  fdc_override *ov = text ? nx_apply_overrides(bd, mb->path, pname, &text) : NULL;
  if (ov) where = p;
  char err[300];
  if (!text || nx_take_text(bd, p, text) != 0) {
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
             nx_resolve_file(bd, p, mb->path, pname, ov ? NULL : fdc_node_file(where),
                             &mb->values[k]) != 0) {
    rc = -1;
  } else {
    pm->given[k] = 1;
    pm->written[k] = p;
    if (!ov) {
      pm->from[k] = where;
      if (note_origin(bd, &mb->origins[k], where, text) != 0) rc = -1;
    }
  }
  free(text);
  return rc;
}

/* Every <param> of the block's element el. 0, or -1 after reporting (the
   others are still read). */
static int read_params(builder *bd, int s, const xmlNode *el, fdc_net_block *mb,
                       const fdc_block_type *type, param_marks *pm) {
  int rc = 0;
  for (const xmlNode *p = el->children; p; p = p->next) {
    if (!nx_is_el(p, "param")) continue;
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
    } else if (pm->given[k]) {
      ERR(p, "block '%s': parameter '%s' is given twice", mb->path, pname);
      rc = -1;
    } else if (read_param(bd, s, el, p, mb, type, k, pname, pm) != 0) {
      rc = -1;
    }
    xmlFree(pname);
  }
  return rc;
}

/* Every parameter the block needs has a value, and every file a default
   names is found. 0, or -1 after reporting. */
static int check_complete(builder *bd, const xmlNode *el, fdc_net_block *mb,
                          const fdc_block_type *type, const param_marks *pm) {
  char err[300];
  int bad = fdc_params_complete(type, mb->values, pm->given, err, sizeof err);
  if (bad >= 0 && pm->from[bad] && pm->from[bad] != pm->written[bad]) {
    /* A value written elsewhere (a data file, the diagram's use of a
       subsystem): said once there, however many blocks read it. */
    report_at_origin(bd, &mb->origins[bad], type->params[bad].name, err);
    fdc_note_at(bd->diag, fdc_node_file(pm->written[bad]),
                fdc_node_line(pm->written[bad]), "read by block '%s' (%s) here", mb->path,
                type->name);
    return -1;
  } else if (bad >= 0) {
    ERR(el, "block '%s': %s", mb->path, err);
    return -1;
  }
  /* A file named by a default is taken relative to the block's file. */
  for (int k = 0; k < type->nparams; k++)
    if (!pm->given[k] && type->params[k].kind == FDC_FILE &&
        nx_resolve_file(bd, el, mb->path, type->params[k].name, fdc_node_file(el),
                        &mb->values[k]) != 0)
      return -1;
  return 0;
}

/* Block bi's setup (when its parameters are good: rc 0) and its input and
   output endpoints. rc, or -1 after reporting. */
static int set_up_block(builder *bd, int s, int bi, const xmlNode *el,
                        const fdc_block_type *type, int rc) {
  fdc_net_block *mb = &bd->nl->blocks[bi];
  fdc_block_begin(&mb->b, type, mb->path);
  mb->b.p = mb->values;
  mb->b.shared = bd->nl->shared;
  if (rc == 0 && fdc_block_setup(&mb->b) != 0) {
    ERR(el, "block '%s' (%s): %s", mb->path, type->name, mb->b.message);
    rc = -1;
  }
  bd->in_base[bi] = bd->neps;
  for (int i = 0; rc == 0 && i < mb->b.nin; i++)
    if (nx_new_endpoint(bd, EP_PRIM_IN, bi, i) < 0) rc = -1;
  bd->out_base[bi] = bd->neps;
  for (int i = 0; rc == 0 && i < mb->b.nout; i++)
    if (nx_new_endpoint(bd, EP_PRIM_OUT, bi, i) < 0) rc = -1;
  if (rc != 0) {
    mb->b.nin = mb->b.nout = 0;
    note_instances(bd, s);
  }
  return rc;
}

int nx_make_primitive(builder *bd, int s, const xmlNode *el, const fdc_block_type *type,
                      const char *name) {
  param_marks pm;
  int bi = claim_block(bd, s, el, type, name, &pm);
  if (bi < 0) return -1;
  fdc_net_block *mb = &bd->nl->blocks[bi];
  int rc = read_params(bd, s, el, mb, type, &pm);
  if (rc == 0) rc = overrides_of_defaults(bd, el, mb, type, pm.given);
  if (rc == 0) rc = check_complete(bd, el, mb, type, &pm);
  /* Missing values stay zeroed so that freeing is uniform. */
  free_marks(&pm);
  rc = set_up_block(bd, s, bi, el, type, rc);
  return rc == 0 ? bi : -1;
}
