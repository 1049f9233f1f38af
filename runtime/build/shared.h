/*
 * shared.h: the data one model's blocks share (fdc_block_shared in
 * fdc/block.h), such as a data file's parsed table read by every instance
 * of a subsystem.
 *
 * A store belongs to one build: the netlist makes it, the model takes it
 * over with the blocks and frees it after every block's release. Two
 * models built at once, in two threads, have two stores, so nothing here
 * is locked; one model's blocks are set up in one thread.
 */
#ifndef FDC_SHARED_H
#define FDC_SHARED_H

typedef struct fdc_shared_store fdc_shared_store;

/* An empty store, or NULL when out of memory. */
fdc_shared_store *fdc_shared_store_new(void);

/* Drops every entry's data (drop functions called), then the store. */
void fdc_shared_store_free(fdc_shared_store *s);

/* How many times a make function ran, and how many requests the store
   answered in all (made or found): for tests and benchmarks. */
long fdc_shared_store_made(const fdc_shared_store *s);
long fdc_shared_store_requests(const fdc_shared_store *s);

#endif
