/* Degeneracy diagnosis, Sect. 5.2: GRIC of F against a homography, on
 * planar, rotation-only and plane-plus-parallax scenes. */
#include <math.h>
#include <string.h>

#include "test.h"
#include "scenes.h"
#include "internal.h"

#define N_MATCHES 120
#define MAX_MATCHES 900

typedef struct matches {
  size_t n;
  double x1[2 * MAX_MATCHES], x2[2 * MAX_MATCHES];
} matches;

/* n matches of fmsynth's default cameras: the first `on_plane` on the
 * fronto-parallel plane at depth 6, the others at depths uniform in
 * [4, 8], with Gaussian noise sigma. Points are drawn through random
 * pixels of image 1 (focal 800, centre (320, 240)) and kept when they fall
 * inside image 2. */
static void plane_and_parallax(size_t n, size_t on_plane, double sigma,
                               uint64_t seed, matches *m)
{
  double P1[12], P2[12];
  fmi_rng rng;
  size_t i = 0;
  fm_synth *g = fm_synth_new();
  fm_synth_cameras(g, P1, P2, NULL);
  fm_synth_free(g);
  fmi_rng_init(&rng, seed, 0);
  while (i < n) {
    double u = 640 * fmi_rng_uniform(&rng), v = 480 * fmi_rng_uniform(&rng);
    double depth = i < on_plane ? 6 : 4 + 4 * fmi_rng_uniform(&rng);
    double X[3], y1[2], y2[2];
    int k;
    X[0] = (u - 320) * depth / 800;
    X[1] = (v - 240) * depth / 800;
    X[2] = depth;
    scene_project(P1, X, y1);
    scene_project(P2, X, y2);
    if (!(y2[0] >= 0 && y2[0] <= 640 && y2[1] >= 0 && y2[1] <= 480))
      continue;
    for (k = 0; k < 2; k++) {
      m->x1[2 * i + k] = y1[k] + sigma * fmi_rng_gaussian(&rng);
      m->x2[2 * i + k] = y2[k] + sigma * fmi_rng_gaussian(&rng);
    }
    i++;
  }
  m->n = n;
}

/* Camera 2 only turns (its centre 1e-6 from camera 1's: parallax of
 * 2e-4 px, far below the noise). */
static void rotation_only(double sigma, matches *m)
{
  fm_synth *g = fm_synth_new();
  fm_synth_set_int(g, "n", N_MATCHES);
  fm_synth_set_double(g, "sigma", sigma);
  fm_synth_set_double(g, "baseline-x", 1e-6);
  fm_synth_set_double(g, "baseline-y", 0);
  fm_synth_set_double(g, "baseline-z", 0);
  fm_synth_set_double(g, "pan", -8);
  CHECK_STATUS(fm_synth_generate(g, m->x1, m->x2, NULL, NULL, NULL), FM_OK);
  fm_synth_free(g);
  m->n = N_MATCHES;
}

/* Estimates with method; returns 1 (H), 0 (F) or -1 (failed: *status). */
static int diagnose(const char *method, const matches *m, double *gric_F,
                    double *gric_H, fm_status *status, char *warning)
{
  fm_estimator *e = fm_estimator_new();
  fm_result *r = NULL;
  int verdict = -1;
  fm_estimator_set_string(e, "method", method);
  *status = fm_estimate(e, m->n, m->x1, m->x2, &r);
  if (*status == FM_OK) {
    CHECK_STATUS(fm_result_get_gric(r, gric_F, gric_H, NULL), FM_OK);
    verdict = fm_result_prefers_homography(r);
    snprintf(warning, FMI_MESSAGE_SIZE, "%s", fm_result_warning(r));
  }
  fm_result_free(r);
  fm_estimator_free(e);
  return verdict;
}

/* A general scene and a plane with half of the matches off it: F. */
static void parallax_is_F(void)
{
  static const char *const methods[] = {"8point", "nonlinear", "ransac",
                                        "lmeds"};
  matches m;
  double gF, gH;
  fm_status status;
  char warning[FMI_MESSAGE_SIZE];
  int k;
  plane_and_parallax(N_MATCHES, N_MATCHES / 2, 0.5, 1, &m);
  for (k = 0; k < 4; k++) {
    CHECK(diagnose(methods[k], &m, &gF, &gH, &status, warning) == 0);
    CHECK(gF < gH);
    CHECK(strcmp(warning, "") == 0);
  }
  plane_and_parallax(N_MATCHES, 0, 0.5, 2, &m);
  CHECK(diagnose("ransac", &m, &gF, &gH, &status, warning) == 0);
  CHECK(gF + 50 < gH);
}

/* A noisy plane: the methods that compute F flag it, the robust ones
 * refuse it as before (an exact degeneracy to them). */
