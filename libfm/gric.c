/* Degeneracy diagnosis, Sect. 5.2: are the matches better explained by a
 * homography than by F? A plane of the scene, or a camera that only
 * rotates, relates the matches by one homography H; with noise, F is then
 * still computed, but it is one arbitrary member of the family [e2]x H
 * (Sect. 5.2). The two models are compared by Torr's geometric robust
 * information criterion (GRIC; Torr 1997, "An assessment of information
 * criteria for motion model selection"):
 *
 *   GRIC = sum_i rho(e_i^2 / sigma^2) + lambda1 d n + lambda2 k,
 *   rho(x) = min(x, lambda3 (r - d)),
 *
 * for n matches, data of dimension r = 4 (x1, y1, x2, y2), a model
 * manifold of dimension d (3 for F, 2 for H) with k parameters (7 for F,
 * 8 for H), lambda1 = ln r, lambda2 = ln(r n), lambda3 = 2, and e_i the
 * distance in R^4 of match i to the model's manifold: the Sampson
 * distance for F (eq. 21), and its counterpart for H (the first-order
 * distance to the two equations x2 ~ H x1). The lower score wins.
 *
 * The matches are the inliers of the estimate (all of them for the
 * non-robust methods), so that a homography wins only when it explains
 * the very matches F was fitted to; sigma is the robust standard deviation
 * of their Sampson distances under F (eq. 29's rule, 1.4826 (1 + 5 /
 * (n - 7)) times their median), the same for both models. */
#include <stdlib.h>
#include <string.h>

#include "internal.h"

#define FMI_GRIC_R 4.0       /* dimension of a match (x1, y1, x2, y2) */
#define FMI_GRIC_LAMBDA3 2.0 /* the robust cap, per codimension */

/* Squared first-order distance (pixels^2) in R^4 of a match u1 -> u2 (the
 * coordinates of m) to the manifold of H (u2 ~ H u1): eps^T (J J^T)^-1
 * eps with eps the two DLT residuals and J their derivatives with respect
 * to the pixel coordinates (those of u times s1 and s2). */
static double homography_sampson2(const fmi_matches *m, const double H[9],
                                  size_t i)
{
  double p[2], q[2], w, e[2], J[2][4], A[3], det;
  int r;
  fmi_match_u(m, i, p, q);
  w = H[6] * p[0] + H[7] * p[1] + H[8];
  e[0] = q[0] * w - (H[0] * p[0] + H[1] * p[1] + H[2]);
  e[1] = q[1] * w - (H[3] * p[0] + H[4] * p[1] + H[5]);
  for (r = 0; r < 2; r++) {
    J[r][0] = m->s1 * (q[r] * H[6] - H[3 * r]);
    J[r][1] = m->s1 * (q[r] * H[7] - H[3 * r + 1]);
    J[r][2] = r == 0 ? m->s2 * w : 0;
    J[r][3] = r == 1 ? m->s2 * w : 0;
  }
  /* A = J J^T (symmetric 2 x 2: a00, a01, a11). */
  A[0] = J[0][0] * J[0][0] + J[0][1] * J[0][1] + J[0][2] * J[0][2];
  A[1] = J[0][0] * J[1][0] + J[0][1] * J[1][1];
  A[2] = J[1][0] * J[1][0] + J[1][1] * J[1][1] + J[1][3] * J[1][3];
  det = A[0] * A[2] - A[1] * A[1];
  if (!(det > 0))
    return HUGE_VAL; /* the point maps to infinity: not on the plane */
  return (A[2] * e[0] * e[0] - 2 * A[1] * e[0] * e[1] + A[0] * e[1] * e[1]) /
         det;
}

/* The inliers of the estimate: the matches flagged in mask, every one
 * when mask is NULL. */
static int is_inlier(const unsigned char *mask, size_t i)
{
  return !mask || mask[i];
}

/* GRIC's robust cost of a match at squared distance e2, noise sigma, on
 * a manifold of dimension d. */
static double gric_term(double e2, double sigma, double d)
{
  return fmin(e2 / (sigma * sigma), FMI_GRIC_LAMBDA3 * (FMI_GRIC_R - d));
}

/* The GRIC of a model of manifold dimension d and k parameters from the
 * sum of the n matches' gric_term. */
static double gric(size_t n, double sum, double d, double k)
{
  return sum + log(FMI_GRIC_R) * d * (double)n +
         log(FMI_GRIC_R * (double)n) * k;
}

/* The robust standard deviation of signed residuals whose squares are
 * e2[0..n-1] (n > 7, reordered), eq. (29)'s rule with p = 7; at least
 * floor. */
