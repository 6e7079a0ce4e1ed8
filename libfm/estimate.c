/* fm_estimate: checks the matches, normalises them, runs the chosen linear
 * method and packs the result. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

/* Fewest matches each method needs, in FMI_METHOD_* order. */
static const size_t min_matches[] = {7, 8, 8, 8, 8, 8, 8, 8, 4, 5};

/* The coordinates libfm computes with: their squares and the squares of the
 * points' spread must be normal doubles (below 2^1022 and above 2^-1022),
 * so that the point statistics, the normalisation and F in pixels (whose
 * entries scale with the squares) neither overflow nor lose precision. */
#define FMI_COORDINATE_LIMIT 0x1p510 /* 3.4e153 */
#define FMI_SPREAD_LIMIT 0x1p-510    /* 3.0e-154 */

/* How many times eps the degeneracy tests allow for rounding errors. The
 * input coordinates are known to eps |x|, i.e. to eps |x| / spread as
 * positions within their point set. In experiments, exactly collinear
 * points (rounded to doubles) showed a minor spread of up to
 * 4 eps (|x| + major spread), and noise-free degenerate matches singular
 * values of U_n of up to 0.2 eps |x| / spread per image plus, from its QR
 * reduction, 0.06 eps sqrt(n), relative to the largest: 64 leaves a margin
 * of one to three orders of magnitude, while real spreads and singular
 * values of non-degenerate data lie many orders above. */
#define FMI_ROUNDING_FACTOR 64

/* The linear method that starts method nonlinear, by option "initial". */
static const int initial_methods[] = {FMI_METHOD_8POINT,
                                      FMI_METHOD_8POINT_FIXED,
                                      FMI_METHOD_RANK2};

/* Coordinates beyond the range libfm computes with, and identical or
 * collinear points of one image (which make F undetermined), each to
 * within the rounding errors of the coordinates. */
static fm_status check_spread(fm_estimator *self, int image,
                              const fmi_point_stats *st)
{
  double major = st->spread_major, minor = st->spread_minor;
  double rounding = FMI_ROUNDING_FACTOR * DBL_EPSILON * st->max_coordinate;
  if (st->max_coordinate > FMI_COORDINATE_LIMIT) {
    fmi_message_set(self->message, "a coordinate of image %d is %g: libfm "
                    "accepts magnitudes up to %.2g (their squares must not "
                    "overflow); rescale the points", image,
                    st->max_coordinate, FMI_COORDINATE_LIMIT);
    return FM_EDEGENERATE;
  }
  if (major == 0) {
    fmi_message_set(self->message, "all points of image %d are identical",
                    image);
    return FM_EDEGENERATE;
  }
  if (major < FMI_SPREAD_LIMIT) {
    fmi_message_set(self->message, "the points of image %d spread over %g "
                    "only: libfm needs at least %.2g (squares must not "
                    "underflow); rescale the points", image, major,
                    FMI_SPREAD_LIMIT);
    return FM_EDEGENERATE;
  }
  if (major <= rounding) {
    fmi_message_set(self->message, "all points of image %d are identical to "
                    "double precision: they spread over %g at coordinates of "
                    "%g", image, major, st->max_coordinate);
    return FM_EDEGENERATE;
  }
  if (minor <= rounding + FMI_ROUNDING_FACTOR * DBL_EPSILON * major) {
    fmi_message_set(self->message,
                    "the points of image %d are collinear: F is not "
                    "determined", image);
    return FM_EDEGENERATE;
  }
  return FM_OK;
}

/* Enough matches, all finite, spread in both images; computes the point
 * statistics the normalisation needs. */
static fm_status check_matches(fm_estimator *self, const fm_result *r,
                               fmi_point_stats *st1, fmi_point_stats *st2)
{
  size_t i, n = r->n, need = min_matches[r->method];
  fm_status status;
  if (n < need) {
    fmi_message_set(self->message,
                    "method '%s' needs at least %zu matches, got %zu",
                    r->method_name, need, n);
    return FM_ETOOFEW;
  }
  for (i = 0; i < n; i++)
    if (!fmi_all_finite(2, &r->x1[2 * i]) || !fmi_all_finite(2, &r->x2[2 * i])) {
      fmi_message_set(self->message,
                      "match %zu of %zu (counting from 1) has a NaN or "
                      "infinite coordinate", i + 1, n);
      return FM_ENONFINITE;
    }
  fmi_point_stats_compute(n, r->x1, st1);
  fmi_point_stats_compute(n, r->x2, st2);
  status = check_spread(self, 1, st1);
  if (status == FM_OK)
    status = check_spread(self, 2, st2);
  return status;
}

