/* F from cameras: from two projection matrices by the general formula
 * (6)-(7), and from intrinsics and motion by eq. (1). */
#include <float.h>
#include <math.h>
#include <string.h>

#include "internal.h"

/* The 3x3 determinant of the columns of the 3x4 row-major P other than
 * `skip`. */
static double minor_without_column(const double P[12], int skip)
{
  double M[9];
  int i, j, col;
  for (i = 0; i < 3; i++)
    for (j = 0, col = 0; j < 4; j++)
      if (j != skip)
        M[3 * i + col++] = P[4 * i + j];
  return fmi_det3(M);
}

/* The optical centre: the null vector p_perp of P that eq. (7) defines up
 * to scale, here by signed maximal minors (P c = 0 is the Laplace expansion
 * of a 4x4 determinant with a repeated row). Zero when rank P < 3. */
static void camera_centre(const double P[12], double c[4])
{
  int j;
  for (j = 0; j < 4; j++)
    c[j] = (j % 2 ? -1 : 1) * minor_without_column(P, j);
}

/* The pseudo-inverse P^+ = P^T (P P^T)^-1 of eq. (4), 4x3 row-major. */
static fm_status pseudo_inverse(const double P[12], double Pplus[12])
{
  double PPt[9], inv[9];
  int i, j, k;
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++) {
      double sum = 0;
      for (k = 0; k < 4; k++)
        sum += P[4 * i + k] * P[4 * j + k];
      PPt[3 * i + j] = sum;
    }
  if (fmi_inverse3(PPt, inv) != FM_OK)
    return FM_EDEGENERATE;
  for (i = 0; i < 4; i++)
    for (j = 0; j < 3; j++)
      Pplus[3 * i + j] = P[i] * inv[j] + P[4 + i] * inv[3 + j] +
                         P[8 + i] * inv[6 + j];
  return FM_OK;
}

static double norm_of(size_t n, const double *v)
{
  double sum = 0;
  size_t i;
  for (i = 0; i < n; i++)
    sum += v[i] * v[i];
  return sqrt(sum);
}

fm_status fm_from_projections(const double P1[12], const double P2[12],
                              double F[9])
{
  double c1[4], c2[4], e2[3], P1plus[12], M[9], S[9];
  int i, j, k;
  if (!P1 || !P2 || !F || !fmi_all_finite(12, P1) || !fmi_all_finite(12, P2))
    return FM_EINVAL;
  camera_centre(P1, c1);
  camera_centre(P2, c2);
  if (norm_of(4, c1) == 0 || norm_of(4, c2) == 0 ||
      pseudo_inverse(P1, P1plus) != FM_OK)
    return FM_EDEGENERATE; /* a camera of rank below 3 */
  /* Eq. (6) with the roles of the images swapped for x2^T F x1 = 0:
   * F = [P2 c1]_x P2 P1^+, e2 = P2 c1 the epipole in image 2. */
  for (i = 0; i < 3; i++)
    e2[i] = P2[4 * i] * c1[0] + P2[4 * i + 1] * c1[1] +
            P2[4 * i + 2] * c1[2] + P2[4 * i + 3] * c1[3];
  /* Coincident centres (to working precision): no epipolar geometry. */
  if (norm_of(3, e2) <= 64 * DBL_EPSILON * norm_of(12, P2) * norm_of(4, c1))
    return FM_EDEGENERATE;
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++) {
      double sum = 0;
      for (k = 0; k < 4; k++)
        sum += P2[4 * i + k] * P1plus[3 * k + j];
      M[3 * i + j] = sum;
    }
  fmi_skew(e2, S);
  fmi_mul3(S, M, F);
  return fm_normalize_F(F, F);
}

fm_status fm_from_motion(const double K1[9], const double K2[9],
                         const double R[9], const double t[3], double F[9])
{
  double K1inv[9], K2inv[9], K2invT[9], S[9];
  if (!K1 || !K2 || !R || !t || !F || !fmi_all_finite(9, K1) ||
      !fmi_all_finite(9, K2) || !fmi_all_finite(9, R) || !fmi_all_finite(3, t))
    return FM_EINVAL;
  if (t[0] == 0 && t[1] == 0 && t[2] == 0)
    return FM_EDEGENERATE; /* pure rotation: no epipolar geometry */
  if (fmi_inverse3(K1, K1inv) != FM_OK || fmi_inverse3(K2, K2inv) != FM_OK)
    return FM_EDEGENERATE;
  /* Eq. (1) transposed (the review's "convention note"): with X2 = R X1 + t,
   * the essential matrix is [t]_x R and F = K2^-T [t]_x R K1^-1. */
  fmi_skew(t, S);
  fmi_mul3(S, R, F);
  fmi_mul3(F, K1inv, F);
  fmi_transpose3(K2inv, K2invT);
  fmi_mul3(K2invT, F, F);
  return fm_normalize_F(F, F);
}
