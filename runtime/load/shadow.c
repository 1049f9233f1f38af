/* shadow.c: names that would hide one another (see shadow.h). */
#include "shadow.h"

#include <stdlib.h>
#include <string.h>

#include "fdc/registry.h"
#include "loader.h"
#include "names.h"

static int is_el(const xmlNode *n, const char *name) {
  return n->type == XML_ELEMENT_NODE && xmlStrcmp(n->name, (const xmlChar *)name) == 0;
}

static int is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

/* elements= of port: each name once. */
static int check_elements(const xmlNode *port, fdc_diag *diag) {
  char *text = fdc_attr(port, "elements");
  if (!text) return 0;
  fdc_name_index ix = {0};
  int rc = 0, k = 0;
  for (char *c = text; *c;) {
    while (is_space(*c))
      c++;
    if (!*c) break;
    char *name = c;
    while (*c && !is_space(*c))
      c++;
    if (*c) *c++ = '\0';
    k++;
    int before = fdc_name_add(&ix, name, k);
    if (before == -2) {
      fdc_error_at(diag, fdc_node_file(port), fdc_node_line(port), "out of memory");
      rc = -1;
      break;
    }
    if (before >= 0) {
      fdc_error_at(diag, fdc_node_file(port), fdc_node_line(port),
                   "elements: '%s' names elements %d and %d; a name.%s would mean only "
                   "the first: give each element its own name",
                   name, before, k, name);
      rc = -1;
      break;
    }
  }
  fdc_name_index_free(&ix);
  xmlFree(text);
  return rc;
}

int fdc_check_shadowing(const xmlNode *def, fdc_diag *diag) {
  int rc = 0;
  char *type = fdc_attr(def, "type");
  if (type && fdc_find_block_type(type)) {
    fdc_error_at(diag, fdc_node_file(def), fdc_node_line(def),
                 "subsystem type '%s' is the name of a built-in block type, which would "
                 "be used instead of this definition: rename the subsystem",
                 type);
    rc = -1;
  }
  xmlFree(type);
  /* Inports by name; an outport of one of those names is the shadow (two
     ports of one kind are the builder's "declared twice"). */
  fdc_name_index inports = {0};
  char **names = NULL;
  int nnames = 0;
  for (const xmlNode *n = def->children; n && rc != -2; n = n->next) {
    if (!is_el(n, "inport") && !is_el(n, "outport")) continue;
    if (check_elements(n, diag) != 0) rc = -1;
    if (!is_el(n, "inport")) continue;
    char *name = fdc_attr(n, "name");
    char **grown = name ? realloc(names, (size_t)(nnames + 1) * sizeof *names) : NULL;
    if (!grown) {
      xmlFree(name);
      rc = -2;
      break;
    }
    names = grown;
    names[nnames] = name;
    if (fdc_name_add(&inports, name, (int)fdc_node_line(n)) == -2) rc = -2;
    nnames++;
  }
  for (const xmlNode *n = def->children; n && rc != -2; n = n->next) {
    if (!is_el(n, "outport")) continue;
    char *name = fdc_attr(n, "name");
    int line = name ? fdc_name_find(&inports, name) : -1;
    if (line >= 0) {
      fdc_error_at(diag, fdc_node_file(n), fdc_node_line(n),
                   "outport '%s' has the name of the inport on line %d; a connection "
                   "from outside names only one of them: rename one",
                   name, line);
      rc = -1;
    }
    xmlFree(name);
  }
  if (rc == -2)
    fdc_error_at(diag, fdc_node_file(def), fdc_node_line(def), "out of memory");
  fdc_name_index_free(&inports);
  for (int i = 0; i < nnames; i++)
    xmlFree(names[i]);
  free(names);
  return rc == 0 ? 0 : -1;
}
