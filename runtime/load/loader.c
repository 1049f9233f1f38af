/*
 * loader.c: safe reading of diagram, library and data files (see loader.h).
 */
#define _DEFAULT_SOURCE
#include "loader.h"

#include "install_dir.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <libxml/parser.h>
#include <libxml/xmlschemas.h>

#include "shadow.h"

extern const char fdc_schema_text[];

const char *fdc_node_file(const xmlNode *n) {
  return n && n->doc && n->doc->URL ? (const char *)n->doc->URL : "?";
}

long fdc_node_line(const xmlNode *n) { return n ? xmlGetLineNo((xmlNode *)n) : 0; }

char *fdc_attr(const xmlNode *n, const char *name) {
  return (char *)xmlGetProp((xmlNode *)n, (const xmlChar *)name);
}

/* Why a path cannot be opened, in the user's terms. */
static const char *path_problem(int err) {
  switch (err) {
  case ENOENT:
    return "file not found";
  case ELOOP:
    return "its symbolic links form a loop (or are nested too deep)";
  case ENOTDIR:
    return "a part of the path is not a directory";
  case EACCES:
    return "permission denied";
  case ENAMETOOLONG:
    return "the path is too long";
  default:
    return strerror(err);
  }
}

/* ---- libxml2 error capture ------------------------------------------- */

typedef struct capture {
  fdc_diag *diag;
  const char *file;
  int reported;
} capture;

static void report_xml_error(void *ctx, xmlErrorPtr e) {
  capture *c = ctx;
  if (!e || e->level == XML_ERR_WARNING) return;
  /* libxml2 repeats itself after the first fatal error; one is enough. */
  if (c->reported >= 5) return;
  c->reported++;
  char msg[600];
  snprintf(msg, sizeof msg, "%s", e->message ? e->message : "malformed XML");
  /* libxml2's limits name its own options; say what the file did. */
  char *huge = strstr(msg, " use XML_PARSE_HUGE option");
  if (huge) *huge = '\0';
  int depth;
  if (sscanf(msg, "Excessive depth in document: %d", &depth) == 1)
    snprintf(msg, sizeof msg, "elements nested more than %d deep", depth);
  size_t n = strlen(msg);
  while (n > 0 && (msg[n - 1] == '\n' || msg[n - 1] == ' '))
    msg[--n] = '\0';
  const char *file = e->file ? e->file : c->file;
  fdc_error_at(c->diag, file, e->line, "%s", msg);
}

static void reject_dtd(void *ctx, const xmlChar *name, const xmlChar *ext,
                       const xmlChar *sys) {
  xmlParserCtxtPtr p = ctx;
  capture *c = p->_private;
  fdc_error_at(c->diag, c->file, xmlSAX2GetLineNumber(ctx),
               "document type declarations (DTDs, entities) are not allowed");
  c->reported = 99;
  xmlStopParser(p);
}

/* ---- reading ----------------------------------------------------------- */

static int read_limited(const char *path, char **buf, size_t *len, fdc_diag *diag) {
  /* Non-blocking, so that a FIFO or a device is refused below instead of
     waiting for a writer. */
  int fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  FILE *f = fd >= 0 ? fdopen(fd, "rb") : NULL;
  if (!f) {
    fdc_error_at(diag, path, 0, "cannot open: %s", path_problem(errno));
    fdc_diag_blame_file(diag);
    if (fd >= 0) close(fd);
    return -1;
  }
  struct stat st;
  if (fstat(fileno(f), &st) != 0 || !S_ISREG(st.st_mode)) {
    fdc_error_at(diag, path, 0, "not a regular file");
    fclose(f);
    return -1;
  }
  if (st.st_size > FDC_MAX_FILE_BYTES) {
    fdc_error_at(diag, path, 0, "file is %lld bytes; at most %ld are read",
                 (long long)st.st_size, FDC_MAX_FILE_BYTES);
    fclose(f);
    return -1;
  }
  size_t cap = (size_t)st.st_size + 1;
  char *data = malloc(cap);
  if (!data) {
    fclose(f);
    fdc_error_at(diag, path, 0, "out of memory");
    return -1;
  }
  size_t got = fread(data, 1, cap, f);
  int bad = ferror(f);
  fclose(f);
  if (bad || got > (size_t)st.st_size) {
    fdc_error_at(diag, path, 0, bad ? "read error" : "file grew while being read");
    free(data);
    return -1;
  }
  data[got] = '\0';
  *buf = data;
  *len = got;
  return 0;
}