/* Enough distinct matches for the method: checked up front by the
 * sampling methods (7 for a subsample, one more to tell its solutions
 * apart; repeated matches would otherwise only show as degenerate
 * subsamples), and by the linear ones to explain a rank deficiency. */
static fm_status check_distinct(fm_estimator *self, const fm_result *r)
{
  size_t distinct = fmi_distinct_matches(r->n, r->x1, r->x2);
  if (distinct == 0) {
    fmi_message_set(self->message, "out of memory");
    return FM_ENOMEM;
  }
  if (distinct >= min_matches[r->method])
    return FM_OK;
  fmi_message_set(self->message, "only %zu of the %zu matches are distinct; "
                  "method '%s' needs %zu", distinct, r->n, r->method_name,
                  min_matches[r->method]);
  return FM_EDEGENERATE;
}

/* The relative size of the rounding errors in the normalised U_n: those of
 * the coordinates, eps |x| / spread in each image, and those of its QR
 * reduction, eps sqrt(n) (see FMI_ROUNDING_FACTOR). A singular value of
 * U_n below it times the largest is zero; it also decides the rank of the
 * least-squares subproblems of methods 8point-fixed and rank2. */
static double design_rounding(size_t n, const fmi_point_stats *st1,
                              const fmi_point_stats *st2)
{
  return FMI_ROUNDING_FACTOR * DBL_EPSILON *
         (sqrt((double)n) + st1->max_coordinate / st1->mean_distance +
          st2->max_coordinate / st2->mean_distance);
}

/* The linear system must leave F unique: a null space of U_n of dimension
 * 1 (2 for the 7-point, whose cubic then picks F). Too few distinct
 * matches, or noise-free coplanar points or a pure rotation, leave it
 * larger (Sect. 5.2): a singular value within rounding of zero, or below
 * the option rank-tolerance. */
static fm_status check_rank(fm_estimator *self, const fm_result *r,
                            const double s[9], double rounding)
{
  double tolerance =
      fmax(self->options[FMI_EST_RANK_TOLERANCE].real, rounding);
  int k = r->linear == FMI_METHOD_7POINT ? 6 : 7;
  if (s[k] > tolerance * s[0])
    return FM_OK;
  /* Say why: duplicates are the simple explanation, checked only now so
   * that the common path does not pay for sorting. */
  if (check_distinct(self, r) == FM_EDEGENERATE)
    return FM_EDEGENERATE;
  fmi_message_set(self->message,
                  "the %zu matches leave F undetermined: U_n has rank "
                  "below %d (coplanar scene points, or a critical "
                  "configuration; Sect. 5.2)", r->n, k + 1);
  return FM_EDEGENERATE;
}

/* The method's solutions in normalised coordinates; returns their count, 0
 * on failure (with the message set). */
static int solve(fm_estimator *self, const fm_result *r, const double R[81],
                 const double Vt[81], double rcond,
                 double F[FM_MAX_SOLUTIONS][9])
{
  int method = r->linear;
  int enforce = self->options[FMI_EST_ENFORCE_RANK2].integer != 0;
  int count = 1;
  switch (method) {
  case FMI_METHOD_7POINT:
    count = fmi_seven_point(Vt, F);
    break;
  case FMI_METHOD_8POINT:
    fmi_eight_point(Vt, F[0]);
    break;
  case FMI_METHOD_8POINT_FIXED:
    if (fmi_eight_point_fixed(R, rcond, F[0]) != FM_OK)
      count = 0;
    break;
  case FMI_METHOD_RANK2:
    enforce = 0; /* the solution is singular by construction */
    if (fmi_rank2_analytic(R, rcond, F[0]) != FM_OK)
      count = 0;
    break;
  }
  if (count == 0)
    fmi_message_set(self->message, "method '%s' found no solution: the "
                    "matches are degenerate for it", r->method_name);
  else if (enforce && (method == FMI_METHOD_8POINT ||
                       method == FMI_METHOD_8POINT_FIXED))
    fm_closest_singular(F[0], F[0]);
  return count;
}

