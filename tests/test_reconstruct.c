/* Projective reconstruction, Appendix A: cameras from F, the five-point
 * basis, the four triangulation methods, and the flags of points at
 * infinity, behind a camera and on the baseline. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include <lapacke.h>

#include "internal.h"
#include "scenes.h"
#include "test.h"

#define N 200

/* A scene of the generator: matches, true points (n x 3), cameras, F. */
typedef struct world {
  size_t n;
  double x1[2 * N], x2[2 * N], clean1[2 * N], clean2[2 * N], points[3 * N];
  double P1[12], P2[12], F[9];
} world;

static int make_world(world *w, size_t n, double sigma, long long seed)
{
  fm_synth *g = fm_synth_new();
  int ok;
  fm_synth_set_int(g, "n", (long long)n);
  fm_synth_set_int(g, "seed", seed);
  ok = fm_synth_generate(g, w->clean1, w->clean2, NULL, w->points, w->F) ==
       FM_OK;
  fm_synth_set_double(g, "sigma", sigma);
  ok = ok && fm_synth_generate(g, w->x1, w->x2, NULL, NULL, NULL) == FM_OK &&
       fm_synth_cameras(g, w->P1, w->P2, NULL) == FM_OK;
  w->n = n;
  fm_synth_free(g);
  return ok;
}

static void project(const double P[12], const double X[4], double x[2])
{
  double p[3];
  int i;
  for (i = 0; i < 3; i++)
    p[i] = P[4 * i] * X[0] + P[4 * i + 1] * X[1] + P[4 * i + 2] * X[2] +
           P[4 * i + 3] * X[3];
  x[0] = p[0] / p[2];
  x[1] = p[1] / p[2];
}

static void test_cameras(void)
{
  world w;
  double P1[12], P2[12], G[9], v[3] = {0.3, -0.2, 0.5}, bad[9];
  CHECK(make_world(&w, 20, 0, 1));
  CHECK_STATUS(fm_cameras_canonical(w.F, P1, P2), FM_OK);
  CHECK_STATUS(fm_from_projections(P1, P2, G), FM_OK);
  CHECK(F_distance(G, w.F) < 1e-12);
  CHECK_NEAR(P1[0] * P1[5] * P1[10], 1, 0);
  CHECK_STATUS(fm_cameras_from_F(w.F, v, 2.5, P1, P2), FM_OK);
  CHECK_STATUS(fm_from_projections(P1, P2, G), FM_OK);
  CHECK(F_distance(G, w.F) < 1e-12);
  /* Bad input. */
  CHECK_STATUS(fm_cameras_from_F(w.F, v, 0, P1, P2), FM_EINVAL);
  CHECK_STATUS(fm_cameras_canonical(NULL, P1, P2), FM_EINVAL);
  CHECK_STATUS(fm_cameras_canonical(w.F, NULL, P2), FM_EINVAL);
  memcpy(bad, w.F, sizeof bad);
  bad[4] = NAN;
  CHECK_STATUS(fm_cameras_canonical(bad, P1, P2), FM_EINVAL);
  memset(bad, 0, sizeof bad);
  bad[0] = 1; /* rank 1: no epipole */
  CHECK_STATUS(fm_cameras_canonical(bad, P1, P2), FM_EDEGENERATE);
}

/* Noise-free matches triangulate onto the true points by every method. */
static void test_exact(void)
{
  world w;
  double X[4 * N], err[2 * N];
  unsigned char flags[N];
  int m;
  CHECK(make_world(&w, 50, 0, 2));
  for (m = 0; m < 4; m++) {
    double worst = 0, worst_err = 0;
    size_t i;
    CHECK_STATUS(fm_triangulate(w.P1, w.P2, (fm_triangulation)m, w.n,
                                w.clean1, w.clean2, X, err, flags), FM_OK);
    for (i = 0; i < w.n; i++) {
      int k;
      for (k = 0; k < 3; k++)
        worst = fmax(worst, fabs(X[4 * i + k] / X[4 * i + 3] -
                                 w.points[3 * i + k]));
      worst_err = fmax(worst_err, fmax(err[2 * i], err[2 * i + 1]));
      CHECK(flags[i] == 0);
    }
    CHECK(worst < 1e-9);
    CHECK(worst_err < 1e-8);
  }
}

/* The 4 x 4 H (row-major) with H X_i ~ (Y_i, 1), by the DLT: per point
 * (H X)_k - Y_k (H X)_3 = 0 for k = 0..2, the null vector by SVD. */
