/* The noise level and the inliers of an F from its residuals: EM on a
 * mixture of inliers (half-normal) and outliers (uniform), Sect. 3.7's
 * "robust standard deviation" without a threshold, and the mixture's
 * likelihood by which different F compare (MLESAC's criterion). */
#include <math.h>
#include <string.h>

#include "internal.h"

/* Most EM iterations of the noise-level estimate, and the relative change
 * of sigma at which it stops. */
#define FMI_EM_ITERATIONS 100
#define FMI_EM_TOLERANCE 1e-6
/* Beyond this log-density ratio a match's posterior (1 / (1 + e^40) =
 * 4e-18) and its share of the log-likelihood (log1p(e^-40)) are below the
 * rounding of the sums they enter: exp need not be called. */
#define FMI_EM_NEGLIGIBLE 40.0

/* The mixture: inliers half-normal with standard deviation sigma and
 * share gamma, outliers uniform on [0, range] (the largest distance, at
 * least the images' extent). */
typedef struct mixture {
  double sigma, gamma, range, loglik;
  double cap; /* the largest plausible noise */
} mixture;

/* log of the inlier density (times gamma) of distance r; base is
 * log(gamma sqrt(2 / pi) / sigma). */
static double log_inlier(const mixture *x, double base, double r)
{
  double z = r / x->sigma;
  return base - 0.5 * z * z;
}

static int em_step(mixture *x, const double *r, const unsigned char *eligible,
                   size_t n)
{
  /* The posterior of distance r is 1 / (1 + exp(d)), d = log(outlier
   * density) - log(inlier density) = base + r^2 / (2 sigma^2). */
  double base = log((1 - x->gamma) / x->range) -
                log(x->gamma * 0.7978845608028654 / x->sigma);
  double half = 0.5 / (x->sigma * x->sigma), sw = 0, swr2 = 0, next;
  size_t i;
  for (i = 0; i < n; i++) {
    double d = base + half * r[i] * r[i];
    double w = d > FMI_EM_NEGLIGIBLE || (eligible && !eligible[i])
                   ? 0
                   : 1 / (1 + exp(d));
    sw += w;
    swr2 += w * r[i] * r[i];
  }
  if (!(sw > 0)) {
    /* sigma far below every distance: no match looks like an inlier yet. */
    x->sigma *= 4;
    return x->sigma < x->cap;
  }
  next = fmin(fmax(sqrt(swr2 / sw), 1e-12 * x->range), x->cap);
  x->gamma = fmin(fmax(sw / (double)n, 1e-6), 1 - 1e-9);
  if (fabs(next - x->sigma) <= FMI_EM_TOLERANCE * x->sigma) {
    x->sigma = next;
    return 0;
  }
  x->sigma = next;
  return 1;
}

double fmi_mixture_inliers(const fmi_matches *m, const double *r,
                           const unsigned char *eligible, double sigma0,
                           double gamma0, unsigned char *mask, size_t *count,
                           double *loglik)
{
  double scale = fmi_matches_scale(m), rmax = 0, base, out;
  mixture x;
  size_t i;
  int it;
  for (i = 0; i < m->n; i++)
    rmax = fmax(rmax, r[i]);
  /* Every match fits to rounding level: noise-free data, nothing to tell
   * apart. */
  if (!(rmax > 1e-10 * scale)) {
    for (i = 0, *count = 0; i < m->n; i++) {
      int in = !eligible || eligible[i];
      if (mask)
        mask[i] = (unsigned char)in;
      *count += (size_t)in;
    }
    *loglik = HUGE_VAL;
    return 0;
  }
  /* A false match lands anywhere in the image, so its distance to an
   * epipolar line spreads over the image's extent, not only up to the
   * largest residual seen (which with few matches may be an inlier's). */
  x.range = fmax(rmax, 2 * scale);
  /* Noise beyond FMI_IMPLAUSIBLE_NOISE of the images' scale is not noise:
   * without this bound a wrong F whose residuals spread over the image
   * would pass for one with huge noise and every match an inlier. */
  x.cap = FMI_IMPLAUSIBLE_NOISE * scale;
  x.sigma = fmin(sigma0 > 0 ? sigma0 : rmax, x.cap);
  x.gamma = fmin(fmax(gamma0, 1e-6), 1 - 1e-9);
  for (it = 0; it < FMI_EM_ITERATIONS && em_step(&x, r, eligible, m->n);
       it++)
    ;
  *count = 0;
  x.loglik = 0;
  base = log(x.gamma * 0.7978845608028654 / x.sigma);
  out = log((1 - x.gamma) / x.range);
  for (i = 0; i < m->n; i++) {
    double in;
    if (eligible && !eligible[i]) { /* an outlier by construction */
      if (mask)
        mask[i] = 0;
      x.loglik += out;
      continue;
    }
    in = log_inlier(&x, base, r[i]);
    if (mask)
      mask[i] = in >= out;
    *count += in >= out;
    x.loglik += fmax(in, out);
    if (fabs(in - out) < FMI_EM_NEGLIGIBLE)
      x.loglik += log1p(exp(-fabs(in - out)));
  }
  *loglik = x.loglik;
  return x.sigma;
}

void fmi_sampson_distances(const fmi_matches *m, const double F[9],
                           double *r)
{
  size_t i;
  for (i = 0; i < m->n; i++)
    r[i] = sqrt(fmi_match_residual(FMI_RES_SAMPSON, m, F, i));
}

