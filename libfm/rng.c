/* Counter-based random numbers: number k of stream s under seed is
 * mix(key(seed, s) + (k + 1) * gamma), with mix the SplitMix64 finaliser.
 * A stream is thus a pure function of (seed, stream, k), so any split of
 * the work over threads draws the same numbers. */
#include <math.h>

#include "internal.h"

#define FMI_GAMMA UINT64_C(0x9e3779b97f4a7c15) /* 2^64 / golden ratio */

static uint64_t mix64(uint64_t z)
{
  z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
  z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
  return z ^ (z >> 31);
}

void fmi_rng_init(fmi_rng *rng, uint64_t seed, uint64_t stream)
{
  /* Two rounds of mixing so that neighbouring seeds and streams give
   * unrelated keys. */
  rng->key = mix64(mix64(seed * FMI_GAMMA + 1) ^ mix64(~stream));
  rng->counter = 0;
}

uint64_t fmi_rng_next(fmi_rng *rng)
{
  rng->counter++;
  return mix64(rng->key + rng->counter * FMI_GAMMA);
}

double fmi_rng_uniform(fmi_rng *rng)
{
  return (double)(fmi_rng_next(rng) >> 11) * 0x1.0p-53;
}

double fmi_rng_gaussian(fmi_rng *rng)
{
  /* Box-Muller; 1 - u lies in (0, 1], so the logarithm is finite. */
  double u = 1 - fmi_rng_uniform(rng), v = fmi_rng_uniform(rng);
  const double two_pi = 6.283185307179586476925;
  return sqrt(-2 * log(u)) * cos(two_pi * v);
}
