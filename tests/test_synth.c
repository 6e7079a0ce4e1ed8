/* The synthetic scene generator and the counter-based random streams. */
#include <string.h>

#include "test.h"
#include "scenes.h"
#include "internal.h"

static void rng_streams(void)
{
  fmi_rng a, b, c;
  double sum = 0, sum2 = 0, gsum = 0, gsum2 = 0, g4 = 0;
  const int n = 200000;
  int i, same = 0;
  fmi_rng_init(&a, 7, 3);
  fmi_rng_init(&b, 7, 3);
  fmi_rng_init(&c, 7, 4);
  for (i = 0; i < 1000; i++) {
    uint64_t va = fmi_rng_next(&a), vb = fmi_rng_next(&b);
    CHECK(va == vb);
    same += va == fmi_rng_next(&c);
  }
  CHECK(same == 0); /* neighbouring streams are unrelated */
  fmi_rng_init(&a, 8, 3);
  fmi_rng_init(&b, 7, 3);
  CHECK(fmi_rng_next(&a) != fmi_rng_next(&b));
  /* Moments: uniform mean 1/2, variance 1/12; Gaussian 0, 1, kurtosis 3.
   * Bounds are about 5 standard errors. */
  fmi_rng_init(&a, 1, 0);
  for (i = 0; i < n; i++) {
    double u = fmi_rng_uniform(&a), g = fmi_rng_gaussian(&a);
    CHECK(u >= 0 && u < 1);
    sum += u;
    sum2 += u * u;
    gsum += g;
    gsum2 += g * g;
    g4 += g * g * g * g;
  }
  CHECK_NEAR(sum / n, 0.5, 5 * sqrt(1.0 / 12 / n));
  CHECK_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12, 0.002);
  CHECK_NEAR(gsum / n, 0, 5 / sqrt((double)n));
  CHECK_NEAR(gsum2 / n, 1, 5 * sqrt(2.0 / n));
  CHECK_NEAR(g4 / n, 3, 5 * sqrt(96.0 / n));
}

static void reproducible(void)
{
  static scene a, b, c;
  size_t i;
  CHECK(make_scene(&a, SCENE_GENERAL, 500, 1, 0.3, 17));
  CHECK(make_scene(&b, SCENE_GENERAL, 500, 1, 0.3, 17));
  CHECK(memcmp(a.x1, b.x1, 1000 * sizeof(double)) == 0);
  CHECK(memcmp(a.x2, b.x2, 1000 * sizeof(double)) == 0);
  CHECK(memcmp(a.inlier, b.inlier, 500) == 0);
  CHECK(make_scene(&c, SCENE_GENERAL, 500, 1, 0.3, 18));
  CHECK(memcmp(a.x1, c.x1, 1000 * sizeof(double)) != 0);
  /* Match i depends on (seed, i) only: a shorter scene is a prefix. */
  CHECK(make_scene(&c, SCENE_GENERAL, 200, 1, 0, 17));
  CHECK(memcmp(a.x1, c.x1, 400 * sizeof(double)) == 0);
  for (i = 0; i < 200; i++)
    if (a.inlier[i])
      CHECK(memcmp(&a.x2[2 * i], &c.x2[2 * i], 2 * sizeof(double)) == 0);
}

static void geometry_of_matches(void)
{
  static scene s;
  size_t i, outliers = 0;
  double noise2 = 0;
  CHECK(make_scene(&s, SCENE_GENERAL, 1000, 0, 0.25, 5));
  for (i = 0; i < s.n; i++) {
    CHECK(s.x1[2 * i] >= 0 && s.x1[2 * i] < 640 && s.x1[2 * i + 1] >= 0 &&
          s.x1[2 * i + 1] < 480);
    CHECK(s.x2[2 * i] >= 0 && s.x2[2 * i] < 640);
    if (s.inlier[i])
      CHECK_NEAR(fmi_sampson(s.F, &s.x1[2 * i], &s.x2[2 * i]), 0, 1e-9);
    else
      outliers++;
  }
  CHECK(outliers == 250); /* exactly round(0.25 n) */
  /* Noise of sigma = 2 px: the Sampson distance of an inlier is then about
   * sigma times a chi with one degree of freedom, E[d^2] = sigma^2. */
  CHECK(make_scene(&s, SCENE_GENERAL, 2000, 2, 0, 6));
  for (i = 0; i < s.n; i++) {
    double d = fmi_sampson(s.F, &s.x1[2 * i], &s.x2[2 * i]);
    noise2 += d * d;
  }
  CHECK_NEAR(sqrt(noise2 / (double)s.n), 2, 0.15);
}