static xmlSchemaPtr the_schema;

static void parse_schema(void) {
  xmlSchemaParserCtxtPtr pc =
      xmlSchemaNewMemParserCtxt(fdc_schema_text, (int)strlen(fdc_schema_text));
  the_schema = xmlSchemaParse(pc);
  xmlSchemaFreeParserCtxt(pc);
}

/* Parsed once, whichever thread asks first (batch workers load too). */
static xmlSchemaPtr shared_schema(void) {
  static pthread_once_t once = PTHREAD_ONCE_INIT;
  pthread_once(&once, parse_schema);
  return the_schema;
}

static int root_is(const xmlNode *root, const char *const *names) {
  for (int i = 0; names[i]; i++)
    if (xmlStrcmp(root->name, (const xmlChar *)names[i]) == 0) return 1;
  return 0;
}

/* Parses path; its root must be one of roots. NULL after reporting. */
static xmlDoc *parse_file(const char *path, const char *const *roots, fdc_diag *diag) {
  char *buf;
  size_t len;
  if (read_limited(path, &buf, &len, diag) != 0) return NULL;
  if (len > INT_MAX) {
    free(buf);
    return NULL;
  }
  capture cap = {diag, path, 0};
  xmlParserCtxtPtr p = xmlNewParserCtxt();
  if (!p) {
    free(buf);
    fdc_error_at(diag, path, 0, "out of memory");
    return NULL;
  }
  p->_private = &cap;
  p->sax->internalSubset = reject_dtd;
  xmlSetStructuredErrorFunc(&cap, report_xml_error);
  xmlDoc *doc = xmlCtxtReadMemory(p, buf, (int)len, path, NULL,
                                  XML_PARSE_NONET | XML_PARSE_NOERROR |
                                      XML_PARSE_NOWARNING | XML_PARSE_BIG_LINES);
  int ok = p->wellFormed && doc && cap.reported == 0;
  xmlFreeParserCtxt(p);
  free(buf);
  if (!ok) {
    if (cap.reported == 0) fdc_error_at(diag, path, 0, "malformed XML");
    xmlSetStructuredErrorFunc(NULL, NULL);
    xmlFreeDoc(doc);
    return NULL;
  }
  xmlNode *root = xmlDocGetRootElement(doc);
  if (!root || !root_is(root, roots)) {
    char want[200] = "";
    for (int i = 0; roots[i]; i++) {
      strncat(want, i ? (roots[i + 1] ? ", <" : " or <") : "<",
              sizeof want - strlen(want) - 1);
      strncat(want, roots[i], sizeof want - strlen(want) - 1);
      strncat(want, ">", sizeof want - strlen(want) - 1);
    }
    fdc_error_at(diag, path, root ? xmlGetLineNo(root) : 1,
                 "root element <%s> found where %s was expected",
                 root ? (const char *)root->name : "", want);
    xmlSetStructuredErrorFunc(NULL, NULL);
    xmlFreeDoc(doc);
    return NULL;
  }
  xmlSchemaPtr schema = shared_schema();
  if (!schema) {
    fdc_error_at(diag, NULL, 0, "internal: the built-in schema does not parse");
    xmlSetStructuredErrorFunc(NULL, NULL);
    xmlFreeDoc(doc);
    return NULL;
  }
  xmlSchemaValidCtxtPtr v = xmlSchemaNewValidCtxt(schema);
  xmlSchemaSetValidStructuredErrors(v, report_xml_error, &cap);
  int rc = xmlSchemaValidateDoc(v, doc);
  xmlSchemaFreeValidCtxt(v);
  xmlSetStructuredErrorFunc(NULL, NULL);
  if (rc != 0) {
    if (cap.reported == 0) fdc_error_at(diag, path, 0, "does not follow the fdc schema");
    xmlFreeDoc(doc);
    return NULL;
  }
  return doc;
}

