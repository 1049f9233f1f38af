/*
 * netlist_xml.h: a loaded diagram's XML into a netlist.
 *
 * Takes the loader's parsed documents (loader.h) and the command line's
 * --set values. Gives a netlist (netlist.h): the subsystem hierarchy
 * flattened into primitive instances, every parameter's text found
 * (inline, ref= to a subsystem parameter or a data entry, --set) and
 * parsed, every input's driver followed through the subsystem ports, and
 * the <experiment>, <log> and <stop> elements as text. Besides the
 * loader, this is the only code that reads XML. Every problem is reported
 * located at the element that causes it.
 */
#ifndef FDC_NETLIST_XML_H
#define FDC_NETLIST_XML_H

#include "loader.h"
#include "netlist.h"

/* A --set PATH.PARAM=VALUE from the command line. */
typedef struct fdc_override {
  const char *key;   /* "ac.aero.AM" */
  const char *value; /* the text */
  int used;
} fdc_override;

/* Fills nl (which the caller frees with fdc_netlist_free in any case).
   0, or -1 after reporting every error found to diag. */
int fdc_netlist_from_xml(fdc_netlist *nl, const fdc_loader *l, fdc_override *overrides,
                         int noverrides, fdc_diag *diag);

#endif
