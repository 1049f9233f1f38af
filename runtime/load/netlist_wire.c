/* netlist_wire.c: each input's driver through the subsystem ports, the ports as
   other names, and the settings as text (see xml_builder.h). */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "instance.h"
#include "suggest.h"
#include "value.h"
#include "xml_builder.h"

char *nx_endpoint_name(builder *bd, int e) {
  endpoint *ep = &bd->eps[e];
  char pb[64];
  if (ep->kind == EP_PRIM_IN || ep->kind == EP_PRIM_OUT) {
    fdc_net_block *mb = &bd->nl->blocks[ep->owner];
    const char *pn = ep->kind == EP_PRIM_IN
                         ? fdc_input_name(&mb->b, ep->port, pb, sizeof pb)
                         : fdc_output_name(&mb->b, ep->port, pb, sizeof pb);
    return nx_join_path(mb->path, pn);
  }
  scope *sc = &bd->scopes[ep->owner];
  return nx_join_path(sc->path, ep->kind == EP_SUB_IN ? sc->in_names[ep->port]
                                                      : sc->out_names[ep->port]);
}

/* The same for a message, cut to fit buf. */
void nx_describe_endpoint(builder *bd, int e, char *buf, size_t len) {
  char *name = nx_endpoint_name(bd, e);
  snprintf(buf, len, "%s", name ? name : "?");
  free(name);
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

/* Sets a place from a node (NULL: none); 0, or -1 when out of memory. */
static int place_of(builder *bd, const xmlNode *n, fdc_net_place *p) {
  p->file = NULL;
  p->line = 0;
  if (!n) return 0;
  p->file = strdup(fdc_node_file(n));
  p->line = fdc_node_line(n);
  return p->file ? 0 : nx_out_of_memory(bd);
}

/* Each primitive input's driver, followed through the subsystem ports. */
int nx_wire(builder *bd) {
  fdc_netlist *m = bd->nl;
  int rc = 0;
  bd->drv_memo = malloc(((size_t)bd->neps + 1) * 2 * sizeof(int));
  for (int e = 0; bd->drv_memo && e < 2 * bd->neps; e++)
    bd->drv_memo[e] = -3;
  /* Drivers of every primitive input. */
  for (int b = 0; b < m->nblocks; b++) {
    fdc_net_block *mb = &m->blocks[b];
    for (int i = 0; i < mb->b.nin; i++) {
      int e = bd->in_base[b] + i, last;
      int drv = trace_driver(bd, e, &last);
      char name[300];
      nx_describe_endpoint(bd, e, name, sizeof name);
      if (drv < 0) {
        if (last == e) {
          fdc_error_at(bd->diag, mb->file, mb->line, "input '%s' has no driver", name);
          nx_note_block_instances(bd, b);
        } else if (drv == -2) {
          char port[300];
          nx_describe_endpoint(bd, last, port, sizeof port);
          const xmlNode *at = bd->eps[last].via;
          fdc_error_at(bd->diag, fdc_node_file(at), fdc_node_line(at),
                       "input '%s' has no driver: subsystem ports are wired in a ring "
                       "(through '%s') that no block output feeds",
                       name, port);
        } else {
          char port[300];
          nx_describe_endpoint(bd, last, port, sizeof port);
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
      } else {
        endpoint *dp = &bd->eps[drv];
        mb->in[i].block = dp->owner;
        mb->in[i].port = dp->port;
        if (place_of(bd, bd->eps[e].via, &mb->in[i].via) != 0) return -1;
      }
    }
  }
  return rc;
}

/* Subsystem ports become other names of the outputs they carry. */
int nx_collect_aliases(builder *bd) {
  fdc_netlist *nl = bd->nl;
  nl->aliases = calloc((size_t)bd->neps + 1, sizeof *nl->aliases);
  if (!nl->aliases) return nx_out_of_memory(bd);
  for (int e = 0; e < bd->neps; e++) {
    endpoint *ep = &bd->eps[e];
    if (ep->kind != EP_SUB_IN && ep->kind != EP_SUB_OUT) continue;
    int last;
    int drv = trace_driver(bd, e, &last);
    if (drv < 0) continue;
    fdc_net_alias *a = &nl->aliases[nl->naliases++];
    a->name = nx_endpoint_name(bd, e);
    a->block = bd->eps[drv].owner;
    a->port = bd->eps[drv].port;
    a->inport = ep->kind == EP_SUB_IN;
    a->width = ep->width;
    char *el = fdc_attr(ep->decl, "elements");
    a->elements = el ? strdup(el) : NULL;
    xmlFree(el);
    char *units = fdc_attr(ep->decl, "units"), *doc = fdc_attr(ep->decl, "doc");
    a->units = units ? strdup(units) : NULL;
    a->doc = doc ? strdup(doc) : NULL;
    int lost = (units && !a->units) || (doc && !a->doc);
    xmlFree(units);
    xmlFree(doc);
    if (!a->name || (el && !a->elements) || lost ||
        place_of(bd, ep->decl, &a->decl) != 0 || place_of(bd, ep->via, &a->via) != 0)
      return nx_out_of_memory(bd);
  }
  return 0;
}

/* Every attribute of el into a setting of list. 0, or -1. */
static int read_setting(builder *bd, const xmlNode *el, fdc_net_setting **list, int *n) {
  fdc_net_setting *s =
      fdc_netlist_new_setting(list, n, fdc_node_file(el), fdc_node_line(el));
  if (!s) return nx_out_of_memory(bd);
  for (const xmlAttr *a = el->properties; a; a = a->next) {
    char *text = fdc_attr(el, (const char *)a->name);
    int rc = text ? fdc_net_setting_add(s, (const char *)a->name, text) : 0;
    xmlFree(text);
    if (rc != 0) return nx_out_of_memory(bd);
  }
  return 0;
}

/* The <experiment>, <log> and <stop> elements, as text. */
int nx_read_settings(builder *bd, const xmlNode *top) {
  fdc_netlist *nl = bd->nl;
  for (const xmlNode *el = top->children; el; el = el->next) {
    int rc = 0;
    if (nx_is_el(el, "experiment")) {
      rc = read_setting(bd, el, &nl->experiments, &nl->nexperiments);
    } else if (nx_is_el(el, "stop")) {
      rc = read_setting(bd, el, &nl->stops, &nl->nstops);
    } else if (nx_is_el(el, "log")) {
      nl->has_log = 1;
      for (const xmlNode *s = el->children; s && rc == 0; s = s->next) {
        if (!nx_is_el(s, "signal")) continue;
        char *ref = fdc_attr(s, "ref");
        if (fdc_netlist_add_log(nl, ref, fdc_node_file(s), fdc_node_line(s)) != 0)
          rc = nx_out_of_memory(bd);
        xmlFree(ref);
      }
    }
    if (rc != 0) return -1;
  }
  return 0;
}
