/* The uncertainty of F and of the epipoles, Sect. 3.8: the analytical
 * covariance agrees with the statistical one, its 95 % ellipses and bands
 * cover the truth about 95 % of the time, an epipole at infinity says so,
 * and the statistical method gives the same bits on any thread count. */
#include <stdlib.h>
#include <string.h>

#include "scenes.h"
#include "test.h"

static fm_estimator *uncertainty_estimator(const char *method,
                                           const char *kind, long long runs,
                                           long long threads)
{
  fm_estimator *e = fm_estimator_new();
  fm_estimator_set_string(e, "method", method);
  fm_estimator_set_string(e, "uncertainty", kind);
  fm_estimator_set_int(e, "uncertainty-runs", runs);
  fm_estimator_set_int(e, "threads", threads);
  return e;
}

static fm_result *estimate_uncertainty(const char *method, const char *kind,
                                       long long runs, const scene *s)
{
  fm_estimator *e = uncertainty_estimator(method, kind, runs, 1);
  fm_result *r = NULL;
  CHECK_STATUS(fm_estimate(e, s->n, s->x1, s->x2, &r), FM_OK);
  fm_estimator_free(e);
  return r;
}

static void cross(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

static int all_finite(const double *v, int count)
{
  int k;
  for (k = 0; k < count; k++)
    if (!isfinite(v[k]))
      return 0;
  return 1;
}

static int compare_doubles(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

static double median9(double v[9])
{
  qsort(v, 9, sizeof *v, compare_doubles);
  return v[4];
}

static double trace(const double *c, int m)
{
  double t = 0;
  int i;
  for (i = 0; i < m; i++)
    t += c[m * i + i];
  return t;
}

/* The analytical and statistical covariances of F and of the epipoles of
 * a forward-motion scene (epipoles inside the images); cov, when not
 * NULL, the covariance of every point. */
static void compare_kinds(const scene *s, const double *cov, double ratio[3])
{
  fm_result *r[2] = {NULL, NULL};
  double C[2][81], e[2][2][4];
  int k, image;
  for (k = 0; k < 2; k++) {
    fm_estimator *est = uncertainty_estimator(
        "nonlinear", k == 0 ? "analytic" : "statistical", 3000, 2);
    CHECK_STATUS(fm_estimate_weighted(est, s->n, s->x1, s->x2, cov, cov,
                                      &r[k]), FM_OK);
    fm_estimator_free(est);
    if (!r[k])
      break;
    CHECK_STATUS(fm_result_get_F_covariance(r[k], C[k], NULL), FM_OK);
    for (image = 1; image <= 2; image++)
      CHECK_STATUS(fm_result_get_epipole_covariance(r[k], image,
                                                    e[k][image - 1]), FM_OK);
  }
  ratio[0] = ratio[1] = ratio[2] = 0;
  if (r[0] && r[1]) {
    ratio[0] = trace(C[0], 9) / trace(C[1], 9);
    ratio[1] = trace(e[0][0], 2) / trace(e[1][0], 2);
    ratio[2] = trace(e[0][1], 2) / trace(e[1][1], 2);
    CHECK(strcmp(fm_result_uncertainty(r[0]), "analytic") == 0);
    CHECK(strcmp(fm_result_uncertainty(r[1]), "statistical") == 0);
    CHECK(fm_result_uncertainty_failures(r[1]) == 0);
    CHECK(fm_result_uncertainty_runs(r[1]) == 3000);
    CHECK(fm_result_uncertainty_runs(r[0]) == 0);
  }
  fm_result_free(r[0]);
  fm_result_free(r[1]);
}

/* The analytical covariance within 10 % of 3000 statistical runs in the
 * trace of F's and of each epipole's, at small noise where first order
 * holds; sigma is estimated with p = 7, near the true one. */
static void test_analytic_matches_statistical(void)
{
  static scene s;
  double ratio[3];
  fm_result *r;
  int k;
  CHECK(make_scene(&s, SCENE_FORWARD, 100, 0.1, 0, 7));
  compare_kinds(&s, NULL, ratio);
  for (k = 0; k < 3; k++)
    CHECK_NEAR(ratio[k], 1, 0.1);
  r = estimate_uncertainty("nonlinear", "analytic", 0, &s);
  CHECK(r && fabs(fm_result_uncertainty_sigma(r) - 0.1) < 0.02);
  fm_result_free(r);
}

/* A match 10 px from e1 (the scene of seed 3): its residuals bend on that
 * scale, and the Gauss-Newton forms of the Hessian and of the data
 * sensitivity gave 0.73 of F's trace and 0.83 of the epipoles'. Given
 * point covariances of (1e-3 px)^2 keep the statistical runs to first
 * order, so that the two must agree. */
static void test_match_near_epipole(void)
{
  static scene s;
  static double cov[3 * 60];
  double ratio[3];
  size_t i;
  int k;
  CHECK(make_scene(&s, SCENE_FORWARD, 60, 0.1, 0, 3));
  for (i = 0; i < 60; i++) {
    cov[3 * i] = cov[3 * i + 2] = 1e-6;
    cov[3 * i + 1] = 0;
  }
  compare_kinds(&s, cov, ratio);
  for (k = 0; k < 3; k++)
    CHECK_NEAR(ratio[k], 1, 0.1);
}

/* Whether the true epipole lies in the estimated p-ellipse. */
static int epipole_covered(const fm_result *r, int image, const double t[2])
{
  double c[4], e1[3], e2[3], d0, d1, det;
  fm_result_get_epipoles(r, e1, e2);
  if (fm_result_get_epipole_covariance(r, image, c) != FM_OK)
    return 0;
  d0 = t[0] - (image == 1 ? e1[0] / e1[2] : e2[0] / e2[2]);
  d1 = t[1] - (image == 1 ? e1[1] / e1[2] : e2[1] / e2[2]);
  det = c[0] * c[3] - c[1] * c[2];
  /* Mahalanobis distance against the chi-square 95 % quantile. */
  return (c[3] * d0 * d0 - 2 * c[1] * d0 * d1 + c[0] * d1 * d1) / det <=
         5.991464547107979;
}

/* Whether the true epipolar line of x1 lies in the band of 95 %: its unit
 * vector, aligned to the estimated one, within the region of the line's
 * covariance (rank 2: tested in the plane orthogonal to the line). */
static int line_covered(const fm_result *r, const double Ftrue[9],
                        const double x1[2])
{
  double C[9], L[9], F[9], l[3], t[3], ln = 0, tn = 0, dot = 0, d[3];
  double u[3], v[3], a, b, c, du, dv, det;
  const double x_axis[3] = {1, 0, 0};
  int k;
  fm_result_get_F(r, F);
  if (fm_result_epipolar_band(r, 1, x1, 0.95, C, L) != FM_OK)
    return 0;
  for (k = 0; k < 3; k++) {
    l[k] = F[3 * k] * x1[0] + F[3 * k + 1] * x1[1] + F[3 * k + 2];
    t[k] = Ftrue[3 * k] * x1[0] + Ftrue[3 * k + 1] * x1[1] + Ftrue[3 * k + 2];
    ln += l[k] * l[k];
    tn += t[k] * t[k];
    dot += l[k] * t[k];
  }
  for (k = 0; k < 3; k++)
    d[k] = (dot < 0 ? -1 : 1) * t[k] / sqrt(tn) - l[k] / sqrt(ln);
  /* An orthonormal basis u, v of the plane orthogonal to l. */
  cross(l, x_axis, u);
  a = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (k = 0; k < 3; k++)
    u[k] /= a;
  cross(l, u, v);
  a = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (k = 0; k < 3; k++)
    v[k] /= a;
  a = b = c = du = dv = 0;
  for (k = 0; k < 9; k++) {
    a += u[k / 3] * L[k] * u[k % 3];
    b += u[k / 3] * L[k] * v[k % 3];
    c += v[k / 3] * L[k] * v[k % 3];
  }
  for (k = 0; k < 3; k++) {
    du += d[k] * u[k];
    dv += d[k] * v[k];
  }
  det = a * c - b * b;
  return (c * du * du - 2 * b * du * dv + a * dv * dv) / det <=
         5.991464547107979;
}

/* 300 forward-motion scenes of independent seeds (the same cameras, other
 * points and noise; n = 50, sigma = 0.5 px): the true epipoles inside
 * their analytical 95 % ellipses, and the true epipolar line of a point
 * inside its 95 % band, 95 % of the time (the binomial standard deviation
 * is 1.3 %: 90 to 99 % is over 3 of them). */
static void test_coverage(void)
{
  static scene s;
  double t1[2], t2[2], e1[3], e2[3], x[2] = {200, 150};
  int draw, hits1 = 0, hits2 = 0, band = 0, draws = 300;
  CHECK(make_scene(&s, SCENE_FORWARD, 50, 0, 0, 1));
  fm_epipoles(s.F, e1, e2);
  t1[0] = e1[0] / e1[2]; t1[1] = e1[1] / e1[2];
  t2[0] = e2[0] / e2[2]; t2[1] = e2[1] / e2[2];
  for (draw = 0; draw < draws; draw++) {
    static scene noisy;
    fm_result *r;
    CHECK(make_scene(&noisy, SCENE_FORWARD, 50, 0.5, 0, 1000 + draw));
    r = estimate_uncertainty("nonlinear", "analytic", 0, &noisy);
    if (!r)
      continue;
    hits1 += epipole_covered(r, 1, t1);
    hits2 += epipole_covered(r, 2, t2);
    band += line_covered(r, noisy.F, x);
    fm_result_free(r);
  }
  CHECK(hits1 >= 0.90 * draws && hits1 <= 0.99 * draws);
  CHECK(hits2 >= 0.90 * draws && hits2 <= 0.99 * draws);
  CHECK(band >= 0.90 * draws && band <= 0.99 * draws);
}

/* A pure sideways motion puts both epipoles at infinity: their statuses
 * say so, no pixel ellipse is given, the homogeneous covariance is. */
static void test_epipole_at_infinity(void)
{
  static scene s;
  fm_result *r;
  double c[4], h[9], centre[2], axes[2], angle;
  int image;
  CHECK(make_scene(&s, SCENE_SIDEWAYS, 100, 1, 0, 3));
  r = estimate_uncertainty("nonlinear", "analytic", 0, &s);
  CHECK(r != NULL);
  for (image = 1; r && image <= 2; image++) {
    CHECK(fm_result_epipole_status(r, image) != FM_EPIPOLE_FINITE);
    CHECK(fm_result_epipole_status(r, image) != FM_EPIPOLE_NONE);
    CHECK_STATUS(fm_result_get_epipole_covariance(r, image, c),
                 FM_EDEGENERATE);
    CHECK_STATUS(fm_result_epipole_ellipse(r, image, 0.95, centre, axes,
                                           &angle), FM_EDEGENERATE);
    CHECK_STATUS(fm_result_get_epipole_covariance_homogeneous(r, image, h),
                 FM_OK);
    CHECK(h[0] + h[4] + h[8] > 0 && all_finite(h, 9));
  }
  fm_result_free(r);
}

/* An ellipse of probability p is bounded only while the confidence
 * region of that p stays off the line at infinity: an epipole finite at
 * 95 % (far out in image 2 of the general scene) has none at higher p. */
static void test_ellipse_reaches_infinity(void)
{
  static scene s;
  const double p[3] = {0.95, 0.999, 1 - 1e-9};
  int seed, image, k, unbounded = 0;
  for (seed = 1; seed <= 4; seed++) {
    fm_result *r;
    CHECK(make_scene(&s, SCENE_GENERAL, 100, 0.5, 0, seed));
    r = estimate_uncertainty("nonlinear", "analytic", 0, &s);
    CHECK(r != NULL);
    for (image = 1; r && image <= 2; image++) {
      double e1[3], e2[3], h[9], centre[2], axes[2], angle;
      const double *e = image == 1 ? e1 : e2;
      if (fm_result_epipole_status(r, image) != FM_EPIPOLE_FINITE)
        continue;
      fm_result_get_epipoles(r, e1, e2);
      fm_result_get_epipole_covariance_homogeneous(r, image, h);
      for (k = 0; k < 3; k++) {
        int reaches = fabs(e[2]) <= sqrt(-2 * log1p(-p[k]) * h[8]);
        unbounded += reaches;
        CHECK_STATUS(fm_result_epipole_ellipse(r, image, p[k], centre, axes,
                                               &angle),
                     reaches ? FM_EDEGENERATE : FM_OK);
      }
    }
    fm_result_free(r);
  }
  CHECK(unbounded > 0);
}

/* The statistical method: one seed, the same bits on 1 and 3 threads;
 * another seed, other bits. */
static void test_threads_independence(void)
{
  static scene s;
  double C[3][81];
  int k;
  CHECK(make_scene(&s, SCENE_GENERAL, 40, 1, 0, 5));
  for (k = 0; k < 3; k++) {
    fm_estimator *e =
        uncertainty_estimator("nonlinear", "statistical", 60, k == 1 ? 3 : 1);
    fm_result *r = NULL;
    fm_estimator_set_int(e, "seed", k == 2 ? 8 : 7);
    CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &r), FM_OK);
    CHECK_STATUS(fm_result_get_F_covariance(r, C[k], NULL), FM_OK);
    fm_result_free(r);
    fm_estimator_free(e);
  }
  CHECK(memcmp(C[0], C[1], sizeof C[0]) == 0);
  CHECK(memcmp(C[0], C[2], sizeof C[0]) != 0);
}

