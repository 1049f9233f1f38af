/*
 * seed.h: the experiment's random seed (<experiment seed="...">, fdcrun
 * --seed). Every noise block draws its stream from this seed and its own
 * path (blocks/core/stream.h), so a seed gives the same run on any machine
 * and adding a block does not change the others' noise.
 */
#ifndef FDC_SEED_H
#define FDC_SEED_H

/* The seed when neither the diagram nor the command line gives one. */
#define FDC_DEFAULT_SEED 0ULL

/* Parses a seed: a decimal integer 0 .. 2^64 - 1, nothing else. 0, or -1
   (out untouched). */
int fdc_seed_parse(const char *text, unsigned long long *out);

#endif
