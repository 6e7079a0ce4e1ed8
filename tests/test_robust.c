/* The robust methods: the sampling kernel against method 7point, the
 * bucketed sampler, recovery of F among outliers, thread-count
 * independence, a dominant plane, and the outputs. */
#include <math.h>
#include <string.h>

#include "internal.h"
#include "scenes.h"
#include "test.h"

static scene noisy, clean;

/* ---- the 7-point kernel agrees with method 7point ------------------------ */

static double closest_solution(const double F[9], double G[][9], int count)
{
  double best = HUGE_VAL, A[9], B[9];
  int k;
  fm_normalize_F(F, A);
  for (k = 0; k < count; k++) {
    fm_normalize_F(G[k], B);
    best = fmin(best, F_distance(A, B));
  }
  return best;
}

static void kernel_case(const double *x1, const double *x2, double tol)
{
  fmi_matches m;
  fmi_point_stats st1, st2;
  double u[28], Fn[FM_MAX_SOLUTIONS][9], F[FM_MAX_SOLUTIONS][9];
  double ref[FM_MAX_SOLUTIONS][9];
  size_t idx[7] = {0, 1, 2, 3, 4, 5, 6};
  fm_result *r = NULL;
  int count, k, i;
  memset(&m, 0, sizeof m);
  fmi_point_stats_compute(7, x1, &st1);
  fmi_point_stats_compute(7, x2, &st2);
  fmi_normalization(FMI_NORM_ISOTROPIC, &st1, m.T1);
  fmi_normalization(FMI_NORM_ISOTROPIC, &st2, m.T2);
  for (i = 0; i < 7; i++) {
    u[2 * i] = m.T1[0] * x1[2 * i] + m.T1[2];
    u[2 * i + 1] = m.T1[4] * x1[2 * i + 1] + m.T1[5];
    u[14 + 2 * i] = m.T2[0] * x2[2 * i] + m.T2[2];
    u[14 + 2 * i + 1] = m.T2[4] * x2[2 * i + 1] + m.T2[5];
  }
  count = fmi_seven_point_sample(u, u + 14, idx, Fn);
  CHECK_STATUS(estimate_with("7point", "isotropic", 7, x1, x2, &r), FM_OK);
  CHECK(count == fm_result_solution_count(r));
  for (k = 0; k < fm_result_solution_count(r); k++)
    fm_result_get_solution(r, k, ref[k]);
  for (k = 0; k < count; k++)
    fmi_denormalize(m.T1, m.T2, Fn[k], F[k]);
  for (k = 0; k < count && k < fm_result_solution_count(r); k++) {
    if (!(closest_solution(ref[k], F, count) < tol))
      fprintf(stderr, "kernel: solution %d of %d is %g away\n", k, count,
              closest_solution(ref[k], F, count));
    CHECK(closest_solution(ref[k], F, count) < tol);
  }
  fm_result_free(r);
}

static void test_kernel(void)
{
  long long seed;
  for (seed = 0; seed < 200; seed++) {
    double x1[14], x2[14];
    make_scene(&noisy, SCENE_GENERAL, 7, seed % 2 ? 1.0 : 0.0, 0, seed);
    memcpy(x1, noisy.x1, sizeof x1);
    memcpy(x2, noisy.x2, sizeof x2);
    if (seed % 4 == 3) { /* near-degenerate: 5 points close to a line */
      int i;
      for (i = 0; i < 5; i++) {
        x1[2 * i] = 100 + 50.0 * i;
        x1[2 * i + 1] = 200 + 20.0 * i + 1e-3 * (double)(i * i);
      }
    }
    /* Both solve the same cubic; near-degenerate samples make its roots
     * sensitive to the rounding of the two null-space computations. */
    kernel_case(x1, x2, seed % 4 == 3 ? 1e-5 : 1e-8);
  }
}

/* A repeated match or 7 collinear points: no solution, no crash. */
static void test_kernel_degenerate(void)
{
  double u1[14], u2[14], F[FM_MAX_SOLUTIONS][9];
  size_t idx[7] = {0, 1, 2, 3, 4, 5, 6};
  int i;
  for (i = 0; i < 7; i++) {
    u1[2 * i] = 0.1 * i;
    u1[2 * i + 1] = 0.2 * i - 0.3;
    u2[2 * i] = 0.3 * i * i - 0.5;
    u2[2 * i + 1] = 0.1 * i;
  }
  CHECK(fmi_seven_point_sample(u1, u2, idx, F) == 0);
}

/* ---- the bucketed sampler (Sect. 3.7.2) ---------------------------------- */

