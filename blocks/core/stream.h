/*
 * stream.h: the seed of a noise block's random stream, from the
 * experiment's seed (<experiment seed>, --seed), the block's own seed
 * parameter and its path in the flattened diagram, by a fixed hash:
 * FNV-1a (64 bit) over the path, mixed with the two seeds by the
 * SplitMix64 finaliser. The same seeds and path give the same stream on
 * any machine; another path (a block added, renamed or moved) gives an
 * unrelated one, and the others' streams do not change.
 */
#ifndef FDC_BLOCKS_STREAM_H
#define FDC_BLOCKS_STREAM_H

#include <stdint.h>

static inline uint64_t stream_mix(uint64_t z) {
  z += 0x9e3779b97f4a7c15u;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9u;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebu;
  return z ^ (z >> 31);
}

/* FNV-1a over a block's path: computed once, in init. */
static inline uint64_t stream_path_hash(const char *path) {
  uint64_t h = 0xcbf29ce484222325u;
  for (const unsigned char *c = (const unsigned char *)path; *c; c++) {
    h ^= *c;
    h *= 0x100000001b3u;
  }
  return h;
}

/* The stream's seed from the experiment's seed, the block's own and the
   hash of its path. */
static inline uint64_t stream_seed(uint64_t run_seed, uint64_t own_seed,
                                   uint64_t path_hash) {
  return stream_mix(stream_mix(stream_mix(run_seed) ^ own_seed) ^ path_hash);
}

/* The 32 bits GSL's generators take from a seed (gsl_rng_set uses the low
   32 bits of MT19937's): both halves folded in. */
static inline unsigned long stream_seed32(uint64_t s) {
  return (unsigned long)((s ^ (s >> 32)) & 0xffffffffu);
}

#endif
