/* Methods lmeds (Sect. 3.7.2) and ransac: the sampling search, then the
 * inliers, their noise level and the nonlinear refinement over them. */
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

/* Rounds of "re-select the inliers, fit them" at the end: linear ones, then
 * ones with the refinement. */
#define FMI_FINAL_ROUNDS 20
#define FMI_REFINED_ROUNDS 3
/* The band of inliers of noise sigma (a half-normal holds 99.7 % of its
 * values within 3 sigma). */
#define FMI_NOISE_SIGMAS 5.0
/* Residuals at the rounding of the coordinates, relative to their scale:
 * the noise of noise-free matches. */
#define FMI_ROUNDING_NOISE 1e-8
/* The searches of method ransac: at the threshold, then at bands
 * FMI_BAND_GROWTH times wider, at most FMI_SEARCHES in all, while the band
 * is within FMI_BAND_REACH times what the best fit's noise needs. */
#define FMI_SEARCHES 4
#define FMI_BAND_GROWTH 2.0
#define FMI_BAND_REACH 4.0

fm_status fmi_matches_init(fmi_matches *m, const fm_result *r)
{
  fmi_point_stats st1, st2;
  memset(m, 0, sizeof *m);
  m->n = r->n;
  m->x1 = r->x1;
  m->x2 = r->x2;
  fmi_point_stats_compute(r->n, r->x1, &st1);
  fmi_point_stats_compute(r->n, r->x2, &st2);
  if (fmi_normalization(FMI_NORM_ISOTROPIC, &st1, m->T1) != FM_OK ||
      fmi_normalization(FMI_NORM_ISOTROPIC, &st2, m->T2) != FM_OK)
    return FM_EDEGENERATE;
  m->s1 = m->T1[0];
  m->s2 = m->T2[0];
  return FM_OK;
}

double fmi_matches_scale(const fmi_matches *m)
{
  return fmin(1 / m->T1[0], 1 / m->T2[0]);
}

/* ---- selecting and refining the inliers ---------------------------------- */

/* Flags the matches with squared residual at most limit2; returns their
 * count. */
static size_t select_inliers(const fmi_matches *m, int residual,
                             const double F[9], double limit2,
                             unsigned char *mask)
{
  size_t i, count = 0;
  for (i = 0; i < m->n; i++) {
    double r2 = fmi_match_residual(residual, m, F, i);
    mask[i] = r2 <= limit2;
    count += mask[i];
  }
  return count;
}

/* The inliers must determine F by themselves: U_n of the inliers of rank 8
 * (noise-free coplanar inliers, for instance, do not, Sect. 5.2). On
 * success, F8 is their 8-point F (rank 2, pixels): the least-squares step
 * of Sect. 3.7.2. */
static fm_status inlier_eight_point(fm_estimator *self,
                                    const fmi_matches *in, double F8[9])
{
  double R[81], s[9], Vt[81];
  double tolerance = self->options[FMI_EST_RANK_TOLERANCE].real;
  /* The rounding floor of the linear methods' rank test, for coordinates
   * normalised to unit scale. */
  double rounding = 64 * DBL_EPSILON * (sqrt((double)in->n) + 2);
  fmi_design_reduce(in->n, in->x1, in->x2, in->T1, in->T2, NULL, R);
  if (fmi_svd9(R, s, Vt) != FM_OK) {
    fmi_message_set(self->message, "LAPACK failed on the design matrix");
    return FM_ENUMERIC;
  }
  if (!(s[7] > fmax(tolerance, rounding) * s[0])) {
    fmi_message_set(self->message, "the %zu inliers leave F undetermined: "
                    "their U_n has rank below 8 (coplanar scene points or a "
                    "critical configuration; Sect. 5.2)", in->n);
    return FM_EDEGENERATE;
  }
  fmi_eight_point(Vt, F8);
  fm_closest_singular(F8, F8);
  return fm_normalize_F(F8, F8) == FM_OK ? FM_OK : FM_EDEGENERATE;
}

static double sampson_cost(const fmi_matches *in, const double F[9])
{
  double sum = 0;
  size_t i;
  for (i = 0; i < in->n; i++)
    sum += fmi_match_residual(FMI_RES_SAMPSON, in, F, i);
  return sum;
}

/* The count inliers of m (mask) into *in, normalised as m, their pixel
 * coordinates in buffer (4 count doubles). */
static void gather_inliers(const fmi_matches *m, const unsigned char *mask,
                           size_t count, double *buffer, fmi_matches *in)
{
  size_t i, k = 0;
  *in = *m;
  in->n = count;
  in->x1 = buffer;
  in->x2 = buffer + 2 * count;
  for (i = 0; i < m->n; i++)
    if (mask[i]) {
      memcpy(&buffer[2 * k], &m->x1[2 * i], 2 * sizeof *buffer);
      memcpy(&buffer[2 * (count + k)], &m->x2[2 * i], 2 * sizeof *buffer);
      k++;
    }
}

/* Method nonlinear with `criterion` (FMI_REFINE_*) over the count inliers
 * of m (mask; st1, st2 their point statistics), from F; F updated in
 * place. The optimiser reads them through an index, not a copy. */