static void test_buckets(void)
{
  enum { N = 300, DRAWS = 20000 };
  static double x1[2 * N];
  static long hits[N];
  fmi_sampler s;
  size_t idx[7];
  long long k;
  int i, a, b, distinct = 1;
  double expected = 7.0 * DRAWS / N, worst = 0;
  for (i = 0; i < N; i++) {
    fmi_rng rng;
    fmi_rng_init(&rng, 5, (uint64_t)i);
    x1[2 * i] = 640 * fmi_rng_uniform(&rng);
    x1[2 * i + 1] = 480 * fmi_rng_uniform(&rng);
  }
  CHECK_STATUS(fmi_sampler_init(&s, FMI_SAMPLER_BUCKETED, N, x1, 8, 0),
               FM_OK);
  CHECK(s.kind == FMI_SAMPLER_BUCKETED);
  for (k = 0; k < DRAWS; k++) {
    size_t cell[7];
    fmi_sampler_draw(&s, 11, k, idx);
    for (a = 0; a < 7; a++) {
      hits[idx[a]]++;
      cell[a] = 0;
      for (b = 0; b < (int)s.buckets; b++) {
        size_t j;
        for (j = s.first[b]; j < s.first[b + 1]; j++)
          if (s.members[j] == idx[a])
            cell[a] = (size_t)b;
      }
    }
    for (a = 0; a < 7; a++)
      for (b = a + 1; b < 7; b++)
        if (cell[a] == cell[b])
          distinct = 0;
  }
  CHECK(distinct);
  /* Every match is drawn about as often: within 20 % of the mean (the
   * binomial spread alone is 4 %; the distinct-bucket rule makes the share
   * only approximately equal, Fig. 3). */
  for (i = 0; i < N; i++)
    worst = fmax(worst, fabs((double)hits[i] - expected) / expected);
  if (!(worst < 0.2))
    fprintf(stderr, "bucketing: a match is drawn %.0f %% off the mean\n",
            100 * worst);
  CHECK(worst < 0.2);
  fmi_sampler_free(&s);
}

/* ---- recovery of F among outliers ---------------------------------------- */

static fm_status run(const char *method, const scene *s, long long threads,
                     fm_result **r)
{
  fm_estimator *e = fm_estimator_new();
  fm_status status;
  fm_estimator_set_string(e, "method", method);
  fm_estimator_set_int(e, "seed", 7);
  fm_estimator_set_int(e, "threads", threads);
  status = fm_estimate(e, s->n, s->x1, s->x2, r);
  fm_estimator_free(e);
  return status;
}

/* The error of the 8-point fitted to the true inliers alone. */
static double inlier_fit_error(const scene *s, const scene *truth)
{
  static double x1[4000], x2[4000];
  size_t i, k = 0;
  fm_result *r = NULL;
  double F[9], err;
  for (i = 0; i < s->n; i++)
    if (s->inlier[i]) {
      memcpy(&x1[2 * k], &s->x1[2 * i], 2 * sizeof *x1);
      memcpy(&x2[2 * k], &s->x2[2 * i], 2 * sizeof *x2);
      k++;
    }
  if (estimate_with("8point", "isotropic", k, x1, x2, &r) != FM_OK)
    return 0;
  fm_result_get_F(r, F);
  fm_result_free(r);
  err = truth_error(F, truth);
  return err;
}

/* Over 8 scenes, the mean error of the method is within `factor` of the
 * mean error of the 8-point fitted to the true inliers alone. */
static void recovery(const char *method, double outliers, double factor)
{
  double error = 0, reference = 0;
  long long seed;
  for (seed = 1; seed <= 8; seed++) {
    fm_result *r = NULL;
    double F[9];
    make_scene(&noisy, SCENE_GENERAL, 300, 0.5, outliers, seed);
    make_scene(&clean, SCENE_GENERAL, 300, 0, 0, seed);
    reference += inlier_fit_error(&noisy, &clean) / 8;
    CHECK_STATUS(run(method, &noisy, 1, &r), FM_OK);
    fm_result_get_F(r, F);
    error += (r ? truth_error(F, &clean) : HUGE_VAL) / 8;
    fm_result_free(r);
  }
  if (!(error <= factor * reference))
    fprintf(stderr, "%s, %.0f %% outliers: mean error %g px, the 8-point on "
            "the true inliers %g px\n", method, 100 * outliers, error,
            reference);
  CHECK(error <= factor * reference);
}

static void test_recovery(void)
{
  /* Measured factors (mean error over the 8-point on the true inliers):
   * LMedS's sigma from the median grows with the outlier fraction, and its
   * 2.5 sigma band then admits outliers near the epipolar lines; ransac's
   * mixture admits a few such outliers at 70-80 %. */
  recovery("lmeds", 0, 1.5);
  recovery("lmeds", 0.15, 1.5);
  recovery("lmeds", 0.3, 2);
  recovery("lmeds", 0.45, 5);
  recovery("m-estimator", 0, 1.5);
  recovery("m-estimator", 0.1, 1.5);
  recovery("m-estimator", 0.25, 1.5);
  recovery("ransac", 0, 1.5);
  recovery("ransac", 0.3, 1.5);
  recovery("ransac", 0.5, 1.5);
  recovery("ransac", 0.7, 2.5);
  recovery("ransac", 0.8, 2.5);
}

/* ---- threads, outputs ------------------------------------------------------ */

static void test_threads_identical(void)
{
  static const char *const methods[] = {"lmeds", "ransac"};
  static unsigned char m1[2000], m8[2000];
  int k;
  make_scene(&noisy, SCENE_FORWARD, 1000, 1, 0.4, 3);
  for (k = 0; k < 2; k++) {
    fm_result *r1 = NULL, *r2 = NULL, *r8 = NULL;
    double F1[9], F2[9], F8[9];
    CHECK_STATUS(run(methods[k], &noisy, 1, &r1), FM_OK);
    CHECK_STATUS(run(methods[k], &noisy, 2, &r2), FM_OK);
    CHECK_STATUS(run(methods[k], &noisy, 8, &r8), FM_OK);
    fm_result_get_F(r1, F1);
    fm_result_get_F(r2, F2);
    fm_result_get_F(r8, F8);
    CHECK(memcmp(F1, F2, sizeof F1) == 0 && memcmp(F1, F8, sizeof F1) == 0);
    fm_result_get_inliers(r1, m1);
    fm_result_get_inliers(r8, m8);
    CHECK(memcmp(m1, m8, noisy.n) == 0);
    CHECK(fm_result_samples(r1) == fm_result_samples(r8));
    fm_result_free(r1);
    fm_result_free(r2);
    fm_result_free(r8);
  }
}