static int fit_homography(size_t n, const double *X, const double *Y,
                          double H[16])
{
  static double A[3 * N * 16];
  double s[16], Vt[256], superb[15];
  size_t i, rows = 3 * n;
  int k, j;
  memset(A, 0, sizeof A);
  for (i = 0; i < n; i++)
    for (k = 0; k < 3; k++)
      for (j = 0; j < 4; j++) { /* column-major, rows x 16 */
        A[(4 * k + j) * rows + 3 * i + k] = X[4 * i + j];
        A[(12 + j) * rows + 3 * i + k] = -Y[3 * i + k] * X[4 * i + j];
      }
  if (LAPACKE_dgesvd(LAPACK_COL_MAJOR, 'N', 'A', (int)rows, 16, A,
                     (int)rows, s, NULL, 1, Vt, 16, superb) != 0)
    return 0;
  for (k = 0; k < 16; k++)
    H[k] = Vt[16 * k + 15];
  return 1;
}

/* Reprojection of the fitted points through the true cameras against the
 * noise-free matches (pixels, RMS), and their mean 3D error. */
static void homography_residual(const world *w, const double *X,
                                const double H[16], double *rms,
                                double *mean3d)
{
  double sum = 0, sum3 = 0;
  size_t i;
  for (i = 0; i < w->n; i++) {
    double Y[4], y1[2], y2[2];
    int a, b;
    for (a = 0; a < 4; a++) {
      Y[a] = 0;
      for (b = 0; b < 4; b++)
        Y[a] += H[4 * a + b] * X[4 * i + b];
    }
    project(w->P1, Y, y1);
    project(w->P2, Y, y2);
    sum += pow(y1[0] - w->clean1[2 * i], 2) + pow(y1[1] - w->clean1[2 * i + 1], 2) +
           pow(y2[0] - w->clean2[2 * i], 2) + pow(y2[1] - w->clean2[2 * i + 1], 2);
    sum3 += sqrt(pow(Y[0] / Y[3] - w->points[3 * i], 2) +
                 pow(Y[1] / Y[3] - w->points[3 * i + 1], 2) +
                 pow(Y[2] / Y[3] - w->points[3 * i + 2], 2));
  }
  *rms = sqrt(sum / (double)(4 * w->n));
  *mean3d = sum3 / (double)w->n;
}

/* F estimated from the matches, the canonical cameras, optimal
 * triangulation: the true scene up to one homography. */
static void test_projective_equivalence(double sigma, double max_rms,
                                        double max_3d)
{
  world w;
  fm_estimator *e = fm_estimator_new();
  fm_result *r = NULL;
  double F[9], P1[12], P2[12], H[16], rms, mean3d;
  static double X[4 * N];
  unsigned char flags[N];
  size_t i, behind = 0;
  CHECK(make_world(&w, 100, sigma, 3));
  fm_estimator_set_string(e, "method", "nonlinear");
  fm_estimator_set_string(e, "criterion", "reprojection");
  CHECK_STATUS(fm_estimate(e, w.n, w.x1, w.x2, &r), FM_OK);
  fm_result_get_F(r, F);
  CHECK_STATUS(fm_cameras_canonical(F, P1, P2), FM_OK);
  CHECK_STATUS(fm_cameras_orient(P1, P2, w.n, w.x1, w.x2), FM_OK);
  CHECK_STATUS(fm_triangulate(P1, P2, FM_TRIANGULATE_OPTIMAL, w.n, w.x1,
                              w.x2, X, NULL, flags), FM_OK);
  for (i = 0; i < w.n; i++)
    behind += (flags[i] & FM_POINT_BEHIND) != 0;
  CHECK(behind == 0);
  CHECK(fit_homography(w.n, X, w.points, H));
  homography_residual(&w, X, H, &rms, &mean3d);
  printf("sigma %.2g: residual after the homography %.3g px, 3D %.3g\n",
         sigma, rms, mean3d);
  CHECK(rms <= max_rms);
  CHECK(mean3d <= max_3d);
  fm_result_free(r);
  fm_estimator_free(e);
}

/* Mean of the RMS reprojection error over the matches, per method, at
 * noise sigma with the true cameras; and the mean 3D error. */