static double robust_sigma(size_t n, double *e2, double floor)
{
  double median = sqrt(fmi_select(e2, n, n / 2));
  return fmax(1.4826 * (1 + 5.0 / (double)(n - 7)) * median, floor);
}

/* The GRIC of F (normalised coordinates) over the count inliers of m. */
static double F_gric(const fmi_matches *m, const unsigned char *mask,
                     size_t count, const double F[9], double sigma)
{
  double sum = 0;
  size_t i;
  for (i = 0; i < m->n; i++)
    if (is_inlier(mask, i))
      sum += gric_term(fmi_match_residual(FMI_RES_SAMPSON, m, F, i), sigma,
                       3);
  return gric(count, sum, 3, 7);
}

/* The GRIC of homography H over the count inliers of m. */
static double homography_gric(const fmi_matches *m, const unsigned char *mask,
                              size_t count, const double H[9], double sigma)
{
  double sum = 0;
  size_t i;
  for (i = 0; i < m->n; i++)
    if (is_inlier(mask, i))
      sum += gric_term(homography_sampson2(m, H, i), sigma, 2);
  return gric(count, sum, 2, 8);
}

/* The homographies are fitted to at most this many matches, evenly spread
 * over the inliers, so that the fits cost the same whatever n; each is
 * then scored over every inlier. */
#define FMI_GRIC_FIT_MATCHES 500

/* A plane wins GRIC only when it holds about four in five of the matches
 * or more. Per match, H saves ln 4 = 1.39 of the dimension term, but pays
 * about 1.73 (E min(chi2_2, 4)) for a match on the plane and the cap, 4,
 * for one off it, where F pays about 0.74 (E min(chi2_1, 2)) for either:
 * H wins below some 18 % off the plane. 17 draws of 4 find a plane of
 * 70 % with probability 0.99: log(0.01) / log(1 - 0.7^4). */
#define FMI_GRIC_PLANE_SAMPLES 17

/* The seed of the diagnosis' draws (not option seed, which only the
 * sampling methods read), and the stream of the subset's, apart from the
 * planes'. */
#define FMI_GRIC_SEED UINT64_C(0x4752494300000000)
#define FMI_GRIC_SUBSET_STREAM UINT64_C(0x4753000000000000)

/* At most FMI_GRIC_FIT_MATCHES of the count inliers of m drawn at random
 * (a partial Fisher-Yates shuffle of their indices in pool, n of room,
 * from the streams of seed; every inlier when there are no more) into
 * few, their pixel coordinates in buffer (4 FMI_GRIC_FIT_MATCHES
 * doubles). Random rather than every k-th: matches in a structured order
 * (a plane's, then the rest's) would otherwise give a biased subset. */
static void random_subset(const fmi_matches *m, const unsigned char *mask,
                          size_t count, uint64_t seed, size_t *pool,
                          double *buffer, fmi_matches *few)
{
  size_t i, k = 0, drawn = count < FMI_GRIC_FIT_MATCHES ? count
                                                        : FMI_GRIC_FIT_MATCHES;
  double *x1 = buffer, *x2 = buffer + 2 * FMI_GRIC_FIT_MATCHES;
  fmi_rng rng;
  fmi_rng_init(&rng, seed, FMI_GRIC_SUBSET_STREAM);
  for (i = 0; i < m->n; i++)
    if (is_inlier(mask, i))
      pool[k++] = i;
  for (k = 0; k < drawn; k++) {
    size_t j = k, t;
    if (drawn < count) {
      j = k + (size_t)(fmi_rng_uniform(&rng) * (double)(count - k));
      j = j < count ? j : count - 1;
    }
    t = pool[k];
    pool[k] = pool[j];
    pool[j] = t;
    memcpy(&x1[2 * k], &m->x1[2 * pool[k]], 2 * sizeof *x1);
    memcpy(&x2[2 * k], &m->x2[2 * pool[k]], 2 * sizeof *x2);
  }
  *few = *m; /* the normalisation of m */
  few->x1 = x1;
  few->x2 = x2;
  few->n = drawn;
}

/* The best GRIC over the count inliers of m of the homographies: the
 * least-squares fit of the subset few (a rotation, a single plane), its
 * dominant plane (a plane with a little parallax, whose off-plane matches
 * are charged GRIC's cap), and that plane's least-squares refits to the
 * inliers within band of it; HUGE_VAL when none is found. pool: n
 * indices. */
