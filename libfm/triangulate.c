/* Triangulation of matches seen by two cameras, Appendix A.3 of the
 * review: the linear method (A.3.1), its reweighted iteration (A.3.2), the
 * reprojection error minimised by Levenberg-Marquardt (A.3.3), and
 * Hartley-Sturm's optimal method, which corrects the match to the nearest
 * pair on the epipolar variety (the degree-6 polynomial of correction.c)
 * and intersects the then coplanar rays exactly. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cminpack.h>
#include <lapacke.h>

#include "internal.h"

/* Below this share of the largest singular value, the second smallest of
 * the 4 x 4 system leaves a line of solutions: the rays coincide. */
#define FMI_RAY_TOLERANCE 1e-10
/* |X4| below this share of ||X||: a point at infinity of the frame. */
#define FMI_INFINITY_TOLERANCE 1e-12
/* Reweighting rounds of A.3.2 (Hartley and Sturm found a few enough) and
 * the relative change of the weights at which they stop. */
#define FMI_ITERATIVE_ROUNDS 10
#define FMI_ITERATIVE_TOLERANCE 1e-12
/* Levenberg-Marquardt of A.3.3: tolerance and most evaluations. */
#define FMI_LM_TOLERANCE 1e-12
#define FMI_LM_EVALUATIONS 200

static const char *const method_names[] = {"linear", "iterative", "nonlinear",
                                           "optimal"};

const char *fm_triangulation_name(fm_triangulation method)
{
  return (int)method >= 0 && (int)method < 4 ? method_names[method] : "";
}

fm_status fm_triangulation_from_name(const char *name,
                                     fm_triangulation *method)
{
  int k;
  if (!name || !method)
    return FM_EINVAL;
  for (k = 0; k < 4; k++)
    if (strcmp(name, method_names[k]) == 0) {
      *method = (fm_triangulation)k;
      return FM_OK;
    }
  return FM_EINVAL;
}

/* Row r of P times X. */
static double row_dot(const double P[12], int r, const double X[4])
{
  return P[4 * r] * X[0] + P[4 * r + 1] * X[1] + P[4 * r + 2] * X[2] +
         P[4 * r + 3] * X[3];
}

/* A.3.1: s x = P X gives x p3^T X - p1^T X = 0 and y p3^T X - p2^T X = 0
 * per camera; each camera's pair divided by its weight w (1 for the plain
 * method). X is the right singular vector of the smallest singular value;
 * returns 0 when the second smallest vanishes too (coinciding rays). */
static int linear_point(const double P1[12], const double P2[12],
                        const double x1[2], const double x2[2], double w1,
                        double w2, double X[4])
{
  const double *P[2] = {P1, P2}, *x[2] = {x1, x2}, w[2] = {w1, w2};
  double A[16], s[4], Vt[16], work[64];
  int c, a, j;
  for (c = 0; c < 2; c++)
    for (a = 0; a < 2; a++)
      for (j = 0; j < 4; j++) /* column-major 4 x 4, row 2 c + a */
        A[4 * j + 2 * c + a] =
            (x[c][a] * P[c][8 + j] - P[c][4 * a + j]) / w[c];
  if (LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'N', 'A', 4, 4, A, 4, s, NULL, 1,
                          Vt, 4, work, 64) != 0)
    return -1;
  for (j = 0; j < 4; j++)
    X[j] = Vt[4 * j + 3];
  return s[2] > FMI_RAY_TOLERANCE * s[0];
}

/* A.3.2: the equations of camera i reweighted by 1 / (p3^T X) of the last
 * estimate, so that their residuals become image distances, until the
 * weights settle. */
static int iterative_point(const double P1[12], const double P2[12],
                           const double x1[2], const double x2[2],
                           double X[4])
{
  double w1 = 1, w2 = 1;
  int round, determined = linear_point(P1, P2, x1, x2, 1, 1, X);
  for (round = 0; round < FMI_ITERATIVE_ROUNDS && determined > 0; round++) {
    double v1 = row_dot(P1, 2, X), v2 = row_dot(P2, 2, X), Y[4];
    if (v1 == 0 || v2 == 0)
      break;
    /* Weights are defined up to a common scale (X is). */
    v2 /= fabs(v1);
    v1 = v1 > 0 ? 1 : -1;
    if (fabs(v1 - w1) <= FMI_ITERATIVE_TOLERANCE * fabs(w1) &&
        fabs(v2 - w2) <= FMI_ITERATIVE_TOLERANCE * fabs(w2))
      break;
    w1 = v1;
    w2 = v2;
    determined = linear_point(P1, P2, x1, x2, w1, w2, Y);
    if (determined >= 0)
      memcpy(X, Y, sizeof Y);
  }
  return determined;
}