typedef struct progress_log {
  long long calls, last, total;
  int decreased;
} progress_log;

static void log_progress(void *user, long long done, long long total)
{
  progress_log *log = user;
  if (done < log->last)
    log->decreased = 1;
  log->calls++;
  log->last = done;
  log->total = total;
}

/* The progress function: called from the calling thread with growing
 * counts ending at the total, and it changes no bit of the result. */
static void test_progress(void)
{
  static scene s;
  double C[2][81];
  int k;
  CHECK(make_scene(&s, SCENE_GENERAL, 40, 1, 0, 5));
  for (k = 0; k < 2; k++) {
    fm_estimator *e = uncertainty_estimator("nonlinear", "statistical", 250, 2);
    progress_log log = {0, 0, 0, 0};
    fm_result *r = NULL;
    if (k == 1)
      CHECK_STATUS(fm_estimator_set_progress(e, log_progress, &log), FM_OK);
    CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &r), FM_OK);
    CHECK_STATUS(fm_result_get_F_covariance(r, C[k], NULL), FM_OK);
    if (k == 1) {
      CHECK(log.calls >= 2 && log.calls <= 260);
      CHECK(log.last == 250 && log.total == 250 && !log.decreased);
    }
    fm_result_free(r);
    fm_estimator_free(e);
  }
  CHECK(memcmp(C[0], C[1], sizeof C[0]) == 0);
  CHECK_STATUS(fm_estimator_set_progress(NULL, log_progress, NULL), FM_EINVAL);
}

