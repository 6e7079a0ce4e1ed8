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
  const double *p = &m->u1[2 * i], *q = &m->u2[2 * i];
  double w = H[6] * p[0] + H[7] * p[1] + H[8];
  double e[2], J[2][4], A[3], det;
  int r;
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

/* The GRIC of a model of manifold dimension d and k parameters from the
 * n squared distances e2 and the noise level sigma. */
static double gric(size_t n, const double *e2, double sigma, double d,
                   double k)
{
  double sum = 0, cap = FMI_GRIC_LAMBDA3 * (FMI_GRIC_R - d);
  size_t i;
  for (i = 0; i < n; i++)
    sum += fmin(e2[i] / (sigma * sigma), cap);
  return sum + log(FMI_GRIC_R) * d * (double)n +
         log(FMI_GRIC_R * (double)n) * k;
}

/* The robust standard deviation of signed residuals whose squares are
 * e2[0..n-1] (n > 7), eq. (29)'s rule with p = 7; at least floor. */
static double robust_sigma(size_t n, const double *e2, double *scratch,
                           double floor)
{
  double median;
  memcpy(scratch, e2, n * sizeof *scratch);
  median = sqrt(fmi_select(scratch, n, n / 2));
  return fmax(1.4826 * (1 + 5.0 / (double)(n - 7)) * median, floor);
}

