/* The 7-point solver of the sampling loops (Sect. 3.1) without a LAPACK
 * call: the two-dimensional null space of the 7 x 9 system by Gauss-Jordan
 * elimination with partial pivoting, then the cubic det(l F1 + m F2) = 0.
 * Method "7point" takes the null space from an SVD instead; both give the
 * same solutions (tests/test_robust.c). */
#include <math.h>
#include <string.h>

#include "internal.h"

int fmi_seven_point_sample(const double *u1, const double *u2,
                           const size_t idx[7], double F[FM_MAX_SOLUTIONS][9])
{
  double A[7][9], F1[9], F2[9];
  int pivot[7], free_cols[2], nfree = 0, col, r;
  for (r = 0; r < 7; r++)
    fmi_design_row(&u1[2 * idx[r]], &u2[2 * idx[r]], A[r]);
  if (fmi_row_reduce9(A, 7, pivot) < 7)
    return 0;
  for (col = 0, r = 0; col < 9; col++) {
    if (r < 7 && pivot[r] == col)
      r++;
    else
      free_cols[nfree++] = col;
  }
  fmi_null_vector9(A, 7, pivot, free_cols[0], F1);
  fmi_null_vector9(A, 7, pivot, free_cols[1], F2);
  return fmi_singular_pencil(F1, F2, F);
}

int fmi_seven_point_matches(const fmi_matches *m,
                            const size_t idx[FMI_SAMPLE_SIZE],
                            double F[FM_MAX_SOLUTIONS][9])
{
  static const size_t in_order[FMI_SAMPLE_SIZE] = {0, 1, 2, 3, 4, 5, 6};
  double u1[2 * FMI_SAMPLE_SIZE], u2[2 * FMI_SAMPLE_SIZE];
  int k;
  for (k = 0; k < FMI_SAMPLE_SIZE; k++)
    fmi_match_u(m, idx[k], &u1[2 * k], &u2[2 * k]);
  return fmi_seven_point_sample(u1, u2, in_order, F);
}