static fm_status minimise_over(fm_estimator *self, fm_result *r,
                               const fmi_matches *m,
                               const unsigned char *mask, size_t count,
                               const fmi_point_stats *st1,
                               const fmi_point_stats *st2, int criterion,
                               double F[9])
{
  fm_estimator sub = *self;
  fm_result part;
  fmi_normalized_F est;
  size_t i, k = 0, *idx = malloc(count * sizeof *idx);
  fm_status status;
  if (!idx) {
    fmi_message_set(self->message, "out of memory");
    return FM_ENOMEM;
  }
  for (i = 0; i < m->n; i++)
    if (mask[i])
      idx[k++] = i;
  memset(&part, 0, sizeof part);
  part.x1 = (double *)m->x1; /* only read */
  part.x2 = (double *)m->x2;
  part.n = count;
  memcpy(est.T1, m->T1, sizeof est.T1);
  memcpy(est.T2, m->T2, sizeof est.T2);
  memcpy(est.F, F, sizeof est.F);
  sub.options[FMI_EST_CRITERION].integer = criterion - 1;
  sub.options[FMI_EST_OPTIMIZER].integer = FMI_OPTIMIZER_MINPACK;
  status = fmi_refine_result(&sub, &part, idx, st1, st2, &est);
  free(idx);
  if (status == FM_OK)
    status = fmi_normalized_F_in(&est, m->T1, m->T2, F);
  if (status != FM_OK) {
    memcpy(self->message, sub.message, sizeof self->message);
    return status;
  }
  r->refine = part.refine;
  return FM_OK;
}

/* The least-squares step of Sect. 3.7.2 and `criterion` (FMI_REFINE_*)
 * minimised over the inliers (method nonlinear on them), F (normalised
 * coordinates) updated in place; the report goes to r->refine. */
static fm_status refine_inliers(fm_estimator *self, fm_result *r,
                                const fmi_matches *m,
                                const unsigned char *mask, size_t count,
                                int criterion, double F[9])
{
  double F8[9], *buffer = malloc(4 * count * sizeof *buffer);
  fmi_matches in;
  fmi_point_stats st1, st2;
  fm_status status;
  if (!buffer) {
    fmi_message_set(self->message, "out of memory");
    return FM_ENOMEM;
  }
  gather_inliers(m, mask, count, buffer, &in);
  status = inlier_eight_point(self, &in, F8);
  /* Start from whichever of the search's F and the inliers' 8-point F fits
   * them better. */
  if (status == FM_OK && sampson_cost(&in, F8) < sampson_cost(&in, F))
    memcpy(F, F8, sizeof F8);
  if (criterion != FMI_REFINE_NONE) {
    fmi_point_stats_compute(count, in.x1, &st1);
    fmi_point_stats_compute(count, in.x2, &st2);
  }
  /* The copy goes before the minimiser's buffers come. */
  free(buffer);
  if (status == FM_OK && criterion != FMI_REFINE_NONE)
    status = minimise_over(self, r, m, mask, count, &st1, &st2, criterion,
                           F);
  return status;
}


/* ---- the methods ------------------------------------------------------- */

void fmi_set_stop_reason(fm_result *r, int stop)
{
  static const char *const reasons[] = {
      "", "every subsample of eq. (30) drawn", "confidence reached",
      "max-iterations reached", "every subsample degenerate"};
  snprintf(r->stop_reason, sizeof r->stop_reason, "%s", reasons[stop]);
}

static fm_status search(fm_estimator *self, fm_result *r,
                        const fmi_matches *m, fmi_search_config *cfg,
                        int sampler_kind, fmi_search_report *rep)
{
  fmi_sampler sampler;
  fm_status status = fmi_sampler_init(
      &sampler, sampler_kind, m->n, m->x1,
      (int)self->options[FMI_EST_BUCKETS].integer, cfg->max_samples);
  if (status == FM_OK) {
    cfg->sampler = &sampler;
    cfg->seed = (uint64_t)self->options[FMI_EST_SEED].integer;
    cfg->threads = fmi_thread_count(self->options[FMI_EST_THREADS].integer);
    status = fmi_search(m, cfg, rep);
  }
  fmi_sampler_free(&sampler);
  return fmi_search_outcome(self, r, rep, status, "F");
}

fm_status fmi_search_outcome(fm_estimator *self, fm_result *r,
                             const fmi_search_report *rep, fm_status status,
                             const char *model)
{
  if (status != FM_OK) {
    fmi_message_set(self->message, "out of memory");
    return status;
  }
  r->samples = rep->drawn;
  r->degenerate_samples = rep->degenerate;
  fmi_set_stop_reason(r, rep->stop);
  if (!(rep->best.score < HUGE_VAL) &&
      rep->stop == FMI_STOP_MAX_ITERATIONS) {
    fmi_message_set(self->message, "every one of the %lld subsamples drawn "
                    "before max-iterations stopped the sampling was "
                    "degenerate: too few to tell whether the matches "
                    "determine %s", rep->drawn, model);
    return FM_EDEGENERATE;
  }
  if (!(rep->best.score < HUGE_VAL)) {
    fmi_message_set(self->message, "every one of the %lld subsamples was "
                    "degenerate: the matches do not determine %s",
                    rep->drawn, model);
    return FM_EDEGENERATE;
  }
  return FM_OK;
}

/* Below the 50 % breakdown point the least median F passes through the
 * inliers, and a mixture fit of the residuals finds most matches to be
 * inliers. Beyond it the median is an outlier's residual and F fits no
 * majority: the mixture then finds fewer than half. */
