/* draw.c: pictures of diagrams with Graphviz (see draw.h). */
#define _POSIX_C_SOURCE 200809L
#include "draw.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <graphviz/cgraph.h>
#include <graphviz/gvc.h>

#include "build.h"
#include "cli.h"
#include "fdc/registry.h"
#include "fdc/status.h"
#include "outfile.h"

/* Fill colours of the frames, by nesting level. */
static const char *const frame_colour[] = {"#eef3fb", "#f6f1e6", "#edf6ee", "#f5ecf4"};

typedef struct drawing {
  const fdc_loader *l;
  fdc_draw_opts *o;
  Agraph_t *root;
  int edges;
} drawing;

static int is_element(const xmlNode *n, const char *name) {
  return n->type == XML_ELEMENT_NODE && strcmp((const char *)n->name, name) == 0;
}

/* The subsystem definition a block stands for, or NULL for a primitive. */
static xmlNode *definition(const drawing *d, const xmlNode *block) {
  char *type = fdc_attr(block, "type");
  xmlNode *def = type ? fdc_loader_find_def(d->l, type) : NULL;
  xmlFree(type);
  return def;
}

/* A growing list of names. */
typedef struct names {
  char **v;
  int n;
} names;

static int names_has(const names *s, const char *x) {
  for (int i = 0; i < s->n; i++)
    if (strcmp(s->v[i], x) == 0) return 1;
  return 0;
}

static void names_add(names *s, const char *x) {
  if (names_has(s, x)) return;
  char **g = realloc(s->v, (size_t)(s->n + 1) * sizeof *g);
  if (!g) return;
  s->v = g;
  if ((g[s->n] = strdup(x))) s->n++;
}

static void names_free(names *s) {
  for (int i = 0; i < s->n; i++)
    free(s->v[i]);
  free(s->v);
  memset(s, 0, sizeof *s);
}

/* Splits "blk.port" at its first dot; *port NULL when there is none. */
static void split_ref(const char *ref, char *blk, size_t len, const char **port) {
  const char *dot = strchr(ref, '.');
  if (!dot) {
    snprintf(blk, len, "%s", ref);
    *port = NULL;
    return;
  }
  snprintf(blk, len, "%.*s", (int)(dot - ref), ref);
  *port = dot + 1;
}

/* A block's ports: those its type or definition declares, then any other
   its scope's connections use (the inputs of a variadic Sum, say). */
static void block_ports(const drawing *d, const xmlNode *scope, const xmlNode *block,
                        const char *bname, names *in, names *out) {
  xmlNode *def = definition(d, block);
  if (def) {
    for (xmlNode *c = def->children; c; c = c->next) {
      if (!is_element(c, "inport") && !is_element(c, "outport")) continue;
      char *pn = fdc_attr(c, "name");
      if (pn) names_add(is_element(c, "inport") ? in : out, pn);
      xmlFree(pn);
    }
  } else {
    char *type = fdc_attr(block, "type");
    const fdc_block_type *t = type ? fdc_find_block_type(type) : NULL;
    xmlFree(type);
    if (t && !(t->flags & FDC_VARIADIC_INPUTS))
      for (int i = 0; i < t->ninputs; i++)
        names_add(in, t->inputs[i].name);
    if (t && !(t->flags & FDC_VARIADIC_OUTPUTS))
      for (int i = 0; i < t->noutputs; i++)
        names_add(out, t->outputs[i].name);
  }
  for (xmlNode *c = scope->children; c; c = c->next) {
    if (!is_element(c, "connect")) continue;
    for (int side = 0; side < 2; side++) {
      char *ref = fdc_attr(c, side ? "to" : "from");
      char blk[256];
      const char *port;
      if (ref) {
        split_ref(ref, blk, sizeof blk, &port);
        if (port && strcmp(blk, bname) == 0) {
          /* "blk.port.element" connects the port. */
          char p[256];
          snprintf(p, sizeof p, "%.*s", (int)strcspn(port, ".["), port);
          names_add(side ? in : out, p);
        }
      }
      xmlFree(ref);
    }
  }
}

