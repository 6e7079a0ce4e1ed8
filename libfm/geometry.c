/* Epipolar geometry of a given F: epipoles, epipolar lines and the
 * distances of matches to them (Sect. 2.1, 2.2, 3.2.4, 3.5). */
#include <float.h>
#include <math.h>
#include <string.h>

#include "internal.h"

int fmi_all_finite(size_t count, const double *v)
{
  size_t i;
  for (i = 0; i < count; i++)
    if (!isfinite(v[i]))
      return 0;
  return 1;
}

fm_status fm_normalize_F(const double F[9], double out[9])
{
  double norm = 0, big = 0, scale;
  int i, arg = 0;
  if (!F || !out || !fmi_all_finite(9, F))
    return FM_EINVAL;
  for (i = 0; i < 9; i++)
    if (fabs(F[i]) > big) {
      big = fabs(F[i]);
      arg = i;
    }
  if (big == 0)
    return FM_EDEGENERATE;
  /* The norm of F / big: no square overflows or underflows. */
  for (i = 0; i < 9; i++)
    norm += (F[i] / big) * (F[i] / big);
  /* Divided by big first: 1 / big overflows for a subnormal big. */
  scale = (F[arg] < 0 ? -1 : 1) / sqrt(norm);
  for (i = 0; i < 9; i++)
    out[i] = F[i] / big * scale;
  return FM_OK;
}

/* Unit vector with a non-negative last coordinate, or, when it is exactly
 * zero, a positive first non-zero one. */
static void orient_point(double e[3])
{
  int k = e[2] != 0 ? 2 : (e[0] != 0 ? 0 : 1);
  if (e[k] < 0) {
    e[0] = -e[0];
    e[1] = -e[1];
    e[2] = -e[2];
  }
}

int fmi_unit_point(double e[3])
{
  double norm = hypot(hypot(e[0], e[1]), e[2]);
  if (!(norm > 0) || !isfinite(norm))
    return 0;
  e[0] /= norm;
  e[1] /= norm;
  e[2] /= norm;
  orient_point(e);
  return 1;
}

fm_status fm_epipoles(const double F[9], double e1[3], double e2[3])
{
  double U[9], s[3], Vt[9];
  fm_status status;
  int i;
  if (!F || !fmi_all_finite(9, F))
    return FM_EINVAL;
  status = fmi_svd3(F, U, s, Vt);
  if (status != FM_OK)
    return status;
  /* Rank below 2 to working precision: no single epipole. */
  if (!(s[1] > 4 * DBL_EPSILON * s[0]))
    return FM_EDEGENERATE;
  if (e1) {
    for (i = 0; i < 3; i++)
      e1[i] = Vt[6 + i]; /* F e1 = 0: last right singular vector */
    orient_point(e1);
  }
  if (e2) {
    for (i = 0; i < 3; i++)
      e2[i] = U[3 * i + 2]; /* F^T e2 = 0: last left singular vector */
    orient_point(e2);
  }
  return FM_OK;
}

double fm_point_line_distance(const double l[3], const double p[2])
{
  double norm;
  if (!l || !p)
    return NAN;
  norm = hypot(l[0], l[1]);
  if (norm == 0)
    return NAN;
  return (l[0] * p[0] + l[1] * p[1] + l[2]) / norm;
}

fm_status fm_epipolar_lines(const double F[9], fm_image image, size_t n,
                            const double *points, double *lines)
{
  double M[9];
  size_t i;
  if (!F || (n > 0 && (!points || !lines)) || !fmi_all_finite(9, F))
    return FM_EINVAL;
  if (image == FM_IMAGE_1)
    memcpy(M, F, sizeof M); /* l2 = F x1 */
  else if (image == FM_IMAGE_2)
    fmi_transpose3(F, M);   /* l1 = F^T x2 */
  else
    return FM_EINVAL;
  for (i = 0; i < n; i++) {
    const double x[3] = {points[2 * i], points[2 * i + 1], 1};
    double *l = &lines[3 * i], norm;
    fmi_mul3v(M, x, l);
    norm = hypot(l[0], l[1]);
    if (norm > 0) {
      l[0] /= norm;
      l[1] /= norm;
      l[2] /= norm;
    } else {
      l[0] = l[1] = l[2] = 0;
    }
  }
  return FM_OK;
}

/* The epipolar lines of a match: g = F x1 in image 2, h = F^T x2 in image 1,
 * and the algebraic residual r = x2^T F x1. */
static double match_lines(const double F[9], const double x1[2],
                          const double x2[2], double g[2], double h[2])
{
  g[0] = F[0] * x1[0] + F[1] * x1[1] + F[2];
  g[1] = F[3] * x1[0] + F[4] * x1[1] + F[5];
  h[0] = F[0] * x2[0] + F[3] * x2[1] + F[6];
  h[1] = F[1] * x2[0] + F[4] * x2[1] + F[7];
  return x2[0] * g[0] + x2[1] * g[1] +
         (F[6] * x1[0] + F[7] * x1[1] + F[8]);
}

