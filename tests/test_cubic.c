/* The cubic solver behind the 7-point and rank-2 methods. */
#include "test.h"
#include "internal.h"

/* Roots of the homogeneous cubic with roots t_k = l/m given as products. */
static void expect_roots(const double c[4], int expected, const double *t,
                         double tol)
{
  double l[3], m[3];
  int count = fmi_homogeneous_cubic_roots(c, l, m), k, j;
  CHECK(count == expected);
  for (j = 0; j < expected && j < count; j++) {
    /* Each expected ratio appears among the roots (t = inf: m = 0). */
    double best = HUGE_VAL;
    for (k = 0; k < count; k++) {
      double d = isinf(t[j]) ? fabs(m[k] / l[k]) : fabs(l[k] / m[k] - t[j]);
      if (d < best)
        best = d;
    }
    CHECK(best <= tol * (isinf(t[j]) ? 1 : fmax(1, fabs(t[j]))));
  }
}

int main(void)
{
  /* (t - 1)(t - 2)(t - 3) = t^3 - 6 t^2 + 11 t - 6. */
  const double three[4] = {-6, 11, -6, 1}, r3[3] = {1, 2, 3};
  /* (t - 2)(t^2 + 1): one real root. */
  const double one[4] = {-2, 1, -2, 1}, r1[1] = {2};
  /* Roots 1e-6, 1, 1e6: widely spread. */
  const double a = 1e-6, b = 1, cc = 1e6;
  const double spread[4] = {-a * b * cc, a * b + a * cc + b * cc,
                            -(a + b + cc), 1};
  const double rs[3] = {1e-6, 1, 1e6};
  /* Leading coefficient zero: a root at t = infinity (m = 0), and
   * (t - 4)(t + 5) = t^2 + t - 20 for the others. */
  const double inf_root[4] = {-20, 1, 1, 0};
  const double ri[3] = {HUGE_VAL, 4, -5};
  const double zero[4] = {0, 0, 0, 0};
  double l[3], m[3];
  expect_roots(three, 3, r3, 1e-12);
  expect_roots(one, 1, r1, 1e-12);
  expect_roots(spread, 3, rs, 1e-9);
  expect_roots(inf_root, 3, ri, 1e-12);
  CHECK(fmi_homogeneous_cubic_roots(zero, l, m) == 0);

  /* det(l A + m B) against its expansion at a few (l, m). */
  {
    const double A[9] = {1, 2, -1, 0.5, 3, 2, -2, 1, 4};
    const double B[9] = {0.3, -1, 2, 1, 0, -0.5, 2, 2, 1};
    const double lm[4][2] = {{1, 0}, {0, 1}, {0.7, -1.3}, {2, 5}};
    double c[4];
    int i, j;
    fmi_det_pencil(A, B, c);
    for (i = 0; i < 4; i++) {
      double M[9], L = lm[i][0], Mu = lm[i][1];
      for (j = 0; j < 9; j++)
        M[j] = L * A[j] + Mu * B[j];
      CHECK_NEAR(fmi_det3(M), c[3] * L * L * L + c[2] * L * L * Mu +
                                  c[1] * L * Mu * Mu + c[0] * Mu * Mu * Mu,
                 1e-12);
    }
  }
  return test_finish("test_cubic");
}
