/* A contrario tests (Moisan and Stival 2004): how many models of a given
 * quality matches without any common geometry would yield. A model is
 * found only when that expected number is below one. */
#include <math.h>

#include "internal.h"

/* ln Gamma(x) for x >= 1: Stirling's series from x = 10 on (its error
 * there is below 1e-12), Gamma(x) = Gamma(x + 1) / x below. C99's lgamma
 * would do, but it sets the global signgam: two estimates on two threads
 * would race. */
static double log_gamma(double x)
{
  double shift = 0, z, z2;
  while (x < 10) {
    shift -= log(x);
    x += 1;
  }
  z = 1 / x;
  z2 = z * z;
  return shift + (x - 0.5) * log(x) - x + 0.91893853320467274178 +
         z * (1.0 / 12 - z2 * (1.0 / 360 - z2 * (1.0 / 1260 - z2 / 1680)));
}

/* log C(n, k). */
static double log_choose(double n, double k)
{
  return log_gamma(n + 1) - log_gamma(k + 1) - log_gamma(n - k + 1);
}

/* log P(Binomial(n, p) >= k); 0 (a tail of 1) at or below the mean. */
static double log_binomial_tail(double n, double k, double p)
{
  double first, sum = 0, j;
  if (k <= 0 || p >= 1)
    return 0;
  if (!(p > 0))
    return -HUGE_VAL;
  /* At or below the mean the tail is about one half or more; 0 (a tail
   * of 1) bounds it, and the terms would rise for a long way. */
  if (k <= n * p)
    return 0;
  first = log_choose(n, k) + k * log(p) + (n - k) * log1p(-p);
  /* Beyond the mean the terms fall geometrically. */
  for (j = k; j <= n; j++) {
    double term = exp(log_choose(n, j) + j * log(p) +
                      (n - j) * log1p(-p) - first);
    sum += term;
    if (term < 1e-17 * sum)
      break;
  }
  return first + log(sum);
}

/* The larger side of the bounding box of image 2's points, pixels. */
static double image2_extent(const fmi_matches *m)
{
  double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
  size_t i;
  int k;
  for (i = 0; i < m->n; i++)
    for (k = 0; k < 2; k++) {
      lo[k] = fmin(lo[k], m->x2[2 * i + k]);
      hi[k] = fmax(hi[k], m->x2[2 * i + k]);
    }
  return fmax(hi[0] - lo[0], hi[1] - lo[1]);
}

double fmi_log_false_alarms(size_t n, int sample, double solutions,
                            size_t count, size_t beside, double least)
{
  double rest = (double)n - sample;
  /* The band is as wide as one strip beside it, and the two strips make
   * FMI_CHANCE_BESIDE - 1 of its width together. */
  double p = fmin(1, fmax((double)beside / (FMI_CHANCE_BESIDE - 1) / rest,
                          least));
  /* C(n, sample) samples could have drawn the model; the matches outside
   * one fall in its band with probability p. */
  return log_choose((double)n, sample) + log(solutions) +
         log_binomial_tail(rest, (double)count - sample, p);
}

double fmi_log_false_alarms_F(const fmi_matches *m, const double F[9],
                              const unsigned char *mask,
                              const unsigned char *ignore, size_t count,
                              double *scratch)
{
  double band = 0, extent = image2_extent(m);
  size_t i, beside = 0;
  fmi_sampson_distances(m, F, scratch);
  for (i = 0; i < m->n; i++)
    if (mask[i])
      band = fmax(band, scratch[i]);
  for (i = 0; i < m->n; i++)
    beside += (!ignore || !ignore[i]) && scratch[i] > band &&
              scratch[i] <= FMI_CHANCE_BESIDE * band;
  /* Distances up to b from a line make a strip 2 b wide: a match spread
   * evenly over image 2 lands in it at least as often as 2 b over the
   * larger side of the points' box. Up to three solutions a subsample.
   * The band is not given but the largest inlier distance, one of the
   * n - 7 that the matches outside the sample could set: each choice is
   * one more test (Moisan and Stival's factor n - 7). */
  return log((double)(m->n - FMI_SAMPLE_SIZE)) +
         fmi_log_false_alarms(m->n, FMI_SAMPLE_SIZE, 3, count, beside,
                              extent > 0 ? 2 * band / extent : 1);
}
