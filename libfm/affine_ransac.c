/* Method ransac-affine: the affine F of Sect. 5.3 robustly. The sampling
 * loop of the robust methods (search.c) with a minimal solver of its own
 * (four matches fix the four ratios of (a, b, c, d, e)), the marginal
 * score on the Sampson distance, which for an affine F is the orthogonal
 * distance in R^4 (the exact reprojection error); then the inliers within
 * option "threshold" and the orthogonal regression over them, repeated
 * until the inliers settle, and a test that they are more than chance
 * gathers. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

/* Matches of a minimal sample. */
#define FMI_AFFINE_SAMPLE 4
/* Rounds of "select the inliers, fit them" at the end. */
#define FMI_AFFINE_ROUNDS 20
/* The inliers must spread beyond this many times their noise in a third
 * direction of R^4 to determine the hyperplane (the band of robust.c). */
#define FMI_AFFINE_NOISE_SIGMAS 5.0

/* Evidence against chance, a contrario (Moisan and Stival 2004): matches
 * without a common geometry fall within the threshold of a hyperplane as
 * densely as they lie beside it (between one and FMI_CHANCE_BESIDE
 * thresholds away), and at least as densely as if they were spread evenly
 * over the width of their bounding box along its normal. With that
 * probability p for each of the n - 4 matches not in a sample, over the
 * C(n, 4) samples that could have drawn a hyperplane, the expected number
 * of hyperplanes that gather k or more matches by chance is
 * C(n, 4) P(Binomial(n - 4, p) >= k - 4). It must be below one (their
 * usual epsilon) for the inliers to count as found. */
#define FMI_AFFINE_LOG_FALSE_ALARMS 0.0

/* The entries of F that vanish for affine cameras: F11, F12, F21, F22. */
static const int zero_entries[4] = {0, 1, 3, 4};

/* The affine F through the four matches idx of m: four epipolar equations
 * and the four zero entries leave a one-dimensional null space of the
 * 8 x 9 system. 0 for a degenerate sample. */
static int affine_sample(const fmi_matches *m, const size_t *idx,
                         double F[FM_MAX_SOLUTIONS][9])
{
  double A[8][9];
  int pivot[8], r, col, free_col = 8;
  for (r = 0; r < FMI_AFFINE_SAMPLE; r++) {
    double u1[2], u2[2];
    fmi_match_u(m, idx[r], u1, u2);
    fmi_design_row(u1, u2, A[r]);
    memset(A[4 + r], 0, sizeof A[4 + r]);
    A[4 + r][zero_entries[r]] = 1;
  }
  if (fmi_row_reduce9(A, 8, pivot) < 8)
    return 0;
  for (col = 0, r = 0; col < 9; col++) {
    if (r < 8 && pivot[r] == col) {
      r++;
    } else {
      free_col = col;
      break;
    }
  }
  fmi_null_vector9(A, 8, pivot, free_col, F[0]);
  for (r = 0; r < 4; r++)
    F[0][zero_entries[r]] = 0;
  return 1;
}

static fm_status sample(fm_estimator *self, fm_result *r,
                        const fmi_matches *m, fmi_search_report *rep)
{
  fmi_search_config cfg;
  fmi_sampler sampler;
  int sorted = self->options[FMI_EST_SORTED].integer != 0;
  fm_status status;
  memset(&cfg, 0, sizeof cfg);
  cfg.score.scorer = FMI_SCORER_MARGINAL;
  cfg.score.residual = FMI_RES_SAMPSON;
  cfg.score.threshold = self->options[FMI_EST_THRESHOLD].real;
  cfg.max_samples = self->options[FMI_EST_MAX_ITERATIONS].integer;
  cfg.adaptive = 1;
  cfg.confidence = self->options[FMI_EST_CONFIDENCE].real;
  cfg.seed = (uint64_t)self->options[FMI_EST_SEED].integer;
  cfg.threads = fmi_thread_count(self->options[FMI_EST_THREADS].integer);
  cfg.solve = affine_sample;
  cfg.sample_size = FMI_AFFINE_SAMPLE;
  status = fmi_sampler_init_sized(&sampler, sorted ? FMI_SAMPLER_PROSAC
                                                   : FMI_SAMPLER_UNIFORM,
                                  m->n, m->x1, 0, cfg.max_samples,
                                  FMI_AFFINE_SAMPLE);
  cfg.sampler = &sampler;
  if (status == FM_OK)
    status = fmi_search(m, &cfg, rep);
  fmi_sampler_free(&sampler);
  return fmi_search_outcome(self, r, rep, status, "the affine F");
}

/* Flags the matches within tau (pixels) of the pixel F; returns their
 * count and whether the flags changed. */
static size_t select_inliers(const fm_result *r, const double F[9],
                             double tau, unsigned char *mask, int *changed)
{
  size_t i, count = 0;
  *changed = 0;
  for (i = 0; i < r->n; i++) {
    unsigned char in =
        fabs(fmi_sampson(F, &r->x1[2 * i], &r->x2[2 * i])) <= tau;
    *changed |= in != mask[i];
    mask[i] = in;
    count += in;
  }
  return count;
}

/* The noise level of the inliers: the RMS of their distances to the
 * hyperplane, with the four degrees of freedom of the fit taken out. */
