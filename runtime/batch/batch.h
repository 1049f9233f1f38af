/*
 * batch.h: `fdcrun batch`, a study of many cases on every core, and
 * `fdcrun batch merge`, which joins the parts of a study run in shards
 * (docs/batch.md, docs/cluster.md).
 *
 * The results table is CSV: a first line naming the plan (a hash of its
 * bytes), the seed and the number of cases (and the shard, in a part),
 * the column names, then one row per case in case order: its index, the
 * values of the plan's variables, its status and message, its metrics.
 * Rows are written as the cases finish, through a reorder buffer of a
 * few rows per thread, so memory does not grow with the number of cases;
 * the file is written under a temporary name and renamed when complete.
 */
#ifndef FDC_BATCH_H
#define FDC_BATCH_H

#include <stddef.h>

/* argv[0] is "batch". Returns fdcrun's exit code. */
int fdc_cmd_batch(int argc, char **argv);

/*
 * The same for a program (the Python package's fdc.batch): runs plan into
 * output with threads workers (0: the cores) and, when nshards > 0, only
 * shard K of N. Installs no signal handler. Returns the exit code fdcrun
 * would (0, or 4 when some case failed: the table is written either way);
 * message gets the first line of what fdcrun would print.
 */
int fdc_batch_run(const char *plan, const char *output, int threads, int shard,
                  int nshards, char *message, size_t len);

#endif
