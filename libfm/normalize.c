/* Normalisation of image coordinates before solving, Sect. 3.2.5, and the
 * point statistics it shares with the degeneracy checks. */
#include <math.h>
#include <string.h>

#include "internal.h"

/* Eigen-decomposition of the symmetric 2x2 [[a, b], [b, d]]: l0 >= l1 and a
 * unit eigenvector v0 of l0. l1 carries an absolute error of eps l0: too
 * much for a collinearity test (see fmi_point_stats_compute). */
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

/* Passes over the points: the centroid (corrected) and the largest
 * coordinate; the
 * largest centred coordinate M; the scatter of the centred points divided
 * by M (so that no square overflows or underflows) and their mean
 * distance; and the spread across the major axis, from the projections
 * themselves: the minor eigenvalue of the scatter would carry an error of
 * eps times the major one, i.e. a spread of sqrt(eps) ~ 1.5e-8 of the major
 * spread for exactly collinear points, whereas the projections err by eps
 * times the coordinates. */
void fmi_point_stats_compute(size_t n, const double *x, fmi_point_stats *st)
{
  double cx = 0, cy = 0, ex = 0, ey = 0, big = 0, M = 0;
  double sxx = 0, sxy = 0, syy = 0;
  double dist = 0, across = 0, l0, l1, v[2];
  size_t i;
  for (i = 0; i < n; i++) {
    cx += x[2 * i];
    cy += x[2 * i + 1];
    big = fmax(big, fmax(fabs(x[2 * i]), fabs(x[2 * i + 1])));
  }
  cx /= (double)n;
  cy /= (double)n;
  /* The mean of the deviations corrects the rounding of the sums (up to
   * n eps |x|, which would show as a spread across a line). */
  for (i = 0; i < n; i++) {
    ex += x[2 * i] - cx;
    ey += x[2 * i + 1] - cy;
  }
  cx += ex / (double)n;
  cy += ey / (double)n;
  for (i = 0; i < n; i++)
    M = fmax(M, fmax(fabs(x[2 * i] - cx), fabs(x[2 * i + 1] - cy)));
  st->centroid[0] = cx;
  st->centroid[1] = cy;
  st->max_coordinate = big;
  if (!(M > 0) || !isfinite(M)) {
    memset(st->scatter, 0, sizeof st->scatter);
    st->mean_distance = st->spread_major = st->spread_minor = 0;
    return;
  }
  for (i = 0; i < n; i++) {
    double dx = (x[2 * i] - cx) / M, dy = (x[2 * i + 1] - cy) / M;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
    dist += sqrt(dx * dx + dy * dy); /* |dx|, |dy| <= 1: no overflow */
  }
  st->scatter[0] = sxx / (double)n;
  st->scatter[1] = sxy / (double)n;
  st->scatter[2] = syy / (double)n;
  sym2_eigen(st->scatter, &l0, &l1, v);
  for (i = 0; i < n; i++) {
    double d = (-(x[2 * i] - cx) * v[1] + (x[2 * i + 1] - cy) * v[0]) / M;
    across += d * d;
  }
  st->spread_major = M * sqrt(l0 > 0 ? l0 : 0);
  st->spread_minor = M * sqrt(across / (double)n);
  st->mean_distance = M * (dist / (double)n);
  st->major_axis[0] = v[0];
  st->major_axis[1] = v[1];
  /* Back to pixels^2: M^2 is finite for coordinates within the range
   * fm_estimate accepts. */
  st->scatter[0] *= M * M;
  st->scatter[1] *= M * M;
  st->scatter[2] *= M * M;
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

/* The isotropic scaling of COLMAP and MATLAB: centroid to the origin, RMS
 * distance to the origin sqrt(2), i.e. s^2 (var_x + var_y) = 2. */
static fm_status isotropic_rms(const fmi_point_stats *st, double T[9])
{
  double rms = sqrt(st->scatter[0] + st->scatter[2]), s;
  if (!(rms > 0) || !isfinite(rms))
    return FM_EDEGENERATE;
  s = sqrt(2.0) / rms;
  T[0] = s; T[1] = 0; T[2] = -s * st->centroid[0];
  T[3] = 0; T[4] = s; T[5] = -s * st->centroid[1];
  T[6] = 0; T[7] = 0; T[8] = 1;
  return FM_OK;
}

/* The affine variant: centroid to the origin and both principal moments
 * equal to one, T = [S^-1/2, -S^-1/2 c; 0 0 1] with S the scatter matrix. */
static fm_status affine(const fmi_point_stats *st, double T[9])
{
  const double *c = st->centroid, *v = st->major_axis;
  double W[4], a, b;
  if (!(st->spread_minor > 0) || !isfinite(st->spread_major))
    return FM_EDEGENERATE;
  a = 1 / st->spread_major;
  b = 1 / st->spread_minor;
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

void fmi_scale_to_unit_max(const double A[9], double out[9])
{
  double big = 0;
  int k;
  for (k = 0; k < 9; k++)
    big = fmax(big, fabs(A[k]));
  for (k = 0; k < 9; k++)
    out[k] = big > 0 ? A[k] / big : A[k];
}

fm_status fmi_normalization(int kind, const fmi_point_stats *st, double T[9])
{
  static const double identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  switch (kind) {
  case FMI_NORM_NONE: memcpy(T, identity, sizeof identity); return FM_OK;
  case FMI_NORM_ISOTROPIC: return isotropic(st, T);
  case FMI_NORM_AFFINE: return affine(st, T);
  case FMI_NORM_ISOTROPIC_RMS: return isotropic_rms(st, T);
  }
  return FM_EINVAL;
}

fm_status fmi_denormalize(const double T1[9], const double T2[9],
                          const double Fn[9], double F[9])
{
  double S1[9], S2t[9];
  /* Each T divided by its largest entry first: F is defined up to scale,
   * and the products then stay finite for any coordinates accepted. */
  fmi_scale_to_unit_max(T1, S1);
  fmi_scale_to_unit_max(T2, S2t);
  fmi_transpose3(S2t, S2t);
  fmi_mul3(S2t, Fn, F);
  fmi_mul3(F, S1, F);
  return fm_normalize_F(F, F);
}
