/* libfm — fm_estimator.h: estimating F from point matches.
 *
 * An fm_estimator holds options (see fm_options.h for the table, or
 * `fmatrix --help`); fm_estimate() runs it on n matches and returns an
 * fm_result with F, every solution the method found, the epipoles, the
 * residuals and diagnostics.
 *
 * Points are pixel coordinates as n x 2 row-major arrays (x0 y0 x1 y1 ...);
 * x1[i] in image 1 matches x2[i] in image 2, and the estimate satisfies
 * x2^T F x1 = 0. Every F returned has unit Frobenius norm and the sign that
 * makes its entry of largest magnitude positive (the first such entry in
 * row-major order when several tie), so that results compare directly.
 *
 * Methods (option "method"; sections of Zhang's review):
 *   "7point"        exact solution from 7 matches, Sect. 3.1: one to three
 *                   solutions, all returned. With more than 7 matches the
 *                   two-dimensional least-squares null space is used and the
 *                   solutions are ranked by RMS Sampson distance.
 *   "8point"        eigen analysis with ||f|| = 1, Sect. 3.2.2 (computed by
 *                   SVD of U_n), then rank 2 by SVD, Sect. 3.2.3.
 *   "8point-fixed"  linear least squares with one coefficient of F fixed to
 *                   1, Sect. 3.2.1; all nine choices are tried and the one
 *                   with the smallest ||U_n f|| / ||f|| is kept.
 *   "rank2"         analytic method with the rank-2 constraint, Sect. 3.3:
 *                   all 36 pairs of free coefficients, up to 108 candidates,
 *                   the one with the smallest ||U_n f|| (||f|| = 1) kept.
 *   "nonlinear"     the linear method of option "initial", refined by
 *                   minimising option "criterion" (Sect. 3.4-3.6):
 *                   "epipolar" (eq. 15), "sampson" (eq. 21),
 *                   "reprojection" (eqs. 22-23, the maximum-likelihood
 *                   estimate for Gaussian noise) or "iterative-linear"
 *                   (the reweighted 8-point scheme of Sect. 3.4.1, whose
 *                   fixed point is near the minimiser of eq. 15 but not
 *                   on it; its optimizer is reported as
 *                   "reweighted-8point"), with
 *                   option "optimizer": "minpack" (Levenberg-Marquardt over
 *                   the 36-map parameterisation of Sect. 3.4.2, the map
 *                   re-chosen as it degrades) or "nlopt" (SLSQP over the
 *                   unit 9-vector with det F = 0). Both start from the
 *                   closest rank-2 matrix to the linear estimate and never
 *                   end above its cost; an exact start (noise-free
 *                   matches) is returned at once. Distances are in pixels
 *                   whatever coordinates the optimiser uses.
 *   "lmeds"         least median of squares, Sect. 3.7.2: bucketed 7-point
 *                   subsamples, as many as eq. (30) asks for, the inliers
 *                   within option "inlier-sigmas" robust standard
 *                   deviations (eq. 29), then option "refine" over them.
 *                   Breakdown point 50 %.
 *   "m-estimator"   iteratively reweighted least squares, eq. (28),
 *                   Sect. 3.7.1, with option "weight", from the 8-point.
 *   "ransac"        the default: 7-point subsamples scored by the
 *                   truncated quadratic averaged over every threshold up
 *                   to option "threshold", with SPRT, local optimisation
 *                   and a plane-and-parallax test; the inliers and their
 *                   noise level from a Gaussian plus uniform mixture fit
 *                   (the search repeated at the band that noise needs when
 *                   the threshold is far from it, the most likely fit
 *                   kept), then option "refine" over the inliers.
 *                   lmeds and ransac need 8 distinct matches and refuse
 *                   inliers that do not determine F (FM_EDEGENERATE).
 *   "affine"        affine cameras, Sect. 5.3: F = [[0,0,a],[0,0,b],[c,d,e]]
 *                   by orthogonal regression of the matches (x1, y1, x2,
 *                   y2) in R^4, the maximum-likelihood estimate under the
 *                   same isotropic noise in both images (both images are
 *                   centred and scaled by one common factor whatever
 *                   option "normalization" says). 4 distinct matches;
 *                   FM_EDEGENERATE when they span fewer than three
 *                   dimensions of R^4 (a scene plane). The condition
 *                   number is the ratio of the largest to the second
 *                   smallest eigenvalue of their 4 x 4 scatter matrix.
 *   "ransac-affine" its robust variant: 4-match subsamples on the engine
 *                   of ransac, scored by its marginal score on the Sampson
 *                   (here orthogonal) distance, the inliers within option
 *                   "threshold" and the regression over them until they
 *                   settle; sigma is their RMS distance with the fit's 4
 *                   degrees of freedom taken out. 5 distinct matches;
 *                   FM_EDEGENERATE when the inliers do not spread beyond
 *                   5 sigma in a third dimension, or are no more than
 *                   matches without a common geometry gather by chance
 *                   (an a-contrario test, see fmatrix(1)).
 * Coordinates are normalised inside every method (option "normalization",
 * Sect. 3.2.5) and F is mapped back to pixels.
 */