static void error_table(double sigma, double mean[4], double err3d[4])
{
  world w;
  static double X[4 * N], err[2 * N];
  int m;
  CHECK(make_world(&w, N, sigma, 4));
  for (m = 0; m < 4; m++) {
    double sum = 0, sum3 = 0;
    size_t i;
    CHECK_STATUS(fm_triangulate(w.P1, w.P2, (fm_triangulation)m, w.n, w.x1,
                                w.x2, X, err, NULL), FM_OK);
    for (i = 0; i < w.n; i++) {
      double *Xi = &X[4 * i];
      sum += sqrt((err[2 * i] * err[2 * i] + err[2 * i + 1] * err[2 * i + 1]) / 2);
      sum3 += sqrt(pow(Xi[0] / Xi[3] - w.points[3 * i], 2) +
                   pow(Xi[1] / Xi[3] - w.points[3 * i + 1], 2) +
                   pow(Xi[2] / Xi[3] - w.points[3 * i + 2], 2));
    }
    mean[m] = sum / (double)w.n;
    err3d[m] = sum3 / (double)w.n;
  }
}

static void test_error_order(void)
{
  const double sigmas[] = {0.5, 1, 2, 4};
  int k, m;
  printf("method     sigma  mean reprojection (px)  mean 3D error\n");
  for (k = 0; k < 4; k++) {
    double mean[4], err3d[4];
    error_table(sigmas[k], mean, err3d);
    for (m = 0; m < 4; m++)
      printf("%-10s %5.2g  %22.6f  %13.6f\n",
             fm_triangulation_name((fm_triangulation)m), sigmas[k], mean[m],
             err3d[m]);
    /* optimal <= nonlinear <= iterative <= linear, up to rounding between
     * the two that reach the same minimum. */
    CHECK(mean[FM_TRIANGULATE_OPTIMAL] <=
          mean[FM_TRIANGULATE_NONLINEAR] * (1 + 1e-9));
    CHECK(mean[FM_TRIANGULATE_NONLINEAR] <= mean[FM_TRIANGULATE_ITERATIVE]);
    CHECK(mean[FM_TRIANGULATE_ITERATIVE] <= mean[FM_TRIANGULATE_LINEAR]);
  }
}

/* A point at infinity, one behind camera 2 only, and a match at the
 * epipoles get their flags; an ordinary one none. */
static void test_flags(void)
{
  world w;
  double pts[4 * 4], x1[8], x2[8], X[16], err[8], e1[3], e2[3];
  unsigned char flags[4];
  int k;
  CHECK(make_world(&w, 10, 0, 5));
  /* A direction (at infinity) in front of both, a point 0.1 in front of
   * camera 1 far to the side, behind camera 2, and an ordinary point. */
  const double cases[3][4] = {{0.1, 0.05, 1, 0}, {5, 0, 0.1, 1},
                              {0.2, 0.1, 5, 1}};
  for (k = 0; k < 3; k++) {
    memcpy(&pts[4 * k], cases[k], sizeof cases[k]);
    project(w.P1, cases[k], &x1[2 * k]);
    project(w.P2, cases[k], &x2[2 * k]);
  }
  CHECK_STATUS(fm_epipoles(w.F, e1, e2), FM_OK);
  x1[6] = e1[0] / e1[2];
  x1[7] = e1[1] / e1[2];
  x2[6] = e2[0] / e2[2];
  x2[7] = e2[1] / e2[2];
  for (k = 0; k < 4; k++) {
    CHECK_STATUS(fm_triangulate(w.P1, w.P2, (fm_triangulation)k, 4, x1, x2,
                                X, err, flags), FM_OK);
    CHECK(flags[0] == FM_POINT_AT_INFINITY);
    CHECK(flags[1] == FM_POINT_BEHIND);
    CHECK(flags[2] == 0);
    CHECK((flags[3] & FM_POINT_UNDETERMINED) != 0);
  }
  CHECK_STATUS(fm_reprojection_errors(w.P1, w.P2, 3, pts, x1, x2, err,
                                      flags), FM_OK);
  CHECK(flags[0] == FM_POINT_AT_INFINITY && flags[1] == FM_POINT_BEHIND &&
        flags[2] == 0);
  CHECK(err[0] < 1e-9 && err[5] < 1e-9);
}

