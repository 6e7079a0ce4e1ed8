/* A projective basis chosen in the scene, Appendix A.2.2: the homography
 * that takes five reconstructed points in general position to the standard
 * frame E_1 .. E_4, (1, 1, 1, 1). Two reconstructions of one scene, which
 * differ by a 4 x 4 homography (A.1), coincide in that frame. */
#include <math.h>
#include <string.h>

#include <lapacke.h>

#include "internal.h"

/* Below this, relative to the largest singular value of the four points'
 * matrix (columns of unit norm), four of the points count as coplanar; the
 * same share of the largest |lambda_k| puts the fifth on a plane through
 * three others. */
#define FMI_BASIS_TOLERANCE 1e-10

/* Scales the homogeneous point X (4) to unit norm with X4 >= 0 (or the
 * first non-zero coordinate positive when X4 = 0); 0 when it is zero. */
int fmi_unit_point4(double X[4])
{
  double norm = sqrt(X[0] * X[0] + X[1] * X[1] + X[2] * X[2] + X[3] * X[3]);
  static const int order[4] = {3, 0, 1, 2};
  double sign = 0, big = 0;
  int k;
  if (!(norm >= 0x1p-500) || !isfinite(norm)) {
    /* The squares overflowed or underflowed: a homogeneous point has no
     * scale, so take it by its largest entry first. */
    for (k = 0; k < 4; k++)
      big = fmax(big, fabs(X[k]));
    if (!(big > 0) || !isfinite(big))
      return 0;
    for (k = 0; k < 4; k++)
      X[k] /= big;
    norm = sqrt(X[0] * X[0] + X[1] * X[1] + X[2] * X[2] + X[3] * X[3]);
  }
  for (k = 0; k < 4 && sign == 0; k++)
    if (X[order[k]] != 0)
      sign = X[order[k]] > 0 ? 1 : -1;
  for (k = 0; k < 4; k++)
    X[k] *= sign / norm;
  return 1;
}

/* The smallest over the largest singular value of the 4 x 4 column-major
 * A; -1 when LAPACK fails. */
static double inverse_condition4(const double A[16])
{
  double a[16], s[4], work[64];
  memcpy(a, A, sizeof a);
  if (LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'N', 'N', 4, 4, a, 4, s, NULL, 1,
                          NULL, 1, work, 64) != 0)
    return -1;
  return s[0] > 0 ? s[3] / s[0] : 0;
}

/* Solves A x = B for the 4 x 4 column-major A and nrhs right-hand sides
 * (column-major, overwritten by x). */
static int solve4(const double A[16], double *B, int nrhs)
{
  double a[16];
  lapack_int ipiv[4];
  memcpy(a, A, sizeof a);
  return LAPACKE_dgesv_work(LAPACK_COL_MAJOR, 4, nrhs, a, 4, ipiv, B, 4) == 0;
}

fm_status fm_projective_basis(const double X[20], double H[16],
                              double Hinv[16])
{
  double A[16], B[16], lambda[4], Binv[16], pts[20], largest = 0;
  int i, j;
  if (!X)
    return FM_EINVAL;
  if (!fmi_all_finite(20, X))
    return FM_ENONFINITE;
  memcpy(pts, X, sizeof pts);
  for (j = 0; j < 5; j++)
    if (!fmi_unit_point4(&pts[4 * j]))
      return FM_EDEGENERATE;
  /* Columns of A are X_0 .. X_3; lambda solves A lambda = X_4, so that
   * B = A diag(lambda) takes E_k to X_k and (1, 1, 1, 1) to X_4. */
  for (j = 0; j < 4; j++)
    for (i = 0; i < 4; i++)
      A[4 * j + i] = pts[4 * j + i];
  if (!(inverse_condition4(A) > FMI_BASIS_TOLERANCE))
    return FM_EDEGENERATE;
  memcpy(lambda, &pts[16], sizeof lambda);
  if (!solve4(A, lambda, 1))
    return FM_EDEGENERATE;
  for (j = 0; j < 4; j++)
    largest = fmax(largest, fabs(lambda[j]));
  for (j = 0; j < 4; j++)
    if (!(fabs(lambda[j]) > FMI_BASIS_TOLERANCE * largest))
      return FM_EDEGENERATE;
  for (j = 0; j < 4; j++)
    for (i = 0; i < 4; i++)
      B[4 * j + i] = A[4 * j + i] * lambda[j];
  for (i = 0; i < 16; i++)
    Binv[i] = i % 5 == 0;
  if (!solve4(B, Binv, 4))
    return FM_EDEGENERATE;
  /* B and its inverse Binv are column-major; the outputs row-major. */
  for (i = 0; i < 4; i++)
    for (j = 0; j < 4; j++) {
      if (H)
        H[4 * i + j] = Binv[4 * j + i];
      if (Hinv)
        Hinv[4 * i + j] = B[4 * j + i];
    }
  return FM_OK;
}

fm_status fm_transform_points(const double H[16], size_t n, const double *X,
                              double *Y)
{
  size_t p;
  int i, j;
  if (!H || (n > 0 && (!X || !Y)))
    return FM_EINVAL;
  if (!fmi_all_finite(16, H) || !fmi_all_finite(4 * n, X))
    return FM_ENONFINITE;
  for (p = 0; p < n; p++) {
    double y[4];
    for (i = 0; i < 4; i++) {
      y[i] = 0;
      for (j = 0; j < 4; j++)
        y[i] += H[4 * i + j] * X[4 * p + j];
    }
    if (!fmi_unit_point4(y))
      return FM_EDEGENERATE;
    memcpy(&Y[4 * p], y, sizeof y);
  }
  return FM_OK;
}

fm_status fm_transform_camera(const double P[12], const double Hinv[16],
                              double Q[12])
{
  double out[12];
  int i, j, k;
  if (!P || !Hinv || !Q)
    return FM_EINVAL;
  if (!fmi_all_finite(12, P) || !fmi_all_finite(16, Hinv))
    return FM_ENONFINITE;
  for (i = 0; i < 3; i++)
    for (j = 0; j < 4; j++) {
      out[4 * i + j] = 0;
      for (k = 0; k < 4; k++)
        out[4 * i + j] += P[4 * i + k] * Hinv[4 * k + j];
    }
  memcpy(Q, out, sizeof out);
  return FM_OK;
}