#ifndef FM_ESTIMATOR_H
#define FM_ESTIMATOR_H

#include <stddef.h>
#include "fm_base.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct fm_estimator fm_estimator;
typedef struct fm_result fm_result;

/* The largest number of solutions a result can hold (the 7-point's cubic). */
#define FM_MAX_SOLUTIONS 3

/* Distances between a match and the epipolar geometry, all in pixels except
 * the algebraic residual. */
typedef enum fm_distance {
  FM_DISTANCE_ALGEBRAIC = 0, /* x2^T F x1 with ||F||_Frobenius = 1 (no unit) */
  FM_DISTANCE_SYMMETRIC = 1, /* sqrt((d1^2 + d2^2) / 2): d1, d2 the distances
                                of x1, x2 to their epipolar lines F^T x2 and
                                F x1 (the RMS of the two, eq. (15)) */
  FM_DISTANCE_SAMPSON = 2,   /* first-order geometric distance, eq. (21) */
  FM_DISTANCE_MAX_EPIPOLAR = 3 /* max(d1, d2), the larger of the two
                                  point-line distances: the distance that
                                  OpenCV's FM_RANSAC compares with its
                                  threshold */
} fm_distance;
/* The number of kinds of distance: they are 0 .. FM_DISTANCE_COUNT - 1. */
#define FM_DISTANCE_COUNT 4

/* ---- create and destroy ------------------------------------------------ */

/* A new estimator with every option at its default. NULL when out of memory. */
FM_API fm_estimator *fm_estimator_new(void);
/* A copy with the same options. NULL when out of memory or self is NULL. */
FM_API fm_estimator *fm_estimator_copy(const fm_estimator *self);
/* Frees the estimator; NULL is a no-op. */
FM_API void fm_estimator_free(fm_estimator *self);

/* ---- set and get options (names from FM_TABLE_ESTIMATOR) -------------- */

/* Each setter returns FM_OK, or FM_EINVAL for an unknown name, a value of
 * the wrong type or out of range (the option then keeps its value, and
 * fm_estimator_message() says why). set_string accepts every type written as
 * text ("0.99", "42", "true"); set_double accepts integers of integer
 * options; set_int sets integers, booleans (0/1) and doubles. */
FM_API fm_status fm_estimator_set_double(fm_estimator *self, const char *name,
                                         double value);
FM_API fm_status fm_estimator_set_int(fm_estimator *self, const char *name,
                                      long long value);
FM_API fm_status fm_estimator_set_string(fm_estimator *self, const char *name,
                                         const char *value);
/* Getters return FM_EINVAL for an unknown name or a type mismatch (get_string
 * works for every type and writes the value as text into buf, truncated to
 * size bytes including the terminating NUL). */
FM_API fm_status fm_estimator_get_double(const fm_estimator *self,
                                         const char *name, double *value);
FM_API fm_status fm_estimator_get_int(const fm_estimator *self,
                                      const char *name, long long *value);
FM_API fm_status fm_estimator_get_string(const fm_estimator *self,
                                         const char *name, char *buf,
                                         size_t size);

/* The message of the last failed call on this estimator (a setter or
 * fm_estimate), "" when there was none. Valid until the next call. The
 * message of fm_estimate is kept per thread: each thread reads that of its
 * own last fm_estimate call on self (until it calls fm_estimate on another
 * estimator). */
