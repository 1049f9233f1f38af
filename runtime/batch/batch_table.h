/*
 * batch_table.h: the results file of a batch study, written under a
 * temporary name beside its final one and renamed when complete, so a
 * failed or interrupted study never leaves a half-written table.
 */
#ifndef FDC_BATCH_TABLE_H
#define FDC_BATCH_TABLE_H

#include <stdint.h>
#include <stdio.h>

typedef struct fdc_batch_file {
  FILE *f;
  char *path; /* NULL: standard output */
  char *tmp;
} fdc_batch_file;

/* Opens path ("-" or NULL: standard output); 0, or -1 after a message. */
int fdc_batch_file_open(fdc_batch_file *bf, const char *path);
/* Closes and renames it into place; 0, or -1 after a message (the
   temporary file removed). */
int fdc_batch_file_commit(fdc_batch_file *bf);
/* Closes and removes the temporary file. */
void fdc_batch_file_abandon(fdc_batch_file *bf);

/* The table's first line: "# fdc batch plan=HASH seed=SEED cases=N"
   and, for a part, " shard=K/N". */
void fdc_batch_identity(char *buf, size_t len, uint64_t hash, uint64_t seed,
                        long long ncases, int shard, int nshards);

/* The cases shard k of n (1-based) runs: [*first, *end). */
void fdc_batch_shard_range(long long ncases, int k, int n, long long *first,
                           long long *end);

/* `fdcrun batch merge -o OUT PART...`: argv[0] is "merge". */
int fdc_batch_merge(int argc, char **argv);

#endif