/* Appends text to a record label with its special characters escaped. */
static void record_text(char *buf, size_t len, const char *text) {
  size_t k = strlen(buf);
  for (const char *p = text; *p && k + 2 < len; p++) {
    if (strchr("{}|<> \\\"", *p)) buf[k++] = '\\';
    buf[k++] = *p;
  }
  buf[k] = '\0';
}

static void record_ports(char *buf, size_t len, const names *s, const char *prefix) {
  strncat(buf, "{", len - strlen(buf) - 1);
  for (int i = 0; i < s->n; i++) {
    char field[300];
    snprintf(field, sizeof field, "%s<%s%s> ", i ? "|" : "", prefix, s->v[i]);
    strncat(buf, field, len - strlen(buf) - 1);
    record_text(buf, len, s->v[i]);
  }
  strncat(buf, "}|", len - strlen(buf) - 1);
}

static void block_node(drawing *d, Agraph_t *g, const xmlNode *scope,
                       const xmlNode *block, const char *path, const char *bname) {
  names in = {0}, out = {0};
  block_ports(d, scope, block, bname, &in, &out);
  char *type = fdc_attr(block, "type");
  char label[8192] = "{";
  if (in.n) record_ports(label, sizeof label, &in, "i_");
  record_text(label, sizeof label, bname);
  strncat(label, "\\n", sizeof label - strlen(label) - 1);
  record_text(label, sizeof label, type ? type : "?");
  if (out.n) {
    strncat(label, "|", sizeof label - strlen(label) - 1);
    record_ports(label, sizeof label, &out, "o_");
    label[strlen(label) - 1] = '\0'; /* the trailing '|' */
  }
  strncat(label, "}", sizeof label - strlen(label) - 1);
  Agnode_t *n = agnode(g, (char *)path, 1);
  agsafeset(n, "label", label, "");
  agsafeset(n, "class", "block", "");
  if (definition(d, block)) {
    /* An unopened subsystem: a double frame. */
    agsafeset(n, "peripheries", "2", "");
  }
  xmlFree(type);
  names_free(&in);
  names_free(&out);
  d->o->blocks++;
}

/* A subsystem's own port, drawn inside its frame. */
static void port_node(drawing *d, Agraph_t *g, const char *path, const char *pname,
                      int inport) {
  char id[600];
  snprintf(id, sizeof id, "%s/%s/%s", path, inport ? "in" : "out", pname);
  Agnode_t *n = agnode(g, id, 1);
  agsafeset(n, "label", (char *)pname, "");
  agsafeset(n, "shape", "cds", "");
  agsafeset(n, "style", "filled", "");
  agsafeset(n, "fillcolor", inport ? "#d8e6f5" : "#f5e2cc", "");
  agsafeset(n, "class", "port", "");
  d->o->ports++;
}

static void scope_path(char *buf, size_t len, const char *prefix, const char *name) {
  if (prefix && *prefix)
    snprintf(buf, len, "%s.%s", prefix, name);
  else
    snprintf(buf, len, "%s", name);
}

/* The block element called name in scope, or NULL. */
static xmlNode *find_block(const xmlNode *scope, const char *name) {
  for (xmlNode *c = scope->children; c; c = c->next) {
    if (!is_element(c, "block")) continue;
    char *n = fdc_attr(c, "name");
    int same = n && strcmp(n, name) == 0;
    xmlFree(n);
    if (same) return c;
  }
  return NULL;
}

static int opened(const drawing *d, int level) {
  return d->o->depth < 0 || level < d->o->depth;
}

/*
 * The node (and record port) one end of a connection in scope attaches to:
 * the scope's own port (no dot), a port of a block, or the port node
 * inside an opened subsystem's frame.
 */
static Agnode_t *endpoint(drawing *d, const xmlNode *scope, const char *prefix, int level,
                          const char *ref, int head, char *port, size_t plen) {
  char blk[256], path[600], id[900];
  const char *p;
  split_ref(ref, blk, sizeof blk, &p);
  port[0] = '\0';
  if (!p) {
    /* The scope's own inport (a source) or outport (a destination). */
    snprintf(id, sizeof id, "%s/%s/%s", prefix, head ? "out" : "in", blk);
    return agnode(d->root, id, 0);
  }
  char pn[256];
  snprintf(pn, sizeof pn, "%.*s", (int)strcspn(p, ".["), p);
  scope_path(path, sizeof path, prefix, blk);
  xmlNode *b = find_block(scope, blk);
  if (b && definition(d, b) && opened(d, level)) {
    snprintf(id, sizeof id, "%s/%s/%s", path, head ? "in" : "out", pn);
    return agnode(d->root, id, 0);
  }
  snprintf(port, plen, "%s%s:%s", head ? "i_" : "o_", pn, head ? "w" : "e");
  return agnode(d->root, path, 0);
}

