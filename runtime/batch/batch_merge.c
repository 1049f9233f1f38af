/* batch_merge.c: the results file and the merge of shards (see batch_table.h). */
#define _POSIX_C_SOURCE 200809L
#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "batch_table.h"
#include "fdc/status.h"

int fdc_batch_file_open(fdc_batch_file *bf, const char *path) {
  memset(bf, 0, sizeof *bf);
  if (!path || strcmp(path, "-") == 0) {
    bf->f = stdout;
    return 0;
  }
  size_t n = strlen(path) + 16;
  bf->path = strdup(path);
  bf->tmp = malloc(n);
  if (!bf->path || !bf->tmp) {
    fprintf(stderr, "fdcrun: out of memory\n");
    return -1;
  }
  snprintf(bf->tmp, n, "%s.tmp-XXXXXX", path);
  int fd = mkstemp(bf->tmp);
  bf->f = fd >= 0 ? fdopen(fd, "w") : NULL;
  if (!bf->f) {
    fprintf(stderr, "fdcrun: %s: cannot write: %s\n", path, strerror(errno));
    if (fd >= 0) {
      close(fd);
      unlink(bf->tmp);
    }
    free(bf->path);
    free(bf->tmp);
    bf->path = bf->tmp = NULL;
    return -1;
  }
  return 0;
}

int fdc_batch_file_commit(fdc_batch_file *bf) {
  if (!bf->path) return fflush(stdout) == 0 ? 0 : -1;
  int bad = ferror(bf->f);
  if (fclose(bf->f) != 0) bad = 1;
  bf->f = NULL;
  if (bad || rename(bf->tmp, bf->path) != 0) {
    fprintf(stderr, "fdcrun: %s: write failed: %s; no results file written\n", bf->path,
            strerror(errno ? errno : EIO));
    unlink(bf->tmp);
    bad = 1;
  }
  free(bf->path);
  free(bf->tmp);
  bf->path = bf->tmp = NULL;
  return bad ? -1 : 0;
}

void fdc_batch_file_abandon(fdc_batch_file *bf) {
  if (!bf->path) return;
  if (bf->f) fclose(bf->f);
  unlink(bf->tmp);
  free(bf->path);
  free(bf->tmp);
  memset(bf, 0, sizeof *bf);
}

void fdc_batch_identity(char *buf, size_t len, uint64_t hash, uint64_t seed,
                        long long ncases, int shard, int nshards) {
  int n =
      snprintf(buf, len, "# fdc batch plan=%016" PRIx64 " seed=%" PRIu64 " cases=%lld",
               hash, seed, ncases);
  if (nshards > 0 && n >= 0 && (size_t)n < len)
    snprintf(buf + n, len - (size_t)n, " shard=%d/%d", shard, nshards);
}

void fdc_batch_shard_range(long long ncases, int k, int n, long long *first,
                           long long *end) {
  /* Contiguous parts, so that merging is joining them in order. */
  *first = (long long)((__int128)ncases * (k - 1) / n);
  *end = (long long)((__int128)ncases * k / n);
}

/* ---- merge ------------------------------------------------------------------ */

typedef struct part {
  const char *path;
  FILE *f;
  char *ident; /* the first line without its shard */
  char *columns;
  int k, n;
  long long ncases;
} part;

static char *read_line(FILE *f) {
  char *line = NULL;
  size_t cap = 0;
  ssize_t got = getline(&line, &cap, f);
  if (got < 0) {
    free(line);
    return NULL;
  }
  return line;
}

static int open_part(part *p, const char *path) {
  memset(p, 0, sizeof *p);
  p->path = path;
  p->f = fopen(path, "r");
  if (!p->f) {
    fprintf(stderr, "fdcrun: %s: cannot read: %s\n", path, strerror(errno));
    return -1;
  }
  p->ident = read_line(p->f);
  p->columns = read_line(p->f);
  char *shard = p->ident ? strstr(p->ident, " shard=") : NULL;
  char *cases = p->ident ? strstr(p->ident, " cases=") : NULL;
  if (!p->columns || strncmp(p->ident, "# fdc batch plan=", 17) != 0 || !shard ||
      !cases || sscanf(shard, " shard=%d/%d", &p->k, &p->n) != 2 ||
      sscanf(cases, " cases=%lld", &p->ncases) != 1) {
    fprintf(stderr,
            "fdcrun: %s:1: error: not a part of a batch study (fdcrun batch --shard)\n",
            path);
    return -1;
  }
  *shard = '\0';
  return 0;
}

