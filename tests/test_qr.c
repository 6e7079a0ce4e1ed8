/* The hand-written blocked Householder reduction of U_n agrees with
 * LAPACK's dgeqrf on the whole matrix: the same R up to the signs of its
 * rows, and ||R f|| = ||U_n f||. */
#include <lapacke.h>
#include <string.h>

#include "test.h"
#include "scenes.h"
#include "internal.h"

/* U_n of the normalised matches, column-major n x 9 (eq. (8)). */
static void design_matrix(size_t n, const double *x1, const double *x2,
                          const double T1[9], const double T2[9], double *U)
{
  size_t i;
  for (i = 0; i < n; i++) {
    double a = T1[0] * x1[2 * i] + T1[1] * x1[2 * i + 1] + T1[2];
    double b = T1[3] * x1[2 * i] + T1[4] * x1[2 * i + 1] + T1[5];
    double c = T2[0] * x2[2 * i] + T2[1] * x2[2 * i + 1] + T2[2];
    double d = T2[3] * x2[2 * i] + T2[4] * x2[2 * i + 1] + T2[5];
    const double u[9] = {c * a, c * b, c, d * a, d * b, d, a, b, 1};
    int j;
    for (j = 0; j < 9; j++)
      U[i + n * (size_t)j] = u[j];
  }
}

static void compare(size_t n, int norm, long long seed)
{
  static scene s;
  static double U[2000 * 9];
  fmi_point_stats st1, st2;
  double T1[9], T2[9], R[81], tau[9], scale = 0;
  int i, j;
  CHECK(make_scene(&s, SCENE_GENERAL, n, 1, 0.2, seed));
  fmi_point_stats_compute(n, s.x1, &st1);
  fmi_point_stats_compute(n, s.x2, &st2);
  CHECK_STATUS(fmi_normalization(norm, &st1, T1), FM_OK);
  CHECK_STATUS(fmi_normalization(norm, &st2, T2), FM_OK);
  fmi_design_reduce(n, s.x1, s.x2, T1, T2, NULL, R);
  design_matrix(n, s.x1, s.x2, T1, T2, U);
  CHECK(LAPACKE_dgeqrf(LAPACK_COL_MAJOR, (lapack_int)n, 9, U, (lapack_int)n,
                       tau) == 0);
  for (i = 0; i < 81; i++)
    scale = fmax(scale, fabs(R[i]));
  for (i = 0; i < 9; i++) {
    /* Row i of both, signs aligned on the diagonal. */
    double sign = (R[i + 9 * i] < 0) == (U[i + n * (size_t)i] < 0) ? 1 : -1;
    for (j = 0; j < 9; j++) {
      double lapack = j >= i ? U[(size_t)i + n * (size_t)j] : 0;
      CHECK_NEAR(R[i + 9 * j], sign * lapack, 1e-12 * scale);
    }
  }
}

int main(void)
{
  compare(9, FMI_NORM_ISOTROPIC, 1);
  compare(63, FMI_NORM_ISOTROPIC, 2);   /* less than one block */
  compare(64, FMI_NORM_AFFINE, 3);      /* exactly one block */
  compare(65, FMI_NORM_ISOTROPIC, 4);   /* one row more */
  compare(2000, FMI_NORM_ISOTROPIC, 5); /* many blocks */
  compare(500, FMI_NORM_NONE, 6);       /* pixel coordinates */
  return test_finish("test_qr");
}