static void draw_scope(drawing *d, Agraph_t *g, const xmlNode *scope, const char *prefix,
                       int level);

static void open_subsystem(drawing *d, Agraph_t *g, const xmlNode *def, const char *path,
                           const char *bname, const char *type, int level) {
  char cname[700], label[700];
  snprintf(cname, sizeof cname, "cluster_%s", path);
  Agraph_t *c = agsubg(g, cname, 1);
  snprintf(label, sizeof label, "Level %d: %s (%s)", level + 1, bname, type);
  agsafeset(c, "label", label, "");
  agsafeset(c, "style", "rounded,filled", "");
  agsafeset(c, "fillcolor", (char *)frame_colour[level % 4], "");
  agsafeset(c, "color", "#7a8799", "");
  agsafeset(c, "class", "subsystem", "");
  d->o->subsystems++;
  for (xmlNode *p = def->children; p; p = p->next)
    if (is_element(p, "inport") || is_element(p, "outport")) {
      char *pn = fdc_attr(p, "name");
      if (pn) port_node(d, c, path, pn, is_element(p, "inport"));
      xmlFree(pn);
    }
  draw_scope(d, c, def, path, level + 1);
}

static void draw_scope(drawing *d, Agraph_t *g, const xmlNode *scope, const char *prefix,
                       int level) {
  for (xmlNode *b = scope->children; b; b = b->next) {
    if (!is_element(b, "block")) continue;
    char *bname = fdc_attr(b, "name"), *type = fdc_attr(b, "type");
    char path[600];
    scope_path(path, sizeof path, prefix, bname ? bname : "?");
    xmlNode *def = definition(d, b);
    if (def && opened(d, level))
      open_subsystem(d, g, def, path, bname ? bname : "?", type ? type : "?", level);
    else
      block_node(d, g, scope, b, path, bname ? bname : "?");
    xmlFree(bname);
    xmlFree(type);
  }
  for (xmlNode *c = scope->children; c; c = c->next) {
    if (!is_element(c, "connect")) continue;
    char *from = fdc_attr(c, "from"), *to = fdc_attr(c, "to");
    char tport[300], hport[300];
    Agnode_t *t =
        from ? endpoint(d, scope, prefix, level, from, 0, tport, sizeof tport) : NULL;
    Agnode_t *h =
        to ? endpoint(d, scope, prefix, level, to, 1, hport, sizeof hport) : NULL;
    if (t && h) {
      char ename[32];
      snprintf(ename, sizeof ename, "c%d", d->edges++);
      Agedge_t *e = agedge(d->root, t, h, ename, 1);
      /* The signal: the driving port's name (its block's, for a subsystem
         inport). */
      const char *dot = strchr(from, '.');
      /* xlabel: labels placed after the layout. Graphviz 2.42 frees memory
         twice laying out labelled edges between nodes of one rank inside
         nested clusters (dot_position, flat_edges). */
      agsafeset(e, "xlabel", (char *)(dot ? dot + 1 : from), "");
      agsafeset(e, "tooltip", from, "");
      agsafeset(e, "class", "connection", "");
      if (tport[0]) agsafeset(e, "tailport", tport, "");
      if (hport[0]) agsafeset(e, "headport", hport, "");
      d->o->connections++;
    }
    xmlFree(from);
    xmlFree(to);
  }
}

static const char *const formats[] = {"svg", "svg", "pdf", "pdf", "png", "png",
                                      "dot", "dot", "gv",  "dot", NULL};