FM_API const char *fm_estimator_message(const fm_estimator *self);

/* ---- process ----------------------------------------------------------- */

/* Estimates F from n matches x1[i] <-> x2[i] (n x 2 row-major arrays; the
 * library copies what it needs and keeps no pointer). It only reads the
 * estimator: many threads may call it at once on one configured estimator
 * (as long as none changes its options meanwhile), each getting its own
 * message. (Built with a compiler that offers no thread-local storage,
 * which the common ones all do, the message is kept in the estimator,
 * which then must not be shared.) On FM_OK, *result is
 * a new result the caller frees with fm_result_free(); on failure *result is
 * NULL and fm_estimator_message() explains. Failures: FM_EINVAL (NULL
 * pointers), FM_ETOOFEW, FM_ENONFINITE, FM_EDEGENERATE (identical or
 * collinear points, too few distinct matches, a rank-deficient system such
 * as noise-free coplanar points; also coordinates libfm cannot compute
 * with: beyond 3.4e153 in magnitude, or points spread over less than
 * 3e-154, where squares overflow or underflow), FM_ENUMERIC, FM_ENOMEM.
 * Far from the origin, F in pixels is only as good as its entries' rounding
 * allows (at 1e8 px from points spread over 200 px, about 1e-4 px); the
 * epipoles are computed where F is well scaled. When that rounding moves
 * the distances of the matches (those of nonzero weight) by more than a
 * tenth of their RMS under the estimate plus 1e-4 of their spread, F is
 * refused: FM_ENUMERIC (at 1e11 px, say, it errs by 100 px and more). */
FM_API fm_status fm_estimate(fm_estimator *self, size_t n, const double *x1,
                             const double *x2, fm_result **result);

/* The same with per-match 2x2 covariances of the points (pixels^2), cov1
 * for image 1 and cov2 for image 2, n x 3 row-major (var_x, cov_xy,
 * var_y): the criteria are then Mahalanobis distances (Sect. 3.6). Both
 * NULL is fm_estimate. Only method "nonlinear" uses covariances (FM_EINVAL
 * otherwise, and for one that is not positive definite). */
FM_API fm_status fm_estimate_weighted(fm_estimator *self, size_t n,
                                      const double *x1, const double *x2,
                                      const double *cov1, const double *cov2,
                                      fm_result **result);

/* ---- get results -------------------------------------------------------- */

/* The getters accept a NULL result: they then write nothing and return 0,
 * "", NaN or FM_EINVAL. */

/* Frees the result; NULL is a no-op. */
FM_API void fm_result_free(fm_result *self);

/* The estimate (the first solution). */
FM_API void fm_result_get_F(const fm_result *self, double F[9]);
/* Number of solutions, 1 to FM_MAX_SOLUTIONS (only "7point" gives more than
 * one), and solution k (0 <= k < count; FM_EINVAL otherwise). */
FM_API int fm_result_solution_count(const fm_result *self);
FM_API fm_status fm_result_get_solution(const fm_result *self, int k,
                                        double F[9]);
/* Epipoles of the estimate: F e1 = 0 and F^T e2 = 0, homogeneous unit
 * vectors (see fm_epipoles() for the sign rule). */
FM_API void fm_result_get_epipoles(const fm_result *self, double e1[3],
                                   double e2[3]);
/* Number of matches the estimate was computed from. */
FM_API size_t fm_result_match_count(const fm_result *self);
/* Per-match distances of the estimate (n values into out). */
FM_API fm_status fm_result_get_residuals(const fm_result *self,
                                         fm_distance distance, double *out);
/* Mean, RMS and maximum of a distance over the matches; any output pointer
 * may be NULL. For the algebraic residual, of its absolute value. */
FM_API fm_status fm_result_residual_stats(const fm_result *self,
                                          fm_distance distance, double *mean,
                                          double *rms, double *max);
/* Condition number kappa = lambda_1 / lambda_8 of U_n^T U_n in the
 * normalised coordinates the method worked in, Sect. 3.2.5 (for method
 * "nonlinear", of its linear start). */
