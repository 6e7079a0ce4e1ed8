/* Epipolar geometry of a known F (Sect. 2), F from cameras (eqs. (1), (6),
 * (7)) and the closest singular matrix (Appendix B). */
#include "test.h"
#include "scenes.h"
#include "internal.h"

static double det3(const double A[9]) { return fmi_det3(A); }

/* A rotation from three angles (radians). */
static void rotation(double a, double b, double c, double R[9])
{
  const double Rx[9] = {1, 0, 0, 0, cos(a), -sin(a), 0, sin(a), cos(a)};
  const double Ry[9] = {cos(b), 0, sin(b), 0, 1, 0, -sin(b), 0, cos(b)};
  const double Rz[9] = {cos(c), -sin(c), 0, sin(c), cos(c), 0, 0, 0, 1};
  fmi_mul3(Rx, Ry, R);
  fmi_mul3(R, Rz, R);
}

/* P = K [R | t]. */
static void camera(const double K[9], const double R[9], const double t[3],
                   double P[12])
{
  double KR[9], Kt[3];
  int i;
  fmi_mul3(K, R, KR);
  fmi_mul3v(K, t, Kt);
  for (i = 0; i < 3; i++) {
    P[4 * i] = KR[3 * i];
    P[4 * i + 1] = KR[3 * i + 1];
    P[4 * i + 2] = KR[3 * i + 2];
    P[4 * i + 3] = Kt[i];
  }
}

/* Eq. (1) (intrinsics and motion) and eq. (6) (projection matrices) give the
 * same F for perspective cameras. */
static void motion_matches_projections(void)
{
  const double K1[9] = {700, 0.5, 310, 0, 690, 250, 0, 0, 1};
  const double K2[9] = {820, 0, 330, 0, 800, 230, 0, 0, 1};
  const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, zero[3] = {0, 0, 0};
  const double t[3] = {0.7, -0.2, 0.3};
  double R[9], P1[12], P2[12], Fm[9], Fp[9];
  rotation(0.1, -0.2, 0.05, R);
  camera(K1, I, zero, P1);
  camera(K2, R, t, P2); /* X2 = R X1 + t */
  CHECK_STATUS(fm_from_motion(K1, K2, R, t, Fm), FM_OK);
  CHECK_STATUS(fm_from_projections(P1, P2, Fp), FM_OK);
  CHECK(F_distance(Fm, Fp) < 1e-12);
  /* A scene point satisfies x2^T F x1 = 0. */
  {
    const double X[4] = {0.3, -0.4, 5, 1};
    double x1[2], x2[2], p[3];
    int i, j;
    for (i = 0; i < 3; i++)
      for (j = 0, p[i] = 0; j < 4; j++)
        p[i] += P1[4 * i + j] * X[j];
    x1[0] = p[0] / p[2];
    x1[1] = p[1] / p[2];
    for (i = 0; i < 3; i++)
      for (j = 0, p[i] = 0; j < 4; j++)
        p[i] += P2[4 * i + j] * X[j];
    x2[0] = p[0] / p[2];
    x2[1] = p[1] / p[2];
    CHECK_NEAR(fmi_algebraic(Fp, x1, x2), 0, 1e-14);
  }
  CHECK_STATUS(fm_from_motion(K1, K2, R, zero, Fm), FM_EDEGENERATE);
  CHECK_STATUS(fm_from_projections(P1, P1, Fp), FM_EDEGENERATE);
}

/* Affine cameras (last row (0, 0, 0, 1)): eq. (6) still applies and gives
 * F = [[0, 0, a], [0, 0, b], [c, d, e]] (Sect. 5.3). */