static int beyond_breakdown(const fmi_matches *m, const double F[9],
                            double sigma, double *scratch, double *noise)
{
  double *sorted = scratch + m->n, quartile, loglik;
  size_t count;
  fmi_sampson_distances(m, F, scratch);
  memcpy(sorted, scratch, m->n * sizeof *sorted);
  /* The noise level starts from the lowest quarter of the distances (the
   * lower quartile of a half-normal is 0.3186 sigma), not from the median,
   * which beyond the breakdown point is an outlier's. */
  quartile = fmi_select(sorted, m->n, m->n / 4);
  *noise = fmi_mixture_inliers(m, scratch, NULL,
                           quartile > 0 ? quartile / 0.3186 : 1, 0.5, NULL,
                           &count, &loglik);
  /* Or eq. (29)'s sigma is a sizeable share of the images' extent: no
   * feature matcher has such noise, the median is an outlier's residual. */
  return 2 * count < m->n ||
         sigma > FMI_IMPLAUSIBLE_NOISE * fmi_matches_scale(m);
}

/* The inliers must determine F beyond their noise sigma (pixels, of the
 * Sampson distance): not lie along a line in either image, and not all on
 * one homography (a scene plane, or a camera rotating about its centre,
 * Sect. 5.2), which leaves F a family [e2]x H; F = [e2]x H needs two
 * matches off H to fix e2 (DEGENSAC's plane-and-parallax). Deviations
 * within FMI_NOISE_SIGMAS sigma count as noise: the transfer error of a
 * match on H has two coordinates, each with the noise of both images, so
 * its band is wider by 2. *on_plane (when not NULL) gets the number of
 * inliers on the dominant homography. */
static fm_status check_determined(fm_estimator *self, const fmi_matches *m,
                                  const unsigned char *mask, double sigma,
                                  size_t *on_plane)
{
  fmi_point_stats st;
  double minor, *in = malloc(2 * m->n * sizeof *in);
  size_t i, count = 0, parallax, chance, outliers;
  size_t *pool = malloc(m->n * sizeof *pool);
  uint64_t seed = (uint64_t)self->options[FMI_EST_SEED].integer;
  double H[9];
  int image;
  if (!in || !pool) {
    free(in);
    free(pool);
    fmi_message_set(self->message, "out of memory");
    return FM_ENOMEM;
  }
  for (image = 1; image <= 2; image++) {
    const double *x = image == 1 ? m->x1 : m->x2;
    for (i = 0, count = 0; i < m->n; i++)
      if (mask[i]) {
        memcpy(&in[2 * count], &x[2 * i], 2 * sizeof *in);
        count++;
      }
    fmi_point_stats_compute(count, in, &st);
    minor = st.spread_minor;
    if (minor <= FMI_NOISE_SIGMAS * sigma) {
      free(in);
      free(pool);
      fmi_message_set(self->message, "the %zu inliers of image %d lie "
                      "along a line within their noise (spread %g px across "
                      "it, noise %g px): F is not determined", count, image,
                      minor, sigma);
      return FM_EDEGENERATE;
    }
  }
  free(in);
  for (i = 0, count = 0; i < m->n; i++)
    if (mask[i])
      pool[count++] = i;
  parallax = fmi_parallax_count(m, pool, count, 2 * FMI_NOISE_SIGMAS * sigma,
                                seed, H);
  if (on_plane)
    *on_plane = count - parallax;
  /* Parallax that false matches also reach, aligned with some F of the
   * plane's family, is no evidence of depth: the inliers off the plane must
   * outnumber what the outliers gather by chance. */
  for (i = 0, outliers = 0; i < m->n; i++)
    if (!mask[i])
      pool[outliers++] = i;
  /* Chance can gather no more than all the outliers. */
  chance = parallax > outliers
               ? outliers
               : fmi_parallax_chance(m, H, pool, outliers,
                                     FMI_NOISE_SIGMAS * sigma * sqrt(2.0),
                                     seed);
  free(pool);
  if (parallax >= 2 && parallax > chance)
    return FM_OK;
  fmi_message_set(self->message, "the %zu inliers all fit one homography "
                  "within their noise (%g px): a scene plane or a rotation "
                  "about the camera centre, which leaves F undetermined "
                  "(Sect. 5.2)", count, sigma);
  return FM_EDEGENERATE;
}

/* LMedS, Sect. 3.7.2: m subsamples from eq. (30), the least median of
 * d^2(x2, F x1) + d^2(x1, F^T x2), sigma of eq. (29), inliers within
 * inlier-sigmas sigma, then the refinement over them. */