static void test_outputs(void)
{
  static unsigned char mask[2000];
  static double w[2000];
  fm_result *r = NULL;
  size_t i, agree = 0, inliers = 0;
  make_scene(&noisy, SCENE_GENERAL, 400, 0.5, 0.3, 9);
  CHECK_STATUS(run("lmeds", &noisy, 1, &r), FM_OK);
  CHECK_STATUS(fm_result_get_inliers(r, mask), FM_OK);
  CHECK_STATUS(fm_result_get_weights(r, w), FM_OK);
  for (i = 0; i < noisy.n; i++) {
    agree += mask[i] == noisy.inlier[i];
    inliers += mask[i];
    CHECK(w[i] == (double)mask[i]);
  }
  CHECK(inliers == fm_result_inlier_count(r));
  CHECK(agree >= noisy.n * 95 / 100);
  /* sigma of eq. (29) of r = sqrt(d1^2 + d2^2), about twice the Sampson
   * distance: 1 px for noise of 0.5 px, inflated by the outliers that
   * push the median up the inliers' distribution. */
  if (!(fm_result_sigma(r) > 0.7 && fm_result_sigma(r) < 3))
    fprintf(stderr, "lmeds sigma %g\n", fm_result_sigma(r));
  CHECK(fm_result_sigma(r) > 0.7 && fm_result_sigma(r) < 3);
  /* 163 subsamples for 40 % outliers and P = 0.99 (Sect. 3.7.2). */
  CHECK(fm_result_samples(r) == 163);
  CHECK(strcmp(fm_result_stop_reason(r), "") != 0);
  CHECK(strcmp(fm_result_warning(r), "") == 0);
  fm_result_free(r);
  /* The refinement of ransac's inliers reports its costs: the Sampson
   * cost of the inliers, about their count times (0.5 px)^2, lowered. */
  CHECK_STATUS(run("ransac", &noisy, 1, &r), FM_OK);
  CHECK(fm_result_cost(r) <= fm_result_initial_cost(r));
  CHECK(fm_result_cost(r) > 0.5 * 0.25 * (double)fm_result_inlier_count(r) &&
        fm_result_cost(r) < 2 * 0.25 * (double)fm_result_inlier_count(r));
  CHECK(fm_result_evaluations(r) > 0);
  fm_result_free(r);
  /* Linear methods: every match an inlier of weight 1, sigma NaN. */
  CHECK_STATUS(run("8point", &noisy, 1, &r), FM_OK);
  fm_result_get_inliers(r, mask);
  CHECK(fm_result_inlier_count(r) == noisy.n && mask[0] == 1);
  CHECK(isnan(fm_result_sigma(r)) && fm_result_samples(r) == 0);
  fm_result_free(r);
}

/* LMedS beyond its breakdown point says so. */
static void test_breakdown_warning(void)
{
  fm_result *r = NULL;
  make_scene(&noisy, SCENE_GENERAL, 300, 0.5, 0.6, 0);
  CHECK_STATUS(run("lmeds", &noisy, 1, &r), FM_OK);
  CHECK(strstr(fm_result_warning(r), "breakdown") != NULL);
  fm_result_free(r);
  /* and not below it */
  make_scene(&noisy, SCENE_GENERAL, 300, 0.5, 0.45, 4);
  CHECK_STATUS(run("lmeds", &noisy, 1, &r), FM_OK);
  CHECK(strcmp(fm_result_warning(r), "") == 0);
  fm_result_free(r);
}

/* ---- a dominant plane (plane plus parallax) -------------------------------- */

/* Matches of N points, 80 % on the plane Z = 6 + 0.2 X with noise
 * plane_sigma px, the rest off it with noise off_sigma px, and every fifth
 * plane point (index 5k + 1) an outlier; clean keeps the noise-free
 * matches. */
static void plane_scene(long long seed, double plane_sigma, double off_sigma)
{
  enum { N = 300 };
  fmi_rng rng;
  size_t i;
  make_scene(&clean, SCENE_GENERAL, N, 0, 0, seed);
  noisy = clean;
  fmi_rng_init(&rng, (uint64_t)seed, 99);
  for (i = 0; i < N; i++) {
    double X[3], depth = i % 5 ? 0 : 4 + 4 * fmi_rng_uniform(&rng);
    double sigma = depth > 0 ? off_sigma : plane_sigma;
    int k;
    X[0] = 4 * fmi_rng_uniform(&rng) - 2;
    X[1] = 3 * fmi_rng_uniform(&rng) - 1.5;
    X[2] = depth > 0 ? depth : 6 + 0.2 * X[0];
    if (depth > 0) {
      X[0] *= depth / 6;
      X[1] *= depth / 6;
    }
    scene_project(clean.P1, X, &clean.x1[2 * i]);
    scene_project(clean.P2, X, &clean.x2[2 * i]);
    for (k = 0; k < 2; k++) {
      noisy.x1[2 * i + k] = clean.x1[2 * i + k] +
                            sigma * fmi_rng_gaussian(&rng);
      noisy.x2[2 * i + k] = clean.x2[2 * i + k] +
                            sigma * fmi_rng_gaussian(&rng);
    }
    if (i % 5 == 1) {
      noisy.x2[2 * i] = 640 * fmi_rng_uniform(&rng);
      noisy.x2[2 * i + 1] = 480 * fmi_rng_uniform(&rng);
    }
  }
}

