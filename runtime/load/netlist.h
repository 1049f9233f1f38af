/*
 * netlist.h: a diagram as flat primitive instances and their connections.
 *
 * The first stage of building. Takes block types and parameter texts,
 * from the diagram reader (netlist_xml.h) or from a C caller of the
 * functions below. Gives plain data: every primitive block instance, set
 * up from its parsed parameter values (port counts and the widths its
 * parameters declare are known), each input's driver (an instance's
 * output), the other names of signals (subsystem ports they pass
 * through), where each thing was written (for messages), and the
 * experiment, log and stop settings as they were read, still as text.
 *
 * Nothing here knows XML: the model stage (build.h) reads a netlist
 * however it was made.
 */
#ifndef FDC_NETLIST_H
#define FDC_NETLIST_H

#include "diag.h"
#include "fdc/block.h"

/* Where something was written: file NULL for the command line or an API
   call, line 0 for the file as a whole. */
typedef struct fdc_net_place {
  char *file;
  long line;
} fdc_net_place;

/* A subsystem instance, for "in 'ac.eom', an instance of subsystem EOM"
   notes after an error inside a definition used more than once. */
typedef struct fdc_net_scope {
  int parent; /* -1: directly in the diagram */
  char *path;
  char *type;
  fdc_net_place use; /* the <block> that instances it */
} fdc_net_scope;

/* The driver of one input: output `port` of instance `block`. */
typedef struct fdc_net_input {
  int block; /* -1: not connected (never in a finished netlist) */
  int port;
  fdc_net_place via; /* the connection that feeds the input */
} fdc_net_input;

/* Where a parameter's value was written, following ref= to the <param>
   of a diagram, a subsystem use or a data file; at.file NULL for a
   default or a --set. Messages about the value go there. */
typedef struct fdc_net_origin {
  fdc_net_place at;
  char *name; /* the name it was written under ("x0", "GM1") */
  int comma;  /* the text separates numbers with ',' (a decimal comma?) */
} fdc_net_origin;

typedef struct fdc_net_block {
  fdc_block b; /* set up; b.path and b.p point at path and values */
  char *path;
  char *file; /* where the block is written */
  long line;
  fdc_value *values;       /* b.type->nparams of them */
  fdc_net_origin *origins; /* norigins (b.type->nparams) of them, or NULL */
  int norigins;
  int scope; /* index in scopes, or -1 */
  fdc_net_input in[FDC_MAX_PORTS];
} fdc_net_block;

/* Another name of an output: a subsystem port it passes through. */
typedef struct fdc_net_alias {
  char *name; /* "ac.eom.x" */
  int block;  /* the output it names */
  int port;
  int inport;     /* 1: an inport, 0: an outport */
  int width;      /* declared width, 0 when not declared */
  char *elements; /* declared element names (text), or NULL */
  fdc_net_place decl, via;
} fdc_net_alias;

/* One attribute of a setting element, as text. */
typedef struct fdc_net_attr {
  char *name, *text;
} fdc_net_attr;

/* An <experiment> or <stop> element as read. */
typedef struct fdc_net_setting {
  fdc_net_place at;
  fdc_net_attr *attrs;
  int nattrs;
} fdc_net_setting;

/* A logged signal, as the user named it. */
typedef struct fdc_net_log {
  char *ref;
  fdc_net_place at;
} fdc_net_log;

typedef struct fdc_netlist {
  char *path; /* the diagram, for messages about it as a whole */
  fdc_net_block *blocks;
  int nblocks, cap_blocks;
  fdc_net_scope *scopes;
  int nscopes;
  fdc_net_alias *aliases;
  int naliases;
  fdc_net_setting *experiments; /* later ones override earlier ones */
  int nexperiments;
  fdc_net_setting *stops;
  int nstops;
  fdc_net_log *log;
  int nlog;
  int has_log; /* a log section was written (possibly empty) */
} fdc_netlist;

/* An empty netlist; name is used for messages about the whole. 0, or -1
   when out of memory. */
int fdc_netlist_init(fdc_netlist *nl, const char *name);

void fdc_netlist_free(fdc_netlist *nl);

/* ---- building one by calls --------------------------------------------- */

/*
 * Adds an instance of the block type called type, at path, with the
 * parameters names[k] = texts[k] (the others take their defaults), and
 * runs the type's setup. Returns its index, or -1 after reporting to diag.
 */
int fdc_netlist_add_block(fdc_netlist *nl, const char *type, const char *path,
                          const char *const *names, const char *const *texts, int n,
                          fdc_diag *diag);

/* Connects output `out` of instance from to input `in` of instance to (port
   names as a diagram writes them). 0, or -1 after reporting. */
int fdc_netlist_connect(fdc_netlist *nl, int from, const char *out, int to,
                        const char *in, fdc_diag *diag);

/* Sets an experiment attribute ("stop", "dt-out", "method", ...) as text,
   as an <experiment> element would. 0, or -1 when out of memory. */
int fdc_netlist_set(fdc_netlist *nl, const char *name, const char *text);

/* Logs a signal, as a <log><signal ref=...> would. 0, or -1. */
int fdc_netlist_log(fdc_netlist *nl, const char *ref);

/* ---- for the readers ---------------------------------------------------- */

/* A fresh, zeroed instance slot; its index, or -1 when out of memory. */
int fdc_netlist_new_block(fdc_netlist *nl);

/* A setting element slot at place (file copied); NULL when out of memory. */
fdc_net_setting *fdc_netlist_new_setting(fdc_net_setting **list, int *n, const char *file,
                                         long line);
int fdc_net_setting_add(fdc_net_setting *s, const char *name, const char *text);
/* The text of attribute name (the last given), or NULL. */
const char *fdc_net_setting_get(const fdc_net_setting *s, const char *name);

/* Attribute name as a finite number into *out (kept when absent); 0, or -1
   after a message located at s. */
int fdc_net_setting_number(const fdc_net_setting *s, const char *name, double *out,
                           fdc_diag *diag);

int fdc_netlist_add_log(fdc_netlist *nl, const char *ref, const char *file, long line);

/* The notes that say which subsystem instance scope is, out to the top. */
void fdc_netlist_note_scope(const fdc_netlist *nl, fdc_diag *diag, int scope);

/* After an error about the value written at o: if its text has a ','
   (a decimal comma, as in "21,3996"?), a note that ',' separates values. */
void fdc_net_origin_note_comma(const fdc_net_origin *o, fdc_diag *diag);

/* Index of input/output called name of block b, or -1. */
int fdc_net_input_index(const fdc_block *b, const char *name);
int fdc_net_output_index(const fdc_block *b, const char *name);

#endif