static fm_status lmeds(fm_estimator *self, fm_result *r, const fmi_matches *m,
                       double *scratch)
{
  fmi_search_config cfg;
  fmi_search_report rep;
  double eps = self->options[FMI_EST_OUTLIER_FRACTION].real;
  double P = self->options[FMI_EST_CONFIDENCE].real;
  double k = self->options[FMI_EST_INLIER_SIGMAS].real, limit2, F[9];
  int buckets = (int)self->options[FMI_EST_BUCKETS].integer, capped;
  double noise;
  size_t count;
  fm_status status;
  memset(&cfg, 0, sizeof cfg);
  cfg.score.scorer = FMI_SCORER_MEDIAN;
  cfg.score.residual = FMI_RES_SYMMETRIC_SUM;
  cfg.max_samples = fmi_samples_needed(1 - eps, P, LLONG_MAX);
  capped = cfg.max_samples > self->options[FMI_EST_MAX_ITERATIONS].integer;
  if (capped)
    cfg.max_samples = self->options[FMI_EST_MAX_ITERATIONS].integer;
  status = search(self, r, m, &cfg, buckets > 0 ? FMI_SAMPLER_BUCKETED
                                                : FMI_SAMPLER_UNIFORM, &rep);
  if (status != FM_OK)
    return status;
  if (capped)
    fmi_set_stop_reason(r, FMI_STOP_MAX_ITERATIONS);
  /* Eq. (29) with M_J the h-th smallest squared residual (score.c); at
   * least the rounding of the coordinates (noise-free matches), far below
   * any real noise. */
  r->sigma = fmax(1.4826 * (1 + 5.0 / (double)(m->n - FMI_SAMPLE_SIZE)) *
                      sqrt(rep.best.score),
                  FMI_ROUNDING_NOISE * fmi_matches_scale(m));
  limit2 = k * k * r->sigma * r->sigma;
  memcpy(F, rep.best.F, sizeof F);
  count = select_inliers(m, cfg.score.residual, F, limit2, r->inliers);
  if (count < 8) {
    fmi_message_set(self->message, "only %zu matches lie within %g sigma of "
                    "the least-median F: too few to determine F", count, k);
    return FM_EDEGENERATE;
  }
  status = refine_inliers(self, r, m, r->inliers, count,
                          (int)self->options[FMI_EST_REFINE].integer, F);
  if (status != FM_OK)
    return status;
  count = select_inliers(m, cfg.score.residual, F, limit2, r->inliers);
  memcpy(r->F[0], F, sizeof F);
  if (beyond_breakdown(m, F, r->sigma, scratch, &noise)) {
    fmi_message_set(r->warning, "the median residual is far above the "
                    "noise of the best-fitting matches: more than half of "
                    "the matches look like outliers, beyond the 50 %% "
                    "breakdown point of LMedS; F may be wrong (method ransac "
                    "has no such limit)");
    return FM_OK;
  }
  /* Eq. (29)'s sigma, from a high quantile of the inliers when there are
   * outliers, overstates their noise; the mixture's is the inliers' own
   * (on the Sampson distance). */
  return check_determined(self, m, r->inliers, noise, NULL);
}

/* The marginal score of method ransac at threshold tau, and a local
 * optimisation context over it (lo->pool and lo->weights allocated: free
 * them with lo_free). */
static fm_status ransac_scoring(fm_estimator *self, const fmi_matches *m,
                                double tau,
                                double *scratch, fmi_score_config *score,
                                fmi_lo_context *lo)
{
  memset(score, 0, sizeof *score);
  score->scorer = FMI_SCORER_MARGINAL;
  score->residual = self->options[FMI_EST_DISTANCE].integer ==
                            FMI_DIST_SYMMETRIC
                        ? FMI_RES_SYMMETRIC : FMI_RES_SAMPSON;
  score->threshold = tau;
  lo->m = m;
  lo->score = score;
  lo->seed = (uint64_t)self->options[FMI_EST_SEED].integer;
  lo->scratch = scratch;
  lo->pool = malloc(m->n * sizeof *lo->pool);
  lo->weights = malloc(5 * fmi_lo_row_count(m->n) * sizeof *lo->weights);
  if (lo->pool && lo->weights) {
    lo->rows = lo->weights + fmi_lo_row_count(m->n);
    return FM_OK;
  }
  free(lo->pool);
  free(lo->weights);
  fmi_message_set(self->message, "out of memory");
  return FM_ENOMEM;
}

static void lo_free(fmi_lo_context *lo)
{
  free(lo->pool);
  free(lo->weights);
}

/* The plane-and-parallax completion of the dominant homography scored at
 * band, locally optimised, into *plane (score HUGE_VAL when there is
 * none). Only a plane holding `least` matches (half of the search's best
 * support) can have misled the sampling. */
static fm_status plane_parallax(fm_estimator *self, const fmi_matches *m,
                                double band, size_t least, long long sample,
                                double *scratch, fmi_hypothesis *plane)
{
  fmi_score_config score;
  fmi_lo_context lo;
  fm_status status = ransac_scoring(self, m, band, scratch, &score, &lo);
  plane->score = HUGE_VAL;
  plane->support = 0;
  if (status != FM_OK)
    return status;
  if (fmi_plane_parallax(m, &score, lo.seed, least, scratch, lo.pool,
                         plane)) {
    plane->sample = sample; /* its own local-optimisation streams */
    plane->solution = 0;
    fmi_local_optimisation(&lo, plane);
  }
  lo_free(&lo);
  return FM_OK;
}

/* The search of method ransac at threshold tau: the marginal score with
 * SPRT and local optimisation into rep; groups: the matches' shared
 * points. */
static fm_status ransac_search(fm_estimator *self, fm_result *r,
                               const fmi_matches *m, double tau,
                               long long budget, fmi_point_groups *groups,
                               double *scratch, fmi_search_report *rep)
{
  fmi_search_config cfg;
  fmi_lo_context lo;
  int sorted = self->options[FMI_EST_SORTED].integer != 0;
  fm_status status;
  memset(&cfg, 0, sizeof cfg);
  status = ransac_scoring(self, m, tau, scratch, &cfg.score, &lo);
  if (status != FM_OK)
    return status;
  /* The SPRT from the start with a cautious guess (a bad model is
   * consistent with 1 % of the matches, a good one with 10 %); every batch
   * then updates delta and epsilon from what it saw. */
  cfg.score.sprt_delta = 0.01;
  cfg.score.sprt_epsilon = 0.1;
  cfg.score.sprt_A = fmi_sprt_threshold(cfg.score.sprt_delta,
                                        cfg.score.sprt_epsilon);
  cfg.max_samples = budget;
  cfg.groups = groups;
  cfg.adaptive = 1;
  cfg.confidence = self->options[FMI_EST_CONFIDENCE].real;
  cfg.improve = fmi_local_optimisation;
  cfg.improve_runner = fmi_reweighted_optimisation;
  cfg.context = &lo;
  status = search(self, r, m, &cfg, sorted ? FMI_SAMPLER_PROSAC
                                           : FMI_SAMPLER_UNIFORM, rep);
  lo_free(&lo);
  return status;
}