static double rms_sampson(const double F[9], size_t n, const double *x1,
                          const double *x2)
{
  double sum = 0;
  size_t i;
  for (i = 0; i < n; i++) {
    double d = fmi_sampson(F, &x1[2 * i], &x2[2 * i]);
    sum += d * d;
  }
  return sqrt(sum / (double)n);
}

static void swap9(double a[9], double b[9])
{
  double tmp[9];
  memcpy(tmp, a, sizeof tmp);
  memcpy(a, b, sizeof tmp);
  memcpy(b, tmp, sizeof tmp);
}

/* Several solutions from more than 7 matches: best RMS Sampson first (F in
 * pixels, and Fn in normalised coordinates alike). With exactly 7 all fit
 * exactly and keep the order of the cubic's roots. */
static void rank_solutions(int count, double F[FM_MAX_SOLUTIONS][9],
                           double Fn[FM_MAX_SOLUTIONS][9], size_t n,
                           const double *x1, const double *x2)
{
  double score[FM_MAX_SOLUTIONS], t;
  int i, j;
  if (count < 2 || n <= 7)
    return;
  for (i = 0; i < count; i++)
    score[i] = rms_sampson(F[i], n, x1, x2);
  for (i = 1; i < count; i++)
    for (j = i; j > 0 && score[j] < score[j - 1]; j--) {
      t = score[j]; score[j] = score[j - 1]; score[j - 1] = t;
      swap9(F[j], F[j - 1]);
      swap9(Fn[j], Fn[j - 1]);
    }
}

/* The epipoles in pixels of the estimate est, found in the normalised
 * coordinates it was computed in (where F is well scaled: in pixels its
 * entries may span thirty orders of magnitude) and mapped back:
 * e = T^-1 e_n. FM_EDEGENERATE when it has rank below 2. */
static fm_status pixel_epipoles(const fmi_normalized_F *est, double e1[3],
                                double e2[3])
{
  double e1n[3], e2n[3], S[9], Sinv[9];
  if (fm_epipoles(est->F, e1n, e2n) != FM_OK)
    return FM_EDEGENERATE;
  fmi_scale_to_unit_max(est->T1, S);
  if (fmi_inverse3(S, Sinv) != FM_OK)
    return FM_EDEGENERATE;
  fmi_mul3v(Sinv, e1n, e1);
  fmi_scale_to_unit_max(est->T2, S);
  if (fmi_inverse3(S, Sinv) != FM_OK)
    return FM_EDEGENERATE;
  fmi_mul3v(Sinv, e2n, e2);
  return fmi_unit_point(e1) && fmi_unit_point(e2) ? FM_OK : FM_EDEGENERATE;
}

/* Normalise, reduce U_n, check its rank and solve with the linear method
 * r->linear: the solutions in pixels into r, the estimate in normalised
 * coordinates into est. */
static fm_status run_linear(fm_estimator *self, fm_result *r,
                            const fmi_point_stats *st1,
                            const fmi_point_stats *st2, fmi_normalized_F *est)
{
  double *T1 = est->T1, *T2 = est->T2, R[81], s[9], Vt[81];
  double Fn[FM_MAX_SOLUTIONS][9], rounding = design_rounding(r->n, st1, st2);
  fm_status status;
  int k;
  if (fmi_normalization(r->normalization, st1, T1) != FM_OK ||
      fmi_normalization(r->normalization, st2, T2) != FM_OK) {
    fmi_message_set(self->message, "cannot normalise the points");
    return FM_EDEGENERATE;
  }
  fmi_design_reduce(r->n, r->x1, r->x2, T1, T2, NULL, R);
  if (fmi_svd9(R, s, Vt) != FM_OK) {
    fmi_message_set(self->message, "LAPACK failed on the design matrix");
    return FM_ENUMERIC;
  }
  status = check_rank(self, r, s, rounding);
  if (status != FM_OK)
    return status;
  /* kappa = lambda_1 / lambda_8 of U^T U = (s_1 / s_8)^2, Sect. 3.2.5. */
  r->kappa = s[7] > 0 ? (s[0] / s[7]) * (s[0] / s[7]) : HUGE_VAL;
  r->count = solve(self, r, R, Vt, rounding, Fn);
  if (r->count == 0)
    return FM_EDEGENERATE;
  for (k = 0; k < r->count; k++)
    if (fmi_denormalize(T1, T2, Fn[k], r->F[k]) != FM_OK) {
      fmi_message_set(self->message, "method '%s' returned F = 0",
                      r->method_name);
      return FM_EDEGENERATE;
    }
  rank_solutions(r->count, r->F, Fn, r->n, r->x1, r->x2);
  memcpy(est->F, Fn[0], sizeof est->F);
  return FM_OK;
}

