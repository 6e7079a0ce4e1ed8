/* Real roots of cubic equations, for the 7-point (Sect. 3.1) and analytic
 * rank-2 (Sect. 3.3) methods, and the cubic det(l A + m B). */
#include <math.h>

#include "internal.h"

/* p(x) = a3 x^3 + a2 x^2 + a1 x + a0 and its derivative at x. */
static double cubic_eval(const double a[4], double x, double *deriv)
{
  *deriv = (3 * a[3] * x + 2 * a[2]) * x + a[1];
  return ((a[3] * x + a[2]) * x + a[1]) * x + a[0];
}

/* A few Newton steps from a closed-form root, keeping the best iterate:
 * Cardano's formulas lose digits when roots differ much in size. */
static double polish(const double a[4], double x)
{
  double d, best = x, best_val = fabs(cubic_eval(a, x, &d));
  int it;
  for (it = 0; it < 4 && best_val > 0; it++) {
    double v = cubic_eval(a, x, &d);
    if (d == 0)
      break;
    x -= v / d;
    v = fabs(cubic_eval(a, x, &d));
    if (v < best_val) {
      best_val = v;
      best = x;
    }
  }
  return best;
}

/* Real roots of a3 x^3 + ... + a0 with a3 != 0 (1 or 3 of them). */
static int cubic_real_roots(const double a[4], double x[3])
{
  double b = a[2] / a[3], c = a[1] / a[3], d = a[0] / a[3];
  /* Depressed form x = t - b/3: t^3 + p t + q = 0, via Q = -p/3, R = q/2. */
  double Q = (b * b - 3 * c) / 9;
  double R = (2 * b * b * b - 9 * b * c + 27 * d) / 54;
  double shift = b / 3;
  int count, k;
  if (R * R < Q * Q * Q) {
    /* Three real roots, trigonometric form. */
    double theta = acos(R / sqrt(Q * Q * Q)), s = -2 * sqrt(Q);
    const double two_pi = 6.283185307179586476925;
    x[0] = s * cos(theta / 3) - shift;
    x[1] = s * cos((theta + two_pi) / 3) - shift;
    x[2] = s * cos((theta - two_pi) / 3) - shift;
    count = 3;
  } else {
    double A = -copysign(cbrt(fabs(R) + sqrt(R * R - Q * Q * Q)), R);
    double B = A != 0 ? Q / A : 0;
    x[0] = A + B - shift;
    count = 1;
  }
  for (k = 0; k < count; k++)
    x[k] = polish(a, x[k]);
  return count;
}

int fmi_homogeneous_cubic_roots(const double c[4], double lambda[3],
                                double mu[3])
{
  double a[4], t[3];
  int k, count;
  if (c[0] == 0 && c[1] == 0 && c[2] == 0 && c[3] == 0)
    return 0;
  /* Solve in whichever ratio keeps the leading coefficient the larger of the
   * two extreme ones, so that a root at "infinity" of one ratio is a root
   * at zero of the other and none is lost. */
  if (fabs(c[3]) >= fabs(c[0])) {
    /* t = l / m: c3 t^3 + c2 t^2 + c1 t + c0. */
    a[3] = c[3]; a[2] = c[2]; a[1] = c[1]; a[0] = c[0];
    count = cubic_real_roots(a, t);
    for (k = 0; k < count; k++) {
      lambda[k] = t[k];
      mu[k] = 1;
    }
  } else {
    /* s = m / l: c0 s^3 + c1 s^2 + c2 s + c3. */
    a[3] = c[0]; a[2] = c[1]; a[1] = c[2]; a[0] = c[3];
    count = cubic_real_roots(a, t);
    for (k = 0; k < count; k++) {
      lambda[k] = 1;
      mu[k] = t[k];
    }
  }
  return count;
}

/* Determinant of the matrix whose columns are taken from A or B as the
 * three flags say (1 = from B). */
static double mixed_det(const double A[9], const double B[9], int b0, int b1,
                        int b2)
{
  double M[9];
  const int from_b[3] = {b0, b1, b2};
  int i, j;
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++)
      M[3 * i + j] = from_b[j] ? B[3 * i + j] : A[3 * i + j];
  return fmi_det3(M);
}

void fmi_det_pencil(const double A[9], const double B[9], double c[4])
{
  /* det is multilinear in the columns: expanding det(l A + m B) column by
   * column gives each coefficient as a sum of mixed determinants. */
  c[3] = fmi_det3(A);
  c[2] = mixed_det(A, B, 1, 0, 0) + mixed_det(A, B, 0, 1, 0) +
         mixed_det(A, B, 0, 0, 1);
  c[1] = mixed_det(A, B, 0, 1, 1) + mixed_det(A, B, 1, 0, 1) +
         mixed_det(A, B, 1, 1, 0);
  c[0] = fmi_det3(B);
}