/* The inliers of F and their noise level. The mixture over every match,
 * as the input lists them, classifies the matches and gives *loglik, by
 * which fits compare, and *search_sigma, by which the search's band is
 * judged (the search scores every match): under the scene's F a point's
 * other candidates land near its line too (without them a dominant plane,
 * whose points may be less noisy than the rest, can outscore the scene's
 * F). Of its inliers at most one per point stays (groups, NULL when no
 * point repeats): a point has one true match, so of a matcher's
 * candidates for one point only the one nearest its epipolar lines, and
 * of a match listed twice one (fmi_one_match_per_point); the inliers
 * before that go to every_inliers. *sigma, from which both mixtures
 * start, gets the noise of the inliers kept (the mixture over them
 * alone), in which no correspondence weighs twice. FM_EDEGENERATE when
 * fewer than 8 inliers remain. */
/* Where mixture_step keeps, when points repeat, the mixture's inliers
 * over every match before one per point is kept (n bytes): the second n
 * bytes of the second half of the 2 n doubles of scratch (its first n
 * bytes hold the fits' previous mask, then beyond_chance's flags). */
static unsigned char *every_inliers(const fmi_matches *m, double *scratch)
{
  return (unsigned char *)(scratch + m->n) + m->n;
}

static fm_status mixture_step(fm_estimator *self, const fmi_matches *m,
                              fmi_point_groups *groups, const double F[9],
                              double *scratch, double gamma, double *sigma,
                              double *search_sigma, unsigned char *mask,
                              size_t *count, double *loglik)
{
  fmi_sampson_distances(m, F, scratch);
  *search_sigma = fmi_mixture_inliers(m, scratch, NULL, *sigma, gamma, mask,
                                      count, loglik);
  *sigma = *search_sigma;
  if (groups) {
    size_t kept;
    double unused;
    memcpy(every_inliers(m, scratch), mask, m->n);
    if (fmi_one_match_per_point(groups, scratch, mask, m->n, count) != FM_OK) {
      fmi_message_set(self->message, "out of memory");
      return FM_ENOMEM;
    }
    /* The noise of the inliers kept, one a point. */
    *sigma = fmi_mixture_inliers(m, scratch, mask, *search_sigma, gamma, NULL,
                                 &kept, &unused);
  }
  if (*count >= 8)
    return FM_OK;
  fmi_message_set(self->message, "only %zu matches agree with the best F "
                  "(one per point): too few to determine F", *count);
  return FM_EDEGENERATE;
}

/* Rounds of "inliers and noise level from the mixture, least-squares F of
 * the inliers" (cheap: the 8-point step of Sect. 3.7.2) from start until
 * the inliers settle, or until they are those of a fit already made
 * (known, NULL when there is none), whose refinement settled on them: the
 * caller then takes this fit for that one, without the rounds that could
 * still move it (rarely a different F: 9 of 6400 shuffled kusvod2 runs).
 * F, *sigma, the mask r->inliers and *loglik get the result. */
static fm_status linear_fit(fm_estimator *self, fm_result *r,
                            const fmi_matches *m, fmi_point_groups *groups,
                            const fmi_hypothesis *start,
                            const unsigned char *known, double sigma0,
                            double *scratch, double F[9], double *sigma,
                            double *search_sigma, double *loglik)
{
  unsigned char *previous = (unsigned char *)(scratch + m->n);
  size_t count = start->support;
  int round;
  fm_status status = FM_OK;
  memcpy(F, start->F, 9 * sizeof *F);
  *sigma = sigma0;
  for (round = 0; round < FMI_FINAL_ROUNDS && status == FM_OK; round++) {
    status = mixture_step(self, m, groups, F, scratch,
                          (double)count / (double)m->n, sigma, search_sigma,
                          r->inliers, &count, loglik);
    /* Settled when the inliers are the ones F was fitted to (not merely
     * as many: one candidate of a point may replace another). */
    if (status != FM_OK ||
        (round > 0 && memcmp(previous, r->inliers, m->n) == 0) ||
        (known && memcmp(known, r->inliers, m->n) == 0))
      break;
    memcpy(previous, r->inliers, m->n);
    status = refine_inliers(self, r, m, r->inliers, count, FMI_REFINE_NONE,
                            F);
  }
  return status;
}

/* Rounds of option `refine`'s minimisation over the inliers (mask
 * r->inliers) and the mixture again, until they settle (at most
 * FMI_REFINED_ROUNDS: the minimiser moves F little by then; when the last
 * round still changed them, F is minimised once more over the final
 * ones, so that F is always that of the inliers reported); F, *sigma and
 * the mask updated. */