static void test_dominant_plane(void)
{
  long long seed;
  for (seed = 1; seed <= 5; seed++) {
    fm_result *r = NULL;
    double F[9];
    plane_scene(seed, 0.5, 0.5);
    CHECK_STATUS(run("ransac", &noisy, 1, &r), FM_OK);
    fm_result_get_F(r, F);
    if (!(truth_error(F, &clean) < 1.5))
      fprintf(stderr, "dominant plane, seed %lld: error %g px\n", seed,
              truth_error(F, &clean));
    CHECK(truth_error(F, &clean) < 1.5);
    fm_result_free(r);
  }
}

/* Moves the matches off the plane (index 5k) of noisy and clean to the
 * front, as an input sorted by image position may hold them. */
static void plane_last(void)
{
  static scene n2, c2;
  size_t i, k = 0;
  int pass;
  n2 = noisy;
  c2 = clean;
  for (pass = 0; pass < 2; pass++)
    for (i = 0; i < noisy.n; i++)
      if ((i % 5 == 0) == (pass == 0)) {
        memcpy(&n2.x1[2 * k], &noisy.x1[2 * i], 2 * sizeof(double));
        memcpy(&n2.x2[2 * k], &noisy.x2[2 * i], 2 * sizeof(double));
        memcpy(&c2.x1[2 * k], &clean.x1[2 * i], 2 * sizeof(double));
        memcpy(&c2.x2[2 * k], &clean.x2[2 * i], 2 * sizeof(double));
        k++;
      }
  noisy = n2;
  clean = c2;
}

/* The dominant plane's search rejects a homography early on a prefix of
 * the matches, which must be a fair sample of them however the input is
 * sorted: with the 60 matches off the plane first, the plane (180 of 300
 * matches within 4 px of their transfer) must still be found. */
static void test_plane_found_last(void)
{
  static size_t pool[300];
  long long seed;
  for (seed = 1; seed <= 3; seed++) {
    fmi_matches m;
    fmi_point_stats st1, st2;
    double H[9];
    size_t held = 0;
    plane_scene(seed, 0.5, 0.5);
    plane_last();
    memset(&m, 0, sizeof m);
    m.n = noisy.n;
    m.x1 = noisy.x1;
    m.x2 = noisy.x2;
    fmi_point_stats_compute(m.n, m.x1, &st1);
    fmi_point_stats_compute(m.n, m.x2, &st2);
    fmi_normalization(FMI_NORM_ISOTROPIC, &st1, m.T1);
    fmi_normalization(FMI_NORM_ISOTROPIC, &st2, m.T2);
    m.s1 = m.T1[0];
    m.s2 = m.T2[0];
    CHECK(fmi_dominant_homography(&m, 4.0, 72, (uint64_t)seed, m.n / 2, pool,
                                  H, &held));
    CHECK(held >= m.n / 2 && held <= 200);
  }
}

/* The plane's matches fit far better than those off it (0.15 px against
 * 0.7 px, as with a textured plane before a background): at a threshold
 * of 0.5 px many off-plane matches fall out of the score, yet F must come
 * out right (the real pair box of test_realdata is the harder case). */
static void test_threshold_below_parallax_noise(void)
{
  long long seed;
  for (seed = 1; seed <= 5; seed++) {
    fm_estimator *e = fm_estimator_new();
    fm_result *r = NULL;
    double F[9];
    plane_scene(seed, 0.15, 0.7);
    fm_estimator_set_int(e, "seed", 7);
    fm_estimator_set_double(e, "threshold", 0.5);
    CHECK_STATUS(fm_estimate(e, noisy.n, noisy.x1, noisy.x2, &r), FM_OK);
    fm_result_get_F(r, F);
    if (!(truth_error(F, &clean) < 1.5))
      fprintf(stderr, "plane below the threshold, seed %lld: error %g px\n",
              seed, truth_error(F, &clean));
    CHECK(truth_error(F, &clean) < 1.5);
    fm_result_free(r);
    fm_estimator_free(e);
  }
}

/* Noisy matches that do not determine F: every point on one plane (with
 * 20 % false matches), or image-1 points within 1e-3 px of a line. No
 * robust method returns an F. */