/* ---- A.3.3: Levenberg-Marquardt on the reprojection error --------------- */

typedef struct lm_point {
  const double *P[2], *x[2];
  double X[4]; /* the point; coordinate `fixed` stays at its start */
  int fixed;
} lm_point;

/* X from the three free parameters. */
static void lm_unpack(lm_point *c, const double *p)
{
  int j, k = 0;
  for (j = 0; j < 4; j++)
    if (j != c->fixed)
      c->X[j] = p[k++];
}

/* Residuals u_c - x_c, v_c - y_c of both cameras (u = p1.X / p3.X) and
 * their derivatives d u / d X_j = (p1_j p3.X - p3_j p1.X) / (p3.X)^2. */
static int lm_callback(void *user, int m, int n, const double *p,
                       double *fvec, double *fjac, int ldfjac, int iflag)
{
  lm_point *c = user;
  int cam, a, j, k;
  (void)m;
  (void)n;
  if (iflag == 0)
    return 0;
  lm_unpack(c, p);
  for (cam = 0; cam < 2; cam++) {
    const double *P = c->P[cam];
    double w = row_dot(P, 2, c->X);
    if (w == 0)
      return -1;
    for (a = 0; a < 2; a++) {
      double u = row_dot(P, a, c->X);
      int r = 2 * cam + a;
      if (iflag == 1) {
        fvec[r] = u / w - c->x[cam][a];
        continue;
      }
      for (j = 0, k = 0; j < 4; j++)
        if (j != c->fixed)
          fjac[r + ldfjac * k++] =
              (P[4 * a + j] * w - P[8 + j] * u) / (w * w);
    }
  }
  return 0;
}

/* X (unit, from the linear method) replaced by the minimiser of the
 * reprojection error when it is lower. */
static void nonlinear_point(const double P1[12], const double P2[12],
                            const double x1[2], const double x2[2],
                            double X[4])
{
  lm_point c;
  double p[3], fvec[4], fjac[12], diag[3], qtf[3], wa1[3], wa2[3], wa3[3];
  double wa4[4], start[4], before, after;
  int ipvt[3], nfev, njev, j, k;
  c.P[0] = P1;
  c.P[1] = P2;
  c.x[0] = x1;
  c.x[1] = x2;
  memcpy(c.X, X, sizeof c.X);
  memcpy(start, X, sizeof start);
  /* The largest coordinate of the unit start is at least 1/2: fixing it
   * keeps the parameterisation well scaled, at infinity too. */
  c.fixed = 0;
  for (j = 1; j < 4; j++)
    if (fabs(X[j]) > fabs(X[c.fixed]))
      c.fixed = j;
  for (j = 0, k = 0; j < 4; j++)
    if (j != c.fixed)
      p[k++] = X[j];
  if (lm_callback(&c, 4, 3, p, fvec, NULL, 4, 1) != 0)
    return;
  before = fvec[0] * fvec[0] + fvec[1] * fvec[1] + fvec[2] * fvec[2] +
           fvec[3] * fvec[3];
  lmder(lm_callback, &c, 4, 3, p, fvec, fjac, 4, FMI_LM_TOLERANCE,
        FMI_LM_TOLERANCE, 0, FMI_LM_EVALUATIONS, diag, 1, 100, 0, &nfev,
        &njev, ipvt, qtf, wa1, wa2, wa3, wa4);
  if (lm_callback(&c, 4, 3, p, fvec, NULL, 4, 1) != 0)
    return;
  after = fvec[0] * fvec[0] + fvec[1] * fvec[1] + fvec[2] * fvec[2] +
          fvec[3] * fvec[3];
  /* Never end above the start (lmder returns its best iterate, but a
   * stop on a failed evaluation may leave another). */
  memcpy(X, after <= before ? c.X : start, 4 * sizeof *X);
}

/* Hartley-Sturm: the match corrected to the nearest pair (y1, y2) with
 * y2^T F y1 = 0 (isotropic unit noise: the reprojection error of eq. 22),
 * then the linear method on it, exact for such a pair. */
static int optimal_point(const double P1[12], const double P2[12],
                         const double F[9], const double x1[2],
                         const double x2[2], double X[4])
{
  const double identity[3] = {1, 0, 1};
  double x[4] = {x1[0], x1[1], x2[0], x2[1]}, y[4];
  fmi_optimal_correction(F, x, identity, identity, y);
  return linear_point(P1, P2, &y[0], &y[2], 1, 1, X);
}

/* ---- errors and flags --------------------------------------------------- */

