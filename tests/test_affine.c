/* Affine cameras, Sect. 5.3: method affine (orthogonal regression) and
 * method ransac-affine on orthographic and weak-perspective scenes, and
 * the general methods on the same data. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "internal.h"
#include "scenes.h"
#include "test.h"

#define N 200

typedef struct affine_scene {
  size_t n;
  double x1[2 * N], x2[2 * N], clean1[2 * N], clean2[2 * N], F[9];
  unsigned char inlier[N];
} affine_scene;

static int make_affine(affine_scene *s, const char *projection, size_t n,
                       double sigma, double outliers, long long seed)
{
  fm_synth *g = fm_synth_new();
  int ok;
  fm_synth_set_string(g, "projection", projection);
  fm_synth_set_int(g, "n", (long long)n);
  fm_synth_set_int(g, "seed", seed);
  ok = fm_synth_generate(g, s->clean1, s->clean2, NULL, NULL, s->F) == FM_OK;
  fm_synth_set_double(g, "sigma", sigma);
  fm_synth_set_double(g, "outliers", outliers);
  ok = ok && fm_synth_generate(g, s->x1, s->x2, s->inlier, NULL, NULL) ==
                 FM_OK;
  s->n = n;
  fm_synth_free(g);
  return ok;
}

/* RMS symmetric epipolar distance of the noise-free matches under F. */
static double clean_error(const affine_scene *s, const double F[9])
{
  double sum = 0;
  size_t i;
  for (i = 0; i < s->n; i++) {
    double d = fmi_symmetric(F, &s->clean1[2 * i], &s->clean2[2 * i]);
    sum += d * d;
  }
  return sqrt(sum / (double)s->n);
}

static fm_status run(const char *method, const affine_scene *s, size_t n,
                     double F[9], fm_result **out)
{
  fm_estimator *e = fm_estimator_new();
  fm_result *r = NULL;
  fm_status status;
  fm_estimator_set_string(e, "method", method);
  status = fm_estimate(e, n, s->x1, s->x2, &r);
  if (status == FM_OK)
    fm_result_get_F(r, F);
  if (out)
    *out = r;
  else
    fm_result_free(r);
  fm_estimator_free(e);
  return status;
}

/* The generator's affine cameras give an F of the affine form. */
static void test_scenes(void)
{
  const char *kinds[] = {"orthographic", "weak-perspective"};
  int k;
  for (k = 0; k < 2; k++) {
    affine_scene s;
    double P1[12], P2[12];
    fm_synth *g = fm_synth_new();
    CHECK(make_affine(&s, kinds[k], 20, 0, 0, 1));
    CHECK(fabs(s.F[0]) + fabs(s.F[1]) + fabs(s.F[3]) + fabs(s.F[4]) < 1e-15);
    CHECK(clean_error(&s, s.F) < 1e-9);
    fm_synth_set_string(g, "projection", kinds[k]);
    CHECK_STATUS(fm_synth_cameras(g, P1, P2, NULL), FM_OK);
    CHECK(P1[8] == 0 && P1[10] == 0 && P2[11] == 1 && P2[9] == 0);
    /* The scene's centre behind camera 2: no weak-perspective scale. */
    if (k == 1) {
      fm_synth_set_double(g, "baseline-z", 20);
      CHECK_STATUS(fm_synth_cameras(g, P1, P2, NULL), FM_EDEGENERATE);
      fm_synth_set_double(g, "baseline-z", 0.2);
    }
    /* Same viewing direction: no F. */
    fm_synth_set_double(g, "pan", 0);
    fm_synth_set_double(g, "tilt", 0);
    CHECK_STATUS(fm_synth_cameras(g, P1, P2, NULL), FM_EDEGENERATE);
    fm_synth_free(g);
  }
}

/* Noise-free matches: the true F from four matches on, by both methods;
 * ransac-affine finds the true inliers among 30 % outliers. */
static void test_exact(void)
{
  const char *kinds[] = {"orthographic", "weak-perspective"};
  int k;
  for (k = 0; k < 2; k++) {
    affine_scene s;
    fm_result *r = NULL;
    unsigned char mask[N];
    double F[9];
    size_t i, wrong = 0;
    CHECK(make_affine(&s, kinds[k], 100, 0, 0, 2));
    CHECK_STATUS(run("affine", &s, 4, F, NULL), FM_OK);
    CHECK(F_distance(F, s.F) < 1e-9);
    CHECK(F[0] == 0 && F[1] == 0 && F[3] == 0 && F[4] == 0);
    CHECK_STATUS(run("affine", &s, 100, F, NULL), FM_OK);
    CHECK(F_distance(F, s.F) < 1e-12);
    CHECK_STATUS(run("ransac-affine", &s, 5, F, NULL), FM_OK);
    CHECK(F_distance(F, s.F) < 1e-9);
    CHECK(make_affine(&s, kinds[k], 100, 0, 0.3, 3));
    CHECK_STATUS(run("ransac-affine", &s, 100, F, &r), FM_OK);
    CHECK(F_distance(F, s.F) < 1e-9);
    CHECK_STATUS(fm_result_get_inliers(r, mask), FM_OK);
    for (i = 0; i < s.n; i++)
      wrong += mask[i] != s.inlier[i];
    CHECK(wrong == 0);
    CHECK(strcmp(fm_result_method(r), "ransac-affine") == 0);
    CHECK(fm_result_samples(r) > 0 && fm_result_samples(r) < 1000);
    fm_result_free(r);
  }
}