xmlDoc *fdc_read_xml_file(const char *path, const char *root, fdc_diag *diag) {
  const char *roots[] = {root, NULL};
  return parse_file(path, roots, diag);
}

/* ---- paths ------------------------------------------------------------- */

static int inside(const char *real, const char *root) {
  size_t n = strlen(root);
  if (strncmp(real, root, n) != 0) return 0;
  return real[n] == '/' || real[n] == '\0' || (n > 0 && root[n - 1] == '/');
}

static int allowed(const fdc_loader *l, const char *real) {
  for (int i = 0; i < l->nroots; i++)
    if (inside(real, l->roots[i])) return 1;
  return 0;
}

/* -1 when dir cannot be resolved (errno says why), -2 after reporting
   that memory ran out. */
static int add_root(fdc_loader *l, const char *dir) {
  char real[PATH_MAX];
  if (!realpath(dir, real)) return -1;
  char **grown = realloc(l->roots, (size_t)(l->nroots + 1) * sizeof *grown);
  if (grown) l->roots = grown;
  char *copy = grown ? strdup(real) : NULL;
  if (!copy) {
    fdc_error_at(l->diag, NULL, 0, "out of memory");
    return -2;
  }
  l->roots[l->nroots++] = copy;
  return 0;
}

/* dir on the library path, and a root: as add_root. */
static int add_lib_dir(fdc_loader *l, const char *dir) {
  int rc = add_root(l, dir);
  if (rc != 0) return rc;
  char *copy = strdup(dir);
  if (!copy) {
    fdc_error_at(l->diag, NULL, 0, "out of memory");
    return -2;
  }
  l->lib_dirs[l->nlib_dirs++] = copy;
  return 0;
}

/* The directory part of path; NULL when out of memory. */
static char *dir_of(const char *path) {
  const char *slash = strrchr(path, '/');
  if (!slash) return strdup(".");
  if (slash == path) return strdup("/");
  size_t n = (size_t)(slash - path);
  char *d = malloc(n + 1);
  if (!d) return NULL;
  memcpy(d, path, n);
  d[n] = '\0';
  return d;
}

/* dir/name, or name when it is absolute; NULL when dir is (out of memory). */
static char *join(const char *dir, const char *name) {
  if (name[0] == '/') return strdup(name);
  if (!dir) return NULL;
  size_t n = strlen(dir) + strlen(name) + 2;
  char *p = malloc(n);
  if (!p) return NULL;
  snprintf(p, n, "%s/%s", dir, name);
  return p;
}

static int file_exists(const char *p) {
  struct stat st;
  return stat(p, &st) == 0;
}

/*
 * The path of the file an <include>/<data> element names, checked against
 * the roots. NULL after reporting.
 */
