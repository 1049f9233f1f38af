/* oppoint.c: operating points: variables by name, files read and written (see oppoint.h).
 */
#define _POSIX_C_SOURCE 200809L /* strdup */
#include "oppoint.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/xmlwriter.h>

#include "loader.h"
#include "number.h"
#include "wholefile.h"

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

/* ---- variables by name ------------------------------------------------------ */

const char *const fdc_flight_element[FDC_FL_COUNT] = {
    "V", "alpha", "beta", "p", "q", "r", "psi", "theta", "phi", "xe", "ye", "H"};

/* Fills fl->idx for prefix; returns how many of V .. phi exist. */
static int flight_with_prefix(const fdc_model *m, const char *prefix, fdc_flight *fl) {
  int have = 0;
  for (int k = 0; k < FDC_FL_COUNT; k++) {
    char name[512];
    snprintf(name, sizeof name, "%s.%s", prefix, fdc_flight_element[k]);
    fl->idx[k] = fdc_model_find_state(m, name);
    if (k < FDC_FL_REQUIRED && fl->idx[k] >= 0) have++;
  }
  snprintf(fl->prefix, sizeof fl->prefix, "%s", prefix);
  return have;
}

int fdc_flight_find(const fdc_model *m, const char *prefix, fdc_flight *fl, char *err,
                    size_t len) {
  memset(fl, 0, sizeof *fl);
  for (int k = 0; k < FDC_FL_COUNT; k++)
    fl->idx[k] = -1;
  if (prefix) {
    char p[256];
    snprintf(p, sizeof p, "%s", prefix);
    /* The length of what was kept: a longer prefix is cut to fit p. */
    size_t n = strlen(p);
    if (n > 0 && p[n - 1] == '.') p[n - 1] = '\0';
    if (flight_with_prefix(m, p, fl) < FDC_FL_REQUIRED) {
      char missing[1200] = "";
      for (int k = 0; k < FDC_FL_REQUIRED; k++) {
        if (fl->idx[k] >= 0) continue;
        size_t used = strlen(missing);
        snprintf(missing + used, sizeof missing - used, "%s%s.%s", used ? ", " : "", p,
                 fdc_flight_element[k]);
      }
      snprintf(
          err, len,
          "--states %s: the diagram has no state %s (the flight states are PREFIX.V, "
          "PREFIX.alpha, ... PREFIX.phi; see fdcrun check)",
          prefix, missing);
      memset(fl, 0, sizeof *fl);
      for (int k = 0; k < FDC_FL_COUNT; k++)
        fl->idx[k] = -1;
      return -1;
    }
    fl->found = 1;
    return 0;
  }
  /* Every state "P.V" proposes the prefix P; the complete ones count. */
  fdc_flight best, probe;
  int complete = 0;
  char first[256] = "", second[256] = "";
  for (int i = 0; i < m->nx; i++) {
    const char *name = m->state_names[i];
    size_t n = strlen(name);
    if (n < 3 || strcmp(name + n - 2, ".V") != 0 || n - 2 >= sizeof probe.prefix)
      continue;
    char p[256];
    memcpy(p, name, n - 2);
    p[n - 2] = '\0';
    if (flight_with_prefix(m, p, &probe) == FDC_FL_REQUIRED) {
      if (complete == 0) {
        best = probe;
        snprintf(first, sizeof first, "%s", p);
      } else if (complete == 1) {
        snprintf(second, sizeof second, "%s", p);
      }
      complete++;
    }
  }
  if (complete > 1) {
    snprintf(
        err, len,
        "the diagram has more than one set of flight states (%s and %s); choose one with "
        "--states PREFIX",
        first, second);
    return -1;
  }
  if (complete == 1) {
    *fl = best;
    fl->found = 1;
  }
  return 0;
}

int fdc_flight_role(const fdc_flight *fl, int i) {
  if (!fl || !fl->found) return -1;
  for (int k = 0; k < FDC_FL_COUNT; k++)
    if (fl->idx[k] == i) return k;
  return -1;
}

int fdc_resolve_state(const fdc_model *m, const fdc_flight *fl, const char *name,
                      char *err, size_t len) {
  int i = fdc_model_find_state(m, name);
  if (i >= 0) return i;
  if (fl && fl->found) {
    for (int k = 0; k < FDC_FL_COUNT; k++)
      if (fl->idx[k] >= 0 && strcmp(fdc_flight_element[k], name) == 0) return fl->idx[k];
  }
  size_t n = strlen(name);
  int hit = -1, hits = 0;
  for (int s = 0; s < m->nx; s++) {
    const char *sn = m->state_names[s];
    size_t k = strlen(sn);
    if (k > n && sn[k - n - 1] == '.' && strcmp(sn + k - n, name) == 0) {
      if (hits == 0) hit = s;
      hits++;
    }
  }
  if (hits == 1) return hit;
  if (hits > 1) {
    snprintf(err, len, "'%s' could be any of %d states (%s, ...); give the full name",
             name, hits, m->state_names[hit]);
    return -2;
  }
  snprintf(err, len, "the diagram has no state '%s' (fdcrun check lists them)", name);
  return -1;
}