static fm_status refined_fit(fm_estimator *self, fm_result *r,
                             const fmi_matches *m, fmi_point_groups *groups,
                             double *scratch, double F[9], double *sigma,
                             double *search_sigma, double *loglik)
{
  int refine = (int)self->options[FMI_EST_REFINE].integer, round;
  unsigned char *previous = (unsigned char *)(scratch + m->n);
  size_t count = fm_result_inlier_count(r);
  fm_status status = FM_OK;
  int settled = 1;
  for (round = 0; round < FMI_REFINED_ROUNDS && status == FM_OK &&
                  refine != FMI_REFINE_NONE; round++) {
    memcpy(previous, r->inliers, m->n);
    status = refine_inliers(self, r, m, r->inliers, count, refine, F);
    if (status == FM_OK)
      status = mixture_step(self, m, groups, F, scratch,
                            (double)count / (double)m->n, sigma,
                            search_sigma, r->inliers, &count, loglik);
    settled = memcmp(previous, r->inliers, m->n) == 0;
    if (settled)
      break;
  }
  if (status == FM_OK && !settled)
    status = refine_inliers(self, r, m, r->inliers, count, refine, F);
  return status;
}

/* What a search and the linear fit of its inliers gave. */
typedef struct ransac_fit {
  double F[9], sigma, loglik;
  double search_sigma; /* the noise of every match near F (mixture_step) */
  fmi_refine_report refine;
  size_t inliers, on_plane; /* and how many of them the dominant plane holds */
  int stop;
} ransac_fit;

/* FM_OK when the fit's inliers are more than matches without a common
 * geometry would gather (random matches, say, which some F always fits
 * within their noise): fewer than one such F expected a contrario;
 * FM_EDEGENERATE with a message otherwise. Inliers linked by shared
 * points through matches near their lines (every: the mixture's over all
 * matches; groups) count as one event (fmi_independent_inliers), and the
 * other candidates for an inlier's point leave the density beside the
 * band (fmi_log_false_alarms_F). scratch: 2 n doubles, of which the
 * first n bytes of the second half are used. */
static fm_status beyond_chance(fm_estimator *self, const fmi_matches *m,
                               fmi_point_groups *groups, const double F[9],
                               const unsigned char *mask,
                               const unsigned char *every, size_t count,
                               double *scratch)
{
  unsigned char *sharer = (unsigned char *)(scratch + m->n);
  size_t events;
  double lfa;
  if (fmi_independent_inliers(groups, mask, every, m->n, &events) != FM_OK ||
      fmi_point_sharers(groups, mask, m->n, sharer) != FM_OK) {
    fmi_message_set(self->message, "out of memory");
    return FM_ENOMEM;
  }
  lfa = fmi_log_false_alarms_F(m, F, mask, groups ? sharer : NULL, events,
                               scratch);
  if (lfa < 0)
    return FM_OK;
  fmi_message_set(self->message, "the %zu inliers of the best F (%zu of them "
                  "independent) are no more than chance gathers (%.3g such F "
                  "expected from matches without a common geometry): the "
                  "matches show no epipolar geometry", count, events,
                  exp(lfa));
  return FM_EDEGENERATE;
}

/* The inliers of start (the mixture's EM started at half the threshold),
 * the noise of every match near their F into *search_sigma; kept in *best
 * (mask in best_mask) when their log-likelihood exceeds best's by more
 * than margin, they are more than chance gathers, and they determine F (a
 * dominant plane's own inliers, say, do not: then another fit may).
 * *candidate gets the same noise unless the fit failed, or beat best and
 * gathered more than chance but did not determine F (0 then; a fit that
 * lost on likelihood or to chance is not tested for it). */
static fm_status keep_better_fit(fm_estimator *self, fm_result *r,
                                 const fmi_matches *m,
                                 fmi_point_groups *groups,
                                 const fmi_hypothesis *start, double tau,
                                 double margin, int stop, double *scratch,
                                 ransac_fit *best, unsigned char *best_mask,
                                 double *search_sigma, double *candidate)
{
  ransac_fit fit;
  const unsigned char *known = best->loglik > -HUGE_VAL ? best_mask : NULL;
  fm_status status = linear_fit(self, r, m, groups, start, known, tau / 2,
                                scratch, fit.F, &fit.sigma,
                                &fit.search_sigma, &fit.loglik);
  /* The same inliers as the best fit's: their refinement is that fit. */
  if (status == FM_OK && known && memcmp(known, r->inliers, m->n) == 0) {
    *search_sigma = *candidate = best->search_sigma;
    return FM_OK;
  }
  if (status == FM_OK)
    status = refined_fit(self, r, m, groups, scratch, fit.F, &fit.sigma,
                         &fit.search_sigma, &fit.loglik);
  if (status != FM_OK)
    return status;
  fit.refine = r->refine;
  *search_sigma = *candidate = fit.search_sigma;
  fit.stop = stop;
  if (!(fit.loglik > best->loglik + margin))
    return FM_OK;
  fit.inliers = fm_result_inlier_count(r);
  /* When points repeat, the a-contrario events and the plane test weigh
   * the matches as the mixture over every match classifies them (its
   * inliers and noise, search_sigma, from the last mixture_step): a
   * plane's inliers with one candidate chosen per point show the parallax
   * of whichever candidate lies nearer the line, and the others (as far
   * off the plane) must count among the outliers whose chance parallax it
   * is weighed against. Without repeats the two mixtures are one. */
  status = beyond_chance(self, m, groups, fit.F, r->inliers,
                         groups ? every_inliers(m, scratch) : NULL,
                         fit.inliers, scratch);
  if (status == FM_OK) {
    status = check_determined(self, m,
                              groups ? every_inliers(m, scratch) : r->inliers,
                              fit.search_sigma, &fit.on_plane);
    if (status != FM_OK)
      *candidate = 0;
  }
  if (status != FM_OK)
    return status;
  *best = fit;
  memcpy(best_mask, r->inliers, m->n);
  return FM_OK;
}

