/*
 * WhiteNoise: band-limited white noise (Simulink's Band-Limited White
 * Noise): Gaussian samples held over each sample period Ts.
 *
 *   y(t) = sqrt(PSD / Ts) n_k   for t_k <= t < t_(k+1),  t_k = k Ts,
 *   n_k independent standard normal samples
 *
 * The variance of each sample is PSD/Ts, so that for frequencies well
 * below 1/Ts the output's two-sided power spectral density is PSD: a
 * filter H driven by it gives the variance (1/2 pi) integral |H|^2 PSD dw
 * (PSD = 1 for the Dryden filters). Choose Ts well below the fastest time
 * constant it drives (Simulink's rule of thumb: 1/100 of it).
 *
 * The output has one element per value of PSD (a vector gives independent
 * streams with their own intensities). It is a sampled block: the solver
 * stops at every hit and the output is held in between; the sampled state
 * is the number of samples drawn this run.
 *
 * Random numbers: GSL's MT19937 generator and its ziggurat Gaussian
 * sampler (gsl_ran_gaussian_ziggurat). Each block's stream is seeded from
 * the experiment's seed (<experiment seed>, --seed), the block's own seed
 * and its path (blocks/core/stream.h): the same seeds give the same
 * samples on any machine and in every run, another block path or seed
 * another stream, and adding a block leaves the others' noise unchanged.
 *
 * Ports
 *   output y   width = number of values of PSD
 *
 * Parameters
 *   PSD    noise power: two-sided PSD, scalar or vector, >= 0 (default 1)  [unit^2 s]
 *   Ts     sample period, > 0 (default 0.01)                              [s]
 *   seed   the block's own seed, an integer 0 .. 2^53 (default 0)
 */
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "fdc/block.h"
#include "stream.h"

enum { OUT_Y };
enum { P_PSD, P_TS, P_SEED };
enum { Z_COUNT, NZ };

static const fdc_port_spec outputs[] = {
    [OUT_Y] = {.name = "y", .doc = "the held noise samples"},
};

static const fdc_param_spec params[] = {
    [P_PSD] = {.name = "PSD",
               .kind = FDC_NUMBER,
               .rows = 1,
               .cols = FDC_ANY_SIZE,
               .default_value = "1",
               .unit = "unit^2 s",
               .doc = "two-sided power spectral density, per element"},
    [P_TS] = {.name = "Ts",
              .kind = FDC_NUMBER,
              .rows = 1,
              .cols = 1,
              .default_value = "0.01",
              .unit = "s",
              .doc = "sample period"},
    [P_SEED] = {.name = "seed",
                .kind = FDC_NUMBER,
                .rows = 1,
                .cols = 1,
                .default_value = "0",
                .unit = "",
                .doc = "the block's own seed"},
};

typedef struct noise_work {
  gsl_rng *rng;
  uint64_t path_hash;   /* of b->path (stream.h) */
  uint64_t seeded_with; /* the stream seed the generator was last set from */
  double k;             /* the sample held in cur (-1: none) */
  double *gain;         /* sqrt(PSD/Ts) per element */
  double *cur;          /* sample k, scaled */
} noise_work;

static int setup(fdc_block *b) {
  const fdc_value *psd = &b->p[P_PSD];
  for (int i = 0; i < psd->count; i++)
    if (!(psd->v[i] >= 0.0) || !isfinite(psd->v[i]))
      return fdc_block_fail(b, "PSD[%d] is %g; a noise power must be 0 or more", i + 1,
                            psd->v[i]);
  double Ts = b->p[P_TS].v[0], seed = b->p[P_SEED].v[0];
  if (!(Ts > 0.0) || !isfinite(Ts))
    return fdc_block_fail(b, "parameter 'Ts' is %g; the sample period must be positive",
                          Ts);
  if (!(seed >= 0.0 && seed <= 9007199254740992.0 && seed == floor(seed)))
    return fdc_block_fail(b, "parameter 'seed' is %g; give an integer from 0 to 2^53",
                          seed);
  b->out_width[OUT_Y] = psd->count;
  b->nz = NZ;
  b->sample_period = Ts;
  b->sample_offset = 0.0;
  return 0;
}

static void release(fdc_block *b) {
  noise_work *w = b->work;
  if (!w) return;
  if (w->rng) gsl_rng_free(w->rng);
  free(w->gain);
  free(w);
  b->work = NULL;
}

static int init(fdc_block *b, double *x0) {
  (void)x0;
  int n = b->out_width[OUT_Y];
  noise_work *w = calloc(1, sizeof *w);
  if (w) {
    w->rng = gsl_rng_alloc(gsl_rng_mt19937);
    w->gain = malloc(2 * (size_t)n * sizeof *w->gain);
  }
  b->work = w;
  if (!w || !w->rng || !w->gain) {
    release(b);
    return fdc_block_fail(b, "out of memory");
  }
  w->cur = w->gain + n;
  for (int i = 0; i < n; i++)
    w->gain[i] = sqrt(b->p[P_PSD].v[i] / b->p[P_TS].v[0]);
  w->k = -1.0;
  w->path_hash = stream_path_hash(b->path);
  b->z[Z_COUNT] = 0.0;
  return 0;
}

/* Draws the next sample into cur. */
static void draw(noise_work *w, int n) {
  for (int i = 0; i < n; i++)
    w->cur[i] = w->gain[i] * gsl_ran_gaussian_ziggurat(w->rng, 1.0);
  w->k += 1.0;
}

/* The output is sample z[count] of this run's stream: the generator runs
   forward to it, and starts over when a run starts over (or the seed
   changed). Only the first output of a run reseeds; then each hit draws
   one sample. */
static fdc_block_status output(fdc_block *b, double t) {
  (void)t;
  noise_work *w = b->work;
  int n = b->out_width[OUT_Y];
  double k = b->z[Z_COUNT];
  uint64_t s = stream_seed(*b->seed, (uint64_t)b->p[P_SEED].v[0], w->path_hash);
  if (s != w->seeded_with || k < w->k || w->k < 0.0) {
    gsl_rng_set(w->rng, stream_seed32(s));
    w->seeded_with = s;
    w->k = -1.0;
  }
  while (w->k < k)
    draw(w, n);
  for (int i = 0; i < n; i++)
    b->y[OUT_Y][i] = w->cur[i];
  return FDC_BLOCK_OK;
}

static fdc_block_status update(fdc_block *b, double t) {
  (void)t;
  b->z[Z_COUNT] += 1.0;
  return FDC_BLOCK_OK;
}

const fdc_block_type fdc_block_WhiteNoise = {
    .name = "WhiteNoise",
    .summary =
        "band-limited white noise: Gaussian samples of variance PSD/Ts held over Ts",
    .outputs = outputs,
    .noutputs = FDC_COUNT(outputs),
    .params = params,
    .nparams = FDC_COUNT(params),
    .ndiscrete = NZ,
    .setup = setup,
    .init = init,
    .output = output,
    .update = update,
    .release = release,
};
