/* Real roots of cubic equations, for the 7-point (Sect. 3.1) and analytic
 * rank-2 (Sect. 3.3) methods, and the cubic det(l A + m B).
 *
 * The closed form gives one real root, which Newton's method polishes; the
 * other two come from the quadratic left after dividing it out, in the
 * direction that is stable for it (Wilkinson: dividing out the largest root
 * from the constant term, the smallest from the leading one). Cardano's
 * formulas alone lose the small roots when the roots differ much in size,
 * and decide between one and three real roots by the sign of a
 * discriminant that rounding makes random near a double root. */
#include <float.h>
#include <limits.h>
#include <math.h>

#include <lapacke.h>

#include "internal.h"

/* A value of the cubic below this many ulps of sum |a_k| |x|^k is zero
 * within rounding: Horner's scheme alone errs by up to 6 ulps of it, the
 * rounding of the coefficients (from a determinant) by a few more. */
#define FMI_CUBIC_ROUNDING 16

/* p(x) = a3 x^3 + a2 x^2 + a1 x + a0 and its derivative at x. */
static double cubic_eval(const double a[4], double x, double *deriv)
{
  *deriv = (3 * a[3] * x + 2 * a[2]) * x + a[1];
  return ((a[3] * x + a[2]) * x + a[1]) * x + a[0];
}

/* sum |a_k| |x|^k: the scale of the rounding errors of p(x). */
static double cubic_size(const double a[4], double x)
{
  double r = fabs(x);
  return ((fabs(a[3]) * r + fabs(a[2])) * r + fabs(a[1])) * r + fabs(a[0]);
}

/* Newton steps from x, each shorter than max_step and than the one before,
 * keeping the iterate of smallest |p|: this never makes a root worse, and
 * the bound keeps a root from jumping to a neighbouring one. */
static double polish(const double a[4], double x, double max_step)
{
  double d, v = cubic_eval(a, x, &d), best = x, best_val = fabs(v);
  int it;
  for (it = 0; it < 8 && v != 0 && d != 0; it++) {
    double step = v / d;
    if (!(fabs(step) < max_step))
      break;
    max_step = fabs(step);
    x -= step;
    v = cubic_eval(a, x, &d);
    if (fabs(v) < best_val) {
      best_val = fabs(v);
      best = x;
    }
  }
  return best;
}

/* The monic y^3 + b[2] y^2 + b[1] y + b[0] with x = 2^e y, e chosen so that
 * the coefficients are of order one (below 2, so that the roots are below
 * 3 in magnitude): no overflow, and powers of two scale exactly. a[3] != 0. */
static int scale_monic(const double a[4], double b[4])
{
  int ek[4], e = INT_MIN, k;
  double mk[4];
  for (k = 0; k < 4; k++)
    mk[k] = frexp(a[k], &ek[k]);
  for (k = 0; k < 3; k++)
    if (a[k] != 0) {
      /* ceil((ek - e3) / (3 - k)), so that |a_k / (a3 2^((3-k)e))| < 2. */
      int num = ek[k] - ek[3], den = 3 - k;
      int q = num >= 0 ? (num + den - 1) / den : -((-num) / den);
      if (q > e)
        e = q;
    }
  if (e == INT_MIN)
    e = 0; /* x^3 = 0 */
  b[3] = 1;
  for (k = 0; k < 3; k++)
    b[k] = ldexp(mk[k] / mk[3], ek[k] - ek[3] - (3 - k) * e);
  return e;
}

/* One real root of the monic y^3 + b2 y^2 + b1 y + b0 by the closed form,
 * the largest in magnitude when there are three. */
static double closed_form_root(const double b[4])
{
  /* Depressed form y = z - b2/3: z^3 + p z + q = 0, via Q = -p/3, R = q/2. */
  double Q = (b[2] * b[2] - 3 * b[1]) / 9;
  double R = (2 * b[2] * b[2] * b[2] - 9 * b[2] * b[1] + 27 * b[0]) / 54;
  double shift = b[2] / 3;
  if (R * R < Q * Q * Q) {
    /* Three real roots, trigonometric form. */
    const double two_pi = 6.283185307179586476925;
    double ratio = fmax(-1, fmin(1, R / sqrt(Q * Q * Q)));
    double theta = acos(ratio), s = -2 * sqrt(Q), best = 0;
    int k;
    for (k = -1; k <= 1; k++) {
      double y = s * cos((theta + k * two_pi) / 3) - shift;
      if (fabs(y) > fabs(best))
        best = y;
    }
    return best;
  } else {
    double A = -copysign(cbrt(fabs(R) + sqrt(R * R - Q * Q * Q)), R);
    double B = A != 0 ? Q / A : 0;
    return A + B - shift;
  }
}

/* The roots of y^2 + q1 y + q0 that are real within rounding, as roots of
 * the cubic b that also has the root r: 2 or 0 of them. A complex pair
 * whose real part is a root of the cubic to within rounding is a double
 * real root that rounding has split, and is returned as one (twice). */
