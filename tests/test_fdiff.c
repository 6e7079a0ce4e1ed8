/* The distance between two fundamental matrices, Sect. 4.1 (fm_fdiff):
 * its value where it is known exactly, and the properties the review
 * gives it. */
#include <string.h>

#include "test.h"
#include "internal.h"

static const double size640[2] = {640, 480};

/* F of the sideways stereo pair whose epipolar lines are y2 = y1 + c:
 * x2^T F x1 = y2 - y1 - c. */
static void shifted_rows(double c, double F[9])
{
  const double G[9] = {0, 0, 0, 0, 0, 1, 0, -1, -c};
  memcpy(F, G, sizeof G);
}

/* F of two cameras of focal 800 at the centre of 640 x 480 images, camera
 * 2 moved by (1, 0.1, 0.2) and turned by pan degrees about its Y axis. */
static void panned_pair(double pan, double F[9])
{
  const double K[9] = {800, 0, 320, 0, 800, 240, 0, 0, 1};
  const double t[3] = {-1, -0.1, -0.2};
  double a = pan * 3.14159265358979323846 / 180;
  const double R[9] = {cos(a), 0, sin(a), 0, 1, 0, -sin(a), 0, cos(a)};
  fm_from_motion(K, K, R, t, F);
}

/* Every point lies at distance c from the other matrix's line: the
 * measure is c, its spread 0, also when image 2 is smaller than image 1
 * and lines must be redrawn. */
static void known_value(void)
{
  double F1[9], F2[9], mean, spread, max;
  const double small[2] = {640, 400};
  shifted_rows(0, F1);
  shifted_rows(7.5, F2);
  CHECK_STATUS(fm_fdiff(F1, F2, size640, small, 2000, 1, &mean, &spread,
                        &max), FM_OK);
  CHECK_NEAR(mean, 7.5, 1e-9);
  CHECK_NEAR(spread, 0, 1e-6);
  CHECK_NEAR(max, 7.5, 1e-9);
}

/* 0 for identical geometries and for F against lambda F. */
static void zero_for_same_geometry(void)
{
  double F[9], G[9], mean, max;
  int i;
  panned_pair(-8, F);
  for (i = 0; i < 9; i++)
    G[i] = -3.25 * F[i];
  CHECK_STATUS(fm_fdiff(F, F, size640, size640, 5000, 3, &mean, NULL, &max),
               FM_OK);
  CHECK(mean < 1e-9 && max < 1e-8);
  CHECK_STATUS(fm_fdiff(F, G, size640, size640, 5000, 3, &mean, NULL, &max),
               FM_OK);
  CHECK(mean < 1e-9 && max < 1e-8);
}

/* The same value, to the last bit, with the arguments exchanged; and about
 * the same with the images exchanged (F^T relates image 2 to image 1). */
static void symmetric(void)
{
  double F1[9], F2[9], T1[9], T2[9], a[3], b[3], c;
  const double wide[2] = {800, 480};
  panned_pair(-8, F1);
  panned_pair(-7, F2);
  CHECK_STATUS(fm_fdiff(F1, F2, size640, wide, 4000, 9, &a[0], &a[1], &a[2]),
               FM_OK);
  CHECK_STATUS(fm_fdiff(F2, F1, size640, wide, 4000, 9, &b[0], &b[1], &b[2]),
               FM_OK);
  CHECK(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]);
  CHECK(a[0] > 0.1);
  fmi_transpose3(F1, T1);
  fmi_transpose3(F2, T2);
  CHECK_STATUS(fm_fdiff(T1, T2, wide, size640, 4000, 9, &c, NULL, NULL),
               FM_OK);
  CHECK_NEAR(c / a[0], 1, 0.1);
}

/* A larger rotation of camera 2 moves its F farther away. */
static void grows_with_perturbation(void)
{
  const double steps[4] = {0.01, 0.1, 0.5, 2};
  double F[9], G[9], last = 0;
  int k;
  panned_pair(-8, F);
  for (k = 0; k < 4; k++) {
    double mean;
    panned_pair(-8 + steps[k], G);
    CHECK_STATUS(fm_fdiff(F, G, size640, size640, 5000, 2, &mean, NULL,
                          NULL), FM_OK);
    CHECK(mean > last);
    last = mean;
  }
  CHECK(last > 1);
}

/* Sample k depends on (seed, k) alone: summing the samples in reverse
 * order, or taking a prefix of a longer run, gives the same measure. */
static void independent_of_draw_order(void)
{
  double F1[9], F2[9], mean, sum = 0, d[4];
  long long k, n = 3000;
  panned_pair(-8, F1);
  panned_pair(-6, F2);
  CHECK_STATUS(fm_fdiff(F1, F2, size640, size640, n, 5, &mean, NULL, NULL),
               FM_OK);
  for (k = n - 1; k >= 0; k--) {
    CHECK_STATUS(fmi_fdiff_sample(F1, F2, size640, size640, 5, k, d), FM_OK);
    sum += d[0] + d[1] + d[2] + d[3];
  }
  CHECK_NEAR(sum / (4.0 * (double)n), mean, 1e-12 * mean);
  CHECK_STATUS(fmi_fdiff_sample(F2, F1, size640, size640, 5, n - 1, d),
               FM_OK);
  CHECK(d[0] + d[1] + d[2] + d[3] > 0);
}

/* Different seeds draw different points; the measure agrees within its
 * sampling error. */