/* Noisy matches: the affine F (the maximum-likelihood estimate of its
 * four degrees of freedom) is closer to the truth than the general
 * methods' F of seven; the table goes to the output. */
static void test_accuracy(void)
{
  const char *kinds[] = {"orthographic", "weak-perspective"};
  const char *methods[] = {"affine", "ransac-affine", "8point", "nonlinear",
                           "ransac"};
  int k, m;
  printf("projection        method         mean RMS error of the clean "
         "matches (px), sigma 1, 10 scenes of 50\n");
  for (k = 0; k < 2; k++) {
    double mean[5] = {0, 0, 0, 0, 0};
    long long seed;
    for (seed = 10; seed < 20; seed++) {
      affine_scene s;
      CHECK(make_affine(&s, kinds[k], 50, 1, 0, seed));
      for (m = 0; m < 5; m++) {
        double F[9];
        CHECK_STATUS(run(methods[m], &s, s.n, F, NULL), FM_OK);
        mean[m] += clean_error(&s, F) / 10;
      }
    }
    for (m = 0; m < 5; m++)
      printf("%-17s %-14s %.4f\n", kinds[k], methods[m], mean[m]);
    CHECK(mean[0] < mean[2] && mean[0] < mean[3] && mean[0] < mean[4]);
    CHECK(mean[1] < mean[2] && mean[1] < mean[3] && mean[1] < mean[4]);
    CHECK(mean[0] < 0.5);
  }
}

/* Bad input: too few, duplicates, NaN, a scene plane (an affinity between
 * the images), and the same bits for any thread count. */
static void test_bad_input(void)
{
  affine_scene s;
  fm_estimator *e = fm_estimator_new();
  fm_result *r = NULL, *r2 = NULL;
  double F[9], F2[9];
  size_t i;
  CHECK(make_affine(&s, "orthographic", 100, 0.5, 0.2, 4));
  CHECK_STATUS(run("affine", &s, 3, F, NULL), FM_ETOOFEW);
  CHECK_STATUS(run("ransac-affine", &s, 4, F, NULL), FM_ETOOFEW);
  CHECK_STATUS(run("affine", &s, 0, F, NULL), FM_ETOOFEW);
  memcpy(&s.x1[2], &s.x1[0], 2 * sizeof *s.x1);
  memcpy(&s.x2[2], &s.x2[0], 2 * sizeof *s.x2);
  CHECK_STATUS(run("affine", &s, 4, F, NULL), FM_EDEGENERATE);
  CHECK_STATUS(run("ransac-affine", &s, 5, F, NULL), FM_EDEGENERATE);
  s.x2[7] = NAN;
  CHECK_STATUS(run("affine", &s, 10, F, NULL), FM_ENONFINITE);
  CHECK_STATUS(run("ransac-affine", &s, 10, F, NULL), FM_ENONFINITE);
  /* x2 = A x1 + t: every match on one hyperplane pair. */
  for (i = 0; i < 50; i++) {
    s.x2[2 * i] = 0.9 * s.x1[2 * i] + 0.1 * s.x1[2 * i + 1] + 7;
    s.x2[2 * i + 1] = -0.05 * s.x1[2 * i] + 1.1 * s.x1[2 * i + 1] - 3;
  }
  CHECK_STATUS(run("affine", &s, 50, F, NULL), FM_EDEGENERATE);
  CHECK_STATUS(run("ransac-affine", &s, 50, F, NULL), FM_EDEGENERATE);
  /* The same with isotropic noise: no third direction beyond it. */
  for (i = 0; i < 50; i++) {
    fmi_rng rng;
    fmi_rng_init(&rng, 9, i);
    s.x1[2 * i] += 0.3 * fmi_rng_gaussian(&rng);
    s.x1[2 * i + 1] += 0.3 * fmi_rng_gaussian(&rng);
    s.x2[2 * i] += 0.3 * fmi_rng_gaussian(&rng);
    s.x2[2 * i + 1] += 0.3 * fmi_rng_gaussian(&rng);
  }
  CHECK_STATUS(run("ransac-affine", &s, 50, F, NULL), FM_EDEGENERATE);
  /* Same bits on two threads. */
  CHECK(make_affine(&s, "weak-perspective", 100, 0.5, 0.2, 5));
  fm_estimator_set_string(e, "method", "ransac-affine");
  fm_estimator_set_int(e, "seed", 3);
  CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &r), FM_OK);
  fm_estimator_set_int(e, "threads", 2);
  CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &r2), FM_OK);
  fm_result_get_F(r, F);
  fm_result_get_F(r2, F2);
  CHECK(memcmp(F, F2, sizeof F) == 0);
  CHECK(fm_result_sigma(r) > 0.3 && fm_result_sigma(r) < 0.8);
  CHECK(fm_result_inlier_count(r) >= 75 && fm_result_inlier_count(r) <= 82);
  fm_result_free(r);
  fm_result_free(r2);
  fm_estimator_free(e);
}