FM_API double fm_result_condition_number(const fm_result *self);
/* The method and normalisation that produced the result (option values). */
FM_API const char *fm_result_method(const fm_result *self);
FM_API const char *fm_result_normalization(const fm_result *self);
/* Whether the estimate read the estimator option called name: 1 when its
 * method reads it (fm_options_read_by) or its other settings make it read
 * it (uncertainty "statistical" reads seed, threads and uncertainty-runs
 * with every method, and uncertainty-runs only then), 0 when the option's
 * value played no part, -1 for an unknown option or a NULL result. The
 * estimator accepts every option whatever the method; this tells which
 * ones mattered. */
FM_API int fm_result_option_read(const fm_result *self, const char *name);
/* The same for the next estimate of the configured estimator self (what
 * the front ends check an explicitly given option against). */
FM_API int fm_estimator_reads(const fm_estimator *self, const char *name);

/* Method "nonlinear", and the final refinement of the inliers by methods
 * "lmeds" and "ransac" (option "refine"): the criterion and optimizer (""
 * for the linear methods; "reweighted-8point" for criterion
 * "iterative-linear", which is its own algorithm), how the minimisation
 * ended (FM_CONVERGED, FM_STOP_GRADIENT, FM_STOP_MAXEVAL or
 * FM_STOP_PRECISION; FM_OK when nothing was minimised, FM_EINVAL for a
 * NULL result), its iterations (for optimizer "minpack", the Jacobians
 * it used), evaluations of the criterion and switches of parameterisation
 * map, and the criterion's cost (sum of squared
 * residuals over the matches minimised, pixels^2) at the start and at the
 * end (NaN when nothing was minimised). */
FM_API const char *fm_result_criterion(const fm_result *self);
FM_API const char *fm_result_optimizer(const fm_result *self);
FM_API fm_status fm_result_termination(const fm_result *self);
FM_API int fm_result_iterations(const fm_result *self);
FM_API int fm_result_evaluations(const fm_result *self);
FM_API int fm_result_map_switches(const fm_result *self);
FM_API double fm_result_initial_cost(const fm_result *self);
FM_API double fm_result_cost(const fm_result *self);

/* The robust methods ("lmeds", "m-estimator", "ransac"); the others count
 * every match as an inlier of weight 1.
 * - inliers: n flags (1 = inlier) of the final F, in input order; for
 *   ransac at most one match per point (a point has one true match: of
 *   the matches that share a point in either image, or of a match listed
 *   more than once, only the one nearest its epipolar lines, the first
 *   listed on a tie, is an inlier);
 * - weights: n weights of the final F (0 or 1 for lmeds and ransac, w(r /
 *   sigma) of option "weight" for m-estimator);
 * - sigma: the noise level of the inliers, pixels: the robust standard
 *   deviation of eq. (29) for lmeds (of its residual sqrt(d1^2 + d2^2)) and
 *   m-estimator, the standard deviation of the inlier component of the
 *   Gaussian plus uniform mixture fitted to the Sampson distances of the
 *   inliers (one match per point) for ransac; NaN for the other methods;
 * - samples: subsamples drawn, of which degenerate_samples were rejected
 *   before solving or had no solution (0 for non-sampling methods);
 * - stop_reason: why the sampling stopped ("" for non-sampling methods);
 * - warning: "" or why the estimate may be wrong although it was computed
 *   (LMedS beyond its breakdown point). */
FM_API fm_status fm_result_get_inliers(const fm_result *self,
                                       unsigned char *mask);
FM_API size_t fm_result_inlier_count(const fm_result *self);
FM_API fm_status fm_result_get_weights(const fm_result *self,
                                       double *weights);
FM_API double fm_result_sigma(const fm_result *self);
FM_API long long fm_result_samples(const fm_result *self);
FM_API long long fm_result_degenerate_samples(const fm_result *self);
FM_API const char *fm_result_stop_reason(const fm_result *self);
FM_API const char *fm_result_warning(const fm_result *self);