static void seeds_agree(void)
{
  double F1[9], F2[9], a, b, spread;
  panned_pair(-8, F1);
  panned_pair(-7.5, F2);
  CHECK_STATUS(fm_fdiff(F1, F2, size640, size640, 20000, 1, &a, &spread,
                        NULL), FM_OK);
  CHECK_STATUS(fm_fdiff(F1, F2, size640, size640, 20000, 2, &b, NULL, NULL),
               FM_OK);
  CHECK(a != b);
  CHECK_NEAR(a, b, 5 * spread / sqrt(20000.0));
}

/* The lines of F cross image 2 for one point of image 1 in 2000 (rows
 * y1 > 479.76 only): rare, but above the documented one in 10^4, so the
 * measure is defined, for any number of samples. Below one in 10^4 (one
 * in 1.6 10^5 here) it is not. */
static void thin_overlap(void)
{
  double F1[9], F2[9], mean;
  shifted_rows(-479.76, F1);
  shifted_rows(-479.5, F2);
  CHECK_STATUS(fm_fdiff(F1, F2, size640, size640, 1, 0, &mean, NULL, NULL),
               FM_OK);
  CHECK_STATUS(fm_fdiff(F1, F2, size640, size640, 2000, 0, &mean, NULL,
                        NULL), FM_OK);
  CHECK_NEAR(mean, 0.26, 1e-9);
  shifted_rows(-479.997, F1);
  CHECK_STATUS(fm_fdiff(F1, F2, size640, size640, 20, 0, &mean, NULL, NULL),
               FM_EDEGENERATE);
}

/* The measure is in pixels: scaling both images and the matrices' pixel
 * coordinates by s scales the mean, the spread and the largest distance by
 * s, also where the squares of the distances would overflow. */
static void scales_with_the_images(void)
{
  /* Affine matrices, so that no entry of the scaled ones underflows. */
  const double F1[9] = {0, 0, 0.001, 0, 0, 1, -0.002, -1, 3};
  const double F2[9] = {0, 0, -0.003, 0, 0, 1, 0.001, -0.98, -4};
  double G1[9], G2[9], a[3], b[3];
  const double s = 1e200, big[2] = {640 * s, 480 * s};
  int i;
  /* Pixels x = s x': G = S^-1 F S^-1 with S = diag(s, s, 1). */
  for (i = 0; i < 9; i++) {
    double f = (i / 3 < 2 ? 1 / s : 1) * (i % 3 < 2 ? 1 / s : 1);
    G1[i] = F1[i] * f;
    G2[i] = F2[i] * f;
  }
  CHECK_STATUS(fm_fdiff(F1, F2, size640, size640, 2000, 4, &a[0], &a[1],
                        &a[2]), FM_OK);
  CHECK_STATUS(fm_fdiff(G1, G2, big, big, 2000, 4, &b[0], &b[1], &b[2]),
               FM_OK);
  for (i = 0; i < 3; i++) {
    CHECK(a[i] > 0 && isfinite(b[i]));
    CHECK_NEAR(b[i] / s, a[i], 1e-6 * a[i]);
  }
}

static void bad_input(void)
{
  double F[9], Z[9] = {0}, N[9], mean = -1;
  const double zero[2] = {0, 480}, inf[2] = {INFINITY, 480};
  /* Every line F x1 is y = -1000: it never crosses image 2. */
  const double away[9] = {0, 0, 0, 0, 0, 1, 0, 0, 1000};
  panned_pair(-8, F);
  memcpy(N, F, sizeof N);
  N[4] = NAN;
  CHECK_STATUS(fm_fdiff(NULL, F, size640, size640, 10, 0, &mean, NULL, NULL),
               FM_EINVAL);
  CHECK_STATUS(fm_fdiff(F, N, size640, size640, 10, 0, &mean, NULL, NULL),
               FM_EINVAL);
  CHECK_STATUS(fm_fdiff(F, Z, size640, size640, 10, 0, &mean, NULL, NULL),
               FM_EDEGENERATE);
  CHECK_STATUS(fm_fdiff(F, F, zero, size640, 10, 0, &mean, NULL, NULL),
               FM_EINVAL);
  CHECK_STATUS(fm_fdiff(F, F, size640, inf, 10, 0, &mean, NULL, NULL),
               FM_EINVAL);
  CHECK_STATUS(fm_fdiff(F, F, size640, NULL, 10, 0, &mean, NULL, NULL),
               FM_EINVAL);
  CHECK_STATUS(fm_fdiff(F, F, size640, size640, 0, 0, &mean, NULL, NULL),
               FM_EINVAL);
  CHECK_STATUS(fm_fdiff(F, F, size640, size640, 10, -1, &mean, NULL, NULL),
               FM_EINVAL);
  CHECK_STATUS(fm_fdiff(F, away, size640, size640, 10, 0, &mean, NULL,
                        NULL), FM_EDEGENERATE);
  {
    /* Distances beyond the largest double. */
    const double largest[2] = {1.7e308, 1.7e308};
    const double C[9] = {1e-7, 1e-6, 1e-3, 5e-6, 1e-6, -2e-2, -3e-3, 2e-2, 1};
    double G[9];
    shifted_rows(0, G);
    CHECK_STATUS(fm_fdiff(C, G, largest, largest, 2000, 0, &mean, NULL,
                          NULL), FM_EINVAL);
  }
  CHECK(mean == -1); /* nothing written on failure */
  CHECK_STATUS(fmi_fdiff_sample(F, F, size640, size640, 0, -1, N),
               FM_EINVAL);
}

int main(void)
{
  known_value();
  zero_for_same_geometry();
  symmetric();
  grows_with_perturbation();
  independent_of_draw_order();
  seeds_agree();
  thin_overlap();
  scales_with_the_images();
  bad_input();
  return test_finish("test_fdiff");
}