/* ransac: the covariance of the refinement over the inliers, which
 * outliers do not inflate: close to nonlinear's on the clean matches, for
 * the median of 9 scenes (a false match that happens to fit within the
 * noise moves one scene's by up to 20 %). The epipoles are outside the
 * images: inside (forward motion), false matches near the epipole lie
 * within the noise of some epipolar line with a leverage near 1, and the
 * covariance shrinks (a known defect). */
static void test_robust_on_inliers(void)
{
  static scene s, in;
  fm_estimator *e = uncertainty_estimator("ransac", "analytic", 0, 1);
  double ratio[9], sigma[9];
  int k;
  for (k = 0; k < 9; k++) {
    fm_result *r = NULL, *clean = NULL;
    double C[81], Cc[81];
    size_t i;
    ratio[k] = sigma[k] = HUGE_VAL;
    CHECK(make_scene(&s, SCENE_GENERAL, 200, 0.5, 0.3, 11 + (unsigned)k));
    CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &r), FM_OK);
    in.n = 0;
    for (i = 0; i < s.n; i++)
      if (s.inlier[i]) {
        memcpy(&in.x1[2 * in.n], &s.x1[2 * i], 2 * sizeof(double));
        memcpy(&in.x2[2 * in.n], &s.x2[2 * i], 2 * sizeof(double));
        in.n++;
      }
    clean = estimate_uncertainty("nonlinear", "analytic", 0, &in);
    if (r && clean &&
        fm_result_get_F_covariance(r, C, NULL) == FM_OK &&
        fm_result_get_F_covariance(clean, Cc, NULL) == FM_OK) {
      ratio[k] = trace(C, 9) / trace(Cc, 9);
      sigma[k] = fm_result_uncertainty_sigma(r);
    }
    fm_result_free(r);
    fm_result_free(clean);
  }
  CHECK_NEAR(median9(ratio), 1, 0.1);
  CHECK_NEAR(median9(sigma), 0.5, 0.1);
  fm_estimator_free(e);
}