static void test_undetermined(void)
{
  static const char *const methods[] = {"ransac", "lmeds"};
  static const double H[9] = {1.02, 0.05, 12, -0.03, 0.98, -7, 1e-4, -5e-5, 1};
  fmi_rng rng;
  size_t i;
  int k;
  fmi_rng_init(&rng, 3, 1);
  noisy.n = 200;
  for (i = 0; i < noisy.n; i++) {
    double u = 640 * fmi_rng_uniform(&rng), v = 480 * fmi_rng_uniform(&rng);
    double w = H[6] * u + H[7] * v + H[8];
    noisy.x1[2 * i] = u + 0.5 * fmi_rng_gaussian(&rng);
    noisy.x1[2 * i + 1] = v + 0.5 * fmi_rng_gaussian(&rng);
    noisy.x2[2 * i] = (H[0] * u + H[1] * v + H[2]) / w +
                      0.5 * fmi_rng_gaussian(&rng);
    noisy.x2[2 * i + 1] = (H[3] * u + H[4] * v + H[5]) / w +
                          0.5 * fmi_rng_gaussian(&rng);
    if (i % 5 == 0) {
      noisy.x2[2 * i] = 640 * fmi_rng_uniform(&rng);
      noisy.x2[2 * i + 1] = 480 * fmi_rng_uniform(&rng);
    }
  }
  for (k = 0; k < 2; k++) {
    fm_estimator *e = fm_estimator_new();
    fm_result *r = NULL;
    fm_estimator_set_string(e, "method", methods[k]);
    CHECK_STATUS(fm_estimate(e, noisy.n, noisy.x1, noisy.x2, &r),
                 FM_EDEGENERATE);
    CHECK(strstr(fm_estimator_message(e), "homography") != NULL);
    CHECK(r == NULL);
    fm_estimator_free(e);
  }
  noisy.n = 50;
  for (i = 0; i < noisy.n; i++) {
    double t = 600 * fmi_rng_uniform(&rng);
    noisy.x1[2 * i] = t;
    noisy.x1[2 * i + 1] = 0.5 * t + 10 + 2e-3 * (fmi_rng_uniform(&rng) - 0.5);
    noisy.x2[2 * i] = 640 * fmi_rng_uniform(&rng);
    noisy.x2[2 * i + 1] = 480 * fmi_rng_uniform(&rng);
  }
  {
    fm_estimator *e = fm_estimator_new();
    fm_result *r = NULL;
    CHECK_STATUS(fm_estimate(e, noisy.n, noisy.x1, noisy.x2, &r),
                 FM_EDEGENERATE);
    CHECK(strstr(fm_estimator_message(e), "line") != NULL);
    fm_estimator_free(e);
  }
}

/* A few clean matches are geometry, not chance: 8 to 12 noisy matches of
 * a scene, no false ones, give F (the a-contrario count that asked for
 * fewer than 0.01 chance F refused 8). */
static void test_few_clean_matches(void)
{
  size_t n;
  for (n = 8; n <= 12; n += 2) {
    fm_result *r = NULL;
    double F[9];
    CHECK(make_scene(&noisy, SCENE_GENERAL, n, 0.3, 0, 3));
    CHECK_STATUS(run("ransac", &noisy, 1, &r), FM_OK);
    if (r) {
      fm_result_get_F(r, F);
      CHECK(fm_result_inlier_count(r) == n);
    }
    fm_result_free(r);
  }
}

/* Appends to s, for each of its first `count` matches, another candidate
 * for its image-2 point: an image-1 point `offset` pixels away in a
 * random direction, as a feature matcher proposes for a point it cannot
 * tell apart from its neighbours. */
static void add_candidates(scene *s, size_t count, double offset,
                           uint64_t seed)
{
  fmi_rng rng;
  size_t i;
  fmi_rng_init(&rng, seed, 0);
  for (i = 0; i < count; i++) {
    double angle = 6.283185307179586 * fmi_rng_uniform(&rng);
    size_t k = s->n++;
    s->x1[2 * k] = s->x1[2 * i] + offset * cos(angle);
    s->x1[2 * k + 1] = s->x1[2 * i + 1] + offset * sin(angle);
    memcpy(&s->x2[2 * k], &s->x2[2 * i], 2 * sizeof *s->x2);
    s->inlier[k] = 0;
  }
}

/* Appends copies of the first `count` matches. */
static void add_copies(scene *s, size_t count)
{
  size_t i;
  for (i = 0; i < count; i++, s->n++) {
    memcpy(&s->x1[2 * s->n], &s->x1[2 * i], 2 * sizeof *s->x1);
    memcpy(&s->x2[2 * s->n], &s->x2[2 * i], 2 * sizeof *s->x2);
    s->inlier[s->n] = s->inlier[i];
  }
}

static int same_point(const double *x, size_t a, size_t b)
{
  return x[2 * a] == x[2 * b] && x[2 * a + 1] == x[2 * b + 1];
}

static int share_a_point(const scene *s, size_t a, size_t b)
{
  return same_point(s->x1, a, b) || same_point(s->x2, a, b);
}

/* A point has one true match: of the candidates a matcher gives for one
 * point, and of a match listed twice, ransac's inliers hold one, and F is
 * as accurate as from the true matches alone. */
static void test_one_match_per_point(void)
{
  static unsigned char mask[2000];
  fm_result *r = NULL;
  double F[9], reference;
  size_t i, j, original = 120, flagged = 0;
  CHECK(make_scene(&noisy, SCENE_GENERAL, original, 0.5, 0.2, 11));
  CHECK(make_scene(&clean, SCENE_GENERAL, original, 0, 0, 11));
  reference = inlier_fit_error(&noisy, &clean);
  add_candidates(&noisy, 40, 4, 12);
  add_copies(&noisy, 20);
  CHECK_STATUS(run("ransac", &noisy, 1, &r), FM_OK);
  if (!r)
    return;
  fm_result_get_F(r, F);
  fm_result_get_inliers(r, mask);
  for (i = 0; i < noisy.n; i++) {
    flagged += mask[i];
    for (j = i + 1; j < noisy.n; j++)
      if (mask[i] && mask[j] && share_a_point(&noisy, i, j)) {
        fprintf(stderr, "matches %zu and %zu share a point, both inliers\n",
                i, j);
        CHECK(0);
      }
  }
  CHECK(flagged == fm_result_inlier_count(r));
  /* The inliers' own noise (0.5 px per coordinate), not that of the
   * candidates 4 px off. */
  CHECK(fm_result_sigma(r) > 0.35 && fm_result_sigma(r) < 0.65);
  /* Every true match but a few of the noise's tail, once. */
  CHECK(flagged >= 90 && flagged <= 96);
  CHECK(truth_error(F, &clean) <= 1.5 * reference);
  fm_result_free(r);
}