/* One search at tau and the fits of its winner and of a plane-and-
 * parallax hypothesis (a dominant plane fits its own points so well that
 * at a small threshold it outscores the scene's F, whose mixture
 * nevertheless explains the matches better). The parallax is scored at
 * the band of the noise the winner's fit shows, at least tau: off the
 * plane the matches may be noisier than on it. *sigma gets the noise of
 * every match near the winner's fit (its search_sigma; 0 when it
 * failed), *widest the larger of the two fits' candidate noise levels,
 * whether or not either was kept. A fit that fails (too few inliers,
 * F not determined) leaves the others; the status is then the winner's.
 * A fit replaces *best only when likelier by more than margin. */
static fm_status search_and_fit(fm_estimator *self, fm_result *r,
                                const fmi_matches *m, double tau,
                                double margin, long long budget,
                                fmi_point_groups *groups, double *scratch,
                                ransac_fit *best, unsigned char *best_mask,
                                double *sigma, double *widest)
{
  fmi_search_report rep;
  fmi_hypothesis plane;
  double other_sigma = 0, cand1 = 0, cand2 = 0;
  fm_status winner, other;
  *sigma = 0;
  *widest = 0;
  winner = ransac_search(self, r, m, tau, budget, groups, scratch, &rep);
  if (winner != FM_OK)
    return winner;
  winner = keep_better_fit(self, r, m, groups, &rep.best, tau, margin,
                           rep.stop, scratch, best, best_mask, sigma, &cand1);
  if (winner == FM_ENOMEM)
    return winner;
  other = plane_parallax(self, m, fmax(tau, FMI_NOISE_SIGMAS * *sigma),
                         rep.best.support / 2, rep.drawn, scratch, &plane);
  if (other == FM_OK && plane.score < HUGE_VAL)
    other = keep_better_fit(self, r, m, groups, &plane, tau, margin,
                            rep.stop, scratch, best, best_mask, &other_sigma,
                            &cand2);
  *widest = fmax(cand1, cand2);
  return other == FM_ENOMEM ? other : winner;
}

/* The probability that a 7-match sample of the fit's inliers has 5 or
 * more on its dominant plane: DEGENSAC's degenerate sample, whose F fits
 * the plane and whichever two matches off it were drawn. */
static double plane_sample_share(const ransac_fit *fit)
{
  double p = fit->inliers ? (double)fit->on_plane / (double)fit->inliers : 0;
  double q = 1 - p;
  return 21 * pow(p, 5) * q * q + 7 * pow(p, 6) * q + pow(p, 7);
}

/* The band of the next search after one at tau: FMI_BAND_GROWTH times
 * wider, at most cap; 0 when there is none. Once a fit determines F, a
 * wider band can only help when tau was below the band the noise of the
 * matches the searches score needs (FMI_NOISE_SIGMAS times the larger of
 * the best fit's search_sigma and sigma, the noisiest candidate of the
 * last search's fits, kept or not (keep_better_fit: not a fit that won on
 * likelihood and then proved not to determine F, a plane's fit whose
 * noise a wide band inflates); a fit of chance inliers, or one less
 * likely than the best, may still be the scene's F seen through too
 * narrow a band: the search lost true inliers), or
 * when a sample of the best fit's inliers is more likely than not
 * degenerate for a plane (then the fit may be the plane's with a few
 * matches off it, tighter than the scene's F); and a band FMI_BAND_REACH
 * times wider than the noise needs could only let outliers in. */
static double next_band(double tau, double cap, const ransac_fit *best,
                        double sigma)
{
  double band = fmin(tau * FMI_BAND_GROWTH, cap), needed;
  if (!(tau < cap))
    return 0;
  if (!(best->loglik > -HUGE_VAL))
    return band;
  needed = FMI_NOISE_SIGMAS * fmax(best->search_sigma, sigma);
  if (band > FMI_BAND_REACH * needed ||
      (tau >= needed && plane_sample_share(best) < 0.5))
    return 0;
  return band;
}

/* The band of one narrower search after the first at tau (0 when there is
 * none): the marginal score at a band much wider than the noise lets near
 * outliers in and can prefer a wrong F, and at the cap no wider band is
 * left to try. When a fit determines F and tau exceeds FMI_BAND_GROWTH
 * times the band the noise of the matches near it or near the search's
 * winner (search_sigma, sigma) needs,
 * that band; when no fit determines F and tau is at the cap, a band
 * FMI_BAND_GROWTH^2 times narrower. */
static double narrower_band(double tau, double cap, const ransac_fit *best,
                            double sigma)
{
  double needed;
  if (!(best->loglik > -HUGE_VAL))
    return tau < cap ? 0 : tau / (FMI_BAND_GROWTH * FMI_BAND_GROWTH);
  needed = FMI_NOISE_SIGMAS *
           (sigma > 0 ? fmin(sigma, best->search_sigma) : best->search_sigma);
  return tau > FMI_BAND_GROWTH * needed ? needed : 0;
}