/* The scope --focus names, with its path; NULL with err. */
static xmlNode *focus_scope(const drawing *d, const char *focus, char *type, size_t tlen,
                            char *err, size_t len) {
  xmlNode *scope = d->l->top;
  const char *p = focus;
  while (*p) {
    size_t k = strcspn(p, ".");
    char name[256];
    snprintf(name, sizeof name, "%.*s", (int)k, p);
    xmlNode *b = find_block(scope, name);
    xmlNode *def = b ? definition(d, b) : NULL;
    if (!def) {
      snprintf(err, len, "--focus %s: %s", focus,
               b ? "is a block, not a subsystem" : "no such subsystem");
      return NULL;
    }
    char *t = fdc_attr(b, "type");
    snprintf(type, tlen, "%s", t ? t : "");
    xmlFree(t);
    scope = def;
    p += k;
    if (*p == '.') p++;
  }
  return scope;
}

int fdc_draw(const fdc_loader *l, fdc_draw_opts *o, const char *path, char *err,
             size_t len) {
  const char *format = fdc_format_for(path, formats, err, len);
  if (!format) return -1;
  drawing d = {l, o, NULL, 0};
  o->blocks = o->ports = o->connections = o->subsystems = 0;
  d.root = agopen("diagram", Agdirected, NULL);
  if (!d.root) {
    snprintf(err, len, "out of memory");
    return -1;
  }
  agattr(d.root, AGRAPH, "rankdir", "LR");
  agattr(d.root, AGRAPH, "fontname", "Helvetica");
  agattr(d.root, AGRAPH, "fontsize", "12");
  agattr(d.root, AGRAPH, "nodesep", "0.2");
  agattr(d.root, AGRAPH, "ranksep", "0.45");
  agattr(d.root, AGRAPH, "labelloc", "t");
  agattr(d.root, AGNODE, "shape", "record");
  agattr(d.root, AGNODE, "fontname", "Helvetica");
  agattr(d.root, AGNODE, "fontsize", "9");
  agattr(d.root, AGNODE, "style", "filled");
  agattr(d.root, AGNODE, "fillcolor", "white");
  agattr(d.root, AGNODE, "height", "0.3");
  agattr(d.root, AGEDGE, "fontname", "Helvetica");
  agattr(d.root, AGEDGE, "fontsize", "8");
  agattr(d.root, AGEDGE, "arrowsize", "0.6");
  agattr(d.root, AGEDGE, "color", "#44546a");
  int rc = -1;
  GVC_t *gvc = NULL;
  fdc_outfile of = {0};
  if (o->focus) {
    char type[256], title[700];
    xmlNode *scope = focus_scope(&d, o->focus, type, sizeof type, err, len);
    if (!scope) goto done;
    snprintf(title, sizeof title, "%s: %s (%s)", o->title ? o->title : "", o->focus,
             type);
    agsafeset(d.root, "label", title, "");
    for (xmlNode *p = scope->children; p; p = p->next)
      if (is_element(p, "inport") || is_element(p, "outport")) {
        char *pn = fdc_attr(p, "name");
        if (pn) port_node(&d, d.root, o->focus, pn, is_element(p, "inport"));
        xmlFree(pn);
      }
    draw_scope(&d, d.root, scope, o->focus, 0);
  } else {
    agsafeset(d.root, "label", (char *)(o->title ? o->title : ""), "");
    draw_scope(&d, d.root, l->top, "", 0);
  }
  gvc = gvContext();
  if (!gvc || gvLayout(gvc, d.root, "dot") != 0) {
    snprintf(err, len, "the layout failed");
    goto done;
  }
  if (fdc_outfile_begin(&of, path, err, len) != 0) {
    gvFreeLayout(gvc, d.root);
    goto done;
  }
  errno = 0;
  if (gvRenderFilename(gvc, d.root, format, of.tmp) != 0) {
    snprintf(err, len, "%s: could not write the %s picture", path, format);
    fdc_outfile_abandon(&of);
  } else {
    rc = fdc_outfile_commit(&of, err, len);
  }
  gvFreeLayout(gvc, d.root);
done:
  agclose(d.root);
  if (gvc) gvFreeContext(gvc);
  return rc;
}