/* The noise level of method m-estimator: its final weights are below 1
 * for every residual, so weighting the squared distances by them would
 * take about 0.9 sigma (Tukey); sigma must come out as that of the
 * unweighted nonlinear estimate on the same matches. */
static void test_m_estimator_sigma(void)
{
  static scene s;
  double sum = 0;
  int seed, count = 0;
  for (seed = 1; seed <= 5; seed++) {
    fm_result *m, *nl;
    CHECK(make_scene(&s, SCENE_GENERAL, 300, 0.5, 0, seed));
    m = estimate_uncertainty("m-estimator", "statistical", 10, &s);
    nl = estimate_uncertainty("nonlinear", "analytic", 0, &s);
    if (m && nl) {
      sum += fm_result_uncertainty_sigma(m) / fm_result_uncertainty_sigma(nl);
      count++;
    }
    fm_result_free(m);
    fm_result_free(nl);
  }
  CHECK(count == 5);
  CHECK_NEAR(sum / count, 1, 0.04);
}

/* The affine F of Sect. 5.3 has 4 degrees of freedom, not 7: its sigma
 * takes n - 4 (with n - 7, sigma^2 came out twice the true one from 10
 * matches), and it needs more than 4 matches, not 7. */
static void test_affine_sigma(void)
{
  static double x1[2 * 10], x2[2 * 10];
  double sum = 0;
  int seed, count = 0;
  for (seed = 1; seed <= 40; seed++) {
    fm_synth *g = fm_synth_new();
    fm_estimator *e = uncertainty_estimator("affine", "statistical", 10, 1);
    fm_result *r = NULL;
    fm_synth_set_string(g, "projection", "orthographic");
    fm_synth_set_int(g, "n", 10);
    fm_synth_set_double(g, "sigma", 0.5);
    fm_synth_set_int(g, "seed", seed);
    if (fm_synth_generate(g, x1, x2, NULL, NULL, NULL) == FM_OK &&
        fm_estimate(e, 10, x1, x2, &r) == FM_OK) {
      sum += fm_result_uncertainty_sigma(r) * fm_result_uncertainty_sigma(r);
      count++;
    }
    fm_result_free(r);
    if (seed == 1) {
      CHECK_STATUS(fm_estimate(e, 6, x1, x2, &r), FM_OK);
      fm_result_free(r);
    }
    fm_estimator_free(e);
    fm_synth_free(g);
  }
  CHECK(count == 40);
  CHECK_NEAR(sum / count, 0.25, 0.04);
}