static void test_bad_input(void)
{
  world w;
  double X[8], err[4], P[12], x1[4], x2[4];
  fm_triangulation m;
  CHECK(make_world(&w, 2, 0, 6));
  memcpy(x1, w.clean1, sizeof x1);
  memcpy(x2, w.clean2, sizeof x2);
  CHECK_STATUS(fm_triangulate(NULL, w.P2, FM_TRIANGULATE_LINEAR, 2, x1, x2,
                              X, err, NULL), FM_EINVAL);
  CHECK_STATUS(fm_triangulate(w.P1, w.P2, FM_TRIANGULATE_LINEAR, 2, NULL, x2,
                              X, err, NULL), FM_EINVAL);
  CHECK_STATUS(fm_triangulate(w.P1, w.P2, (fm_triangulation)7, 2, x1, x2, X,
                              err, NULL), FM_EINVAL);
  CHECK_STATUS(fm_triangulate(w.P1, w.P2, FM_TRIANGULATE_OPTIMAL, 0, NULL,
                              NULL, NULL, NULL, NULL), FM_OK);
  x1[3] = NAN;
  CHECK_STATUS(fm_triangulate(w.P1, w.P2, FM_TRIANGULATE_OPTIMAL, 2, x1, x2,
                              X, err, NULL), FM_ENONFINITE);
  x1[3] = INFINITY;
  CHECK_STATUS(fm_triangulate(w.P1, w.P2, FM_TRIANGULATE_NONLINEAR, 2, x1,
                              x2, X, err, NULL), FM_ENONFINITE);
  memcpy(x1, w.clean1, sizeof x1);
  /* Both cameras at one centre; a camera of rank 2. */
  CHECK_STATUS(fm_triangulate(w.P1, w.P1, FM_TRIANGULATE_LINEAR, 2, x1, x2,
                              X, err, NULL), FM_EDEGENERATE);
  memcpy(P, w.P2, sizeof P);
  memset(&P[8], 0, 4 * sizeof *P);
  CHECK_STATUS(fm_triangulate(w.P1, P, FM_TRIANGULATE_ITERATIVE, 2, x1, x2,
                              X, err, NULL), FM_EDEGENERATE);
  P[8] = NAN;
  CHECK_STATUS(fm_triangulate(w.P1, P, FM_TRIANGULATE_ITERATIVE, 2, x1, x2,
                              X, err, NULL), FM_ENONFINITE);
  CHECK_STATUS(fm_triangulation_from_name("optimal", &m), FM_OK);
  CHECK(m == FM_TRIANGULATE_OPTIMAL);
  CHECK_STATUS(fm_triangulation_from_name("Optimal", &m), FM_EINVAL);
  CHECK_STATUS(fm_triangulation_from_name(NULL, &m), FM_EINVAL);
  CHECK(strcmp(fm_triangulation_name((fm_triangulation)-1), "") == 0);
}

/* Two reconstructions of one scene coincide in the frame of five of its
 * points (A.2.2); four coplanar points give no frame. */
static void test_basis(void)
{
  world w;
  double P1[12], P2[12], H[16], Hinv[16], G[16], Q1[12], Q2[12];
  static double X[4 * N], T[4 * N], A[4 * N], B[4 * N];
  double five[20], flat[20], worst = 0, x[2];
  size_t i;
  int k;
  CHECK(make_world(&w, 30, 0, 7));
  CHECK_STATUS(fm_cameras_canonical(w.F, P1, P2), FM_OK);
  CHECK_STATUS(fm_triangulate(P1, P2, FM_TRIANGULATE_LINEAR, w.n, w.clean1,
                              w.clean2, X, NULL, NULL), FM_OK);
  for (i = 0; i < w.n; i++) {
    memcpy(&T[4 * i], &w.points[3 * i], 3 * sizeof *T);
    T[4 * i + 3] = 1;
  }
  CHECK_STATUS(fm_projective_basis(X, H, Hinv), FM_OK);
  CHECK_STATUS(fm_transform_points(H, w.n, X, A), FM_OK);
  CHECK_STATUS(fm_projective_basis(T, G, NULL), FM_OK);
  CHECK_STATUS(fm_transform_points(G, w.n, T, B), FM_OK);
  /* The standard basis, then (1,1,1,1) / 2 (points up to sign: the sign
   * rule of a point at infinity follows rounding). */
  for (k = 0; k < 4; k++)
    CHECK_NEAR(fabs(A[4 * k + k]), 1, 1e-9);
  CHECK_NEAR(A[16] + A[17] + A[18] + A[19], 2, 1e-9);
  for (i = 0; i < w.n; i++) {
    double plus = 0, minus = 0;
    for (k = 0; k < 4; k++) {
      plus = fmax(plus, fabs(A[4 * i + k] - B[4 * i + k]));
      minus = fmax(minus, fabs(A[4 * i + k] + B[4 * i + k]));
    }
    worst = fmax(worst, fmin(plus, minus));
  }
  CHECK(worst < 1e-8);
  /* The cameras in the new frame still project the new points onto the
   * matches. */
  CHECK_STATUS(fm_transform_camera(P1, Hinv, Q1), FM_OK);
  CHECK_STATUS(fm_transform_camera(P2, Hinv, Q2), FM_OK);
  project(Q2, &A[4 * 10], x);
  CHECK_NEAR(x[0], w.clean2[20], 1e-7);
  CHECK_NEAR(x[1], w.clean2[21], 1e-7);
  /* Four coplanar (Z = 5) points, or NaN. */
  for (k = 0; k < 5; k++) {
    flat[4 * k] = k;
    flat[4 * k + 1] = k * k;
    flat[4 * k + 2] = k == 4 ? 7 : 5;
    flat[4 * k + 3] = 1;
  }
  CHECK_STATUS(fm_projective_basis(flat, H, Hinv), FM_EDEGENERATE);
  memcpy(five, T, sizeof five);
  five[4 * 4 + 3] = 0; /* fifth point at infinity: still a basis */
  CHECK_STATUS(fm_projective_basis(five, H, NULL), FM_OK);
  five[4 * 4] = NAN;
  CHECK_STATUS(fm_projective_basis(five, H, NULL), FM_ENONFINITE);
  CHECK_STATUS(fm_projective_basis(NULL, H, NULL), FM_EINVAL);
}

