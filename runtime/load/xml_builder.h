/*
 * xml_builder.h: the diagram reader's own state, shared by its four files
 * (netlist_xml.c: instancing, subsystems and connections within a scope;
 * netlist_prim.c: a primitive block instance and its parameters;
 * netlist_params.c: parameter texts; netlist_wire.c: following connections,
 * port names, settings). Not a public interface: netlist_xml.h is.
 *
 * The graph is kept as endpoints: every primitive input and output and
 * every subsystem inport and outport of every instance. A <connect> gives
 * its destination endpoint a source; following sources from a primitive
 * input through any number of subsystem ports ends at the primitive
 * output that drives it.
 */
#ifndef FDC_XML_BUILDER_H
#define FDC_XML_BUILDER_H

#include <stddef.h>

#include "names.h"
#include "netlist_xml.h"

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
  fdc_override *overrides;
  int noverrides;
  fdc_diag *diag;
  fdc_netlist *nl;
  int cap_blocks;
  scope *scopes;
  int nscopes, cap_scopes;
  endpoint *eps;
  int neps, cap_eps;
  int *in_base, *out_base; /* per block: endpoint indices */
  int *block_scope;        /* per block: the scope it was made in */
  int *net_scope;          /* per scope: its index in nl->scopes, or -1 */
  int *drv_memo;           /* per endpoint: its primitive driver, once traced */
  int full;                /* an instance or text limit was hit: stop instancing */
  int oom;                 /* memory ran out (said once) */
  long param_text;         /* bytes of parameter text taken in so far */
  int set_failed;          /* a --set of a data entry was refused (reported) */
  char near_set[600];      /* the name nearest to an unknown --set */
} builder;

#define ERR(node, ...)                                                                   \
  fdc_error_at(bd->diag, fdc_node_file(node), fdc_node_line(node), __VA_ARGS__)

char *nx_join_path(const char *a, const char *b);
int nx_is_el(const xmlNode *n, const char *name);
/* Memory ran out: said once, and building stops as at a limit. -1. */
int nx_out_of_memory(builder *bd);
/* Counts the parameter text an instance takes in (each use of a subsystem
   copies what it holds); -1 past the limit, reported once. */
int nx_take_text(builder *bd, const xmlNode *at, const char *text);
/* A new endpoint's index, with no source yet; -1 out of memory (said). */
int nx_new_endpoint(builder *bd, int kind, int owner, int port);

/* A primitive block instance (netlist_prim.c). */
/* Block `name` of type `type`, element el, in scope s: its parameters read,
   set up, with its endpoints. Its index, or -1 after reporting. */
int nx_make_primitive(builder *bd, int s, const xmlNode *el, const fdc_block_type *type,
                      const char *name);
/* After an error in block b: which instance of its subsystem it is in. */
void nx_note_block_instances(builder *bd, int b);

/* Parameter texts (netlist_params.c). */
char *nx_node_text(builder *bd, const xmlNode *n);
/* Applies, in order, every --set of path.name (path "" for a data entry),
   whole ("beaver.GM1=...") or one element, counting from 1 as
   fdc_sim_set does ("beaver.GM1[10]=...", "beaver.aero.AM[2,19]=..."), to
   *text (NULL: no text yet). The last one applied, or NULL if none names
   it; *text NULL after reporting a bad one (a command-line error). */
fdc_override *nx_apply_overrides(builder *bd, const char *path, const char *name,
                                 char **text);
char *nx_param_text(builder *bd, int s, const xmlNode *p, const xmlNode **where);
int nx_resolve_file(builder *bd, const xmlNode *at, const char *block, const char *pname,
                    const char *base_file, fdc_value *v);

/* Connections, port names and settings (netlist_wire.c). */
char *nx_endpoint_name(builder *bd, int e);
void nx_describe_endpoint(builder *bd, int e, char *buf, size_t len);
int nx_wire(builder *bd);
int nx_collect_aliases(builder *bd);
int nx_read_settings(builder *bd, const xmlNode *top);

#endif