static char *resolve(fdc_loader *l, const xmlNode *el) {
  char *href = fdc_attr(el, "href");
  char *lib = fdc_attr(el, "lib");
  char *path = NULL;
  const char *what = (const char *)el->name;
  if ((href != NULL) == (lib != NULL)) {
    fdc_error_at(
        l->diag, fdc_node_file(el), fdc_node_line(el),
        "<%s> needs exactly one of href= (relative to this file) or lib= (on the "
        "library path)",
        what);
  } else if (href) {
    char *dir = dir_of(fdc_node_file(el));
    path = join(dir, href);
    free(dir);
    if (!path) {
      fdc_error_at(l->diag, fdc_node_file(el), fdc_node_line(el), "out of memory");
    } else if (!file_exists(path)) {
      fdc_error_at(l->diag, fdc_node_file(el), fdc_node_line(el), "%s '%s': %s", what,
                   href, path_problem(errno));
      free(path);
      path = NULL;
    }
  } else {
    int oom = 0, problem = ENOENT;
    for (int i = 0; i < l->nlib_dirs && !path && !oom; i++) {
      char *p = join(l->lib_dirs[i], lib);
      if (!p) {
        oom = 1;
      } else if (file_exists(p)) {
        path = p;
      } else {
        if (errno != ENOENT) problem = errno;
        free(p);
      }
    }
    if (oom)
      fdc_error_at(l->diag, fdc_node_file(el), fdc_node_line(el), "out of memory");
    else if (!path && problem != ENOENT)
      fdc_error_at(l->diag, fdc_node_file(el), fdc_node_line(el), "%s lib='%s': %s", what,
                   lib, path_problem(problem));
    else if (!path) {
      fdc_error_at(
          l->diag, fdc_node_file(el), fdc_node_line(el),
          "%s lib='%s': not found on the library path (%d director%s; add one with "
          "-I DIR)",
          what, lib, l->nlib_dirs, l->nlib_dirs == 1 ? "y" : "ies");
      for (int i = 0; i < l->nlib_dirs; i++)
        fdc_note_at(l->diag, fdc_node_file(el), fdc_node_line(el), "searched %s",
                    l->lib_dirs[i]);
    }
  }
  if (path) {
    char real[PATH_MAX];
    if (!realpath(path, real)) {
      fdc_error_at(l->diag, fdc_node_file(el), fdc_node_line(el), "%s '%s': %s", what,
                   path, path_problem(errno));
      free(path);
      path = NULL;
    } else if (!allowed(l, real)) {
      fdc_error_at(
          l->diag, fdc_node_file(el), fdc_node_line(el),
          "%s '%s' lies outside the diagram's directory and the library path; pass "
          "-I DIR to allow its directory",
          what, href ? href : lib);
      free(path);
      path = NULL;
    }
  }
  xmlFree(href);
  xmlFree(lib);
  return path;
}

char *fdc_loader_file_path(const fdc_loader *l, const char *base_file, const char *name,
                           char *err, size_t errlen) {
  char *path;
  if (base_file) {
    char *dir = dir_of(base_file);
    path = join(dir, name);
    free(dir);
  } else {
    path = strdup(name);
  }
  char real[PATH_MAX];
  struct stat st;
  char *out = NULL;
  if (!path) {
    snprintf(err, errlen, "out of memory");
  } else if (!realpath(path, real)) {
    snprintf(err, errlen, "file '%s': %s", name, path_problem(errno));
  } else if (base_file && !allowed(l, real)) {
    snprintf(
        err, errlen,
        "file '%s' lies outside the diagram's directory and the library path; pass -I "
        "DIR to allow its directory",
        name);
  } else if (stat(real, &st) != 0 || !S_ISREG(st.st_mode)) {
    snprintf(err, errlen, "file '%s' is not a regular file", name);
  } else if (st.st_size > FDC_MAX_FILE_BYTES) {
    snprintf(err, errlen, "file '%s' is %lld bytes; at most %ld are read", name,
             (long long)st.st_size, FDC_MAX_FILE_BYTES);
  } else if (*l->tally + st.st_size > FDC_MAX_TOTAL_BYTES) {
    snprintf(err, errlen,
             "file '%s' (%lld bytes) would bring what the diagram reads to more than %ld "
             "MiB (each block that names a file reads it)",
             name, (long long)st.st_size, FDC_MAX_TOTAL_BYTES >> 20);
  } else if (!(out = strdup(real))) {
    snprintf(err, errlen, "out of memory");
  } else {
    *l->tally += st.st_size;
  }
  free(path);
  return out;
}

/* ---- tables ------------------------------------------------------------ */

static int add_named(fdc_named_node **list, int *n, fdc_name_index *ix, const char *name,
                     xmlNode *node) {
  /* Doubling at each power of two: a file of 10^5 entries must not cost
     10^10 bytes of copying under an allocator that copies on realloc. */
  fdc_named_node *grown = *list;
  if (*n == 0 || (*n & (*n - 1)) == 0)
    grown = realloc(*list, (size_t)(*n ? 2 * *n : 1) * sizeof *grown);
  if (!grown) return -1;
  *list = grown;
  grown[*n].name = strdup(name);
  grown[*n].node = node;
  if (fdc_name_add(ix, grown[*n].name, *n) == -2) {
    free(grown[*n].name);
    return -1;
  }
  (*n)++;
  return 0;
}