static void affine_cameras(void)
{
  const double P1[12] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1};
  const double P2[12] = {0.9, 0.1, 0.4, 3, -0.1, 0.95, 0.2, -2, 0, 0, 0, 1};
  double F[9];
  CHECK_STATUS(fm_from_projections(P1, P2, F), FM_OK);
  CHECK_NEAR(F[0], 0, 1e-15);
  CHECK_NEAR(F[1], 0, 1e-15);
  CHECK_NEAR(F[3], 0, 1e-15);
  CHECK_NEAR(F[4], 0, 1e-15);
  CHECK(fabs(F[2]) + fabs(F[5]) > 0.1);
}

static void epipoles_and_lines(void)
{
  scene s;
  double e1[3], e2[3], r1[3], r2[3], lines[3 * 10], l_norm;
  size_t i;
  CHECK(make_scene(&s, SCENE_FORWARD, 10, 0, 0, 3));
  CHECK_STATUS(fm_epipoles(s.F, e1, e2), FM_OK);
  fmi_mul3v(s.F, e1, r1);
  {
    double Ft[9];
    fmi_transpose3(s.F, Ft);
    fmi_mul3v(Ft, e2, r2);
  }
  for (i = 0; i < 3; i++) {
    CHECK_NEAR(r1[i], 0, 1e-15);
    CHECK_NEAR(r2[i], 0, 1e-15);
  }
  CHECK(e1[2] >= 0 && e2[2] >= 0);
  CHECK_NEAR(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2], 1, 1e-15);
  /* Forward motion: the epipole is inside image 1, at K C2. */
  CHECK_NEAR(e1[0] / e1[2], 800 * 0.15 / 1.0 + 320, 1e-9);
  CHECK_NEAR(e1[1] / e1[2], 800 * -0.1 / 1.0 + 240, 1e-9);

  /* Lines of image-1 points in image 2 pass through x2 and e2, unit normal. */
  CHECK_STATUS(fm_epipolar_lines(s.F, FM_IMAGE_1, 10, s.x1, lines), FM_OK);
  for (i = 0; i < 10; i++) {
    const double *l = &lines[3 * i];
    l_norm = hypot(l[0], l[1]);
    CHECK_NEAR(l_norm, 1, 1e-15);
    CHECK_NEAR(fm_point_line_distance(l, &s.x2[2 * i]), 0, 1e-9);
    CHECK_NEAR(l[0] * e2[0] + l[1] * e2[1] + l[2] * e2[2], 0, 1e-12);
  }
  CHECK_STATUS(fm_epipolar_lines(s.F, FM_IMAGE_2, 10, s.x2, lines), FM_OK);
  for (i = 0; i < 10; i++)
    CHECK_NEAR(fm_point_line_distance(&lines[3 * i], &s.x1[2 * i]), 0, 1e-9);
  CHECK_STATUS(fm_epipolar_lines(s.F, (fm_image)3, 10, s.x2, lines),
               FM_EINVAL);
  {
    const double rank1[9] = {1, 2, 3, 2, 4, 6, 3, 6, 9};
    CHECK_STATUS(fm_epipoles(rank1, e1, e2), FM_EDEGENERATE);
  }
}

/* Signed distance of Sect. 2.1, and the match distances on a constructed
 * case: x2 moved off its epipolar line by exactly d pixels. */