static int quadratic_roots(const double b[4], double r, double q1, double q0,
                           double y[2])
{
  double h = q1 / 2, disc = h * h - q0, d;
  if (disc >= 0) {
    double w = -(h + copysign(sqrt(disc), h)), v = w != 0 ? q0 / w : 0;
    /* Half the distance to the nearest other root bounds each step. */
    double gap_w = 0.5 * fmin(fabs(w - v), fabs(w - r));
    double gap_v = 0.5 * fmin(fabs(w - v), fabs(v - r));
    y[0] = polish(b, w, gap_w);
    y[1] = polish(b, v, gap_v);
    return 2;
  }
  if (fabs(cubic_eval(b, -h, &d)) <=
      FMI_CUBIC_ROUNDING * DBL_EPSILON * cubic_size(b, -h)) {
    y[0] = y[1] = -h;
    return 2;
  }
  return 0;
}

/* Real roots of a3 x^3 + ... + a0 with a3 != 0, counted with multiplicity
 * (1 or 3 of them). */
static int cubic_real_roots(const double a[4], double x[3])
{
  double b[4], y[3], r, q1, q0;
  int e = scale_monic(a, b), count, k;
  r = polish(b, closed_form_root(b), HUGE_VAL);
  /* Divide out y - r: from the constant term when r is at least as large
   * as the other two (|r|^3 >= |r r1 r2| = |b0|), else from the top. */
  if (r != 0 && fabs(r * r * r) >= fabs(b[0])) {
    q0 = -b[0] / r;
    q1 = (q0 - b[1]) / r;
  } else {
    q1 = b[2] + r;
    q0 = b[1] + r * q1;
  }
  y[0] = r;
  count = 1 + quadratic_roots(b, r, q1, q0, &y[1]);
  for (k = 0; k < count; k++)
    x[k] = ldexp(y[k], e);
  return count;
}

/* (l, m) with l / m = t, or m / l = t when inverted, the larger of |l|
 * and |m| equal to 1: a huge ratio is kept as its reciprocal. */
static void set_ratio(double t, int inverted, double *l, double *m)
{
  double num = fabs(t) > 1 ? 1 : t, den = fabs(t) > 1 ? 1 / t : 1;
  *l = inverted ? den : num;
  *m = inverted ? num : den;
}

int fmi_homogeneous_cubic_roots(const double c[4], double lambda[3],
                                double mu[3])
{
  double a[4], t[3];
  int k, count, inverted;
  if (c[0] == 0 && c[1] == 0 && c[2] == 0 && c[3] == 0)
    return 0;
  if (c[0] == 0 && c[3] == 0) {
    /* l m (c2 l + c1 m): roots l = 0, m = 0 and c2 l + c1 m = 0. */
    lambda[0] = 0; mu[0] = 1;
    lambda[1] = 1; mu[1] = 0;
    if (fabs(c[2]) >= fabs(c[1])) {
      lambda[2] = -c[1] / c[2]; mu[2] = 1;
    } else {
      lambda[2] = 1; mu[2] = -c[2] / c[1];
    }
    return 3;
  }
  /* Solve in whichever ratio keeps the leading coefficient the larger of the
   * two extreme ones, so that a root at "infinity" of one ratio is a root
   * at zero of the other and none is lost. */
  inverted = fabs(c[3]) < fabs(c[0]);
  for (k = 0; k < 4; k++)
    a[k] = inverted ? c[3 - k] : c[k];
  count = cubic_real_roots(a, t);
  for (k = 0; k < count; k++)
    set_ratio(t[k], inverted, &lambda[k], &mu[k]);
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

/* Workspace of dgeev for a companion matrix of order at most 6, on the
 * stack: more than it asks for, so that it never allocates. */
#define FMI_COMPANION_WORK 256

int fmi_polynomial_real_parts(int degree, const double *a, double *re)
{
  double C[36] = {0}, wi[6], work[FMI_COMPANION_WORK];
  int k;
  if (degree < 1 || degree > 6 || a[degree] == 0)
    return 0;
  /* Companion matrix (column-major): first row -a[n-1..0] / a[n], ones on
   * the subdiagonal. dgeev balances it first, which matters for roots of
   * very different sizes. */
  for (k = 0; k < degree; k++)
    C[degree * k] = -a[degree - 1 - k] / a[degree];
  for (k = 1; k < degree; k++)
    C[k + degree * (k - 1)] = 1;
  /* dgeev refuses NaN and infinite entries, and its error handler writes
   * to standard error: coefficients that overflowed have no roots here. */
  if (!fmi_all_finite((size_t)degree, C))
    return 0;
  if (LAPACKE_dgeev_work(LAPACK_COL_MAJOR, 'N', 'N', degree, C, degree, re,
                         wi, NULL, 1, NULL, 1, work, FMI_COMPANION_WORK) != 0)
    return 0;
  return degree;
}