/* What has no covariance says so: a linear method's analytic one, ransac
 * without a refinement, 8 matches statistical of which none may fail
 * silently, and results without uncertainty. */
static void test_refusals(void)
{
  static scene s;
  fm_estimator *e = uncertainty_estimator("8point", "analytic", 0, 1);
  fm_result *r = NULL;
  double C[81], c[4], x[2] = {1, 2}, band[9];
  CHECK(make_scene(&s, SCENE_GENERAL, 30, 1, 0, 2));
  CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &r), FM_EINVAL);
  CHECK(strstr(fm_estimator_message(e), "analytic") != NULL);
  /* The reweighted 8-point solves stop near a minimiser, not on it. */
  fm_estimator_set_string(e, "method", "m-estimator");
  CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &r), FM_EINVAL);
  CHECK(strstr(fm_estimator_message(e), "statistical") != NULL);
  fm_estimator_set_string(e, "method", "nonlinear");
  fm_estimator_set_string(e, "criterion", "iterative-linear");
  CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &r), FM_EINVAL);
  fm_estimator_set_string(e, "criterion", "sampson");
  fm_estimator_set_string(e, "method", "ransac");
  fm_estimator_set_string(e, "refine", "none");
  CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &r), FM_EINVAL);
  fm_estimator_set_string(e, "uncertainty", "statistical");
  CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &r), FM_EINVAL);
  /* 7 matches: no degrees of freedom left for sigma. */
  fm_estimator_set_string(e, "method", "7point");
  CHECK_STATUS(fm_estimate(e, 7, s.x1, s.x2, &r), FM_ETOOFEW);
  CHECK(strstr(fm_estimator_message(e), "more than 7") != NULL);
  /* 8 are enough. */
  CHECK_STATUS(fm_estimate(e, 8, s.x1, s.x2, &r), FM_OK);
  fm_result_free(r);
  fm_estimator_set_string(e, "method", "nonlinear");
  fm_estimator_set_string(e, "uncertainty", "analytic");
  CHECK_STATUS(fm_estimate(e, 8, s.x1, s.x2, &r), FM_OK);
  fm_result_free(r);
  CHECK_STATUS(fm_estimator_set_string(e, "uncertainty", "bogus"), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_int(e, "uncertainty-runs", 1), FM_EINVAL);
  /* A result without uncertainty, and NULL. */
  fm_estimator_set_string(e, "uncertainty", "none");
  CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &r), FM_OK);
  CHECK(strcmp(fm_result_uncertainty(r), "none") == 0);
  CHECK_STATUS(fm_result_get_F_covariance(r, C, NULL), FM_EINVAL);
  CHECK_STATUS(fm_result_get_epipole_covariance(r, 1, c), FM_EINVAL);
  CHECK(fm_result_epipole_status(r, 1) == FM_EPIPOLE_NONE);
  CHECK_STATUS(fm_result_epipolar_band(r, 1, x, 0.95, band, NULL),
               FM_EINVAL);
  fm_result_free(r);
  CHECK(strcmp(fm_result_uncertainty(NULL), "") == 0);
  CHECK(fm_result_uncertainty_sigma(NULL) != fm_result_uncertainty_sigma(NULL));
  CHECK_STATUS(fm_result_get_F_covariance(NULL, C, NULL), FM_EINVAL);
  CHECK_STATUS(fm_result_get_parameter_covariance(NULL, C, NULL), FM_EINVAL);
  fm_estimator_free(e);
}