static void plane_is_H(void)
{
  matches m;
  double gF, gH;
  fm_status status;
  char warning[FMI_MESSAGE_SIZE];
  plane_and_parallax(N_MATCHES, N_MATCHES, 0.5, 3, &m);
  CHECK(diagnose("8point", &m, &gF, &gH, &status, warning) == 1);
  CHECK(gH < gF);
  CHECK(strstr(warning, "homography") != NULL);
  CHECK(diagnose("nonlinear", &m, &gF, &gH, &status, warning) == 1);
  CHECK(diagnose("ransac", &m, &gF, &gH, &status, warning) == -1);
  CHECK_STATUS(status, FM_EDEGENERATE);
  /* Noise-free: the linear system is rank deficient, as before. */
  plane_and_parallax(N_MATCHES, N_MATCHES, 0, 3, &m);
  CHECK(diagnose("8point", &m, &gF, &gH, &status, warning) == -1);
  CHECK_STATUS(status, FM_EDEGENERATE);
}

/* A camera that only turns: a homography (the infinite one). */
static void rotation_is_H(void)
{
  matches m;
  double gF, gH;
  fm_status status;
  char warning[FMI_MESSAGE_SIZE];
  int verdict;
  rotation_only(0.5, &m);
  CHECK(diagnose("8point", &m, &gF, &gH, &status, warning) == 1);
  CHECK(gH < gF);
  CHECK(diagnose("nonlinear", &m, &gF, &gH, &status, warning) == 1);
  /* The robust methods either refuse it or flag it: never F alone. */
  verdict = diagnose("ransac", &m, &gF, &gH, &status, warning);
  CHECK(verdict == 1 || (verdict == -1 && status == FM_EDEGENERATE));
}

/* No comparison (NaN scores, F kept) from too few matches or from
 * residuals that are false matches rather than noise. */
static void undecided(void)
{
  scene s;
  fm_result *r = NULL;
  double gF = 0, gH = 0, sigma = 0;
  CHECK(make_scene(&s, SCENE_GENERAL, 7, 0.5, 0, 1));
  CHECK_STATUS(estimate_with("7point", "isotropic", 7, s.x1, s.x2, &r),
               FM_OK);
  CHECK_STATUS(fm_result_get_gric(r, &gF, &gH, &sigma), FM_OK);
  CHECK(isnan(gF) && isnan(gH) && isnan(sigma));
  CHECK(fm_result_prefers_homography(r) == 0);
  fm_result_free(r);
  CHECK(make_scene(&s, SCENE_GENERAL, 100, 0.5, 0.3, 4));
  CHECK_STATUS(estimate_with("8point", "isotropic", 100, s.x1, s.x2, &r),
               FM_OK);
  CHECK_STATUS(fm_result_get_gric(r, &gF, &gH, &sigma), FM_OK);
  CHECK(isnan(gF) && isnan(gH) && sigma > 5);
  CHECK(fm_result_prefers_homography(r) == 0);
  CHECK(strcmp(fm_result_warning(r), "") == 0);
  fm_result_free(r);
  CHECK_STATUS(fm_result_get_gric(NULL, &gF, &gH, &sigma), FM_EINVAL);
  CHECK(fm_result_prefers_homography(NULL) == 0);
}

/* The same seed gives the same scores (the dominant plane is sampled). */
static void reproducible(void)
{
  matches m;
  double a[2], b[2];
  fm_status status;
  char warning[FMI_MESSAGE_SIZE];
  plane_and_parallax(N_MATCHES, 100, 0.5, 5, &m);
  diagnose("ransac", &m, &a[0], &a[1], &status, warning);
  diagnose("ransac", &m, &b[0], &b[1], &status, warning);
  CHECK(a[0] == b[0] && a[1] == b[1]);
}

/* More matches than the homographies are fitted to (a subset): the
 * verdict and the homography's score do not hang on the order of the
 * matches (the plane's first, interleaved with the rest, or reversed). */
static void order_independent(void)
{
  static matches m, o;
  double gF[3], gH[3];
  fm_status status;
  char warning[FMI_MESSAGE_SIZE];
  int verdict[3], k;
  size_t i, on_plane = MAX_MATCHES * 4 / 5;
  plane_and_parallax(MAX_MATCHES, on_plane, 0.5, 6, &m);
  o.n = m.n;
  for (k = 0; k < 3; k++) {
    size_t plane = 0, rest = on_plane;
    for (i = 0; i < m.n; i++) {
      /* k = 0: as made (the plane's first); 1: one match off the plane
       * after every four on it; 2: reversed. */
      size_t j = i;
      if (k == 2)
        j = m.n - 1 - i;
      else if (k == 1)
        j = (i % 5 == 4 || plane == on_plane) ? rest++ : plane++;
      memcpy(&o.x1[2 * i], &m.x1[2 * j], 2 * sizeof(double));
      memcpy(&o.x2[2 * i], &m.x2[2 * j], 2 * sizeof(double));
    }
    verdict[k] = diagnose("8point", &o, &gF[k], &gH[k], &status, warning);
  }
  for (k = 1; k < 3; k++) {
    CHECK(verdict[k] == verdict[0]);
    CHECK_NEAR(gH[k], gH[0], 0.2 * fabs(gF[0] - gH[0]));
  }
}

int main(void)
{
  parallax_is_F();
  plane_is_H();
  rotation_is_H();
  undecided();
  reproducible();
  order_independent();
  return test_finish("test_gric");
}
