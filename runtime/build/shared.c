/* shared.c: data made once per model and shared by its blocks (shared.h). */
#define _POSIX_C_SOURCE 200809L
#include "shared.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fdc/block.h"
#include "names.h"

typedef struct entry {
  char *key;  /* the make function's address, then the block's key */
  void *data; /* NULL: make failed, with message */
  void (*drop)(void *data);
  char message[sizeof((fdc_block *)0)->message];
} entry;

struct fdc_shared_store {
  entry *entries;
  int n, cap;
  fdc_name_index ix;
  long made, requests;
};

fdc_shared_store *fdc_shared_store_new(void) {
  return calloc(1, sizeof(fdc_shared_store));
}

void fdc_shared_store_free(fdc_shared_store *s) {
  if (!s) return;
  for (int i = 0; i < s->n; i++) {
    if (s->entries[i].data && s->entries[i].drop) s->entries[i].drop(s->entries[i].data);
    free(s->entries[i].key);
  }
  free(s->entries);
  fdc_name_index_free(&s->ix);
  free(s);
}

long fdc_shared_store_made(const fdc_shared_store *s) { return s ? s->made : 0; }
long fdc_shared_store_requests(const fdc_shared_store *s) { return s ? s->requests : 0; }

/* Two block types may read one file in two ways: the make function is
   part of the key. */
static char *entry_key(void *(*make)(fdc_block *, const char *), const char *key) {
  char fn[2 * sizeof make + 3];
  const unsigned char *bytes = (const unsigned char *)&make;
  for (size_t i = 0; i < sizeof make; i++)
    snprintf(fn + 2 * i, 3, "%02x", bytes[i]);
  size_t n = strlen(fn) + strlen(key) + 2;
  char *out = malloc(n);
  if (out) snprintf(out, n, "%s:%s", fn, key);
  return out;
}

const void *fdc_block_shared(fdc_block *b, const char *key,
                             void *(*make)(fdc_block *b, const char *key),
                             void (*drop)(void *data)) {
  fdc_shared_store *s = b->shared;
  if (!s) {
    fdc_block_fail(b, "shared data asked for outside a model (the runtime gives "
                      "b->shared)");
    return NULL;
  }
  s->requests++;
  char *full = entry_key(make, key);
  if (!full) {
    fdc_block_fail(b, "out of memory");
    return NULL;
  }
  int found = fdc_name_find(&s->ix, full);
  if (found >= 0) {
    free(full);
    const entry *e = &s->entries[found];
    if (!e->data) snprintf(b->message, sizeof b->message, "%s", e->message);
    return e->data;
  }
  if (s->n == s->cap) {
    int cap = s->cap ? 2 * s->cap : 8;
    entry *grown = realloc(s->entries, (size_t)cap * sizeof *grown);
    if (!grown) {
      free(full);
      fdc_block_fail(b, "out of memory");
      return NULL;
    }
    s->entries = grown;
    s->cap = cap;
  }
  s->made++;
  b->message[0] = '\0';
  void *data = make(b, key);
  entry *e = &s->entries[s->n];
  e->key = full;
  e->data = data;
  e->drop = drop;
  /* A failure is kept too: the next instance gets the same message
     without reading the file again. */
  snprintf(e->message, sizeof e->message, "%s", b->message[0] ? b->message : "refused");
  if (!data && !b->message[0]) fdc_block_fail(b, "refused");
  if (fdc_name_add(&s->ix, e->key, s->n) == -2) {
    if (data && drop) drop(data);
    free(full);
    fdc_block_fail(b, "out of memory");
    return NULL;
  }
  s->n++;
  return data;
}