static double best_homography_gric(const fmi_matches *m,
                                   const unsigned char *mask, size_t count,
                                   const fmi_matches *few, double sigma,
                                   uint64_t seed, size_t *pool)
{
  /* The plane's members: image-2 transfer errors within the band of
   * GRIC's cap (Sampson distance 2 sigma, transfer about sqrt(2) times
   * more), widened by half. */
  const double band = 3 * sqrt(2.0) * sigma;
  double H[9], best = HUGE_VAL;
  size_t i, held, members;
  int round;
  for (i = 0; i < few->n; i++)
    pool[i] = i;
  if (fmi_fit_homography(few, pool, few->n, H))
    best = homography_gric(m, mask, count, H, sigma);
  if (!fmi_dominant_homography(few, band, FMI_GRIC_PLANE_SAMPLES, seed, 0,
                               pool, H, &held))
    return best;
  best = fmin(best, homography_gric(m, mask, count, H, sigma));
  /* Two rounds of "members over every inlier, least squares over them":
   * the plane found on the subset, made as good as the matches allow. */
  for (round = 0; round < 2; round++) {
    for (i = 0, members = 0; i < m->n; i++)
      if (is_inlier(mask, i) &&
          homography_sampson2(m, H, i) < 0.5 * band * band)
        pool[members++] = i;
    if (members < 8 || !fmi_fit_homography(m, pool, members, H))
      break;
    best = fmin(best, homography_gric(m, mask, count, H, sigma));
  }
  return best;
}

/* The two scores over the count inliers of m (mask r->inliers), F being
 * Fu in the coordinates of m; work: count + 4 FMI_GRIC_FIT_MATCHES
 * doubles (their distances under F, the fits' subset), pool: n
 * indices. */
static void compare_models(const fmi_matches *m, size_t count,
                           const double Fu[9], uint64_t seed, double *work,
                           size_t *pool, fm_result *r)
{
  const unsigned char *mask = r->inliers;
  double *eF = work, best;
  fmi_matches few;
  size_t i, k = 0;
  for (i = 0; i < m->n; i++)
    if (is_inlier(mask, i))
      eF[k++] = fmi_match_residual(FMI_RES_SAMPSON, m, Fu, i);
  /* Noise below rounding would make every difference look significant. */
  r->gric_sigma = robust_sigma(count, eF, 1e-12 * fmi_matches_scale(m));
  /* Residuals beyond any feature matcher's noise are outliers the method
   * kept (a non-robust method on false matches): they tell nothing about
   * a plane. */
  if (r->gric_sigma > FMI_IMPLAUSIBLE_NOISE * fmi_matches_scale(m))
    return;
  r->gric_F = F_gric(m, mask, count, Fu, r->gric_sigma);
  random_subset(m, mask, count, seed, pool, work + count, &few);
  best = best_homography_gric(m, mask, count, &few, r->gric_sigma, seed,
                              pool);
  /* No homography through them: no comparison (F it is). */
  r->gric_H = best < HUGE_VAL ? best : NAN;
}

fm_status fmi_gric_diagnose(fm_result *r, const fmi_normalized_F *est)
{
  const uint64_t seed = FMI_GRIC_SEED;
  fmi_matches m;
  double Fu[9], *work;
  size_t *pool, count = fm_result_inlier_count(r);
  fm_status status;
  r->gric_F = r->gric_H = r->gric_sigma = NAN;
  if (r->n < 8)
    return FM_OK; /* too few matches to tell one model from the other */
  status = fmi_matches_init(&m, r);
  if (status == FM_EDEGENERATE)
    return FM_OK;
  if (status != FM_OK)
    return status;
  pool = malloc(r->n * sizeof *pool);
  work = malloc((count + 4 * FMI_GRIC_FIT_MATCHES) * sizeof *work);
  if (!pool || !work)
    status = FM_ENOMEM;
  else if (count >= 8 && fmi_normalized_F_in(est, m.T1, m.T2, Fu) == FM_OK)
    compare_models(&m, count, Fu, seed, work, pool, r);
  free(pool);
  free(work);
  if (status == FM_OK && fm_result_prefers_homography(r) && !r->warning[0])
    fmi_message_set(r->warning, "the inliers are explained as well by one "
                    "homography (GRIC %.6g against %.6g for F): a plane or a "
                    "rotation about the camera centre, which F does not "
                    "determine", r->gric_H, r->gric_F);
  return status;
}

fm_status fm_result_get_gric(const fm_result *self, double *gric_F,
                             double *gric_H, double *sigma)
{
  if (!self)
    return FM_EINVAL;
  if (gric_F)
    *gric_F = self->gric_F;
  if (gric_H)
    *gric_H = self->gric_H;
  if (sigma)
    *sigma = self->gric_sigma;
  return FM_OK;
}

int fm_result_prefers_homography(const fm_result *self)
{
  /* NaN (an undecided comparison) compares false: F. */
  return self && self->gric_H < self->gric_F;
}