/* A result on the n matches and with the options of self, not yet
 * computed. It reads the caller's arrays until keep_inputs copies them:
 * the copies are made last, once the estimate's buffers are freed, so
 * that they do not add to its peak memory. */
static fm_result *new_result(const fm_estimator *self, size_t n,
                             const double *x1, const double *x2)
{
  size_t count;
  const fmi_option_def *defs = fmi_options_table(FM_TABLE_ESTIMATOR, &count);
  fm_result *r;
  if (n > SIZE_MAX / (3 * sizeof(double)))
    return NULL; /* reported as out of memory */
  r = calloc(1, sizeof *r);
  if (!r)
    return NULL;
  /* Only read (never written) until keep_inputs replaces them. */
  r->x1 = (double *)x1;
  r->x2 = (double *)x2;
  r->n = n;
  memcpy(r->options, self->options, sizeof r->options);
  r->method = (int)self->options[FMI_EST_METHOD].integer;
  r->linear = r->method == FMI_METHOD_NONLINEAR
                  ? initial_methods[self->options[FMI_EST_INITIAL].integer]
                  : r->method >= FMI_METHOD_LMEDS ? FMI_METHOD_8POINT
                                                  : r->method;
  r->sigma = NAN;
  r->normalization = (int)self->options[FMI_EST_NORMALIZATION].integer;
  fmi_option_choice_name(&defs[FMI_EST_METHOD], r->method, r->method_name,
                         sizeof r->method_name);
  fmi_option_choice_name(&defs[FMI_EST_NORMALIZATION], r->normalization,
                         r->normalization_name, sizeof r->normalization_name);
  if (r->method == FMI_METHOD_NONLINEAR) {
    fmi_option_choice_name(&defs[FMI_EST_CRITERION],
                           self->options[FMI_EST_CRITERION].integer,
                           r->criterion_name, sizeof r->criterion_name);
    fmi_option_choice_name(&defs[FMI_EST_OPTIMIZER],
                           self->options[FMI_EST_OPTIMIZER].integer,
                           r->optimizer_name, sizeof r->optimizer_name);
  } else if ((r->method == FMI_METHOD_LMEDS ||
              r->method == FMI_METHOD_RANSAC) &&
             self->options[FMI_EST_REFINE].integer != FMI_REFINE_NONE) {
    /* The final refinement over the inliers is method nonlinear's. */
    fmi_option_choice_name(&defs[FMI_EST_REFINE],
                           self->options[FMI_EST_REFINE].integer,
                           r->criterion_name, sizeof r->criterion_name);
    snprintf(r->optimizer_name, sizeof r->optimizer_name, "minpack");
  }
  return r;
}

/* Covariances must be finite and positive definite, and only method
 * nonlinear uses them. */
static fm_status check_covariances(fm_estimator *self, const fm_result *r,
                                   const double *cov1, const double *cov2)
{
  size_t i;
  if (!cov1 && !cov2)
    return FM_OK;
  if (!cov1 || !cov2) {
    fmi_message_set(self->message, "give the covariances of both images");
    return FM_EINVAL;
  }
  if (r->method != FMI_METHOD_NONLINEAR) {
    fmi_message_set(self->message, "covariances are used by method "
                    "nonlinear only, not by '%s'", r->method_name);
    return FM_EINVAL;
  }
  for (i = 0; i < 2 * r->n; i++) {
    const double *c = i < r->n ? &cov1[3 * i] : &cov2[3 * (i - r->n)];
    if (!fmi_all_finite(3, c) || !(c[0] > 0) || !(c[2] > 0) ||
        !(fabs(c[1]) / sqrt(c[0]) / sqrt(c[2]) < 1)) {
      fmi_message_set(self->message, "the covariance of match %zu of %zu "
                      "(counting from 1) in image %d is not positive "
                      "definite", i % r->n + 1, r->n, i < r->n ? 1 : 2);
      return FM_EINVAL;
    }
  }
  return FM_OK;
}

