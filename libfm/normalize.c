/* Normalisation of image coordinates before solving, Sect. 3.2.5, and the
 * point statistics it shares with the degeneracy checks. */
#include <math.h>
#include <string.h>

#include "internal.h"

void fmi_point_stats_compute(size_t n, const double *x, fmi_point_stats *st)
{
  double cx = 0, cy = 0, sxx = 0, sxy = 0, syy = 0, dist = 0;
  size_t i;
  for (i = 0; i < n; i++) {
    cx += x[2 * i];
    cy += x[2 * i + 1];
  }
  cx /= (double)n;
  cy /= (double)n;
  for (i = 0; i < n; i++) {
    double dx = x[2 * i] - cx, dy = x[2 * i + 1] - cy;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
    dist += sqrt(dx * dx + dy * dy);
  }
  st->centroid[0] = cx;
  st->centroid[1] = cy;
  st->scatter[0] = sxx / (double)n;
  st->scatter[1] = sxy / (double)n;
  st->scatter[2] = syy / (double)n;
  st->mean_distance = dist / (double)n;
}

/* Eigen-decomposition of the symmetric 2x2 [[a, b], [b, d]]: l0 >= l1 and a
 * unit eigenvector v0 of l0. */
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

void fmi_points_spread(const fmi_point_stats *st, double *spread_major,
                       double *spread_minor)
{
  double v[2], l0, l1;
  sym2_eigen(st->scatter, &l0, &l1, v);
  *spread_major = sqrt(l0 > 0 ? l0 : 0);
  *spread_minor = sqrt(l1 > 0 ? l1 : 0);
}

/* Hartley's isotropic scaling: centroid to the origin, mean distance to the
 * origin sqrt(2). */
static fm_status isotropic(const fmi_point_stats *st, double T[9])
{
  double s;
  if (!(st->mean_distance > 0) || !isfinite(st->mean_distance))
    return FM_EDEGENERATE;
  s = sqrt(2.0) / st->mean_distance;
  T[0] = s; T[1] = 0; T[2] = -s * st->centroid[0];
  T[3] = 0; T[4] = s; T[5] = -s * st->centroid[1];
  T[6] = 0; T[7] = 0; T[8] = 1;
  return FM_OK;
}

/* The affine variant: centroid to the origin and both principal moments
 * equal to one, T = [S^-1/2, -S^-1/2 c; 0 0 1] with S the scatter matrix. */
static fm_status affine(const fmi_point_stats *st, double T[9])
{
  const double *c = st->centroid;
  double v[2], l0, l1, W[4], a, b;
  sym2_eigen(st->scatter, &l0, &l1, v);
  if (!(l1 > 0) || !(l0 > 0) || !isfinite(l0))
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

fm_status fmi_normalization(int kind, const fmi_point_stats *st, double T[9])
{
  static const double identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  switch (kind) {
  case FMI_NORM_NONE: memcpy(T, identity, sizeof identity); return FM_OK;
  case FMI_NORM_ISOTROPIC: return isotropic(st, T);
  case FMI_NORM_AFFINE: return affine(st, T);
  }
  return FM_EINVAL;
}
