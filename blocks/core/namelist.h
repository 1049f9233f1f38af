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

/* The widths of the groups: one port each. */
static inline void group_widths(const name_list *l, int *nports, int *width) {
  *nports = l->ngroups;
  for (int g = 0; g < l->ngroups; g++)
    width[g] = l->group_end[g] - (g ? l->group_end[g - 1] : 0);
}

#endif