/* The sign of P2 that puts the matches in front of both cameras. */
static void test_orient(void)
{
  world w;
  double P1[12], P2[12], X[4 * 20];
  unsigned char flags[20];
  size_t i, behind = 0;
  int k;
  CHECK(make_world(&w, 20, 0.5, 8));
  CHECK_STATUS(fm_cameras_canonical(w.F, P1, P2), FM_OK);
  for (k = 0; k < 2; k++) {
    double Q[12];
    int j;
    for (j = 0; j < 12; j++)
      Q[j] = k ? -P2[j] : P2[j];
    CHECK_STATUS(fm_cameras_orient(P1, Q, w.n, w.x1, w.x2), FM_OK);
    CHECK_STATUS(fm_triangulate(P1, Q, FM_TRIANGULATE_OPTIMAL, w.n, w.x1,
                                w.x2, X, NULL, flags), FM_OK);
    for (i = 0, behind = 0; i < w.n; i++)
      behind += (flags[i] & FM_POINT_BEHIND) != 0;
    CHECK(behind == 0);
  }
  CHECK_STATUS(fm_cameras_orient(P1, P2, 0, NULL, NULL), FM_OK);
  CHECK_STATUS(fm_cameras_orient(NULL, P2, 0, NULL, NULL), FM_EINVAL);
}

/* Affine cameras (orthographic): every method recovers the true points
 * of noise-free matches, and the optimal method corrects noisy ones onto
 * the affine epipolar geometry. */
static void test_affine_cameras(void)
{
  fm_synth *g = fm_synth_new();
  static double x1[2 * 40], x2[2 * 40], pts[3 * 40], X[4 * 40], err[2 * 40];
  double P1[12], P2[12];
  unsigned char flags[40];
  int m;
  size_t i;
  fm_synth_set_string(g, "projection", "orthographic");
  fm_synth_set_int(g, "n", 40);
  CHECK_STATUS(fm_synth_generate(g, x1, x2, NULL, pts, NULL), FM_OK);
  CHECK_STATUS(fm_synth_cameras(g, P1, P2, NULL), FM_OK);
  for (m = 0; m < 4; m++) {
    double worst = 0;
    CHECK_STATUS(fm_triangulate(P1, P2, (fm_triangulation)m, 40, x1, x2, X,
                                err, flags), FM_OK);
    for (i = 0; i < 40; i++) {
      int k;
      for (k = 0; k < 3; k++)
        worst = fmax(worst, fabs(X[4 * i + k] / X[4 * i + 3] - pts[3 * i + k]));
      CHECK(flags[i] == 0);
    }
    CHECK(worst < 1e-8);
  }
  fm_synth_free(g);
}