static void distances(void)
{
  const double l[3] = {3, 4, -10}, p[2] = {2, 6};
  scene s;
  double line[3], x2[2], d_sym, d_samp, d_alg;
  CHECK_NEAR(fm_point_line_distance(l, p), (6 + 24 - 10) / 5.0, 1e-15);
  {
    const double q[2] = {0, 0};
    CHECK_NEAR(fm_point_line_distance(l, q), -2, 1e-15);
  }
  CHECK(make_scene(&s, SCENE_GENERAL, 3, 0, 0, 8));
  fm_epipolar_lines(s.F, FM_IMAGE_1, 1, s.x1, line);
  x2[0] = s.x2[0] + 2.5 * line[0];
  x2[1] = s.x2[1] + 2.5 * line[1];
  CHECK_NEAR(fm_point_line_distance(line, x2), 2.5, 1e-9);
  CHECK_STATUS(fm_distances(s.F, FM_DISTANCE_SYMMETRIC, 1, s.x1, x2, &d_sym),
               FM_OK);
  CHECK_STATUS(fm_distances(s.F, FM_DISTANCE_SAMPSON, 1, s.x1, x2, &d_samp),
               FM_OK);
  CHECK_STATUS(fm_distances(s.F, FM_DISTANCE_ALGEBRAIC, 1, s.x1, x2, &d_alg),
               FM_OK);
  /* d2 = 2.5; d1 = r / |F^T x2|, and the definitions tie them together:
   * sym^2 = (d1^2 + d2^2) / 2, 1 / samp^2 = 1 / d1^2 + 1 / d2^2. */
  {
    double d1 = sqrt(2 * d_sym * d_sym - 2.5 * 2.5);
    CHECK_NEAR(1 / (d_samp * d_samp), 1 / (d1 * d1) + 1 / (2.5 * 2.5), 1e-9);
    CHECK(d_samp < 2.5 && d_samp < d_sym);
    CHECK(fabs(d_alg) > 0);
  }
  {
    const double zero[9] = {0};
    CHECK_STATUS(fm_distances(zero, FM_DISTANCE_SAMPSON, 1, s.x1, x2, &d_sym),
                 FM_EDEGENERATE);
    CHECK_STATUS(fm_distances(s.F, (fm_distance)7, 1, s.x1, x2, &d_sym),
                 FM_EINVAL);
  }
}

static void closest_singular(void)
{
  const double A[9] = {2, -1, 0.5, 0.3, 1.7, -2, 1, 0.2, 0.9};
  double B[9], C[9], U[9], s[3], Vt[9], t[3], V2[9];
  int i;
  CHECK_STATUS(fm_closest_singular(A, B), FM_OK);
  CHECK_NEAR(det3(B), 0, 1e-14);
  fmi_svd3(A, U, s, Vt);
  fmi_svd3(B, V2, t, Vt);
  CHECK_NEAR(t[0], s[0], 1e-13);
  CHECK_NEAR(t[1], s[1], 1e-13);
  CHECK_NEAR(t[2], 0, 1e-14);
  {
    /* The Frobenius distance equals the dropped singular value. */
    double d = 0;
    for (i = 0; i < 9; i++)
      d += (A[i] - B[i]) * (A[i] - B[i]);
    CHECK_NEAR(sqrt(d), s[2], 1e-13);
  }
  /* Idempotent on a singular matrix, and in place. */
  memcpy(C, B, sizeof C);
  CHECK_STATUS(fm_closest_singular(C, C), FM_OK);
  for (i = 0; i < 9; i++)
    CHECK_NEAR(C[i], B[i], 1e-14);
  {
    double bad[9] = {1, 0, 0, 0, 1, 0, 0, 0, NAN};
    CHECK_STATUS(fm_closest_singular(bad, C), FM_EINVAL);
  }
}

static void normalize_rule(void)
{
  const double F[9] = {1, -4, 0, 0, 2, 0, 0, 0, 0};
  const double tie[9] = {-3, 0, 0, 3, 0, 0, 0, 0, 1};
  double G[9], zero[9] = {0};
  CHECK_STATUS(fm_normalize_F(F, G), FM_OK);
  CHECK_NEAR(G[1], 4 / sqrt(21.0), 1e-15); /* largest entry positive */
  CHECK_NEAR(G[0], -1 / sqrt(21.0), 1e-15);
  CHECK_STATUS(fm_normalize_F(tie, G), FM_OK);
  CHECK(G[0] > 0); /* first of the tied entries in row-major order */
  CHECK_STATUS(fm_normalize_F(zero, G), FM_EDEGENERATE);
}

int main(void)
{
  motion_matches_projections();
  affine_cameras();
  epipoles_and_lines();
  distances();
  closest_singular();
  normalize_rule();
  return test_finish("test_geometry");
}