double *fdc_input_element(fdc_model *m, int s, int e) {
  const fdc_signal *sg = &m->signals[s];
  fdc_model_block *mb = &m->blocks[sg->block];
  /* Output 0 of such a type is parameter 0's storage itself (the build
     points the signal there), so a value written there is the input. */
  if (!(mb->b.type->flags & FDC_OUTPUT_IS_PARAMETER) || sg->port != 0 || e < 0 ||
      e >= sg->width)
    return NULL;
  return (double *)mb->values[0].v + e;
}

/* Signal s is an input at the top level of the diagram (not in a subsystem). */
static int is_top_input(fdc_model *m, int s) {
  return fdc_input_element(m, s, 0) &&
         strchr(m->blocks[m->signals[s].block].path, '.') == NULL;
}

static int list_add(fdc_input_list *list, double *slot, const char *name) {
  if (fdc_input_list_find(list, slot) >= 0) return 0;
  double **s = realloc(list->slot, (size_t)(list->n + 1) * sizeof *s);
  if (!s) return -1;
  list->slot = s;
  char **nm = realloc(list->name, (size_t)(list->n + 1) * sizeof *nm);
  if (!nm) return -1;
  list->name = nm;
  list->slot[list->n] = slot;
  list->name[list->n] = strdup(name);
  if (!list->name[list->n]) return -1;
  list->n++;
  return 0;
}

/* Adds element e of signal s (all elements for e < 0). */
static int add_signal(fdc_model *m, int s, int e, fdc_input_list *list) {
  const fdc_signal *sg = &m->signals[s];
  for (int k = e < 0 ? 0 : e; k < (e < 0 ? sg->width : e + 1); k++) {
    char name[512];
    fdc_element_name(sg, k, name, sizeof name);
    if (list_add(list, fdc_input_element(m, s, k), name) != 0) return -1;
  }
  return 0;
}

int fdc_resolve_inputs(fdc_model *m, const char *name, fdc_input_list *list, char *err,
                       size_t len) {
  int s, e;
  char ferr[600];
  if (fdc_model_find_signal(m, name, &s, &e, ferr, sizeof ferr) == 0) {
    const fdc_model_block *mb = &m->blocks[m->signals[s].block];
    if (!fdc_input_element(m, s, 0)) {
      snprintf(
          err, len,
          "'%s' is an output of %s block '%s'; inputs are elements of Constant blocks",
          name, mb->b.type->name, mb->path);
      return -1;
    }
    if (add_signal(m, s, e, list) != 0) {
      snprintf(err, len, "out of memory");
      return -1;
    }
    return 0;
  }
  if (!strchr(name, '.') && !strchr(name, '[')) {
    int hit_s = -1, hit_e = -1, hits = 0;
    char other[512] = "";
    for (int i = 0; i < m->nsignals; i++) {
      const fdc_signal *sg = &m->signals[i];
      if (!is_top_input(m, i) || !sg->elements) continue;
      for (int k = 0; k < sg->width; k++) {
        if (!sg->elements[k] || strcmp(sg->elements[k], name) != 0) continue;
        if (hits == 0) {
          hit_s = i;
          hit_e = k;
        } else if (hits == 1) {
          fdc_element_name(sg, k, other, sizeof other);
        }
        hits++;
      }
    }
    if (hits == 1) {
      if (add_signal(m, hit_s, hit_e, list) != 0) {
        snprintf(err, len, "out of memory");
        return -1;
      }
      return 0;
    }
    if (hits > 1) {
      char one[512];
      fdc_element_name(&m->signals[hit_s], hit_e, one, sizeof one);
      snprintf(err, len, "input '%s' is ambiguous (%s or %s); give the full name", name,
               one, other);
      return -1;
    }
  }
  snprintf(err, len, "input '%s': %s", name, ferr);
  return -1;
}

int fdc_top_inputs(fdc_model *m, fdc_input_list *list) {
  for (int k = 0; k < m->nblocks; k++) {
    const fdc_model_block *mb = &m->blocks[m->order[k]];
    if (mb->b.nout < 1 || !is_top_input(m, mb->signal0)) continue;
    if (add_signal(m, mb->signal0, -1, list) != 0) return -1;
  }
  return 0;
}

int fdc_input_list_find(const fdc_input_list *list, const double *slot) {
  for (int i = 0; i < list->n; i++)
    if (list->slot[i] == slot) return i;
  return -1;
}

