/*
 * failmalloc.c: an allocator that refuses large requests, preloaded into
 * fdcrun (LD_PRELOAD) by the out-of-memory tests. Every malloc, calloc or
 * realloc of more than FDC_FAIL_ABOVE bytes (from the environment) returns
 * NULL with errno ENOMEM, as on a machine whose memory has run out; smaller
 * ones go to the C library. Deterministic: the same diagram fails at the same
 * allocation every time.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <stddef.h>
#include <stdlib.h>

static size_t limit(void) {
  static size_t above;
  if (above == 0) {
    const char *text = getenv("FDC_FAIL_ABOVE");
    above = text ? (size_t)strtoull(text, NULL, 10) : (size_t)-1;
    if (above == 0) above = (size_t)-1;
  }
  return above;
}

void *malloc(size_t n) {
  static void *(*real)(size_t);
  if (!real) real = (void *(*)(size_t))dlsym(RTLD_NEXT, "malloc");
  if (n > limit()) {
    errno = ENOMEM;
    return NULL;
  }
  return real(n);
}

void *calloc(size_t count, size_t n) {
  static void *(*real)(size_t, size_t);
  /* dlsym may itself calloc: a small static block serves that one call. */
  static char early[256];
  static int resolving;
  if (!real) {
    if (resolving) return early;
    resolving = 1;
    real = (void *(*)(size_t, size_t))dlsym(RTLD_NEXT, "calloc");
    resolving = 0;
  }
  if (n && count > limit() / n) {
    errno = ENOMEM;
    return NULL;
  }
  return real(count, n);
}

void *realloc(void *p, size_t n) {
  static void *(*real)(void *, size_t);
  if (!real) real = (void *(*)(void *, size_t))dlsym(RTLD_NEXT, "realloc");
  if (n > limit()) {
    errno = ENOMEM;
    return NULL;
  }
  return real(p, n);
}
