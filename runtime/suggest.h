/* suggest.h: "did you mean" for names a user mistyped. */
#ifndef FDC_SUGGEST_H
#define FDC_SUGGEST_H

#include <stddef.h>

/* Edit distance between a and b, ignoring case; large strings are capped. */
int fdc_edit_distance(const char *a, const char *b);

/*
 * Of the n candidates, the one nearest to name, or NULL when none is
 * within a third of the name's length (at least 2 edits). get(i) returns
 * candidate i.
 */
const char *fdc_nearest_name(const char *name, int n,
                             const char *(*get)(int i, const void *ctx), const void *ctx);

/* fdc_nearest_name suggests nothing among more names than this. */
#define FDC_SUGGEST_MAX_CANDIDATES 5000

#endif