static double inlier_sigma(const fm_result *r, const double F[9],
                           const unsigned char *mask, size_t count)
{
  double sum = 0;
  size_t i;
  for (i = 0; i < r->n; i++)
    if (mask[i]) {
      double d = fmi_sampson(F, &r->x1[2 * i], &r->x2[2 * i]);
      sum += d * d;
    }
  return sqrt(sum / (double)(count - FMI_AFFINE_SAMPLE));
}

/* The width, pixels, of the matches' bounding box in R^4 along the unit
 * normal of the pixel affine F. */
static double box_width(const fm_result *r, const double F[9])
{
  const double normal[4] = {F[6], F[7], F[2], F[5]};
  double width = 0, norm = 0;
  int k;
  for (k = 0; k < 4; k++) {
    const double *x = k < 2 ? r->x1 : r->x2;
    double lo = HUGE_VAL, hi = -HUGE_VAL;
    size_t i;
    for (i = 0; i < r->n; i++) {
      lo = fmin(lo, x[2 * i + k % 2]);
      hi = fmax(hi, x[2 * i + k % 2]);
    }
    width += fabs(normal[k]) * (hi - lo);
    norm += normal[k] * normal[k];
  }
  return width / sqrt(norm);
}

/* log of the expected number of hyperplanes of the pixel affine F's
 * quality that matches without a common geometry would give. */
static double log_false_alarms(const fm_result *r, const double F[9],
                               double tau, size_t count)
{
  double width = box_width(r, F);
  size_t i, beside = 0;
  for (i = 0; i < r->n; i++) {
    double d = fabs(fmi_sampson(F, &r->x1[2 * i], &r->x2[2 * i]));
    beside += d > tau && d <= FMI_CHANCE_BESIDE * tau;
  }
  /* The band within the threshold is 2 tau wide; one solution a sample. */
  return fmi_log_false_alarms(r->n, FMI_AFFINE_SAMPLE, 1, count, beside,
                              width > 0 ? 2 * tau / width : 1);
}

/* Rounds of inliers and orthogonal regression from the search's F (pixels
 * in F); the final fit in est and r. */
static fm_status fit_inliers(fm_estimator *self, fm_result *r, double F[9],
                             fmi_normalized_F *est)
{
  double tau = self->options[FMI_EST_THRESHOLD].real;
  fmi_affine_report report = {NAN, 0};
  size_t count;
  int round, changed = 1;
  fm_status status = FM_OK;
  memset(r->inliers, 0, r->n);
  count = select_inliers(r, F, tau, r->inliers, &changed);
  for (round = 0; round < FMI_AFFINE_ROUNDS && changed; round++) {
    if (count <= FMI_AFFINE_SAMPLE) {
      fmi_message_set(self->message, "only %zu matches lie within the "
                      "threshold of the best affine F: too few to determine "
                      "it", count);
      return FM_EDEGENERATE;
    }
    status = fmi_affine_fit(r->n, r->x1, r->x2, r->inliers,
                            self->options[FMI_EST_RANK_TOLERANCE].real, est,
                            &report);
    if (status == FM_OK)
      status = fmi_affine_denormalize(est, F);
    if (status != FM_OK)
      break;
    count = select_inliers(r, F, tau, r->inliers, &changed);
  }
  if (status == FM_OK && count <= FMI_AFFINE_SAMPLE)
    status = FM_EDEGENERATE;
  if (status == FM_OK) {
    double nfa = log_false_alarms(r, F, tau, count);
    if (!(nfa < FMI_AFFINE_LOG_FALSE_ALARMS)) {
      fmi_message_set(self->message, "the %zu matches within the threshold "
                      "of the best affine F are no more than chance gathers "
                      "(%.3g such hyperplanes expected from matches without "
                      "a common geometry): the matches show no affine "
                      "epipolar geometry", count, exp(nfa));
      return FM_EDEGENERATE;
    }
    r->sigma = inlier_sigma(r, F, r->inliers, count);
    if (!(report.spread > FMI_AFFINE_NOISE_SIGMAS * r->sigma))
      status = FM_EDEGENERATE;
  }
  if (status == FM_ENUMERIC || status == FM_ENOMEM)
    fmi_message_set(self->message, status == FM_ENOMEM
                    ? "out of memory" : "LAPACK failed on the matches");
  else if (status != FM_OK)
    fmi_message_set(self->message, "the inliers leave the affine F "
                    "undetermined: they span fewer than three dimensions of "
                    "R^4 beyond their noise (a scene plane; Sect. 5.3)");
  r->kappa = report.kappa;
  return status;
}

fm_status fmi_affine_robust(fm_estimator *self, fm_result *r,
                            fmi_normalized_F *est)
{
  fmi_matches m;
  fmi_search_report rep;
  double F[9];
  fm_status status;
  r->inliers = malloc(r->n ? r->n : 1);
  if (!r->inliers) {
    fmi_message_set(self->message, "out of memory");
    return FM_ENOMEM;
  }
  status = fmi_matches_init(&m, r);
  if (status == FM_ENOMEM)
    fmi_message_set(self->message, "out of memory");
  else if (status != FM_OK)
    fmi_message_set(self->message, "cannot normalise the points");
  if (status == FM_OK)
    status = sample(self, r, &m, &rep);
  if (status == FM_OK)
    status = fmi_denormalize(m.T1, m.T2, rep.best.F, F);
  if (status == FM_OK)
    status = fit_inliers(self, r, F, est);
  if (status == FM_OK) {
    r->count = 1;
    memcpy(r->F[0], F, sizeof F);
  }
  return status;
}
