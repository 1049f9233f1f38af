/*
 * shadow.h: names in a subsystem definition that would hide one another.
 * Each is refused, located, as the definition is read (once, however often
 * the subsystem is used):
 *   - a subsystem type that is also a built-in block type (the built-in
 *     would be used and the definition silently ignored);
 *   - an inport and an outport of the same name (connections to the name
 *     would reach one of them only);
 *   - a port's elements= naming one element twice (name.V would mean the
 *     first).
 */
#ifndef FDC_SHADOW_H
#define FDC_SHADOW_H

#include <libxml/tree.h>

#include "diag.h"

/* 0, or -1 after reporting each problem of the <subsystem> element def. */
int fdc_check_shadowing(const xmlNode *def, fdc_diag *diag);

#endif