static double image_distance(const double P[12], const double X[4],
                             const double x[2])
{
  double w = row_dot(P, 2, X);
  if (w == 0)
    return HUGE_VAL;
  return hypot(row_dot(P, 0, X) / w - x[0], row_dot(P, 1, X) / w - x[1]);
}

static unsigned char point_flags(const double P1[12], const double P2[12],
                                 const double X[4])
{
  double norm = sqrt(X[0] * X[0] + X[1] * X[1] + X[2] * X[2] + X[3] * X[3]);
  unsigned char flags = 0;
  if (fabs(X[3]) <= FMI_INFINITY_TOLERANCE * norm)
    flags |= FM_POINT_AT_INFINITY;
  /* w1 w2 keeps its sign under X -> -X and any change of frame X -> H X,
   * P -> P H^-1: for oriented cameras it is the product of the depths. */
  if (row_dot(P1, 2, X) * row_dot(P2, 2, X) < 0)
    flags |= FM_POINT_BEHIND;
  return flags;
}

/* Finite cameras of rank 3 with distinct centres (those that have an F);
 * F gets it. */
static fm_status check_cameras(const double P1[12], const double P2[12],
                               double F[9])
{
  if (!fmi_all_finite(12, P1) || !fmi_all_finite(12, P2))
    return FM_ENONFINITE;
  return fm_from_projections(P1, P2, F) == FM_OK ? FM_OK : FM_EDEGENERATE;
}

fm_status fm_reprojection_errors(const double P1[12], const double P2[12],
                                 size_t n, const double *X, const double *x1,
                                 const double *x2, double *errors,
                                 unsigned char *flags)
{
  size_t i;
  double F[9];
  fm_status status;
  if (!P1 || !P2 || (n > 0 && (!X || !x1 || !x2 || !errors)))
    return FM_EINVAL;
  status = check_cameras(P1, P2, F);
  if (status != FM_OK)
    return status;
  if (!fmi_all_finite(4 * n, X) || !fmi_all_finite(2 * n, x1) ||
      !fmi_all_finite(2 * n, x2))
    return FM_ENONFINITE;
  for (i = 0; i < n; i++) {
    errors[2 * i] = image_distance(P1, &X[4 * i], &x1[2 * i]);
    errors[2 * i + 1] = image_distance(P2, &X[4 * i], &x2[2 * i]);
    if (flags)
      flags[i] = point_flags(P1, P2, &X[4 * i]);
  }
  return FM_OK;
}

/* One match by the method; returns 0 when its rays coincide, -1 when
 * LAPACK failed. */
static int triangulate_one(const double P1[12], const double P2[12],
                           const double F[9], fm_triangulation method,
                           const double x1[2], const double x2[2],
                           double X[4])
{
  int determined;
  switch (method) {
  case FM_TRIANGULATE_ITERATIVE:
    return iterative_point(P1, P2, x1, x2, X);
  case FM_TRIANGULATE_NONLINEAR:
    determined = linear_point(P1, P2, x1, x2, 1, 1, X);
    if (determined > 0) {
      fmi_unit_point4(X);
      nonlinear_point(P1, P2, x1, x2, X);
    }
    return determined;
  case FM_TRIANGULATE_OPTIMAL:
    return optimal_point(P1, P2, F, x1, x2, X);
  default:
    return linear_point(P1, P2, x1, x2, 1, 1, X);
  }
}

fm_status fm_triangulate(const double P1[12], const double P2[12],
                         fm_triangulation method, size_t n, const double *x1,
                         const double *x2, double *X, double *errors,
                         unsigned char *flags)
{
  double F[9];
  size_t i;
  fm_status status;
  if (!P1 || !P2 || (n > 0 && (!x1 || !x2 || !X)) ||
      !*fm_triangulation_name(method))
    return FM_EINVAL;
  status = check_cameras(P1, P2, F);
  if (status != FM_OK)
    return status;
  if (!fmi_all_finite(2 * n, x1) || !fmi_all_finite(2 * n, x2))
    return FM_ENONFINITE;
  for (i = 0; i < n; i++) {
    double *Xi = &X[4 * i];
    int determined = triangulate_one(P1, P2, F, method, &x1[2 * i],
                                     &x2[2 * i], Xi);
    if (determined < 0)
      return FM_ENUMERIC;
    if (!fmi_unit_point4(Xi))
      return FM_ENUMERIC;
    if (errors) {
      errors[2 * i] = image_distance(P1, Xi, &x1[2 * i]);
      errors[2 * i + 1] = image_distance(P2, Xi, &x2[2 * i]);
    }
    if (flags)
      flags[i] = (unsigned char)(point_flags(P1, P2, Xi) |
                                 (determined ? 0 : FM_POINT_UNDETERMINED));
  }
  return FM_OK;
}