/* Bad arguments of the getters on a result with uncertainty. */
static void test_bad_arguments(void)
{
  static scene s;
  fm_result *r;
  double c[81], centre[2], axes[2], angle, band[9];
  double nan_point[2] = {NAN, 0}, x[2] = {100, 100};
  int map[3];
  CHECK(make_scene(&s, SCENE_FORWARD, 50, 1, 0, 4));
  r = estimate_uncertainty("nonlinear", "analytic", 0, &s);
  if (!r)
    return;
  CHECK_STATUS(fm_result_get_epipole_covariance(r, 0, c), FM_EINVAL);
  CHECK_STATUS(fm_result_get_epipole_covariance(r, 3, c), FM_EINVAL);
  CHECK_STATUS(fm_result_get_epipole_covariance(r, 1, NULL), FM_EINVAL);
  CHECK_STATUS(fm_result_epipole_ellipse(r, 1, 0, centre, axes, &angle),
               FM_EINVAL);
  CHECK_STATUS(fm_result_epipole_ellipse(r, 1, 1, centre, axes, &angle),
               FM_EINVAL);
  CHECK_STATUS(fm_result_epipole_ellipse(r, 1, NAN, centre, axes, &angle),
               FM_EINVAL);
  CHECK_STATUS(fm_result_epipolar_band(r, 1, nan_point, 0.95, band, NULL),
               FM_ENONFINITE);
  CHECK_STATUS(fm_result_epipolar_band(r, 2, x, 0.95, NULL, NULL), FM_EINVAL);
  CHECK_STATUS(fm_result_get_parameter_covariance(r, c, map), FM_OK);
  CHECK(map[0] >= 0 && map[0] < 3 && map[1] >= 0 && map[1] < 3 &&
        map[2] >= 0 && map[2] < 4);
  CHECK_STATUS(fm_result_epipole_ellipse(r, 2, 0.95, centre, axes, &angle),
               FM_OK);
  CHECK(axes[0] >= axes[1] && axes[1] > 0);
  fm_result_free(r);
}

int main(void)
{
  test_affine_sigma();
  test_m_estimator_sigma();
  test_analytic_matches_statistical();
  test_match_near_epipole();
  test_coverage();
  test_epipole_at_infinity();
  test_ellipse_reaches_infinity();
  test_threads_independence();
  test_progress();
  test_robust_on_inliers();
  test_refusals();
  test_bad_arguments();
  return test_finish("test_uncertainty");
}
