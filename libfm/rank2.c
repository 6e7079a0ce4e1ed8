/* Rank 2: the analytic method with the rank-2 constraint (Sect. 3.3) and the
 * closest singular matrix (Sect. 3.2.3, Appendix B). */
#include <math.h>

#include "internal.h"

/* For the pair (p, q) of free coefficients, Sect. 3.3: with B the other
 * seven columns of R, g = -f_p B^+ r_p - f_q B^+ r_q, so f = f_p a + f_q b
 * with a, b below. Returns 0 when B is rank deficient. */
static int pair_basis(const double R[81], int p, int q, double rcond,
                      double a[9], double b[9])
{
  double B[63], rhs[18];
  int i, j, col = 0, rank;
  for (j = 0; j < 9; j++) {
    if (j == p || j == q)
      continue;
    for (i = 0; i < 9; i++)
      B[i + 9 * col] = R[i + 9 * j];
    col++;
  }
  for (i = 0; i < 9; i++) {
    rhs[i] = -R[i + 9 * p];
    rhs[9 + i] = -R[i + 9 * q];
  }
  if (fmi_lstsq(9, 7, 2, B, rhs, rcond, &rank) != FM_OK || rank < 7)
    return 0;
  for (j = 0, col = 0; j < 9; j++) {
    if (j == p) {
      a[j] = 1; b[j] = 0;
    } else if (j == q) {
      a[j] = 0; b[j] = 1;
    } else {
      a[j] = rhs[col];
      b[j] = rhs[9 + col];
      col++;
    }
  }
  return 1;
}

fm_status fmi_rank2_analytic(const double R[81], double rcond, double F[9])
{
  double best = HUGE_VAL;
  int p, q, found = 0;
  for (p = 0; p < 9; p++) {
    for (q = p + 1; q < 9; q++) {
      double a[9], b[9], c[4], lambda[3], mu[3];
      int k, count;
      if (!pair_basis(R, p, q, rcond, a, b))
        continue;
      /* det(f_p A + f_q B) = 0 fixes the ratio f_p : f_q. */
      fmi_det_pencil(a, b, c);
      count = fmi_homogeneous_cubic_roots(c, lambda, mu);
      for (k = 0; k < count; k++) {
        double f[9];
        int j;
        for (j = 0; j < 9; j++)
          f[j] = lambda[k] * a[j] + mu[k] * b[j];
        found |= fmi_keep_best(R, f, &best, F);
      }
    }
  }
  return found ? FM_OK : FM_EDEGENERATE;
}

fm_status fm_closest_singular(const double A[9], double out[9])
{
  double U[9], s[3], Vt[9];
  int i, j;
  fm_status status;
  if (!A || !out || !fmi_all_finite(9, A))
    return FM_EINVAL;
  status = fmi_svd3(A, U, s, Vt);
  if (status != FM_OK)
    return status;
  /* Eckart-Young: drop the smallest singular value. */
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++)
      out[3 * i + j] = U[3 * i] * s[0] * Vt[j] + U[3 * i + 1] * s[1] * Vt[3 + j];
  return FM_OK;
}