/* The best fit (its mask in best_mask) into r. */
static void install_fit(fm_estimator *self, fm_result *r,
                        const fmi_matches *m, const ransac_fit *best,
                        const unsigned char *best_mask)
{
  memcpy(r->F[0], best->F, sizeof best->F);
  memcpy(r->inliers, best_mask, m->n);
  r->sigma = best->sigma;
  r->refine = best->refine;
  self->message[0] = '\0';
  fmi_set_stop_reason(r, best->stop);
  if (best->stop == FMI_STOP_MAX_ITERATIONS)
    fmi_message_set(r->warning, "max-iterations stopped the sampling before "
                    "it reached the confidence for %zu inliers of %zu: F "
                    "may be wrong", fm_result_inlier_count(r), m->n);
}

/* Method ransac. The threshold only guides the search: the inliers and
 * their noise level sigma come from the mixture fit, and the fits of
 * different searches compare by the mixture's likelihood, which has no
 * threshold. A threshold below the noise of some true inliers cuts them
 * from the score, and a subset that fits more tightly can then win the
 * search (a dominant plane and a few matches off it, say); so the search
 * runs again at bands FMI_BAND_GROWTH times wider (next_band), up to
 * FMI_SEARCHES searches within max-iterations in all; and a threshold far
 * above the noise lets near false matches into the score, so after the
 * first search one narrower band may come first (narrower_band). Of the
 * fits that determine F, the likeliest is kept (a later band's by a
 * margin). */
static fm_status ransac(fm_estimator *self, fm_result *r,
                        const fmi_matches *m, double *scratch)
{
  /* A threshold is a bound on the noise, and noise beyond
   * FMI_IMPLAUSIBLE_NOISE of the images' scale is not noise: the search's
   * band stays below FMI_NOISE_SIGMAS times that (with a larger one every
   * match would count as an inlier and the score would be least squares). */
  double cap = FMI_NOISE_SIGMAS * FMI_IMPLAUSIBLE_NOISE * fmi_matches_scale(m);
  double tau = fmin(self->options[FMI_EST_THRESHOLD].real, cap);
  long long budget = self->options[FMI_EST_MAX_ITERATIONS].integer;
  long long drawn = 0, degenerate = 0;
  unsigned char *best_mask = malloc(m->n);
  ransac_fit best;
  fmi_point_groups groups, *shared;
  double narrow;
  fm_status status = best_mask ? fmi_point_groups_init(&groups, m) : FM_ENOMEM;
  fm_status first = FM_OK;
  int k;
  if (status != FM_OK) {
    free(best_mask);
    fmi_message_set(self->message, "out of memory");
    return status;
  }
  /* Without repeated points every subsample of inliers is usable and
   * every inlier its own event: the searches and fits need no groups. */
  shared = groups.group[0] || groups.group[1] ? &groups : NULL;
  best.loglik = -HUGE_VAL;
  for (k = 0; k < FMI_SEARCHES && status != FM_ENOMEM && budget > 0 &&
              tau > 0; k++) {
    double sigma, widest;
    /* The band of a later search is one more parameter the data chose:
     * its fit must beat the earlier ones by the BIC charge for it. */
    double margin = k > 0 ? 0.5 * log((double)m->n) : 0;
    status = search_and_fit(self, r, m, tau, margin, budget, shared,
                            scratch, &best, best_mask, &sigma, &widest);
    drawn += r->samples;
    degenerate += r->degenerate_samples;
    budget -= r->samples;
    if (k == 0)
      first = status;
    narrow = k == 0 ? narrower_band(tau, cap, &best, sigma) : 0;
    tau = narrow > 0 ? narrow : next_band(tau, cap, &best, widest);
  }
  if (status != FM_ENOMEM && best.loglik > -HUGE_VAL) {
    install_fit(self, r, m, &best, best_mask);
    status = FM_OK;
  } else if (status == FM_OK)
    status = first != FM_OK ? first : FM_EDEGENERATE;
  if (status == FM_ENOMEM)
    fmi_message_set(self->message, "out of memory");
  r->samples = drawn;
  r->degenerate_samples = degenerate;
  fmi_point_groups_free(&groups);
  free(best_mask);
  return status;
}

fm_status fmi_robust_estimate(fm_estimator *self, fm_result *r,
                              fmi_normalized_F *est)
{
  fmi_matches m;
  /* Scratch of the steps: 2 n doubles (distances, their sorted copy). */
  size_t n = r->n ? r->n : 1;
  double *scratch = malloc(2 * n * sizeof *scratch);
  fm_status status;
  memset(&m, 0, sizeof m);
  /* The weights of these methods are the 0/1 inlier flags: the result
   * derives them (result.c). */
  r->inliers = malloc(n);
  status = r->inliers && scratch ? fmi_matches_init(&m, r) : FM_ENOMEM;
  if (status == FM_ENOMEM)
    fmi_message_set(self->message, "out of memory");
  else if (status != FM_OK)
    fmi_message_set(self->message, "cannot normalise the points");
  if (status == FM_OK)
    status = r->method == FMI_METHOD_LMEDS ? lmeds(self, r, &m, scratch)
                                           : ransac(self, r, &m, scratch);
  if (status == FM_OK) {
    /* lmeds and ransac leave the normalised-coordinate F in r->F[0]. */
    r->count = 1;
    memcpy(est->T1, m.T1, sizeof est->T1);
    memcpy(est->T2, m.T2, sizeof est->T2);
    status = fm_normalize_F(r->F[0], est->F);
    if (status == FM_OK)
      status = fmi_denormalize(m.T1, m.T2, est->F, r->F[0]);
  }
  free(scratch);
  return status;
}
