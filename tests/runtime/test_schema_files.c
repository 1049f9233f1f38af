/*
 * Every shipped XML file (diagrams, studies, libraries, aircraft data)
 * names docs/fdc.xsd as its schema, by a relative path that leads there,
 * and is valid against that schema as read from docs/ by libxml2 itself
 * (not through the loader). A file that breaks the schema is shown to be
 * refused by the same check, so the check can fail. Every element and
 * attribute the schema declares carries its documentation.
 */
#define _XOPEN_SOURCE 700
#include "harness.h"

#include <dirent.h>
#include <libgen.h>
#include <libxml/parser.h>
#include <libxml/xmlschemas.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static const char xsi_ns[] = "http://www.w3.org/2001/XMLSchema-instance";

static xmlSchemaPtr read_schema(void) {
  xmlSchemaParserCtxtPtr pc = xmlSchemaNewParserCtxt(FDC_SOURCE_DIR "/docs/fdc.xsd");
  assert_non_null(pc);
  xmlSchemaPtr s = xmlSchemaParse(pc);
  xmlSchemaFreeParserCtxt(pc);
  assert_non_null(s);
  return s;
}

static int valid(xmlSchemaPtr schema, xmlDoc *doc) {
  xmlSchemaValidCtxtPtr v = xmlSchemaNewValidCtxt(schema);
  assert_non_null(v);
  int rc = xmlSchemaValidateDoc(v, doc);
  xmlSchemaFreeValidCtxt(v);
  return rc == 0;
}

/* The file's root names a schema whose path, taken from the file's own
   directory, is docs/fdc.xsd. */
static void check_reference(const char *path, xmlDoc *doc) {
  xmlNode *root = xmlDocGetRootElement(doc);
  assert_non_null(root);
  xmlChar *loc = xmlGetNsProp(root, (const xmlChar *)"noNamespaceSchemaLocation",
                              (const xmlChar *)xsi_ns);
  if (!loc) fail_msg("%s: the root has no xsi:noNamespaceSchemaLocation", path);
  char dir[PATH_MAX], target[PATH_MAX * 2], real[PATH_MAX], want[PATH_MAX];
  snprintf(dir, sizeof dir, "%s", path);
  snprintf(target, sizeof target, "%s/%s", dirname(dir), (const char *)loc);
  xmlFree(loc);
  if (!realpath(target, real))
    fail_msg("%s: schema path %s does not exist", path, target);
  assert_non_null(realpath(FDC_SOURCE_DIR "/docs/fdc.xsd", want));
  if (strcmp(real, want) != 0) fail_msg("%s: schema path leads to %s", path, real);
}

/* Checks every *.xml under dir (recursively); returns how many. */
static int check_tree(xmlSchemaPtr schema, const char *dir) {
  DIR *d = opendir(dir);
  if (!d) fail_msg("cannot open %s", dir);
  int n = 0;
  struct dirent *e;
  while ((e = readdir(d)) != NULL) {
    if (e->d_name[0] == '.') continue;
    char path[PATH_MAX];
    snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
    struct stat st;
    assert_int_equal(stat(path, &st), 0);
    if (S_ISDIR(st.st_mode)) {
      n += check_tree(schema, path);
      continue;
    }
    size_t len = strlen(e->d_name);
    if (len < 4 || strcmp(e->d_name + len - 4, ".xml") != 0) continue;
    xmlDoc *doc = xmlReadFile(path, NULL, XML_PARSE_NONET);
    if (!doc) fail_msg("%s: not well-formed", path);
    check_reference(path, doc);
    if (!valid(schema, doc)) fail_msg("%s: not valid against docs/fdc.xsd", path);
    xmlFreeDoc(doc);
    n++;
  }
  closedir(d);
  return n;
}

static void test_shipped_files_are_valid(void **state) {
  (void)state;
  xmlSchemaPtr schema = read_schema();
  /* Each shipped directory holds files of its kind: at least the
     diagrams beaver and f16, the 15 examples, 2 studies, 4 libraries and
     the 3 aircraft data files as shipped. */
  int diagrams = check_tree(schema, FDC_SOURCE_DIR "/diagrams");
  int lib = check_tree(schema, FDC_SOURCE_DIR "/lib");
  assert_true(diagrams >= 3 + 15 + 2);
  assert_true(lib >= 4 + 3);
  xmlSchemaFree(schema);
}

static void test_an_invalid_file_is_refused(void **state) {
  (void)state;
  xmlSchemaPtr schema = read_schema();
  static const char good[] =
      "<diagram xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\""
      " xsi:noNamespaceSchemaLocation=\"fdc.xsd\"><block type=\"Gain\" "
      "name=\"g\"/></diagram>";
  static const char bad[] = "<diagram><block type=\"Gain\" nmae=\"g\"/></diagram>";
  xmlDoc *doc = xmlReadMemory(good, (int)strlen(good), "good.xml", NULL, XML_PARSE_NONET);
  assert_non_null(doc);
  assert_true(valid(schema, doc));
  xmlFreeDoc(doc);
  doc = xmlReadMemory(bad, (int)strlen(bad), "bad.xml", NULL, XML_PARSE_NONET);
  assert_non_null(doc);
  assert_false(valid(schema, doc));
  xmlFreeDoc(doc);
  xmlSchemaFree(schema);
}

static int is_xs(const xmlNode *n, const char *name) {
  return n->type == XML_ELEMENT_NODE && xmlStrcmp(n->name, (const xmlChar *)name) == 0;
}

/* Counts the declarations under n that lack xs:annotation/xs:documentation. */
static int undocumented(const xmlNode *n, int *declared) {
  int missing = 0;
  for (const xmlNode *c = n->children; c; c = c->next) {
    if (c->type != XML_ELEMENT_NODE) continue;
    if ((is_xs(c, "element") || is_xs(c, "attribute")) &&
        xmlHasProp(c, (const xmlChar *)"name")) {
      (*declared)++;
      int documented = 0;
      for (const xmlNode *a = c->children; a; a = a->next)
        if (is_xs(a, "annotation"))
          for (const xmlNode *d = a->children; d; d = d->next)
            if (is_xs(d, "documentation") && d->children && d->children->content &&
                d->children->content[0])
              documented = 1;
      if (!documented) {
        xmlChar *name = xmlGetProp(c, (const xmlChar *)"name");
        print_message("fdc.xsd:%ld: %s '%s' has no documentation\n", xmlGetLineNo(c),
                      (const char *)c->name, (const char *)name);
        xmlFree(name);
        missing++;
      }
    }
    missing += undocumented(c, declared);
  }
  return missing;
}

static void test_every_declaration_is_documented(void **state) {
  (void)state;
  xmlDoc *doc = xmlReadFile(FDC_SOURCE_DIR "/docs/fdc.xsd", NULL, XML_PARSE_NONET);
  assert_non_null(doc);
  int declared = 0;
  assert_int_equal(undocumented(xmlDocGetRootElement(doc), &declared), 0);
  /* the five root elements and their attributes at least */
  assert_true(declared > 100);
  xmlFreeDoc(doc);
}

int main(void) {
  const struct CMUnitTest tests[] = {
      cmocka_unit_test(test_shipped_files_are_valid),
      cmocka_unit_test(test_an_invalid_file_is_refused),
      cmocka_unit_test(test_every_declaration_is_documented),
  };
  return cmocka_run_group_tests(tests, NULL, NULL);
}
