/* Dense linear algebra: tiny 3x3 kernels written out, and the LAPACK calls
 * (through LAPACKE) for every SVD and least-squares problem. */
#include <math.h>
#include <string.h>

#include <lapacke.h>

#include "internal.h"

double fmi_det3(const double A[9])
{
  return A[0] * (A[4] * A[8] - A[5] * A[7]) -
         A[1] * (A[3] * A[8] - A[5] * A[6]) +
         A[2] * (A[3] * A[7] - A[4] * A[6]);
}

void fmi_mul3(const double A[9], const double B[9], double C[9])
{
  double T[9];
  int i, j;
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++)
      T[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] +
                     A[3 * i + 2] * B[6 + j];
  memcpy(C, T, sizeof T);
}

void fmi_transpose3(const double A[9], double At[9])
{
  double T[9];
  int i, j;
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++)
      T[3 * j + i] = A[3 * i + j];
  memcpy(At, T, sizeof T);
}

void fmi_mul3v(const double A[9], const double v[3], double out[3])
{
  double r[3];
  int i;
  for (i = 0; i < 3; i++)
    r[i] = A[3 * i] * v[0] + A[3 * i + 1] * v[1] + A[3 * i + 2] * v[2];
  memcpy(out, r, sizeof r);
}

fm_status fmi_inverse3(const double A[9], double Ainv[9])
{
  double d = fmi_det3(A), adj[9];
  int i;
  if (d == 0 || !isfinite(d))
    return FM_EDEGENERATE;
  adj[0] = A[4] * A[8] - A[5] * A[7];
  adj[1] = A[2] * A[7] - A[1] * A[8];
  adj[2] = A[1] * A[5] - A[2] * A[4];
  adj[3] = A[5] * A[6] - A[3] * A[8];
  adj[4] = A[0] * A[8] - A[2] * A[6];
  adj[5] = A[2] * A[3] - A[0] * A[5];
  adj[6] = A[3] * A[7] - A[4] * A[6];
  adj[7] = A[1] * A[6] - A[0] * A[7];
  adj[8] = A[0] * A[4] - A[1] * A[3];
  for (i = 0; i < 9; i++)
    Ainv[i] = adj[i] / d;
  return FM_OK;
}

void fmi_skew(const double v[3], double S[9])
{
  S[0] = 0;     S[1] = -v[2]; S[2] = v[1];
  S[3] = v[2];  S[4] = 0;     S[5] = -v[0];
  S[6] = -v[1]; S[7] = v[0];  S[8] = 0;
}

fm_status fmi_svd3(const double A[9], double U[9], double s[3], double Vt[9])
{
  double a[9], superb[2];
  memcpy(a, A, sizeof a);
  if (LAPACKE_dgesvd(LAPACK_ROW_MAJOR, 'A', 'A', 3, 3, a, 3, s, U, 3, Vt, 3,
                     superb) != 0)
    return FM_ENUMERIC;
  return FM_OK;
}

fm_status fmi_svd9(const double A[81], double s[9], double Vt[81])
{
  double a[81], superb[8];
  memcpy(a, A, sizeof a);
  if (LAPACKE_dgesvd(LAPACK_COL_MAJOR, 'N', 'A', 9, 9, a, 9, s, NULL, 1, Vt, 9,
                     superb) != 0)
    return FM_ENUMERIC;
  return FM_OK;
}

fm_status fmi_lstsq(int m, int k, int nrhs, double *A, double *B,
                    double rcond, int *rank)
{
  lapack_int jpvt[16] = {0};
  lapack_int r = 0;
  if (k > 16 || m < k)
    return FM_EINVAL;
  if (LAPACKE_dgelsy(LAPACK_COL_MAJOR, m, k, nrhs, A, m, B, m, jpvt, rcond,
                     &r) != 0)
    return FM_ENUMERIC;
  *rank = (int)r;
  return FM_OK;
}