/* A copy of the n x columns doubles of *values in place of them (NULL
 * stays NULL); 0 when out of memory, *values then NULL. */
static int keep_copy(double **values, size_t n, int columns)
{
  size_t bytes = (size_t)columns * n * sizeof(double);
  const double *given = *values;
  if (!given)
    return 1;
  *values = malloc(bytes ? bytes : 1);
  if (!*values)
    return 0;
  if (bytes)
    memcpy(*values, given, bytes);
  return 1;
}

/* The result's own copies of the caller's matches and covariances, which
 * it read until now. */
static fm_status keep_inputs(fm_result *r)
{
  int ok = keep_copy(&r->x1, r->n, 2);
  ok = keep_copy(&r->x2, r->n, 2) && ok;
  ok = keep_copy(&r->cov1, r->n, 3) && ok;
  ok = keep_copy(&r->cov2, r->n, 3) && ok;
  return ok ? FM_OK : FM_ENOMEM;
}

/* Frees a result that still reads the caller's arrays. */
static void free_borrowing(fm_result *r)
{
  if (r)
    r->x1 = r->x2 = r->cov1 = r->cov2 = NULL;
  fm_result_free(r);
}

/* The centre c of T = [W, -W c; 0 0 1] and W (T without its translation). */
static void split_translation(const double T[9], double c[2], double W[9])
{
  double det = T[0] * T[4] - T[1] * T[3];
  c[0] = -(T[4] * T[2] - T[1] * T[5]) / det;
  c[1] = -(T[0] * T[5] - T[3] * T[2]) / det;
  memcpy(W, T, 9 * sizeof *W);
  W[2] = W[5] = 0;
}

/* F in pixels holds the estimate when the matches' distances under it are
 * those under the estimate itself, computed in coordinates centred on the
 * points (exact but for rounding): far from the origin, x2^T F x1 sums
 * terms that cancel, and the rounding of F's entries alone can move the
 * distances by the (offset / spread)^2 times epsilon times the spread. Of
 * the matches of nonzero weight, no distance may move by more than a
 * tenth of their RMS plus 1e-4 of the spread (noise-free matches). */
static fm_status pixel_F_holds(fm_estimator *self, const fm_result *r,
                               const fmi_normalized_F *est)
{
  double c1[2], c2[2], W1[9], W2[9], Fc[9], moved = 0, sum = 0, count = 0;
  double spread, offset = 0;
  size_t i;
  split_translation(est->T1, c1, W1);
  split_translation(est->T2, c2, W2);
  fmi_transpose3(W2, W2);
  fmi_mul3(W2, est->F, Fc);
  fmi_mul3(Fc, W1, Fc);
  if (fm_normalize_F(Fc, Fc) != FM_OK)
    return FM_OK; /* rank and epipoles are judged elsewhere */
  spread = fmax(1 / sqrt(fabs(W1[0] * W1[4] - W1[1] * W1[3])),
                1 / sqrt(fabs(W2[0] * W2[4] - W2[1] * W2[3])));
  for (i = 0; i < r->n; i++) {
    double y1[2], y2[2], d;
    if (fmi_result_weight(r, i) == 0)
      continue;
    y1[0] = r->x1[2 * i] - c1[0];
    y1[1] = r->x1[2 * i + 1] - c1[1];
    y2[0] = r->x2[2 * i] - c2[0];
    y2[1] = r->x2[2 * i + 1] - c2[1];
    d = fabs(fmi_sampson(Fc, y1, y2));
    moved = fmax(moved, fabs(fabs(fmi_sampson(r->F[0], &r->x1[2 * i],
                                              &r->x2[2 * i])) - d));
    sum += d * d;
    count++;
    offset = fmax(offset, fmax(fabs(r->x1[2 * i]), fabs(r->x2[2 * i])));
  }
  if (!(count > 0) || moved <= 0.1 * sqrt(sum / count) + 1e-4 * spread)
    return FM_OK;
  fmi_message_set(self->message, "F in pixels cannot hold the estimate: "
                  "for points %.3g px from the origin, spread over %.3g px, "
                  "rounding F moves their distances by %.3g px (RMS %.3g "
                  "px): shift the coordinates toward the origin",
                  offset, spread, moved, sqrt(sum / count));
  return FM_ENUMERIC;
}