/* The GRIC of homography H over the k matches of sub; eH: k doubles. */
static double homography_gric(const fmi_matches *sub, const double H[9],
                              double sigma, double *eH)
{
  size_t i;
  for (i = 0; i < sub->n; i++)
    eH[i] = homography_sampson2(sub, H, i);
  return gric(sub->n, eH, sigma, 2, 8);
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

/* At most FMI_GRIC_FIT_MATCHES matches of sub drawn at random (a partial
 * Fisher-Yates shuffle of pool, n indices of room, from the streams of
 * seed; every match when there are no more) into few, their coordinates
 * in buffer (4 FMI_GRIC_FIT_MATCHES doubles). Random rather than every
 * k-th: matches in a structured order (a plane's, then the rest's) would
 * otherwise give a biased subset. */
static void random_subset(const fmi_matches *sub, uint64_t seed,
                          size_t *pool, double *buffer, fmi_matches *few)
{
  size_t i, k, count = sub->n < FMI_GRIC_FIT_MATCHES ? sub->n
                                                      : FMI_GRIC_FIT_MATCHES;
  fmi_rng rng;
  fmi_rng_init(&rng, seed, FMI_GRIC_SUBSET_STREAM);
  for (i = 0; i < sub->n; i++)
    pool[i] = i;
  *few = *sub;
  few->u1 = buffer;
  few->u2 = buffer + 2 * FMI_GRIC_FIT_MATCHES;
  for (k = 0; k < count; k++) {
    size_t j = k, t;
    if (count < sub->n) {
      j = k + (size_t)(fmi_rng_uniform(&rng) * (double)(sub->n - k));
      j = j < sub->n ? j : sub->n - 1;
    }
    t = pool[k];
    pool[k] = pool[j];
    pool[j] = t;
    memcpy(&few->u1[2 * k], &sub->u1[2 * pool[k]], 2 * sizeof *buffer);
    memcpy(&few->u2[2 * k], &sub->u2[2 * pool[k]], 2 * sizeof *buffer);
  }
  few->n = count;
}

/* The best GRIC over sub of the homographies: the least-squares fit of
 * the subset few (a rotation, a single plane), its dominant plane (a plane
 * with a little parallax, whose off-plane matches are charged GRIC's cap),
 * and that plane's least-squares refits to the matches of sub within band
 * of it; HUGE_VAL when none is found. eH: n doubles, pool: n indices. */
static double best_homography_gric(const fmi_matches *sub,
                                   const fmi_matches *few, double sigma,
                                   uint64_t seed, double *eH, size_t *pool)
{
  /* The plane's members: image-2 transfer errors within the band of
   * GRIC's cap (Sampson distance 2 sigma, transfer about sqrt(2) times
   * more), widened by half. */
  const double band = 3 * sqrt(2.0) * sigma;
  double H[9], best = HUGE_VAL;
  size_t i, held, count = 0;
  int round;
  for (i = 0; i < few->n; i++)
    pool[i] = i;
  if (fmi_fit_homography(few, pool, few->n, H))
    best = homography_gric(sub, H, sigma, eH);
  if (!fmi_dominant_homography(few, band, FMI_GRIC_PLANE_SAMPLES, seed, 0,
                               pool, H, &held))
    return best;
  best = fmin(best, homography_gric(sub, H, sigma, eH));
  /* Two rounds of "members over every match, least squares over them":
   * the plane found on the subset, made as good as the matches allow. */
  for (round = 0; round < 2; round++) {
    for (i = 0, count = 0; i < sub->n; i++)
      if (homography_sampson2(sub, H, i) < 0.5 * band * band)
        pool[count++] = i;
    if (count < 8 || !fmi_fit_homography(sub, pool, count, H))
      break;
    best = fmin(best, homography_gric(sub, H, sigma, eH));
  }
  return best;
}

/* The two scores over sub, the inliers of the estimate (normalised as m
 * is), F being Fu in their coordinates; work: 3 n + 4
 * FMI_GRIC_FIT_MATCHES doubles, pool: n indices. */
static void compare_models(const fmi_matches *sub, const double Fu[9],
                           uint64_t seed, double *work, size_t *pool,
                           fm_result *r)
{
  const size_t n = sub->n;
  double *eF = work, *eH = work + n, *scratch = work + 2 * n, best;
  fmi_matches few;
  size_t i;
  for (i = 0; i < n; i++)
    eF[i] = fmi_match_residual(FMI_RES_SAMPSON, sub, Fu, i);
  /* Noise below rounding would make every difference look significant. */
  r->gric_sigma = robust_sigma(n, eF, scratch,
                               1e-12 * fmi_matches_scale(sub));
  /* Residuals beyond any feature matcher's noise are outliers the method
   * kept (a non-robust method on false matches): they tell nothing about
   * a plane. */
  if (r->gric_sigma > FMI_IMPLAUSIBLE_NOISE * fmi_matches_scale(sub))
    return;
  r->gric_F = gric(n, eF, r->gric_sigma, 3, 7);
  random_subset(sub, seed, pool, work + 3 * n, &few);
  best = best_homography_gric(sub, &few, r->gric_sigma, seed, eH, pool);
  /* No homography through them: no comparison (F it is). */
  r->gric_H = best < HUGE_VAL ? best : NAN;
}

/* The matches of m flagged in r->inliers (all without flags) into sub,
 * their coordinates in buffer (4 n doubles). */
static void inlier_matches(const fmi_matches *m, const fm_result *r,
                           double *buffer, fmi_matches *sub)
{
  size_t i, k = 0;
  *sub = *m;
  sub->u1 = buffer;
  sub->u2 = buffer + 2 * m->n;
  for (i = 0; i < m->n; i++)
    if (!r->inliers || r->inliers[i]) {
      memcpy(&sub->u1[2 * k], &m->u1[2 * i], 2 * sizeof *buffer);
      memcpy(&sub->u2[2 * k], &m->u2[2 * i], 2 * sizeof *buffer);
      k++;
    }
  sub->n = k;
  sub->x1 = sub->x2 = NULL; /* not those of the inliers: unused */
}

fm_status fmi_gric_diagnose(fm_result *r, const fmi_normalized_F *est)
{
  const uint64_t seed = FMI_GRIC_SEED;
  fmi_matches m, sub;
  double Fu[9], *work;
  size_t *pool;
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
  /* eF, eH and scratch, the fits' subset, the inliers' coordinates. */
  work = malloc((7 * r->n + 4 * FMI_GRIC_FIT_MATCHES) * sizeof *work);
  if (!pool || !work) {
    status = FM_ENOMEM;
  } else if (fmi_normalized_F_in(est, m.T1, m.T2, Fu) == FM_OK) {
    inlier_matches(&m, r, work + 3 * r->n + 4 * FMI_GRIC_FIT_MATCHES, &sub);
    if (sub.n >= 8)
      compare_models(&sub, Fu, seed, work, pool, r);
  }
  free(pool);
  free(work);
  free(m.u1);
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