/* Bad input to the frame and orientation functions. */
static void test_bad_frames(void)
{
  world w;
  double P1[12], P2[12], H[16], X[8], Y[8], x1[4], x2[4];
  CHECK(make_world(&w, 2, 0, 9));
  CHECK_STATUS(fm_cameras_canonical(w.F, P1, P2), FM_OK);
  memcpy(x1, w.clean1, sizeof x1);
  memcpy(x2, w.clean2, sizeof x2);
  x2[1] = NAN;
  CHECK_STATUS(fm_cameras_orient(P1, P2, 2, x1, x2), FM_ENONFINITE);
  CHECK_STATUS(fm_cameras_orient(P1, P2, 2, NULL, x2), FM_EINVAL);
  memset(H, 0, sizeof H);
  memset(X, 0, sizeof X);
  X[3] = X[4] = 1;
  CHECK_STATUS(fm_transform_points(H, 2, X, Y), FM_EDEGENERATE);
  H[0] = NAN;
  CHECK_STATUS(fm_transform_points(H, 2, X, Y), FM_ENONFINITE);
  CHECK_STATUS(fm_transform_points(NULL, 2, X, Y), FM_EINVAL);
  CHECK_STATUS(fm_transform_points(H, 0, NULL, NULL), FM_ENONFINITE);
  CHECK_STATUS(fm_transform_camera(P1, NULL, P2), FM_EINVAL);
  CHECK_STATUS(fm_reprojection_errors(P1, P2, 2, X, x1, w.clean2, NULL,
                                      NULL), FM_EINVAL);
}

/* A homogeneous point has no scale: five points scaled by 1e-200 or
 * 1e200, each differently, give the frame of the unscaled ones. */
static void test_basis_scale(void)
{
  const double X[20] = {0.3, -1.2, 2, 1, 1.5, 0.2, -0.7, 1, -0.4, 0.9,
                        1.1, 1, 2.2, 1.7, 0.1, 1, 0.5, 0.5, 3, 1};
  const double scales[5] = {1e-200, 1e200, 1, 1e-300, 1e300};
  double Y[20], H[16], G[16], Y0[4], Y1[4], dot;
  int i, k;
  CHECK_STATUS(fm_projective_basis(X, H, NULL), FM_OK);
  for (i = 0; i < 20; i++)
    Y[i] = X[i] * scales[i / 4];
  CHECK_STATUS(fm_projective_basis(Y, G, NULL), FM_OK);
  /* Both map each point to the same standard point (unit vectors, whose
   * sign rounding may decide at W = 0). */
  for (k = 0; k < 5; k++) {
    CHECK_STATUS(fm_transform_points(H, 1, &X[4 * k], Y0), FM_OK);
    CHECK_STATUS(fm_transform_points(G, 1, &X[4 * k], Y1), FM_OK);
    for (i = 0, dot = 0; i < 4; i++)
      dot += Y0[i] * Y1[i];
    CHECK_NEAR(fabs(dot), 1, 1e-12);
  }
}

/* Far matches whose polynomial overflows: the optimal method fails or
 * succeeds without LAPACK's error handler writing to standard error. */
static void test_far_optimal(void)
{
  const double F[9] = {-9.37e-08, -1.47e-06, 1.35e-03, 5.10e-06, 9.99e-07,
                       -2.27e-02, -3.39e-03, 2.13e-02, 9.995e-01};
  const double x1[2] = {1e200, 1e200}, x2[2] = {-1e200, 1e200};
  double P1[12], P2[12], X[4], errors[2];
  unsigned char flags;
  FILE *sink = tmpfile();
  int saved = dup(2);
  long written;
  CHECK(sink != NULL && saved >= 0);
  CHECK_STATUS(fm_cameras_canonical(F, P1, P2), FM_OK);
  fflush(stderr);
  dup2(fileno(sink), 2);
  fm_triangulate(P1, P2, FM_TRIANGULATE_OPTIMAL, 1, x1, x2, X, errors,
                 &flags);
  fflush(stderr);
  dup2(saved, 2);
  close(saved);
  fseek(sink, 0, SEEK_END);
  written = ftell(sink);
  fclose(sink);
  CHECK(written == 0);
}

int main(void)
{
  test_cameras();
  test_exact();
  test_projective_equivalence(0, 1e-6, 1e-7);
  test_projective_equivalence(0.5, 1.0, 0.05);
  test_error_order();
  test_flags();
  test_bad_input();
  test_basis();
  test_orient();
  test_affine_cameras();
  test_bad_frames();
  test_far_optimal();
  test_basis_scale();
  return test_finish("test_reconstruct");
}
