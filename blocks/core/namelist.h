/*
 * namelist.h: the named elements of Fcn and Polynomial: words of a text
 * (letters, digits, _; not starting with a digit), separated by spaces or
 * ',', in groups ended by ';' (one group per port).
 */
#ifndef FDC_BLOCKS_NAMELIST_H
#define FDC_BLOCKS_NAMELIST_H

#include <ctype.h>
#include <string.h>

#include "fdc/block.h"

#define NAMELIST_NAME_MAX 64

/* A list of names in groups: the words of a text, ';' ending a group. */
typedef struct name_list {
  int n;                        /* names */
  int ngroups;                  /* groups (0 for an empty text) */
  int group_end[FDC_MAX_PORTS]; /* names before the end of each group */
  char (*name)[NAMELIST_NAME_MAX];
} name_list;

static inline int is_name_start(int c) { return isalpha(c) || c == '_'; }
static inline int is_name_char(int c) { return isalnum(c) || c == '_'; }

/* Splits text into names and groups; -1 with the message set on a bad word.
   With names == NULL only counts. */
static inline int split_names(fdc_block *b, const char *what, const char *text,
                              name_list *out) {
  int n = 0, groups = 0, in_group = 0;
  const char *s = text;
  for (;;) {
    while (*s && (isspace((unsigned char)*s) || *s == ','))
      s++;
    if (*s == ';' || !*s) {
      if (in_group || *s == ';') {
        if (groups == FDC_MAX_PORTS)
          return fdc_block_fail(b, "%s has more than %d groups", what, FDC_MAX_PORTS);
        if (!in_group)
          return fdc_block_fail(b, "%s: group %d has no names", what, groups + 1);
        out->group_end[groups++] = n;
        in_group = 0;
      }
      if (!*s) break;
      s++;
      continue;
    }
    const char *start = s;
    while (*s && !isspace((unsigned char)*s) && *s != ',' && *s != ';')
      s++;
    size_t len = (size_t)(s - start);
    int ok = len < NAMELIST_NAME_MAX && is_name_start((unsigned char)start[0]);
    for (size_t i = 1; ok && i < len; i++)
      ok = is_name_char((unsigned char)start[i]);
    if (!ok)
      return fdc_block_fail(b, "%s: '%.*s' is not a name (letters, digits, _)", what,
                            (int)(len > 40 ? 40 : len), start);
    if (out->name) {
      memcpy(out->name[n], start, len);
      out->name[n][len] = '\0';
    }
    n++;
    in_group = 1;
  }
  out->n = n;
  out->ngroups = groups;
  return 0;
}

/* Splits the parameters inputs, outputs and params (b->p[p_inputs] and the
   two after it) and checks that params names at most max_params. 0, or -1
   with the message set. */
static inline int split_named_params(fdc_block *b, int p_inputs, name_list *in,
                                     name_list *out, name_list *par, int max_params) {
  if (split_names(b, "inputs", b->p[p_inputs].text, in) != 0 ||
      split_names(b, "outputs", b->p[p_inputs + 1].text, out) != 0 ||
      split_names(b, "params", b->p[p_inputs + 2].text, par) != 0)
    return -1;
  if (par->n > max_params)
    return fdc_block_fail(b, "params names %d parameters; there are %d (p1 .. p%d)",
                          par->n, max_params, max_params);
  return 0;
}

/* The widths of the groups: one port each. */
static inline void group_widths(const name_list *l, int *nports, int *width) {
  *nports = l->ngroups;
  for (int g = 0; g < l->ngroups; g++)
    width[g] = l->group_end[g] - (g ? l->group_end[g - 1] : 0);
}

/* The ports of a block with named elements: one input port per group of
   in (none: one input of any width), one output port per group of out
   (none: one output of nresults), every input feeding through. */
static inline void named_ports(fdc_block *b, const name_list *in, const name_list *out,
                               int nresults) {
  if (in->ngroups == 0) {
    b->nin = 1;
    b->in_width[0] = FDC_WIDTH_ANY;
  } else {
    group_widths(in, &b->nin, b->in_width);
  }
  if (out->ngroups == 0) {
    b->nout = 1;
    b->out_width[0] = nresults;
  } else {
    group_widths(out, &b->nout, b->out_width);
  }
  for (int i = 0; i < b->nin; i++)
    b->direct[i] = 1;
}

/* How many items a text has: the non-empty ones between ';'. */
static inline int count_items(const char *text) {
  int n = 0, content = 0;
  for (const char *s = text;; s++) {
    if (*s == ';' || !*s) {
      n += content;
      content = 0;
      if (!*s) break;
    } else if (!isspace((unsigned char)*s)) {
      content = 1;
    }
  }
  return n;
}

/* The parameter specs both blocks have: inputs, outputs and params (the
   names), and p1 .. p8 (numbers), with what_for saying what uses them. */
#define NAMELIST_NAME_SPECS(i_inputs, i_outputs, i_params)                               \
  [i_inputs] = {.name = "inputs",                                                        \
                .kind = FDC_TEXT,                                                        \
                .rows = 1,                                                               \
                .cols = 1,                                                               \
                .default_value = "",                                                     \
                .doc = "names of the input elements, ports separated by ';'"},           \
  [i_outputs] = {.name = "outputs",                                                      \
                 .kind = FDC_TEXT,                                                       \
                 .rows = 1,                                                              \
                 .cols = 1,                                                              \
                 .default_value = "",                                                    \
                 .doc = "names of the results (or inputs) on each output, ports "        \
                        "separated by ';'"},                                             \
  [i_params] = {.name = "params",                                                        \
                .kind = FDC_TEXT,                                                        \
                .rows = 1,                                                               \
                .cols = 1,                                                               \
                .default_value = "",                                                     \
                .doc = "names of p1, p2, ..."}

#define NAMELIST_P(index, k, what_for)                                                   \
  [index] = {.name = "p" #k,                                                             \
             .kind = FDC_NUMBER,                                                         \
             .rows = 1,                                                                  \
             .cols = 1,                                                                  \
             .default_value = "0",                                                       \
             .doc = "a number " what_for}
#define NAMELIST_P1_TO_P8(first, what_for)                                               \
  NAMELIST_P(first, 1, what_for), NAMELIST_P(first + 1, 2, what_for),                    \
      NAMELIST_P(first + 2, 3, what_for), NAMELIST_P(first + 3, 4, what_for),            \
      NAMELIST_P(first + 4, 5, what_for), NAMELIST_P(first + 5, 6, what_for),            \
      NAMELIST_P(first + 6, 7, what_for), NAMELIST_P(first + 7, 8, what_for)

#endif