/* Matches without a common geometry: the best hyperplane gathers a few
 * by chance, which is no affine F; 70 % of outliers still leave one. */
static void test_chance(void)
{
  affine_scene s;
  fm_result *r = NULL;
  double F[9];
  size_t i;
  long long seed;
  for (seed = 0; seed < 5; seed++) {
    fmi_rng rng;
    fmi_rng_init(&rng, (uint64_t)seed, 7);
    for (i = 0; i < 2 * N; i++) {
      s.x1[i] = 640 * fmi_rng_uniform(&rng);
      s.x2[i] = 480 * fmi_rng_uniform(&rng);
    }
    CHECK_STATUS(run("ransac-affine", &s, N, F, NULL), FM_EDEGENERATE);
    CHECK_STATUS(run("ransac-affine", &s, 20, F, NULL), FM_EDEGENERATE);
  }
  CHECK(make_affine(&s, "weak-perspective", N, 1, 0.7, 6));
  CHECK_STATUS(run("ransac-affine", &s, N, F, &r), FM_OK);
  CHECK(clean_error(&s, F) < 1);
  CHECK(fm_result_inlier_count(r) >= 55 && fm_result_inlier_count(r) <= 65);
  fm_result_free(r);
}

/* Subsamples of four need fewer draws (eq. 30). */
static void test_samples_needed(void)
{
  CHECK(fmi_samples_needed_sized(0.5, 0.99, 1000000, 4) == 72);
  CHECK(fmi_samples_needed(0.5, 0.99, 1000000) ==
        fmi_samples_needed_sized(0.5, 0.99, 1000000, 7));
}

/* The noise level of the uncertainty takes out the affine F's 4 degrees of
 * freedom, not the 7 of a general F: sigma^2 = sum d^2 / (n - 4) of the
 * Sampson distances, and 5 matches are enough. Averaged over scenes of 8
 * matches it is the noise level, not twice it. */
static void test_uncertainty_sigma(void)
{
  static const char *const methods[2] = {"affine", "ransac-affine"};
  double mean_sigma2 = 0;
  int m, k, runs = 0;
  for (m = 0; m < 2; m++) {
    affine_scene s;
    fm_estimator *e = fm_estimator_new();
    fm_result *r = NULL;
    double d[N], w[N], sum = 0, count = 0;
    size_t i;
    CHECK(make_affine(&s, "weak-perspective", 12, 1, 0, 5));
    fm_estimator_set_string(e, "method", methods[m]);
    fm_estimator_set_string(e, "uncertainty", "statistical");
    fm_estimator_set_int(e, "uncertainty-runs", 10);
    CHECK_STATUS(fm_estimate(e, 12, s.x1, s.x2, &r), FM_OK);
    CHECK_STATUS(fm_result_get_residuals(r, FM_DISTANCE_SAMPSON, d), FM_OK);
    CHECK_STATUS(fm_result_get_weights(r, w), FM_OK);
    for (i = 0; i < 12; i++) {
      sum += w[i] * d[i] * d[i];
      count += w[i];
    }
    CHECK_NEAR(fm_result_uncertainty_sigma(r), sqrt(sum / (count - 4)),
               1e-12);
    fm_result_free(r);
    r = NULL;
    CHECK_STATUS(fm_estimate(e, 5, s.x1, s.x2, &r), FM_OK);
    fm_result_free(r);
    fm_estimator_free(e);
  }
  for (k = 0; k < 40; k++) {
    affine_scene s;
    fm_estimator *e = fm_estimator_new();
    fm_result *r = NULL;
    CHECK(make_affine(&s, "weak-perspective", 8, 1, 0, 100 + k));
    fm_estimator_set_string(e, "method", "affine");
    fm_estimator_set_string(e, "uncertainty", "statistical");
    fm_estimator_set_int(e, "uncertainty-runs", 10);
    if (fm_estimate(e, 8, s.x1, s.x2, &r) == FM_OK) {
      mean_sigma2 += pow(fm_result_uncertainty_sigma(r), 2);
      runs++;
    }
    fm_result_free(r);
    fm_estimator_free(e);
  }
  CHECK(runs == 40);
  mean_sigma2 /= runs;
  CHECK(mean_sigma2 > 0.6 && mean_sigma2 < 1.6);
}

int main(void)
{
  test_scenes();
  test_exact();
  test_accuracy();
  test_bad_input();
  test_chance();
  test_samples_needed();
  test_uncertainty_sigma();
  return test_finish("test_affine");
}