double fmi_algebraic(const double F[9], const double x1[2], const double x2[2])
{
  double g[2], h[2];
  return match_lines(F, x1, x2, g, h);
}

double fmi_sampson(const double F[9], const double x1[2], const double x2[2])
{
  double g[2], h[2], r = match_lines(F, x1, x2, g, h);
  /* Eq. (21): the residual over the norm of its gradient in (x1, y1, x2,
   * y2), a first-order approximation of the distance in R^4 to the
   * epipolar variety. */
  double grad2 = g[0] * g[0] + g[1] * g[1] + h[0] * h[0] + h[1] * h[1];
  return grad2 > 0 ? fabs(r) / sqrt(grad2) : 0;
}

double fmi_symmetric(const double F[9], const double x1[2], const double x2[2])
{
  double g[2], h[2], r = match_lines(F, x1, x2, g, h);
  double ng2 = g[0] * g[0] + g[1] * g[1], nh2 = h[0] * h[0] + h[1] * h[1];
  /* d1 = |r| / |h| (x1 to F^T x2), d2 = |r| / |g| (x2 to F x1), eq. (14);
   * the RMS of the two, without squaring r (whose square overflows long
   * before the distances do). */
  double d1 = nh2 > 0 ? fabs(r) / sqrt(nh2) : 0;
  double d2 = ng2 > 0 ? fabs(r) / sqrt(ng2) : 0;
  return hypot(d1, d2) * sqrt(0.5);
}

double fmi_max_epipolar(const double F[9], const double x1[2],
                        const double x2[2])
{
  double g[2], h[2], r = match_lines(F, x1, x2, g, h);
  double ng2 = g[0] * g[0] + g[1] * g[1], nh2 = h[0] * h[0] + h[1] * h[1];
  /* max(d1, d2) = |r| / min(|h|, |g|) over the lines that are defined. */
  double least = ng2 > 0 && (nh2 == 0 || ng2 < nh2) ? ng2 : nh2;
  return least > 0 ? fabs(r) / sqrt(least) : 0;
}

static const char *const distance_names[FM_DISTANCE_COUNT] = {
    "algebraic", "symmetric", "sampson", "max-epipolar"};

const char *fm_distance_name(fm_distance distance)
{
  return (int)distance >= 0 && (int)distance < FM_DISTANCE_COUNT
             ? distance_names[distance]
             : "";
}

/* a and b equal, with '_' in a standing for '-'. */
static int same_distance_name(const char *a, const char *b)
{
  for (; *a && *b; a++, b++)
    if (*a != *b && !(*a == '_' && *b == '-'))
      return 0;
  return *a == *b;
}

fm_status fm_distance_from_name(const char *name, fm_distance *distance)
{
  int k;
  if (!name || !distance)
    return FM_EINVAL;
  if (strcmp(name, "epipolar") == 0) {
    *distance = FM_DISTANCE_SYMMETRIC;
    return FM_OK;
  }
  for (k = 0; k < FM_DISTANCE_COUNT; k++)
    if (same_distance_name(name, distance_names[k])) {
      *distance = (fm_distance)k;
      return FM_OK;
    }
  return FM_EINVAL;
}

fm_status fm_distances(const double F[9], fm_distance distance, size_t n,
                       const double *x1, const double *x2, double *d)
{
  double Fn[9];
  size_t i;
  fm_status status;
  if (!F || (n > 0 && (!x1 || !x2 || !d)) || !*fm_distance_name(distance))
    return FM_EINVAL;
  /* A NaN coordinate would get distance 0 (Sampson) or NaN: no number. */
  if (n > 0 && (!fmi_all_finite(2 * n, x1) || !fmi_all_finite(2 * n, x2)))
    return FM_ENONFINITE;
  status = fm_normalize_F(F, Fn);
  if (status != FM_OK)
    return status;
  for (i = 0; i < n; i++) {
    const double *p1 = &x1[2 * i], *p2 = &x2[2 * i];
    switch (distance) {
    case FM_DISTANCE_ALGEBRAIC: d[i] = fmi_algebraic(Fn, p1, p2); break;
    case FM_DISTANCE_SYMMETRIC: d[i] = fmi_symmetric(Fn, p1, p2); break;
    case FM_DISTANCE_SAMPSON: d[i] = fmi_sampson(Fn, p1, p2); break;
    case FM_DISTANCE_MAX_EPIPOLAR: d[i] = fmi_max_epipolar(Fn, p1, p2); break;
    }
  }
  return FM_OK;
}
