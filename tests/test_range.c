/* Coordinates far from the pixel range: a noise-free scene scaled or
 * shifted (x -> a x + b in both images) is estimated as in pixels by every
 * method, and coordinates libfm cannot compute with are refused with a
 * message that names the range. */
#include <string.h>

#include "test.h"
#include "scenes.h"

static const char *const methods[] = {"7point", "8point", "8point-fixed",
                                      "rank2", "nonlinear"};

static void transform(const scene *s, double a, double b, double *x1,
                      double *x2)
{
  size_t k;
  for (k = 0; k < 2 * s->n; k++) {
    x1[k] = a * s->x1[k] + b;
    x2[k] = a * s->x2[k] + b;
  }
}

/* Pixel position of a homogeneous epipole, coordinate k, mapped back. */
static double back(const double e[3], int k, double a, double b)
{
  return (e[k] / e[2] - b) / a;
}

/* The RMS Sampson distance of the original matches under the estimate
 * mapped back, T^T F T with T = [a 0 b; 0 a b; 0 0 1], in extended
 * precision: in double, x2^T F x1 at coordinates of 1e8 would itself err
 * by 1e-4 px. */
static double rms_in_pixels(const scene *s, const double F[9], double a,
                            double b)
{
  const long double T[9] = {a, 0, b, 0, a, b, 0, 0, 1};
  long double G[9] = {0}, P[9] = {0}, norm = 0;
  double Fb[9], d[50], sum = 0;
  size_t i, j, k;
  for (i = 0; i < 3; i++) /* P = F T */
    for (j = 0; j < 3; j++)
      for (k = 0; k < 3; k++)
        P[3 * i + j] += F[3 * i + k] * T[3 * k + j];
  for (i = 0; i < 3; i++) /* G = T^T P */
    for (j = 0; j < 3; j++)
      for (k = 0; k < 3; k++)
        G[3 * i + j] += T[3 * k + i] * P[3 * k + j];
  for (k = 0; k < 9; k++)
    norm += G[k] * G[k];
  for (k = 0; k < 9; k++)
    Fb[k] = (double)(G[k] / sqrtl(norm));
  if (fm_distances(Fb, FM_DISTANCE_SAMPSON, s->n, s->x1, s->x2, d) != FM_OK)
    return HUGE_VAL;
  for (i = 0; i < s->n; i++)
    sum += d[i] * d[i];
  return sqrt(sum / (double)s->n);
}

/* tol: the RMS in pixels the F returned, rounded to doubles, can show: at
 * coordinates 5e5 spreads away from the origin its entries span 1e-22 to
 * 1, and their rounding alone moves the lines by 1e-4 of the spread. */
static void far_coordinates(double a, double b, double tol)
{
  static scene s;
  static double x1[2 * 50], x2[2 * 50];
  double e1[3], e2[3];
  size_t m;
  CHECK(make_scene(&s, SCENE_GENERAL, 50, 0, 0, 8));
  CHECK(fm_epipoles(s.F, e1, e2) == FM_OK);
  transform(&s, a, b, x1, x2);
  for (m = 0; m < sizeof methods / sizeof *methods; m++) {
    fm_estimator *e = fm_estimator_new();
    fm_result *r = NULL;
    double rms, f1[3], f2[3], G[9];
    fm_estimator_set_string(e, "method", methods[m]);
    CHECK_STATUS(fm_estimate(e, s.n, x1, x2, &r), FM_OK);
    if (!r) {
      fprintf(stderr, "x %g + %g, %s: %s\n", a, b, methods[m],
              fm_estimator_message(e));
      fm_estimator_free(e);
      continue;
    }
    /* Noise-free matches fit, in the original pixels. */
    fm_result_get_F(r, G);
    rms = rms_in_pixels(&s, G, a, b);
    if (!(rms < tol))
      fprintf(stderr, "x %g + %g, %s: RMS %g px\n", a, b, methods[m], rms);
    CHECK(rms < tol);
    /* The epipoles are the original ones, transformed. */
    fm_result_get_epipoles(r, f1, f2);
    CHECK_NEAR(back(f1, 0, a, b), e1[0] / e1[2], 1e-6 * fabs(e1[0] / e1[2]));
    CHECK_NEAR(back(f1, 1, a, b), e1[1] / e1[2], 1e-6 * fabs(e1[1] / e1[2]));
    CHECK_NEAR(back(f2, 0, a, b), e2[0] / e2[2], 1e-6 * fabs(e2[0] / e2[2]));
    CHECK_NEAR(back(f2, 1, a, b), e2[1] / e2[2], 1e-6 * fabs(e2[1] / e2[2]));
    fm_result_free(r);
    fm_estimator_free(e);
  }
}