void fdc_input_list_free(fdc_input_list *list) {
  for (int i = 0; i < list->n; i++)
    free(list->name[i]);
  free(list->name);
  free(list->slot);
  memset(list, 0, sizeof *list);
}

int fdc_split_words(const char *text, char ***words) {
  int n = 0;
  char **w = NULL;
  const char *p = text;
  for (;;) {
    while (*p == ',' || *p == ' ' || *p == '\t')
      p++;
    if (!*p) break;
    const char *q = p;
    while (*q && *q != ',' && *q != ' ' && *q != '\t')
      q++;
    char **grown = realloc(w, (size_t)(n + 1) * sizeof *w);
    if (!grown) break;
    w = grown;
    w[n] = malloc((size_t)(q - p) + 1);
    if (!w[n]) break;
    memcpy(w[n], p, (size_t)(q - p));
    w[n][q - p] = '\0';
    n++;
    p = q;
  }
  *words = w;
  return n;
}

void fdc_words_free(char **words, int n) {
  for (int i = 0; i < n; i++)
    free(words[i]);
  free(words);
}

/* ---- writing ------------------------------------------------------------------ */

/* Each call of the writer returns < 0 on failure: counted, not branched on. */
static int write_value(xmlTextWriterPtr w, const char *element, const char *name,
                       double value) {
  int bad = xmlTextWriterStartElement(w, BAD_CAST element) < 0;
  bad |= xmlTextWriterWriteAttribute(w, BAD_CAST "name", BAD_CAST name) < 0;
  bad |= xmlTextWriterWriteFormatAttribute(w, BAD_CAST "value", "%.17g", value) < 0;
  bad |= xmlTextWriterEndElement(w) < 0;
  return bad;
}

static int write_point(xmlTextWriterPtr w, fdc_model *m, const char *diagram,
                       const fdc_input_list *in, const fdc_input_list *extra,
                       const char *const *notes) {
  int bad = xmlTextWriterSetIndent(w, 1) < 0;
  bad |= xmlTextWriterSetIndentString(w, BAD_CAST "  ") < 0;
  bad |= xmlTextWriterStartDocument(w, NULL, "UTF-8", NULL) < 0;
  bad |= xmlTextWriterStartElement(w, BAD_CAST "operating-point") < 0;
  if (diagram)
    bad |= xmlTextWriterWriteAttribute(w, BAD_CAST "diagram", BAD_CAST diagram) < 0;
  bad |= xmlTextWriterWriteFormatAttribute(w, BAD_CAST "time", "%.17g", m->run.start) < 0;
  for (int i = 0; notes && notes[i] && notes[i + 1]; i += 2) {
    bad |= xmlTextWriterStartElement(w, BAD_CAST "note") < 0;
    bad |= xmlTextWriterWriteAttribute(w, BAD_CAST "name", BAD_CAST notes[i]) < 0;
    bad |= xmlTextWriterWriteString(w, BAD_CAST notes[i + 1]) < 0;
    bad |= xmlTextWriterEndElement(w) < 0;
  }
  for (int i = 0; i < m->nx; i++)
    bad |= write_value(w, "state", m->state_names[i], m->x0[i]);
  for (int pass = 0; pass < 2; pass++) {
    const fdc_input_list *l = pass == 0 ? in : extra;
    for (int i = 0; l && i < l->n; i++) {
      if (pass == 1 && fdc_input_list_find(in, l->slot[i]) >= 0) continue;
      bad |= write_value(w, "input", l->name[i], *l->slot[i]);
    }
  }
  bad |= xmlTextWriterEndDocument(w) < 0;
  return bad ? -1 : 0;
}

int fdc_oppoint_write(fdc_model *m, const char *path, const char *diagram,
                      const fdc_input_list *extra, const char *const *notes) {
  fdc_input_list in = {0};
  if (fdc_top_inputs(m, &in) != 0) {
    fdc_input_list_free(&in);
    errno = ENOMEM;
    return -1;
  }
  /* Opened here, so that a file that cannot be written says why (errno);
     whole or absent (wholefile.h). */
  fdc_wholefile wf;
  if (fdc_wholefile_open(&wf, path) != 0) {
    int e = errno;
    fdc_input_list_free(&in);
    errno = e;
    return -1;
  }
  errno = 0;
  xmlOutputBufferPtr buf = xmlOutputBufferCreateFile(wf.f, NULL);
  xmlTextWriterPtr w = buf ? xmlNewTextWriter(buf) : NULL;
  if (!w) xmlOutputBufferClose(buf); /* NULL-safe */
  int rc = w ? write_point(w, m, diagram, &in, extra, notes) : -1;
  xmlFreeTextWriter(w); /* flushes and closes buf, not the file */
  fdc_input_list_free(&in);
  return fdc_wholefile_close(&wf, rc == 0); /* errno EIO when rc gave none */
}