/* Few true matches and as many other candidates for their points: those
 * lie by the true ones whatever the geometry, and are no evidence that
 * chance gathers the inliers. 12 and 16 clean matches, each with one
 * other candidate 2 px away, give F with one inlier per point for all of
 * them, or all but two (the candidate nearer the line may be taken, or
 * the noise's tail cut). */
static void test_few_matches_with_candidates(void)
{
  size_t n;
  for (n = 12; n <= 16; n += 4) {
    fm_result *r = NULL;
    CHECK(make_scene(&noisy, SCENE_GENERAL, n, 0.3, 0, 13));
    add_candidates(&noisy, n, 2, 14);
    CHECK_STATUS(run("ransac", &noisy, 1, &r), FM_OK);
    if (r && fm_result_inlier_count(r) + 2 < n)
      fprintf(stderr, "%zu clean matches with candidates: %zu inliers\n", n,
              fm_result_inlier_count(r));
    CHECK(r && fm_result_inlier_count(r) + 2 >= n &&
          fm_result_inlier_count(r) <= n);
    fm_result_free(r);
  }
}

/* Every point with a second candidate in image 2, as a matcher that keeps
 * its two nearest descriptors gives: anywhere, or another point's match
 * (which links the two points, though far from its line). F to noise
 * level, with one inlier per point. */
static void test_two_candidates_everywhere(void)
{
  int existing;
  for (existing = 0; existing <= 1; existing++) {
    fm_result *r = NULL;
    double F[9], reference;
    fmi_rng rng;
    size_t i, n = 150;
    CHECK(make_scene(&noisy, SCENE_GENERAL, n, 0.5, 0, 15));
    CHECK(make_scene(&clean, SCENE_GENERAL, n, 0, 0, 15));
    reference = inlier_fit_error(&noisy, &clean);
    fmi_rng_init(&rng, 16, 0);
    for (i = 0; i < n; i++, noisy.n++) {
      size_t other = (size_t)(fmi_rng_uniform(&rng) * (double)(n - 1));
      other += other >= i; /* another point, at random */
      memcpy(&noisy.x1[2 * noisy.n], &noisy.x1[2 * i], 2 * sizeof *noisy.x1);
      noisy.x2[2 * noisy.n] =
          existing ? noisy.x2[2 * other] : 640 * fmi_rng_uniform(&rng);
      noisy.x2[2 * noisy.n + 1] =
          existing ? noisy.x2[2 * other + 1] : 480 * fmi_rng_uniform(&rng);
    }
    CHECK_STATUS(run("ransac", &noisy, 1, &r), FM_OK);
    if (r) {
      fm_result_get_F(r, F);
      CHECK(fm_result_inlier_count(r) + 5 >= n &&
            fm_result_inlier_count(r) <= n);
      CHECK(truth_error(F, &clean) <= 1.5 * reference);
    }
    fm_result_free(r);
  }
}

/* A plane whose true matches, for a fifth of its points, were replaced by
 * two other candidates 4 px away in image 1: the nearer of each pair
 * looks like parallax, and the other is as far off the plane. Parallax
 * that false matches off the plane reach as well is no depth: ransac
 * must refuse the plane, seeds 1 to 5. */
static void test_plane_with_candidates(void)
{
  static const double H[9] = {1.1, 0.05, 12, -0.03, 0.95, -7, 1e-4, 2e-4, 1};
  long long seed;
  for (seed = 1; seed <= 5; seed++) {
    fm_estimator *e = fm_estimator_new();
    fm_result *r = NULL;
    fmi_rng rng;
    size_t i;
    int k;
    fmi_rng_init(&rng, (uint64_t)seed, 77);
    noisy.n = 0;
    for (i = 0; i < 150; i++) {
      double u[2], w, v[2];
      u[0] = 640 * fmi_rng_uniform(&rng);
      u[1] = 480 * fmi_rng_uniform(&rng);
      w = H[6] * u[0] + H[7] * u[1] + H[8];
      v[0] = (H[0] * u[0] + H[1] * u[1] + H[2]) / w;
      v[1] = (H[3] * u[0] + H[4] * u[1] + H[5]) / w;
      for (k = 0; k < 2; k++) {
        u[k] += 0.3 * fmi_rng_gaussian(&rng);
        v[k] += 0.3 * fmi_rng_gaussian(&rng);
      }
      for (k = 0; k < (i % 5 ? 1 : 2); k++, noisy.n++) {
        double angle = 6.283185307179586 * fmi_rng_uniform(&rng);
        double offset = i % 5 ? 0 : 4;
        noisy.x1[2 * noisy.n] = u[0] + offset * cos(angle);
        noisy.x1[2 * noisy.n + 1] = u[1] + offset * sin(angle);
        memcpy(&noisy.x2[2 * noisy.n], v, sizeof v);
      }
    }
    fm_estimator_set_double(e, "threshold", 1);
    fm_estimator_set_int(e, "seed", seed);
    CHECK_STATUS(fm_estimate(e, noisy.n, noisy.x1, noisy.x2, &r),
                 FM_EDEGENERATE);
    fm_result_free(r);
    fm_estimator_free(e);
  }
}

