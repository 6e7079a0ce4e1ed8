/* Dense linear algebra: tiny 3x3 kernels written out, and the LAPACK calls
 * (through LAPACKE) for every SVD and least-squares problem. */
#include <math.h>
#include <string.h>

#include <lapacke.h>

#include "internal.h"

const double fmi_identity3[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};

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

void fmi_cofactor3(const double A[9], double C[9])
{
  C[0] = A[4] * A[8] - A[5] * A[7];
  C[1] = A[5] * A[6] - A[3] * A[8];
  C[2] = A[3] * A[7] - A[4] * A[6];
  C[3] = A[2] * A[7] - A[1] * A[8];
  C[4] = A[0] * A[8] - A[2] * A[6];
  C[5] = A[1] * A[6] - A[0] * A[7];
  C[6] = A[1] * A[5] - A[2] * A[4];
  C[7] = A[2] * A[3] - A[0] * A[5];
  C[8] = A[0] * A[4] - A[1] * A[3];
}

fm_status fmi_inverse3(const double A[9], double Ainv[9])
{
  double d = fmi_det3(A), C[9];
  int i, j;
  if (d == 0 || !isfinite(d))
    return FM_EDEGENERATE;
  fmi_cofactor3(A, C);
  for (i = 0; i < 3; i++) /* the adjugate is the cofactors transposed */
    for (j = 0; j < 3; j++)
      Ainv[3 * i + j] = C[3 * j + i] / d;
  return FM_OK;
}

void fmi_skew(const double v[3], double S[9])
{
  S[0] = 0;     S[1] = -v[2]; S[2] = v[1];
  S[3] = v[2];  S[4] = 0;     S[5] = -v[0];
  S[6] = -v[1]; S[7] = v[0];  S[8] = 0;
}

/* Workspace for the small LAPACK calls below, on the stack: more than any
 * of them asks for at these sizes, so that none allocates. */
#define FMI_LAPACK_WORK 1024

fm_status fmi_svd3(const double A[9], double U[9], double s[3], double Vt[9])
{
  /* A row-major is A^T column-major. With A^T = U' S V'^T, A = V' S U'^T:
   * LAPACK's U' buffer read row-major is our Vt, and its V'^T buffer read
   * row-major is our U. No transposition needed. */
  double a[9], work[FMI_LAPACK_WORK];
  memcpy(a, A, sizeof a);
  if (LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'A', 'A', 3, 3, a, 3, s, Vt, 3, U,
                          3, work, FMI_LAPACK_WORK) != 0)
    return FM_ENUMERIC;
  return FM_OK;
}

fm_status fmi_svd9(const double A[81], double s[9], double Vt[81])
{
  double a[81], work[FMI_LAPACK_WORK];
  memcpy(a, A, sizeof a);
  if (LAPACKE_dgesvd_work(LAPACK_COL_MAJOR, 'N', 'A', 9, 9, a, 9, s, NULL, 1,
                          Vt, 9, work, FMI_LAPACK_WORK) != 0)
    return FM_ENUMERIC;
  return FM_OK;
}

fm_status fmi_lstsq(int m, int k, int nrhs, double *A, double *B,
                    double rcond, int *rank)
{
  lapack_int jpvt[16] = {0};
  lapack_int r = 0;
  double work[FMI_LAPACK_WORK];
  if (k > 16 || m < k || m > 16 || nrhs > 16)
    return FM_EINVAL;
  if (LAPACKE_dgelsy_work(LAPACK_COL_MAJOR, m, k, nrhs, A, m, B, m, jpvt,
                          rcond, &r, work, FMI_LAPACK_WORK) != 0)
    return FM_ENUMERIC;
  *rank = (int)r;
  return FM_OK;
}

int fmi_row_reduce9(double (*A)[9], int rows, int pivot[])
{
  double scale = 0;
  int r = 0, c, i, j;
  for (i = 0; i < rows; i++)
    for (j = 0; j < 9; j++)
      scale = fmax(scale, fabs(A[i][j]));
  for (c = 0; c < 9 && r < rows; c++) {
    int best = r;
    for (i = r + 1; i < rows; i++)
      if (fabs(A[i][c]) > fabs(A[best][c]))
        best = i;
    /* A pivot this small relative to the data is rounding noise. */
    if (!(fabs(A[best][c]) > 1e-10 * scale))
      continue;
    if (best != r)
      for (j = 0; j < 9; j++) {
        double t = A[r][j];
        A[r][j] = A[best][j];
        A[best][j] = t;
      }
    for (j = c + 1; j < 9; j++)
      A[r][j] /= A[r][c];
    A[r][c] = 1;
    for (i = 0; i < rows; i++) {
      double factor = A[i][c];
      if (i == r || factor == 0)
        continue;
      for (j = c; j < 9; j++)
        A[i][j] -= factor * A[r][j];
    }
    pivot[r++] = c;
  }
  return r;
}

void fmi_null_vector9(double (*A)[9], int rank, const int pivot[],
                      int free_col, double f[9])
{
  int r;
  memset(f, 0, 9 * sizeof *f);
  f[free_col] = 1;
  for (r = 0; r < rank; r++)
    f[pivot[r]] = -A[r][free_col];
}

void fmi_propagate(int rows, int cols, const double *J, const double *C,
                   double *out)
{
  double JC[9 * 9];
  int a, b, e, f;
  for (a = 0; a < rows; a++)
    for (f = 0; f < cols; f++) {
      JC[cols * a + f] = 0;
      for (e = 0; e < cols; e++)
        JC[cols * a + f] += J[cols * a + e] * C[cols * e + f];
    }
  /* The upper triangle, mirrored: a covariance is symmetric to the bit. */
  for (a = 0; a < rows; a++)
    for (b = a; b < rows; b++) {
      double sum = 0;
      for (f = 0; f < cols; f++)
        sum += JC[cols * a + f] * J[cols * b + f];
      out[rows * a + b] = out[rows * b + a] = sum;
    }
}