static const char draw_help[] =
    "usage: fdcrun draw DIAGRAM.xml -o FILE.svg|.pdf|.png|.dot [options]\n"
    "\n"
    "Draws the diagram with Graphviz: blocks with their ports, connections\n"
    "labelled with their signals, subsystems as frames (FDC's Level 1, Level 2).\n"
    "\n"
    "  -o FILE            the picture; its extension chooses the format\n"
    "  --depth N          open subsystems N levels deep (0: the top level only;\n"
    "                     default: all)\n"
    "  --focus PATH       draw the inside of one subsystem (e.g. beaver.aero)\n"
    "  -I DIR             add DIR to the library path\n";

typedef struct draw_args {
  int depth;
  const char *focus;
} draw_args;

static int draw_extra(void *ctx, const char *opt, const char *arg) {
  draw_args *a = ctx;
  if (strcmp(opt, "--depth") == 0) {
    double v;
    if (!arg) {
      fprintf(stderr, "fdcrun: --depth needs a value\n");
      return -1;
    }
    if (fdc_cli_number(opt, arg, &v) != 0) return -1;
    if (v < 0 || v > 1000 || v != (int)v) {
      fprintf(stderr, "fdcrun: --depth must be a whole number from 0, got %s\n", arg);
      return -1;
    }
    a->depth = (int)v;
    return 2;
  }
  if (strcmp(opt, "--focus") == 0) {
    if (!arg) {
      fprintf(stderr, "fdcrun: --focus needs a value\n");
      return -1;
    }
    a->focus = arg;
    return 2;
  }
  return 0;
}

static const fdc_option draw_options[] = {
    {"depth", 0, "N", "open subsystems N levels deep (0: the top level only)",
     draw_extra},
    {"focus", 0, "PATH", "draw the inside of one subsystem (e.g. beaver.aero)",
     draw_extra},
    {NULL, 0, NULL, NULL, NULL},
};

const fdc_option *fdc_draw_options(void) { return draw_options; }

int fdc_cmd_draw(int argc, char **argv) {
  draw_args a = {-1, NULL};
  fdc_cli cli;
  memset(&cli, 0, sizeof cli);
  cli.extra = draw_options;
  cli.command = "draw";
  cli.extra_ctx = &a;
  int rc = fdc_cli_parse_more(&cli, argc, argv);
  if (rc != 0) {
    if (rc > 0) fputs(draw_help, stdout);
    fdc_cli_free(&cli);
    return rc > 0 ? FDC_OK : FDC_ERR_USAGE;
  }
  int status = FDC_ERR_USAGE;
  char err[1200];
  if (!cli.run.output) {
    fprintf(stderr, "fdcrun: draw: give -o FILE (see fdcrun draw --help)\n");
    goto out;
  }
  if (!fdc_format_for(cli.run.output, formats, err, sizeof err)) {
    fprintf(stderr, "fdcrun: draw: %s\n", err);
    goto out;
  }
  fdc_diag diag;
  fdc_diag_init(&diag, stderr);
  fdc_loader l;
  status = FDC_ERR_DIAGRAM;
  if (fdc_loader_load(&l, cli.diagram, cli.lib_dirs, cli.nlib_dirs, &diag) == 0) {
    /* Only a diagram that builds is drawn: its errors are reported located. */
    fdc_build_options bo = {.overrides = cli.sets, .noverrides = cli.nsets};
    fdc_netlist nl;
    memset(&nl, 0, sizeof nl);
    fdc_model *m = NULL;
    if (fdc_netlist_from_xml(&nl, &l, cli.sets, cli.nsets, &diag) == 0)
      m = fdc_build(&nl, &bo, &diag);
    fdc_netlist_free(&nl);
    if (m) {
      char *title = fdc_attr(l.top, "name");
      fdc_draw_opts o = {a.depth, a.focus, title, 0, 0, 0, 0};
      if (fdc_draw(&l, &o, cli.run.output, err, sizeof err) != 0) {
        fprintf(stderr, "fdcrun: draw: %s\n", err);
        status = strstr(err, "--focus") ? FDC_ERR_USAGE : FDC_ERR_IO;
      } else {
        printf("%s: %d blocks, %d connections, %d subsystems opened\n", cli.run.output,
               o.blocks, o.connections, o.subsystems);
        status = FDC_OK;
      }
      xmlFree(title);
      fdc_model_free(m);
    }
  }
  fdc_loader_free(&l);
out:
  fdc_cli_free(&cli);
  return status;
}