/* Copies part p's rows to out, checking they are its cases, whole. */
static int copy_rows(part *p, FILE *out) {
  long long first, end;
  fdc_batch_shard_range(p->ncases, p->k, p->n, &first, &end);
  long long expect = first;
  long line_no = 2;
  char *line;
  while ((line = read_line(p->f)) != NULL) {
    line_no++;
    char *endp;
    long long idx = strtoll(line, &endp, 10);
    size_t len = strlen(line);
    if (endp == line || *endp != ',' || idx != expect || len == 0 ||
        line[len - 1] != '\n') {
      fprintf(stderr, "fdcrun: %s:%ld: error: expected the row of case %lld%s\n", p->path,
              line_no, expect,
              expect >= end ? " (none: the part has too many rows)" : "");
      free(line);
      return -1;
    }
    fputs(line, out);
    free(line);
    expect++;
  }
  if (expect != end) {
    fprintf(
        stderr,
        "fdcrun: %s:%ld: error: the part ends after case %lld; shard %d/%d runs cases "
        "%lld to %lld (an unfinished part?)\n",
        p->path, line_no, expect - 1, p->k, p->n, first, end - 1);
    return -1;
  }
  return 0;
}

int fdc_batch_merge(int argc, char **argv) {
  const char *output = NULL;
  int nparts = 0;
  const char **paths = calloc((size_t)argc + 1, sizeof *paths);
  if (!paths) return FDC_ERR_MEMORY;
  for (int i = 1; i < argc; i++) {
    if ((strcmp(argv[i], "-o") == 0 || strcmp(argv[i], "--output") == 0) &&
        i + 1 < argc) {
      output = argv[++i];
    } else if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
      printf("usage: fdcrun batch merge -o RESULTS.csv PART.csv...\n");
      free(paths);
      return FDC_OK;
    } else if (argv[i][0] == '-' && argv[i][1]) {
      fprintf(stderr, "fdcrun: batch merge: unknown option '%s'\n", argv[i]);
      free(paths);
      return FDC_ERR_USAGE;
    } else {
      paths[nparts++] = argv[i];
    }
  }
  if (nparts == 0) {
    fprintf(stderr, "fdcrun: batch merge: no parts given\n");
    free(paths);
    return FDC_ERR_USAGE;
  }
  part *parts = calloc((size_t)nparts, sizeof *parts);
  part **by_k = calloc((size_t)nparts + 1, sizeof *by_k);
  int rc = parts && by_k ? FDC_OK : FDC_ERR_MEMORY;
  for (int i = 0; i < nparts && rc == FDC_OK; i++)
    if (open_part(&parts[i], paths[i]) != 0) rc = FDC_ERR_IO;
  for (int i = 0; i < nparts && rc == FDC_OK; i++) {
    part *p = &parts[i];
    if (strcmp(p->ident, parts[0].ident) != 0 ||
        strcmp(p->columns, parts[0].columns) != 0) {
      fprintf(
          stderr,
          "fdcrun: %s:1: error: a part of another study (plan, seed or columns differ "
          "from %s)\n",
          p->path, parts[0].path);
      rc = FDC_ERR_USAGE;
    } else if (p->n != nparts || p->k < 1 || p->k > p->n) {
      fprintf(stderr, "fdcrun: %s:1: error: shard %d/%d, but %d part%s given\n", p->path,
              p->k, p->n, nparts, nparts == 1 ? "" : "s");
      rc = FDC_ERR_USAGE;
    } else if (by_k[p->k - 1]) {
      fprintf(stderr, "fdcrun: %s:1: error: shard %d/%d given twice (also %s)\n", p->path,
              p->k, p->n, by_k[p->k - 1]->path);
      rc = FDC_ERR_USAGE;
    } else {
      by_k[p->k - 1] = p;
    }
  }
  fdc_batch_file out;
  if (rc == FDC_OK && fdc_batch_file_open(&out, output) != 0) rc = FDC_ERR_IO;
  if (rc == FDC_OK) {
    fprintf(out.f, "%s\n", parts[0].ident);
    fputs(parts[0].columns, out.f);
    for (int k = 0; k < nparts && rc == FDC_OK; k++)
      if (copy_rows(by_k[k], out.f) != 0) rc = FDC_ERR_USAGE;
    if (rc == FDC_OK) {
      if (fdc_batch_file_commit(&out) != 0) rc = FDC_ERR_IO;
    } else {
      fdc_batch_file_abandon(&out);
    }
  }
  for (int i = 0; parts && i < nparts; i++) {
    if (parts[i].f) fclose(parts[i].f);
    free(parts[i].ident);
    free(parts[i].columns);
  }
  free(parts);
  free(by_k);
  free(paths);
  return rc;
}