/* Matches without any common geometry: some F always fits a few of them
 * within their noise, and ransac must not report it. 5 random sets of
 * each size, every one refused; and the same test keeps a scene with 80 %
 * false matches. */
static void test_no_geometry(void)
{
  static const size_t sizes[] = {30, 100, 400};
  fm_estimator *e = fm_estimator_new();
  fm_result *r = NULL;
  size_t s, i;
  int set;
  for (s = 0; s < sizeof sizes / sizeof *sizes; s++)
    for (set = 0; set < 5; set++) {
      fmi_rng rng;
      fmi_rng_init(&rng, 100 + (uint64_t)set, sizes[s]);
      noisy.n = sizes[s];
      for (i = 0; i < 2 * noisy.n; i++) {
        noisy.x1[i] = (i % 2 ? 480 : 640) * fmi_rng_uniform(&rng);
        noisy.x2[i] = (i % 2 ? 480 : 640) * fmi_rng_uniform(&rng);
      }
      CHECK_STATUS(fm_estimate(e, noisy.n, noisy.x1, noisy.x2, &r),
                   FM_EDEGENERATE);
      CHECK(r == NULL);
      fm_result_free(r);
      r = NULL;
    }
  CHECK(make_scene(&noisy, SCENE_GENERAL, 200, 1.0, 0.8, 4));
  CHECK_STATUS(fm_estimate(e, noisy.n, noisy.x1, noisy.x2, &r), FM_OK);
  fm_result_free(r);
  fm_estimator_free(e);
}

/* The same when the matcher gave several candidates for each point of
 * image 2: that one of them falls near its line is no more evidence of
 * a geometry. 10 random sets of 20 and 60 points with 3 candidates each,
 * spread 3 px about one position or over the whole image; and 10 sets of
 * 40 matches in clusters of 3 points within 5 px in image 1 each matched
 * to each of 3 within 5 px in image 2 (one cluster, whichever match of
 * it fits, is one event). */
static void test_no_geometry_with_candidates(void)
{
  static const size_t sizes[] = {20, 60};
  fm_estimator *e = fm_estimator_new();
  size_t s, i;
  int set;
  for (s = 0; s < sizeof sizes / sizeof *sizes; s++)
    for (set = 0; set < 10; set++) {
      fm_result *r = NULL;
      double spread = set % 2 ? 3 : 600;
      fmi_rng rng;
      fmi_rng_init(&rng, 200 + (uint64_t)set, sizes[s]);
      noisy.n = 3 * sizes[s];
      for (i = 0; i < sizes[s]; i++) {
        double cx = 640 * fmi_rng_uniform(&rng);
        double cy = 480 * fmi_rng_uniform(&rng);
        double ux = 640 * fmi_rng_uniform(&rng);
        double uy = 480 * fmi_rng_uniform(&rng);
        int k;
        for (k = 0; k < 3; k++) {
          size_t j = 3 * i + (size_t)k;
          noisy.x1[2 * j] = cx + spread * (fmi_rng_uniform(&rng) - 0.5);
          noisy.x1[2 * j + 1] = cy + spread * (fmi_rng_uniform(&rng) - 0.5);
          noisy.x2[2 * j] = ux;
          noisy.x2[2 * j + 1] = uy;
        }
      }
      CHECK_STATUS(fm_estimate(e, noisy.n, noisy.x1, noisy.x2, &r),
                   FM_EDEGENERATE);
      fm_result_free(r);
    }
  for (set = 0; set < 10; set++) {
    fm_result *r = NULL;
    fmi_rng rng;
    fmi_rng_init(&rng, 300 + (uint64_t)set, 40);
    for (noisy.n = 0; noisy.n < 40;) {
      double c[4], p[3][2], q[3][2];
      int a, b;
      for (a = 0; a < 4; a++)
        c[a] = (a % 2 ? 480 : 640) * fmi_rng_uniform(&rng);
      for (a = 0; a < 3; a++)
        for (b = 0; b < 2; b++) {
          p[a][b] = c[b] + 5 * (fmi_rng_uniform(&rng) - 0.5);
          q[a][b] = c[2 + b] + 5 * (fmi_rng_uniform(&rng) - 0.5);
        }
      for (a = 0; a < 3; a++)
        for (b = 0; b < 3 && noisy.n < 40; b++, noisy.n++) {
          memcpy(&noisy.x1[2 * noisy.n], p[a], sizeof p[a]);
          memcpy(&noisy.x2[2 * noisy.n], q[b], sizeof q[b]);
        }
    }
    CHECK_STATUS(fm_estimate(e, noisy.n, noisy.x1, noisy.x2, &r),
                 FM_EDEGENERATE);
    fm_result_free(r);
  }
  fm_estimator_free(e);
}

/* The threshold guides the search only: from well below the noise to well
 * above it, ransac finds F to noise level (the 8-point fitted to the true
 * inliers is the yardstick). */