/* Refused by every method, with a message containing `word`. */
static void refused(const double *x1, const double *x2, size_t n,
                    const char *word)
{
  size_t m;
  for (m = 0; m < sizeof methods / sizeof *methods; m++) {
    fm_estimator *e = fm_estimator_new();
    fm_result *r = NULL;
    fm_estimator_set_string(e, "method", methods[m]);
    CHECK_STATUS(fm_estimate(e, n, x1, x2, &r), FM_EDEGENERATE);
    if (!strstr(fm_estimator_message(e), word))
      fprintf(stderr, "%s: message '%s' lacks '%s'\n", methods[m],
              fm_estimator_message(e), word);
    CHECK(strstr(fm_estimator_message(e), word) != NULL);
    CHECK(r == NULL);
    fm_result_free(r);
    fm_estimator_free(e);
  }
}

static void out_of_range(void)
{
  static scene s;
  static double x1[2 * 50], x2[2 * 50];
  CHECK(make_scene(&s, SCENE_GENERAL, 50, 0, 0, 8));
  /* Squares overflow. */
  transform(&s, 1e155, 0, x1, x2);
  refused(x1, x2, s.n, "accepts magnitudes up to 3.4e+153");
  transform(&s, 1, 0, x1, x2);
  x1[9] = 1e300;
  refused(x1, x2, s.n, "accepts magnitudes up to 3.4e+153");
  /* Squares underflow: subnormal coordinates. */
  transform(&s, 1e-310, 0, x1, x2);
  refused(x1, x2, s.n, "needs at least 3e-154");
  /* Points that differ in the last bits only. */
  transform(&s, 1e-7, 1e10, x1, x2);
  refused(x1, x2, s.n, "identical to double precision");
}

/* Far enough from the origin that F in pixels cannot hold the estimate:
 * refused (FM_ENUMERIC) by every method that returns F at all, never an F
 * that misses its own matches (at 1e12 px it missed them by 1e4 px, at
 * 1e15 px by 1e10 px, with exit 0). Noisy matches, 0.3 px. */
static void beyond_pixel_F(void)
{
  static scene s;
  static double x1[2 * 50], x2[2 * 50];
  static const double offsets[] = {1e10, 1e12, 1e15};
  static const char *const all[] = {"7point", "8point", "8point-fixed",
                                    "rank2", "nonlinear", "m-estimator",
                                    "lmeds", "ransac"};
  size_t m, k;
  CHECK(make_scene(&s, SCENE_GENERAL, 50, 0.3, 0, 8));
  for (k = 0; k < sizeof offsets / sizeof *offsets; k++) {
    transform(&s, 1, offsets[k], x1, x2);
    for (m = 0; m < sizeof all / sizeof *all; m++) {
      fm_estimator *e = fm_estimator_new();
      fm_result *r = NULL;
      fm_status status;
      fm_estimator_set_string(e, "method", all[m]);
      status = fm_estimate(e, s.n, x1, x2, &r);
      CHECK(status == FM_ENUMERIC || status == FM_EDEGENERATE);
      if (status == FM_ENUMERIC)
        CHECK(strstr(fm_estimator_message(e), "cannot hold") != NULL);
      CHECK(r == NULL);
      fm_result_free(r);
      fm_estimator_free(e);
    }
  }
}

int main(void)
{
  far_coordinates(1, 0, 1e-6);
  far_coordinates(1e6, 0, 1e-6);
  far_coordinates(1e-155, 0, 1e-6);
  far_coordinates(1e150, 0, 1e-6);
  far_coordinates(1, 1e8, 1e-3);
  far_coordinates(1e-3, -1e5, 1e-3);
  out_of_range();
  beyond_pixel_F();
  return test_finish("test_range");
}
