/* suggest.c: nearest-name search by edit distance. */
#include "suggest.h"

#include <ctype.h>
#include <string.h>

#define MAX_NAME 64

int fdc_edit_distance(const char *a, const char *b) {
  size_t la = strlen(a), lb = strlen(b);
  if (la > MAX_NAME) la = MAX_NAME;
  if (lb > MAX_NAME) lb = MAX_NAME;
  int row[MAX_NAME + 1];
  for (size_t j = 0; j <= lb; j++)
    row[j] = (int)j;
  for (size_t i = 1; i <= la; i++) {
    int diag = row[0];
    row[0] = (int)i;
    for (size_t j = 1; j <= lb; j++) {
      int up = row[j];
      int cost = tolower((unsigned char)a[i - 1]) != tolower((unsigned char)b[j - 1]);
      int best = diag + cost;
      if (row[j] + 1 < best) best = row[j] + 1;
      if (row[j - 1] + 1 < best) best = row[j - 1] + 1;
      row[j] = best;
      diag = up;
    }
  }
  return row[lb];
}

const char *fdc_nearest_name(const char *name, int n,
                             const char *(*get)(int i, const void *ctx),
                             const void *ctx) {
  const char *best = NULL;
  int best_d = 1 << 30;
  int limit = (int)strlen(name) / 3;
  if (limit < 2) limit = 2;
  /* Among more names than anyone reads a suggestion from, the search
     would only cost time: a file of 10^5 names with many misspellings
     would keep the builder busy for minutes. */
  if (n > FDC_SUGGEST_MAX_CANDIDATES) return NULL;
  for (int i = 0; i < n; i++) {
    const char *c = get(i, ctx);
    if (!c) continue;
    int d = fdc_edit_distance(name, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best_d <= limit ? best : NULL;
}
