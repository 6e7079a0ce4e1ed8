/* Normalisation of image coordinates before solving, Sect. 3.2.5. */
#include <math.h>
#include <string.h>

#include "internal.h"

/* Centroid and 2x2 scatter (covariance) of n points. */
static void centroid_and_scatter(size_t n, const double *x, double c[2],
                                 double S[3] /* sxx, sxy, syy */)
{
  size_t i;
  c[0] = c[1] = 0;
  for (i = 0; i < n; i++) {
    c[0] += x[2 * i];
    c[1] += x[2 * i + 1];
  }
  c[0] /= (double)n;
  c[1] /= (double)n;
  S[0] = S[1] = S[2] = 0;
  for (i = 0; i < n; i++) {
    double dx = x[2 * i] - c[0], dy = x[2 * i + 1] - c[1];
    S[0] += dx * dx;
    S[1] += dx * dy;
    S[2] += dy * dy;
  }
  S[0] /= (double)n;
  S[1] /= (double)n;
  S[2] /= (double)n;
}

/* Eigen-decomposition of the symmetric 2x2 [[a, b], [b, d]]: l0 >= l1 and a
 * unit eigenvector (v0x, v0y) of l0. */
static void sym2_eigen(const double S[3], double *l0, double *l1, double v0[2])
{
  double a = S[0], b = S[1], d = S[2];
  double mean = 0.5 * (a + d), r = hypot(0.5 * (a - d), b);
  double theta = 0.5 * atan2(2 * b, a - d);
  *l0 = mean + r;
  *l1 = mean - r;
  v0[0] = cos(theta);
  v0[1] = sin(theta);
}

void fmi_points_spread(size_t n, const double *x, double *spread_major,
                       double *spread_minor)
{
  double c[2], S[3], v[2], l0, l1;
  centroid_and_scatter(n, x, c, S);
  sym2_eigen(S, &l0, &l1, v);
  *spread_major = sqrt(l0 > 0 ? l0 : 0);
  *spread_minor = sqrt(l1 > 0 ? l1 : 0);
}

/* Hartley's isotropic scaling: centroid to the origin, mean distance to the
 * origin sqrt(2). */
static fm_status isotropic(size_t n, const double *x, double T[9])
{
  double c[2], S[3], mean_dist = 0, s;
  size_t i;
  centroid_and_scatter(n, x, c, S);
  for (i = 0; i < n; i++)
    mean_dist += hypot(x[2 * i] - c[0], x[2 * i + 1] - c[1]);
  mean_dist /= (double)n;
  if (!(mean_dist > 0))
    return FM_EDEGENERATE;
  s = sqrt(2.0) / mean_dist;
  T[0] = s; T[1] = 0; T[2] = -s * c[0];
  T[3] = 0; T[4] = s; T[5] = -s * c[1];
  T[6] = 0; T[7] = 0; T[8] = 1;
  return FM_OK;
}

/* The affine variant: centroid to the origin and both principal moments
 * equal to one, T = [S^-1/2, -S^-1/2 c; 0 0 1] with S the scatter matrix. */
static fm_status affine(size_t n, const double *x, double T[9])
{
  double c[2], S[3], v[2], l0, l1, W[4], a, b;
  centroid_and_scatter(n, x, c, S);
  sym2_eigen(S, &l0, &l1, v);
  if (!(l1 > 0) || !(l0 > 0))
    return FM_EDEGENERATE;
  a = 1 / sqrt(l0);
  b = 1 / sqrt(l1);
  /* W = V diag(a, b) V^T with V = [v, v_perp]. */
  W[0] = a * v[0] * v[0] + b * v[1] * v[1];
  W[1] = (a - b) * v[0] * v[1];
  W[2] = W[1];
  W[3] = a * v[1] * v[1] + b * v[0] * v[0];
  T[0] = W[0]; T[1] = W[1]; T[2] = -(W[0] * c[0] + W[1] * c[1]);
  T[3] = W[2]; T[4] = W[3]; T[5] = -(W[2] * c[0] + W[3] * c[1]);
  T[6] = 0;    T[7] = 0;    T[8] = 1;
  return FM_OK;
}

fm_status fmi_normalize_points(int kind, size_t n, const double *x,
                               double T[9], double *xn)
{
  static const double identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  fm_status s = FM_OK;
  size_t i;
  switch (kind) {
  case FMI_NORM_NONE: memcpy(T, identity, sizeof identity); break;
  case FMI_NORM_ISOTROPIC: s = isotropic(n, x, T); break;
  case FMI_NORM_AFFINE: s = affine(n, x, T); break;
  default: return FM_EINVAL;
  }
  if (s != FM_OK)
    return s;
  for (i = 0; i < n; i++) {
    double u = x[2 * i], v = x[2 * i + 1];
    xn[2 * i] = T[0] * u + T[1] * v + T[2];
    xn[2 * i + 1] = T[3] * u + T[4] * v + T[5];
  }
  return FM_OK;
}
