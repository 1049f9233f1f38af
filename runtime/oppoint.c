/* oppoint.c: reading operating-point files (see oppoint.h). */
#include "oppoint.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "loader.h"
#include "number.h"
#include "opvars.h"

int fdc_input_slot(fdc_model *m, const char *name, double **value, char *err,
                   size_t len) {
  int s, e;
  if (fdc_model_find_signal(m, name, &s, &e, err, len) != 0) return -1;
  const fdc_signal *sg = &m->signals[s];
  const fdc_model_block *mb = &m->blocks[sg->block];
  if (!fdc_input_element(m, s, 0)) {
    snprintf(err, len, "'%s' is an output of %s block '%s'; inputs are Constant elements",
             name, mb->b.type->name, mb->path);
    return -1;
  }
  if (e < 0) {
    if (sg->width != 1) {
      snprintf(err, len, "'%s' has %d elements; name one", name, sg->width);
      return -1;
    }
    e = 0;
  }
  /* A Constant's output is its parameter's storage, so the value written
     there is the input that every reader sees; nothing copies it. */
  *value = fdc_input_element(m, s, e);
  return 0;
}

int fdc_oppoint_apply(fdc_model *m, const char *path, fdc_diag *diag) {
  xmlDoc *doc = fdc_read_xml_file(path, "operating-point", diag);
  if (!doc) return -1;
  int rc = 0;
  for (xmlNode *n = xmlDocGetRootElement(doc)->children; n; n = n->next) {
    if (n->type != XML_ELEMENT_NODE) continue;
    int is_state = xmlStrcmp(n->name, (const xmlChar *)"state") == 0;
    int is_input = xmlStrcmp(n->name, (const xmlChar *)"input") == 0;
    if (!is_state && !is_input) continue;
    /* Each wrong name costs a nearest-name search: a file of thousands
       must not take hours to refuse. */
    if (diag->errors > 50) break;
    char *name = fdc_attr(n, "name");
    char *text = fdc_attr(n, "value");
    double v = 0;
    char err[600];
    if (fdc_number_parse(text ? text : "", &v, err, sizeof err) != 0) {
      fdc_error_at(diag, path, fdc_node_line(n), "'%s': value %s", name, err);
      rc = -1;
    } else if (is_state) {
      int k = fdc_model_find_state(m, name);
      if (k < 0) {
        fdc_error_at(diag, path, fdc_node_line(n), "the diagram has no state '%s'", name);
        rc = -1;
      } else {
        m->x0[k] = v;
      }
    } else {
      double *slot;
      if (fdc_input_slot(m, name, &slot, err, sizeof err) != 0) {
        fdc_error_at(diag, path, fdc_node_line(n), "%s", err);
        rc = -1;
      } else {
        *slot = v;
      }
    }
    xmlFree(name);
    xmlFree(text);
  }
  xmlFreeDoc(doc);
  return rc;
}
