/* The design matrix U_n of eq. (8) and the linear 8-point methods of
 * Sect. 3.2.1 and 3.2.2. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "internal.h"

/* Row u_i of eq. (8) in libfm's convention: u_i^T f = x2^T F x1 with f the
 * row-major F, so u_i = (x2 x1, x2 y1, x2, y2 x1, y2 y1, y2, x1, y1, 1). */
static void design_row(const double p1[2], const double p2[2], double u[9])
{
  u[0] = p2[0] * p1[0]; u[1] = p2[0] * p1[1]; u[2] = p2[0];
  u[3] = p2[1] * p1[0]; u[4] = p2[1] * p1[1]; u[5] = p2[1];
  u[6] = p1[0];         u[7] = p1[1];         u[8] = 1;
}

/* Rows of U_n appended to R per QR step: the buffer stays in cache. */
#define FMI_QR_BLOCK 128

fm_status fmi_design_reduce(size_t n, const double *x1, const double *x2,
                            double R[81])
{
  /* Stream U_n through a (9 + block) x 9 buffer: its first 9 rows hold the R
   * of the rows so far, the next ones a block of new rows; a Householder QR
   * of the buffer gives the R of both. Never U_n^T U_n, which would square
   * the condition number. */
  const lapack_int ld = 9 + FMI_QR_BLOCK;
  double buf[(9 + FMI_QR_BLOCK) * 9], tau[9], u[9], work_size;
  double *work;
  lapack_int lwork;
  size_t i = 0;
  int j, k;
  if (LAPACKE_dgeqrf_work(LAPACK_COL_MAJOR, ld, 9, buf, ld, tau, &work_size,
                          -1) != 0)
    return FM_ENUMERIC;
  lwork = (lapack_int)work_size;
  if (!(work = malloc((size_t)lwork * sizeof *work)))
    return FM_ENOMEM;
  memset(buf, 0, sizeof buf);
  do {
    size_t rows = 0;
    for (; i < n && rows < FMI_QR_BLOCK; i++, rows++) {
      design_row(&x1[2 * i], &x2[2 * i], u);
      for (j = 0; j < 9; j++)
        buf[9 + rows + (size_t)ld * (size_t)j] = u[j];
    }
    for (; rows < FMI_QR_BLOCK; rows++) /* pad the last block with zeros */
      for (j = 0; j < 9; j++)
        buf[9 + rows + (size_t)ld * (size_t)j] = 0;
    if (LAPACKE_dgeqrf_work(LAPACK_COL_MAJOR, ld, 9, buf, ld, tau, work,
                            lwork) != 0) {
      free(work);
      return FM_ENUMERIC;
    }
    for (j = 0; j < 9; j++) /* keep R: zero below its diagonal */
      for (k = j + 1; k < 9; k++)
        buf[k + ld * j] = 0;
  } while (i < n);
  free(work);
  for (j = 0; j < 9; j++)
    for (k = 0; k < 9; k++)
      R[k + 9 * j] = buf[k + ld * j];
  return FM_OK;
}

void fmi_eight_point(const double Vt[81], double F[9])
{
  int j;
  for (j = 0; j < 9; j++)
    F[j] = Vt[8 + 9 * j];
}

double fmi_residual_norm(const double R[81], const double f[9])
{
  double sum = 0;
  int i, j;
  for (i = 0; i < 9; i++) {
    double r = 0;
    for (j = 0; j < 9; j++)
      r += R[i + 9 * j] * f[j];
    sum += r * r;
  }
  return sqrt(sum);
}

/* Sect. 3.2.1 with f_k = 1: min ||R' f' + r_k|| over the other eight
 * coefficients f'. Returns 0 when R' is rank deficient (the choice of k is
 * not usable). */
static int solve_with_fixed(const double R[81], int k, double rcond,
                            double f[9])
{
  double A[72], b[9];
  int i, j, col = 0, rank;
  for (j = 0; j < 9; j++) {
    if (j == k)
      continue;
    for (i = 0; i < 9; i++)
      A[i + 9 * col] = R[i + 9 * j];
    col++;
  }
  for (i = 0; i < 9; i++)
    b[i] = -R[i + 9 * k];
  if (fmi_lstsq(9, 8, 1, A, b, rcond, &rank) != FM_OK || rank < 8)
    return 0;
  for (j = 0, col = 0; j < 9; j++)
    f[j] = j == k ? 1 : b[col++];
  return 1;
}

fm_status fmi_eight_point_fixed(const double R[81], double rcond, double F[9])
{
  double f[9], best = HUGE_VAL;
  int k, found = 0;
  /* Any coefficient may be the one that is really zero; try all nine and
   * compare ||U_n f|| / ||f||, which does not depend on the scale fixed. */
  for (k = 0; k < 9; k++) {
    double norm = 0, score;
    int j;
    if (!solve_with_fixed(R, k, rcond, f))
      continue;
    for (j = 0; j < 9; j++)
      norm += f[j] * f[j];
    score = fmi_residual_norm(R, f) / sqrt(norm);
    if (score < best) {
      best = score;
      memcpy(F, f, sizeof f);
      found = 1;
    }
  }
  return found ? FM_OK : FM_EDEGENERATE;
}