/* ---- uncertainty (option "uncertainty", Sect. 3.8) ---------------------- */
/* With option "uncertainty" "analytic" or "statistical", the result holds
 * the covariance of F (9 x 9, row-major F, of the unit-norm F returned, so
 * of rank 7), of each epipole, and for "analytic" of the seven parameters
 * the covariance was propagated from.
 * - analytic (3.8.2): first order through the minimisation by the
 *   implicit function theorem, Lambda_p = A^-1 B Lambda_x B^T A^-T, with
 *   phi = dC/dp / 2 = 0 at the minimum of the criterion C over the 7
 *   parameters p of the 36-map parameterisation (Sect. 3.4.2), A = d phi /
 *   d p (the Hessian), B = d phi / d x and Lambda_x = sigma^2 I (or the
 *   given covariances) for the matches x; A and B are the whole
 *   derivatives, not their Gauss-Newton forms, which give the review's
 *   (2 C / (n - 7)) H^-1 and miss the sensitivity of matches near an
 *   epipole.
 *   The criterion is that of method "nonlinear" and of option "refine"
 *   over the inliers of "lmeds" and "ransac". Not for the linear methods,
 *   which minimise no criterion, nor for the reweighted 8-point solves
 *   ("m-estimator", criterion "iterative-linear"), whose F is near a
 *   minimiser, not on it, so that the propagation would describe another
 *   estimator (FM_EINVAL; "statistical" serves them).
 * - statistical (3.8.1): "uncertainty-runs" re-estimations on the matches
 *   perturbed by Gaussian noise of level sigma (or of their given
 *   covariances), each F brought to unit norm and to the sign of the
 *   estimate; "nonlinear", "m-estimator" and the linear methods run
 *   again as they are, "lmeds" and "ransac" re-run their final refinement
 *   (method "nonlinear" with criterion "refine") on their perturbed
 *   inliers. Streams keyed by (seed, run): the same bits for every
 *   "threads". Runs that fail are counted and left out.
 * sigma is estimated from the Sampson distances of the matches with
 * weight, sigma^2 = sum w_i d_i^2 / (sum w_i - p), p = 7 (4 for the
 * affine methods; for method m-estimator, whose weights fall with the
 * residual, 1.4826 (1 + 5 / (n - 7)) times their median); with
 * covariances (fm_estimate_weighted) those are taken as they are
 * (sigma = 1). Both need more than p matches with weight (FM_ETOOFEW). */
typedef enum fm_epipole_status {
  FM_EPIPOLE_NONE = -1,         /* no uncertainty was computed */
  FM_EPIPOLE_FINITE = 0,        /* its confidence ellipse is bounded */
  FM_EPIPOLE_NEAR_INFINITY = 1, /* its 95 % confidence region reaches the
                                   line at infinity: only the homogeneous
                                   covariance is meaningful */
  FM_EPIPOLE_AT_INFINITY = 2    /* the epipole is a direction (e[2] = 0) */
} fm_epipole_status;
/* "none", "finite", "near-infinity" or "at-infinity". */
FM_API const char *fm_epipole_status_name(fm_epipole_status status);
/* A function fm_estimate calls, from the calling thread, as the runs of
 * uncertainty "statistical" progress: done of total runs made (at most
 * about a hundred calls, the last with done = total). */
typedef void (*fm_progress_fn)(void *user, long long done, long long total);
/* Installs (or with NULL removes) the progress function of self; copies
 * made by fm_estimator_copy keep it. FM_EINVAL for a NULL self. */
FM_API fm_status fm_estimator_set_progress(fm_estimator *self,
                                           fm_progress_fn progress,
                                           void *user);
/* "none", "analytic" or "statistical" ("" for a NULL result). */
FM_API const char *fm_result_uncertainty(const fm_result *self);
/* The noise level sigma the covariances assume, pixels (1 with given
 * covariances; NaN without uncertainty). */
FM_API double fm_result_uncertainty_sigma(const fm_result *self);
/* Statistical: the runs made and how many of them failed (0 otherwise). */
FM_API long long fm_result_uncertainty_runs(const fm_result *self);
FM_API long long fm_result_uncertainty_failures(const fm_result *self);
/* The 9 x 9 covariance of F (row-major in both indices); statistical also
 * the mean of the aligned runs (mean may be NULL). FM_EINVAL without
 * uncertainty. */
FM_API fm_status fm_result_get_F_covariance(const fm_result *self,
                                            double cov[81], double mean[9]);
/* Analytic: the 7 x 7 covariance of the parameters (x, y, x', y' and the
 * three free of a, b, c, d, Sect. 3.4.2) in the isotropically normalised
 * coordinates of the matches with weight, and the map: the row i0 and
 * column j0 (0..2) eliminated and the fixed coefficient (0..3 for a, b, c,
 * d); map may be NULL. FM_EINVAL otherwise. */