/* The true F is eq. (1) of the cameras: K2^-T [t]_x R K1^-1 with t = -R C. */
static void true_F_is_eq1(void)
{
  fm_synth *g = fm_synth_new();
  double P1[12], P2[12], F[9], G[9];
  const double K[9] = {800, 0, 320, 0, 800, 240, 0, 0, 1};
  double Kinv[9], R[9], t[3];
  int i, j;
  CHECK_STATUS(fm_synth_cameras(g, P1, P2, F), FM_OK);
  fmi_inverse3(K, Kinv);
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++) /* R = K^-1 (left block of P2) */
      R[3 * i + j] = Kinv[3 * i] * P2[j] + Kinv[3 * i + 1] * P2[4 + j] +
                     Kinv[3 * i + 2] * P2[8 + j];
  for (i = 0; i < 3; i++)
    t[i] = Kinv[3 * i] * P2[3] + Kinv[3 * i + 1] * P2[7] +
           Kinv[3 * i + 2] * P2[11];
  CHECK_STATUS(fm_from_motion(K, K, R, t, G), FM_OK);
  CHECK(F_distance(F, G) < 1e-12);
  /* R is a rotation. */
  {
    double Rt[9], I[9];
    fmi_transpose3(R, Rt);
    fmi_mul3(R, Rt, I);
    for (i = 0; i < 9; i++)
      CHECK_NEAR(I[i], i % 4 == 0 ? 1 : 0, 1e-14);
  }
  fm_synth_free(g);
}

static void bad_scenes(void)
{
  fm_synth *g = fm_synth_new();
  double x1[20], x2[20];
  fm_synth_set_int(g, "n", 10);
  CHECK_STATUS(fm_synth_generate(g, NULL, x2, NULL, NULL, NULL), FM_EINVAL);
  fm_synth_set_double(g, "depth-min", 9);
  CHECK_STATUS(fm_synth_generate(g, x1, x2, NULL, NULL, NULL), FM_EINVAL);
  CHECK(strstr(fm_synth_message(g), "depth-min") != NULL);
  fm_synth_set_double(g, "depth-min", 4);
  fm_synth_set_double(g, "pan", 180); /* camera 2 looks away */
  CHECK_STATUS(fm_synth_generate(g, x1, x2, NULL, NULL, NULL), FM_EDEGENERATE);
  CHECK(strstr(fm_synth_message(g), "do not overlap") != NULL);
  fm_synth_set_double(g, "pan", 0);
  fm_synth_set_double(g, "baseline-x", 0);
  fm_synth_set_double(g, "baseline-y", 0);
  fm_synth_set_double(g, "baseline-z", 0);
  CHECK_STATUS(fm_synth_generate(g, x1, x2, NULL, NULL, NULL), FM_EDEGENERATE);
  CHECK_STATUS(fm_synth_set_double(g, "outliers", 1.5), FM_EINVAL);
  CHECK_STATUS(fm_synth_set_int(g, "n", 0), FM_EINVAL);
  CHECK_STATUS(fm_synth_set_string(g, "sigma", "-1"), FM_EINVAL);
  CHECK(fm_synth_match_count(g) == 10);
  CHECK(fm_synth_match_count(NULL) == 0);
  fm_synth_free(g);
  fm_synth_free(NULL);
}

int main(void)
{
  rng_streams();
  reproducible();
  geometry_of_matches();
  true_F_is_eq1();
  bad_scenes();
  return test_finish("test_synth");
}