static xmlNode *find_named(const fdc_named_node *list, const fdc_name_index *ix,
                           const char *name) {
  int i = name ? fdc_name_find(ix, name) : -1;
  return i >= 0 ? list[i].node : NULL;
}

xmlNode *fdc_loader_find_def(const fdc_loader *l, const char *type) {
  return find_named(l->defs, &l->def_ix, type);
}

xmlNode *fdc_loader_find_data(const fdc_loader *l, const char *name) {
  return find_named(l->data, &l->data_ix, name);
}

/* 0, or -1 after reporting. */
static int keep_doc(fdc_loader *l, xmlDoc *doc, const char *real) {
  xmlDoc **d = realloc(l->docs, (size_t)(l->ndocs + 1) * sizeof *d);
  if (d) l->docs = d;
  char **r = d ? realloc(l->doc_real, (size_t)(l->ndocs + 1) * sizeof *r) : NULL;
  if (r) l->doc_real = r;
  char *copy = r ? strdup(real) : NULL;
  if (!copy) {
    fdc_error_at(l->diag, real, 0, "out of memory");
    return -1;
  }
  l->docs[l->ndocs] = doc;
  l->doc_real[l->ndocs] = copy;
  l->ndocs++;
  return 0;
}

static int loaded(const fdc_loader *l, const char *real) {
  for (int i = 0; i < l->ndocs; i++)
    if (strcmp(l->doc_real[i], real) == 0) return 1;
  return 0;
}

static int load_file(fdc_loader *l, const char *path, const xmlNode *from,
                     const char *const *roots, const char *prefix);

static int is_element(const xmlNode *n, const char *name) {
  return n->type == XML_ELEMENT_NODE && xmlStrcmp(n->name, (const xmlChar *)name) == 0;
}

static int register_contents(fdc_loader *l, xmlNode *root, const char *prefix) {
  int rc = 0;
  for (xmlNode *n = root->children; n; n = n->next) {
    if (n->type != XML_ELEMENT_NODE) continue;
    if (is_element(n, "include")) {
      char *path = resolve(l, n);
      static const char *const lib_roots[] = {"library", NULL};
      if (!path || load_file(l, path, n, lib_roots, NULL) != 0) rc = -1;
      free(path);
    } else if (is_element(n, "data")) {
      char *path = resolve(l, n);
      char *as = fdc_attr(n, "as");
      static const char *const data_roots[] = {"parameters", NULL};
      if (!path || load_file(l, path, n, data_roots, as) != 0) rc = -1;
      free(path);
      xmlFree(as);
    } else if (is_element(n, "subsystem")) {
      char *type = fdc_attr(n, "type");
      xmlNode *before = fdc_loader_find_def(l, type);
      if (before) {
        fdc_error_at(l->diag, fdc_node_file(n), fdc_node_line(n),
                     "subsystem type '%s' is defined twice", type);
        fdc_note_at(l->diag, fdc_node_file(before), fdc_node_line(before),
                    "first definition of '%s' is here", type);
        rc = -1;
      } else if (fdc_check_shadowing(n, l->diag) != 0) {
        rc = -1;
      } else if (add_named(&l->defs, &l->ndefs, &l->def_ix, type, n) != 0) {
        fdc_error_at(l->diag, fdc_node_file(n), fdc_node_line(n), "out of memory");
        rc = -1;
      }
      xmlFree(type);
    } else if (is_element(n, "param") && is_element(root, "parameters")) {
      char *name = fdc_attr(n, "name");
      char full[256];
      if (prefix)
        snprintf(full, sizeof full, "%s.%s", prefix, name);
      else
        snprintf(full, sizeof full, "%s", name);
      xmlNode *before = fdc_loader_find_data(l, full);
      if (before) {
        fdc_error_at(l->diag, fdc_node_file(n), fdc_node_line(n),
                     "data parameter '%s' is defined twice", full);
        fdc_note_at(l->diag, fdc_node_file(before), fdc_node_line(before),
                    "first definition of '%s' is here", full);
        rc = -1;
      } else if (add_named(&l->data, &l->ndata, &l->data_ix, full, n) != 0) {
        fdc_error_at(l->diag, fdc_node_file(n), fdc_node_line(n), "out of memory");
        rc = -1;
      }
      xmlFree(name);
    }
  }
  return rc;
}