FM_API fm_status fm_result_get_parameter_covariance(const fm_result *self,
                                                    double cov[49],
                                                    int map[3]);
/* The status of epipole image (1: e1 with F e1 = 0, 2: e2 with F^T e2 = 0). */
FM_API fm_epipole_status fm_result_epipole_status(const fm_result *self,
                                                  int image);
/* The 2 x 2 covariance (pixels^2, row-major) of the epipole's position:
 * FM_OK when its status is finite; FM_EDEGENERATE near infinity (written:
 * the first-order value, which does not describe the region) and at
 * infinity (NaN); FM_EINVAL without uncertainty or for a bad image. */
FM_API fm_status fm_result_get_epipole_covariance(const fm_result *self,
                                                  int image, double cov[4]);
/* The 3 x 3 covariance of the unit homogeneous epipole of
 * fm_result_get_epipoles (tangent to the unit sphere, of rank 2), defined
 * at infinity too. */
FM_API fm_status fm_result_get_epipole_covariance_homogeneous(
    const fm_result *self, int image, double cov[9]);
/* The confidence ellipse of probability p (0 < p < 1; chi-square with 2
 * degrees of freedom, k^2 = -2 ln(1 - p)) of an epipole: its centre
 * (pixels), its semi-axes (major first) and the angle of the major axis
 * from the x axis (radians, in (-pi/2, pi/2]). FM_EDEGENERATE when the
 * epipole is not finite, or when its region of probability p reaches the
 * line at infinity (the ellipse would be unbounded), FM_EINVAL otherwise
 * as above. */
FM_API fm_status fm_result_epipole_ellipse(const fm_result *self, int image,
                                           double p, double center[2],
                                           double axes[2], double *angle);
/* The epipolar band of probability p of point x of image `image` (Csurka,
 * Zeller, Zhang, Faugeras 1997): the conic C = l l^T - k^2 Lambda_l (3 x 3
 * symmetric, row-major) in the other image, l the unit epipolar line (F x
 * for image 1, F^T x for image 2) and Lambda_l its covariance from that of
 * F. A point y of the other image lies in the band when y^T C y <= 0 (y
 * homogeneous, y[2] = 1): the union of the lines within the confidence
 * region of l (chi-square, 2 degrees of freedom). The covariance of the
 * line is written to cov_l (may be NULL). FM_ENONFINITE for a non-finite
 * x, FM_EINVAL as above. */
FM_API fm_status fm_result_epipolar_band(const fm_result *self, int image,
                                         const double x[2], double p,
                                         double C[9], double cov_l[9]);
/* Degeneracy diagnosis (Sect. 5.2), for every method: are the inliers of
 * the estimate (every match for the non-robust methods) better explained
 * by one homography H (a scene plane, or a camera that only rotates) than
 * by F? Both models are scored by Torr's GRIC (1997), sum_i min(e_i^2 /
 * sigma^2, 2 (4 - d)) + ln(4) d n + ln(4 n) k, with e_i the Sampson
 * distance in (x1, y1, x2, y2) of match i to F (d = 3, k = 7) or to H
 * (d = 2, k = 8; H the better of the least-squares homography of the same
 * matches and of their dominant plane, sampled with option seed), and
 * sigma the robust standard deviation of the Sampson distances under F
 * (1.4826 (1 + 5 / (n - 7)) times their median). The lower score wins.
 * get_gric writes both scores and sigma (pixels); any output may be NULL;
 * the scores are NaN when the models cannot be compared: fewer than 8
 * inliers, no homography through them, or sigma above 5 % of the points'
 * spread (such residuals are false matches the method kept, not noise;
 * sigma is then still given). prefers_homography is 1 when H scores
 * lower, and the result then carries a warning (fm_result_warning): F is
 * poorly determined by such matches. Exact degeneracies (noise-free
 * coplanar points, a rank-deficient system) fail with FM_EDEGENERATE
 * before this test. */
FM_API fm_status fm_result_get_gric(const fm_result *self, double *gric_F,
                                    double *gric_H, double *sigma);
FM_API int fm_result_prefers_homography(const fm_result *self);

#ifdef __cplusplus
}
#endif

#endif /* FM_ESTIMATOR_H */