/* fm_estimate_weighted on self, a private copy of the caller's estimator:
 * its message is this call's. */
static fm_status estimate(fm_estimator *self, size_t n, const double *x1,
                          const double *x2, const double *cov1,
                          const double *cov2, fm_result **result)
{
  fmi_point_stats st1, st2;
  fmi_normalized_F est;
  fm_result *r;
  fm_status status;
  if (!result || (n > 0 && (!x1 || !x2))) {
    fmi_message_set(self->message, "fm_estimate: NULL argument");
    return FM_EINVAL;
  }
  r = new_result(self, n, x1, x2);
  if (!r) {
    fmi_message_set(self->message, "out of memory");
    return FM_ENOMEM;
  }
  status = check_covariances(self, r, cov1, cov2);
  if (status == FM_OK && cov1) {
    r->cov1 = (double *)cov1; /* read only, as the matches */
    r->cov2 = (double *)cov2;
  }
  if (status == FM_OK)
    status = check_matches(self, r, &st1, &st2);
  if (status == FM_OK && r->method == FMI_METHOD_AFFINE) {
    status = check_distinct(self, r);
    if (status == FM_OK)
      status = fmi_affine_estimate(self, r, &est);
  } else if (status == FM_OK && r->method == FMI_METHOD_RANSAC_AFFINE) {
    status = check_distinct(self, r);
    if (status == FM_OK)
      status = fmi_affine_robust(self, r, &est);
  } else if (status == FM_OK && (r->method == FMI_METHOD_LMEDS ||
                                 r->method == FMI_METHOD_RANSAC)) {
    r->kappa = NAN; /* no single linear system */
    status = check_distinct(self, r);
    if (status == FM_OK)
      status = fmi_robust_estimate(self, r, &est);
  } else if (status == FM_OK) {
    status = run_linear(self, r, &st1, &st2, &est);
    if (status == FM_OK && r->method == FMI_METHOD_NONLINEAR)
      status = fmi_refine_result(self, r, NULL, &st1, &st2, &est);
    if (status == FM_OK && r->method == FMI_METHOD_M_ESTIMATOR)
      status = fmi_m_estimate(self, r, &est);
  }
  if (status == FM_OK && pixel_epipoles(&est, r->e1, r->e2) != FM_OK) {
    fmi_message_set(self->message, "the estimate has rank below 2: the "
                    "matches are degenerate");
    status = FM_EDEGENERATE;
  }
  if (status == FM_OK)
    status = pixel_F_holds(self, r, &est);
  if (status == FM_OK)
    status = fmi_uncertainty_compute(self, r);
  if (status == FM_OK && fmi_gric_diagnose(r, &est) != FM_OK) {
    fmi_message_set(self->message, "out of memory");
    status = FM_ENOMEM;
  }
  if (status != FM_OK) {
    free_borrowing(r);
    return status;
  }
  if (keep_inputs(r) != FM_OK) {
    fm_result_free(r); /* its copies, NULL or made */
    fmi_message_set(self->message, "out of memory");
    return FM_ENOMEM;
  }
  *result = r;
  return FM_OK;
}

fm_status fm_estimate_weighted(fm_estimator *self, size_t n, const double *x1,
                               const double *x2, const double *cov1,
                               const double *cov2, fm_result **result)
{
  /* Only read self, so that threads may share one configured estimator;
   * the message goes to the calling thread. */
  fm_estimator run;
  fm_status status;
  double start = fmi_seconds_now();
  if (result)
    *result = NULL;
  if (!self)
    return FM_EINVAL;
  memcpy(run.options, self->options, sizeof run.options);
  run.message[0] = '\0';
  run.progress = self->progress;
  run.progress_user = self->progress_user;
  status = estimate(&run, n, x1, x2, cov1, cov2, result);
  if (status == FM_OK)
    (*result)->seconds = fmi_seconds_now() - start;
  fmi_estimate_message_keep(self, run.message);
  return status;
}

fm_status fm_estimate(fm_estimator *self, size_t n, const double *x1,
                      const double *x2, fm_result **result)
{
  return fm_estimate_weighted(self, n, x1, x2, NULL, NULL, result);
}