static int load_file(fdc_loader *l, const char *path, const xmlNode *from,
                     const char *const *roots, const char *prefix) {
  char real[PATH_MAX];
  if (!realpath(path, real)) {
    fdc_error_at(l->diag, path, 0, "cannot open: %s", path_problem(errno));
    /* The diagram itself missing is a file error; a missing include is a
       mistake in the diagram. */
    if (!from) fdc_diag_blame_file(l->diag);
    return -1;
  }
  for (int i = 0; i < l->depth; i++) {
    if (strcmp(l->stack[i], real) == 0) {
      char chain[900] = "";
      for (int k = i; k < l->depth; k++) {
        const char *base = strrchr(l->stack[k], '/');
        strncat(chain, base ? base + 1 : l->stack[k], sizeof chain - strlen(chain) - 1);
        strncat(chain, " -> ", sizeof chain - strlen(chain) - 1);
      }
      const char *base = strrchr(real, '/');
      strncat(chain, base ? base + 1 : real, sizeof chain - strlen(chain) - 1);
      fdc_error_at(l->diag, fdc_node_file(from), fdc_node_line(from), "include cycle: %s",
                   chain);
      return -1;
    }
  }
  if (prefix == NULL && loaded(l, real)) return 0; /* included once already */
  if (l->depth >= FDC_MAX_INCLUDE_DEPTH) {
    fdc_error_at(l->diag, fdc_node_file(from), fdc_node_line(from),
                 "includes nested more than %d deep", FDC_MAX_INCLUDE_DEPTH);
    return -1;
  }
  if (l->ndocs >= FDC_MAX_FILES) {
    fdc_error_at(l->diag, fdc_node_file(from), fdc_node_line(from),
                 "more than %d files included", FDC_MAX_FILES);
    return -1;
  }
  /* The same data file may be read under many names: the total counts. */
  struct stat st;
  if (stat(real, &st) == 0 && S_ISREG(st.st_mode)) {
    if (st.st_size <= FDC_MAX_FILE_BYTES && l->bytes + st.st_size > FDC_MAX_TOTAL_BYTES) {
      fdc_error_at(
          l->diag, from ? fdc_node_file(from) : path, from ? fdc_node_line(from) : 0,
          "the diagram's files add up to more than %ld MiB", FDC_MAX_TOTAL_BYTES >> 20);
      return -1;
    }
    l->bytes += st.st_size;
  }
  xmlDoc *doc = parse_file(path, roots, l->diag);
  if (!doc) return -1;
  if (keep_doc(l, doc, real) != 0) {
    xmlFreeDoc(doc);
    return -1;
  }
  l->stack[l->depth++] = l->doc_real[l->ndocs - 1];
  xmlNode *root = xmlDocGetRootElement(doc);
  if (!from) l->top = root;
  int rc = register_contents(l, root, prefix);
  l->depth--;
  return rc;
}

static char env_copy[4096];
static const char *env_dirs[64];
static int nenv_dirs;
static const char *installed_dir;

static void split_lib_path(void) {
  installed_dir = fdc_installed_lib_dir();
  const char *env = getenv("FDC_LIB_PATH");
  if (!env || !*env || strlen(env) >= sizeof env_copy) return;
  memcpy(env_copy, env, strlen(env) + 1);
  char *save = NULL;
  for (char *tok = strtok_r(env_copy, ":", &save); tok && nenv_dirs < 64;
       tok = strtok_r(NULL, ":", &save))
    env_dirs[nenv_dirs++] = tok;
}