static void test_threshold_insensitive(void)
{
  static const double thresholds[] = {0.2, 0.5, 1, 3, 10};
  double reference;
  int k;
  make_scene(&noisy, SCENE_GENERAL, 300, 1, 0.4, 6);
  make_scene(&clean, SCENE_GENERAL, 300, 0, 0, 6);
  reference = inlier_fit_error(&noisy, &clean);
  for (k = 0; k < 5; k++) {
    fm_estimator *e = fm_estimator_new();
    fm_result *r = NULL;
    double F[9];
    fm_estimator_set_double(e, "threshold", thresholds[k]);
    CHECK_STATUS(fm_estimate(e, noisy.n, noisy.x1, noisy.x2, &r), FM_OK);
    fm_result_get_F(r, F);
    if (!(truth_error(F, &clean) <= 1.5 * reference))
      fprintf(stderr, "threshold %g: error %g px, the 8-point on the true "
              "inliers %g px\n", thresholds[k], truth_error(F, &clean),
              reference);
    CHECK(truth_error(F, &clean) <= 1.5 * reference);
    /* The noise level found is the scene's (1 px per coordinate). */
    CHECK(fm_result_sigma(r) > 0.7 && fm_result_sigma(r) < 1.3);
    fm_result_free(r);
    fm_estimator_free(e);
  }
}

/* A threshold at or beyond the largest band the search uses (a share of
 * the images' extent) lets many false matches into the score, whose best
 * F may then be wrong; a narrower search still finds the scene's F, with
 * no claim of a degenerate scene. */
static void test_threshold_beyond_cap(void)
{
  static const double thresholds[] = {40, 1000};
  double reference;
  int k;
  make_scene(&noisy, SCENE_GENERAL, 200, 1, 0.5, 7);
  make_scene(&clean, SCENE_GENERAL, 200, 0, 0, 7);
  reference = inlier_fit_error(&noisy, &clean);
  for (k = 0; k < 2; k++) {
    fm_estimator *e = fm_estimator_new();
    fm_result *r = NULL;
    double F[9];
    fm_status status;
    fm_estimator_set_double(e, "threshold", thresholds[k]);
    status = fm_estimate(e, noisy.n, noisy.x1, noisy.x2, &r);
    CHECK_STATUS(status, FM_OK);
    if (status == FM_OK) {
      fm_result_get_F(r, F);
      if (!(truth_error(F, &clean) <= 2 * reference))
        fprintf(stderr, "threshold %g: error %g px, the 8-point on the "
                "true inliers %g px\n", thresholds[k],
                truth_error(F, &clean), reference);
      CHECK(truth_error(F, &clean) <= 2 * reference);
    }
    fm_result_free(r);
    fm_estimator_free(e);
  }
}

/* PROSAC (option sorted): with the matches best first it samples them
 * first, and still finds F when the order is only roughly right. */
static void test_sorted(void)
{
  static scene sorted;
  size_t i, k = 0;
  fm_estimator *e = fm_estimator_new();
  fm_result *r = NULL;
  double F[9];
  make_scene(&noisy, SCENE_GENERAL, 400, 0.5, 0.6, 8);
  make_scene(&clean, SCENE_GENERAL, 400, 0, 0, 8);
  sorted = noisy;
  /* Inliers first, then outliers, except every tenth inlier moved last. */
  for (i = 0; i < noisy.n; i++)
    if (noisy.inlier[i] && i % 10) {
      memcpy(&sorted.x1[2 * k], &noisy.x1[2 * i], 2 * sizeof(double));
      memcpy(&sorted.x2[2 * k], &noisy.x2[2 * i], 2 * sizeof(double));
      k++;
    }
  for (i = 0; i < noisy.n; i++)
    if (!noisy.inlier[i] || !(i % 10)) {
      memcpy(&sorted.x1[2 * k], &noisy.x1[2 * i], 2 * sizeof(double));
      memcpy(&sorted.x2[2 * k], &noisy.x2[2 * i], 2 * sizeof(double));
      k++;
    }
  CHECK(k == noisy.n);
  fm_estimator_set_string(e, "sorted", "true");
  CHECK_STATUS(fm_estimate(e, sorted.n, sorted.x1, sorted.x2, &r), FM_OK);
  fm_result_get_F(r, F);
  CHECK(truth_error(F, &clean) <= 1.5 * inlier_fit_error(&noisy, &clean));
  fm_result_free(r);
  fm_estimator_free(e);
}

/* ---- the default method ----------------------------------------------------- */

static void test_default_is_ransac(void)
{
  fm_estimator *e = fm_estimator_new();
  char buf[32];
  fm_estimator_get_string(e, "method", buf, sizeof buf);
  CHECK(strcmp(buf, "ransac") == 0);
  fm_estimator_free(e);
}

int main(void)
{
  test_kernel();
  test_kernel_degenerate();
  test_buckets();
  test_recovery();
  test_threads_identical();
  test_outputs();
  test_breakdown_warning();
  test_dominant_plane();
  test_threshold_below_parallax_noise();
  test_plane_found_last();
  test_undetermined();
  test_no_geometry();
  test_no_geometry_with_candidates();
  test_few_clean_matches();
  test_one_match_per_point();
  test_few_matches_with_candidates();
  test_plane_with_candidates();
  test_two_candidates_everywhere();
  test_threshold_insensitive();
  test_threshold_beyond_cap();
  test_sorted();
  test_default_is_ransac();
  return test_finish("test_robust");
}