int fdc_default_lib_dirs(const char **dirs, int max) {
  int n = 0;
  /* FDC_LIB_PATH is split and the installed library found once,
     whichever thread asks first. */
  static pthread_once_t once = PTHREAD_ONCE_INIT;
  pthread_once(&once, split_lib_path);
  for (int i = 0; i < nenv_dirs && n < max; i++)
    dirs[n++] = env_dirs[i];
  const char *installed = installed_dir;
  if (n < max && installed) dirs[n++] = installed;
#ifdef FDC_LIBDIR_INSTALLED
  if (n < max && file_exists(FDC_LIBDIR_INSTALLED) &&
      (!installed || strcmp(installed, FDC_LIBDIR_INSTALLED) != 0))
    dirs[n++] = FDC_LIBDIR_INSTALLED;
#endif
#ifdef FDC_LIBDIR_SOURCE
  /* The source tree's library serves the build tree only: an installed
     fdc uses its own copy, even where the source tree is still there. */
  if (n < max && !installed && file_exists(FDC_LIBDIR_SOURCE))
    dirs[n++] = FDC_LIBDIR_SOURCE;
#endif
  return n;
}

int fdc_loader_load(fdc_loader *l, const char *diagram_path,
                    const char *const *extra_lib_dirs, int nextra, fdc_diag *diag) {
  memset(l, 0, sizeof *l);
  l->diag = diag;
  l->tally = &l->bytes;
  l->stack = calloc(FDC_MAX_INCLUDE_DEPTH + 1, sizeof *l->stack);
  const char *defaults[16];
  int ndefault = fdc_default_lib_dirs(defaults, 16);
  l->lib_dirs = calloc((size_t)(nextra + ndefault) + 1, sizeof *l->lib_dirs);
  if (!l->stack || !l->lib_dirs) {
    fdc_error_at(diag, diagram_path, 0, "out of memory");
    return -1;
  }
  for (int i = 0; i < nextra; i++) {
    int rc = add_lib_dir(l, extra_lib_dirs[i]);
    if (rc == -1)
      fdc_error_at(diag, NULL, 0, "-I %s: not a directory that can be read",
                   extra_lib_dirs[i]);
    if (rc != 0) return -1;
  }
  for (int i = 0; i < ndefault; i++)
    if (add_lib_dir(l, defaults[i]) == -2) return -1;
  char *dir = dir_of(diagram_path);
  if (!dir) {
    fdc_error_at(diag, diagram_path, 0, "out of memory");
    return -1;
  }
  int ok = add_root(l, dir);
  free(dir);
  if (ok == -2) return -1;
  if (ok != 0 || !file_exists(diagram_path)) {
    fdc_error_at(diag, diagram_path, 0, "cannot open: %s",
                 path_problem(errno ? errno : ENOENT));
    fdc_diag_blame_file(diag);
    return -1;
  }
  static const char *const top_roots[] = {"diagram", NULL};
  if (load_file(l, diagram_path, NULL, top_roots, NULL) != 0) return -1;
  return diag->errors ? -1 : 0;
}

void fdc_loader_free(fdc_loader *l) {
  for (int i = 0; i < l->ndocs; i++) {
    xmlFreeDoc(l->docs[i]);
    free(l->doc_real[i]);
  }
  free(l->docs);
  free(l->doc_real);
  for (int i = 0; i < l->nroots; i++)
    free(l->roots[i]);
  free(l->roots);
  for (int i = 0; i < l->nlib_dirs; i++)
    free(l->lib_dirs[i]);
  free(l->lib_dirs);
  for (int i = 0; i < l->ndefs; i++)
    free(l->defs[i].name);
  free(l->defs);
  for (int i = 0; i < l->ndata; i++)
    free(l->data[i].name);
  free(l->data);
  fdc_name_index_free(&l->def_ix);
  fdc_name_index_free(&l->data_ix);
  free(l->stack);
  memset(l, 0, sizeof *l);
}
