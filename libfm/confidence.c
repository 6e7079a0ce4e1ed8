/* Reading the uncertainty of a result (Sect. 3.8.2): the covariances of F
 * and of the epipoles, the epipoles' confidence ellipses and the epipolar
 * band of a point (Csurka, Zeller, Zhang, Faugeras 1997). */
#include <math.h>
#include <string.h>

#include "internal.h"

/* k^2 of probability p for a chi-square with 2 degrees of freedom, whose
 * distribution function is 1 - exp(-k^2 / 2). */
static double chi2_2dof(double p)
{
  return -2 * log1p(-p);
}

/* The pseudo-inverse of a rank-2 F, from its SVD F = U diag(s) V^T:
 * V diag(1 / s0, 1 / s1, 0) U^T. */
static fm_status rank2_pseudo_inverse(const double F[9], double P[9])
{
  double U[9], s[3], Vt[9];
  int i, j, k;
  if (fmi_svd3(F, U, s, Vt) != FM_OK || !(s[1] > 0))
    return FM_ENUMERIC;
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++) {
      P[3 * i + j] = 0;
      for (k = 0; k < 2; k++)
        P[3 * i + j] += Vt[3 * k + i] * U[3 * j + k] / s[k];
    }
  return FM_OK;
}

int fmi_epipole_status(const double e[3], const double cov_h[9])
{
  /* The confidence region of the unit epipole, an ellipse in the tangent
   * plane, reaches e[2] = 0 when |e[2]| <= k sqrt(var e[2]). */
  if (fabs(e[2]) <= 1e-15)
    return FM_EPIPOLE_AT_INFINITY;
  if (fabs(e[2]) <= sqrt(chi2_2dof(0.95) * cov_h[8]))
    return FM_EPIPOLE_NEAR_INFINITY;
  return FM_EPIPOLE_FINITE;
}

void fmi_epipole_pixel_covariance(const double e[3], const double cov_h[9],
                                  double cov[4])
{
  /* (x, y) = (e0 / e2, e1 / e2): D = [1 0 -x; 0 1 -y] / e2. */
  double D[6], x, y;
  int a, b, i, j;
  if (fabs(e[2]) <= 1e-15) {
    for (a = 0; a < 4; a++)
      cov[a] = NAN;
    return;
  }
  x = e[0] / e[2];
  y = e[1] / e[2];
  D[0] = 1 / e[2]; D[1] = 0; D[2] = -x / e[2];
  D[3] = 0; D[4] = 1 / e[2]; D[5] = -y / e[2];
  for (a = 0; a < 2; a++)
    for (b = 0; b < 2; b++) {
      cov[2 * a + b] = 0;
      for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
          cov[2 * a + b] += D[3 * a + i] * cov_h[3 * i + j] * D[3 * b + j];
    }
}

fm_status fmi_epipole_covariances(const fm_result *r, fmi_uncertainty *u)
{
  /* F e1 = 0 gives dF e1 + F de1 = 0, so de1 = -F^+ dF e1 (orthogonal to
   * e1, as the unit sphere wants); F^T e2 = 0 gives de2 = -F^+T dF^T e2. */
  const double *F = r->F[0], *e1 = r->e1, *e2 = r->e2;
  double P[9], J1[27], J2[27];
  int a, i, j;
  if (rank2_pseudo_inverse(F, P) != FM_OK)
    return FM_ENUMERIC;
  for (a = 0; a < 3; a++)
    for (i = 0; i < 3; i++)
      for (j = 0; j < 3; j++) {
        J1[9 * a + 3 * i + j] = -P[3 * a + i] * e1[j];
        J2[9 * a + 3 * i + j] = -P[3 * j + a] * e2[i];
      }
  fmi_propagate(3, 9, J1, u->cov_F, u->cov_e_h[0]);
  fmi_propagate(3, 9, J2, u->cov_F, u->cov_e_h[1]);
  for (a = 0; a < 2; a++) {
    const double *e = a == 0 ? e1 : e2;
    u->epipole_status[a] = fmi_epipole_status(e, u->cov_e_h[a]);
    fmi_epipole_pixel_covariance(e, u->cov_e_h[a], u->cov_e[a]);
  }
  return FM_OK;
}

/* ---- getters ------------------------------------------------------------ */

const char *fm_result_uncertainty(const fm_result *self)
{
  if (!self)
    return "";
  if (!self->uncertainty)
    return "none";
  return self->uncertainty->kind == FMI_UNCERTAINTY_ANALYTIC ? "analytic"
                                                              : "statistical";
}

double fm_result_uncertainty_sigma(const fm_result *self)
{
  return self && self->uncertainty ? self->uncertainty->sigma : NAN;
}

long long fm_result_uncertainty_runs(const fm_result *self)
{
  return self && self->uncertainty ? self->uncertainty->runs : 0;
}

long long fm_result_uncertainty_failures(const fm_result *self)
{
  return self && self->uncertainty ? self->uncertainty->failures : 0;
}

fm_status fm_result_get_F_covariance(const fm_result *self, double cov[81],
                                     double mean[9])
{
  if (!self || !self->uncertainty || !cov)
    return FM_EINVAL;
  memcpy(cov, self->uncertainty->cov_F, sizeof self->uncertainty->cov_F);
  if (mean)
    memcpy(mean, self->uncertainty->mean_F, sizeof self->uncertainty->mean_F);
  return FM_OK;
}

fm_status fm_result_get_parameter_covariance(const fm_result *self,
                                             double cov[49], int map[3])
{
  const fmi_uncertainty *u = self ? self->uncertainty : NULL;
  if (!u || !u->has_parameters || !cov)
    return FM_EINVAL;
  memcpy(cov, u->cov_p, sizeof u->cov_p);
  if (map) {
    map[0] = u->map.i0;
    map[1] = u->map.j0;
    map[2] = u->map.fixed;
  }
  return FM_OK;
}

/* The uncertainty of self when image is 1 or 2, else NULL. */
static const fmi_uncertainty *of_image(const fm_result *self, int image)
{
  if (!self || (image != 1 && image != 2))
    return NULL;
  return self->uncertainty;
}

fm_epipole_status fm_result_epipole_status(const fm_result *self, int image)
{
  const fmi_uncertainty *u = of_image(self, image);
  return u ? (fm_epipole_status)u->epipole_status[image - 1]
           : FM_EPIPOLE_NONE;
}

fm_status fm_result_get_epipole_covariance(const fm_result *self, int image,
                                           double cov[4])
{
  const fmi_uncertainty *u = of_image(self, image);
  if (!u || !cov)
    return FM_EINVAL;
  memcpy(cov, u->cov_e[image - 1], sizeof u->cov_e[0]);
  return u->epipole_status[image - 1] == FM_EPIPOLE_FINITE ? FM_OK
                                                           : FM_EDEGENERATE;
}

fm_status fm_result_get_epipole_covariance_homogeneous(const fm_result *self,
                                                       int image,
                                                       double cov[9])
{
  const fmi_uncertainty *u = of_image(self, image);
  if (!u || !cov)
    return FM_EINVAL;
  memcpy(cov, u->cov_e_h[image - 1], sizeof u->cov_e_h[0]);
  return FM_OK;
}

static int valid_probability(double p)
{
  return p > 0 && p < 1;
}

fm_status fm_result_epipole_ellipse(const fm_result *self, int image,
                                    double p, double center[2],
                                    double axes[2], double *angle)
{
  const fmi_uncertainty *u = of_image(self, image);
  const double *e, *c;
  double k2, mid, half, l1, l2;
  if (!u || !center || !axes || !angle || !valid_probability(p))
    return FM_EINVAL;
  if (u->epipole_status[image - 1] != FM_EPIPOLE_FINITE)
    return FM_EDEGENERATE;
  e = image == 1 ? self->e1 : self->e2;
  c = u->cov_e[image - 1];
  k2 = chi2_2dof(p);
  /* The status is that of 95 %: a region of higher p may still reach the
   * line at infinity (fmi_epipole_status), and is then unbounded. */
  if (fabs(e[2]) <= sqrt(k2 * u->cov_e_h[image - 1][8]))
    return FM_EDEGENERATE;
  /* Eigenvalues of the symmetric [c0 c1; c1 c3]. */
  mid = 0.5 * (c[0] + c[3]);
  half = hypot(0.5 * (c[0] - c[3]), c[1]);
  l1 = mid + half;
  l2 = fmax(mid - half, 0);
  center[0] = e[0] / e[2];
  center[1] = e[1] / e[2];
  axes[0] = sqrt(k2 * l1);
  axes[1] = sqrt(k2 * l2);
  *angle = 0.5 * atan2(2 * c[1], c[0] - c[3]);
  return FM_OK;
}

fm_status fm_result_epipolar_band(const fm_result *self, int image,
                                  const double x[2], double p, double C[9],
                                  double cov_l[9])
{
  /* l = F x (image 1) or F^T x (image 2) is linear in F: dl_a = sum_j
   * dF_aj x_j or sum_i dF_ia x_i; the unit line's covariance is that of l
   * projected on the tangent of the unit sphere at l / |l|. */
  const fmi_uncertainty *u = of_image(self, image);
  double xh[3], l[3], J[27] = {0}, raw[9], P[9], tmp[9], cov[9], norm, k2;
  int a, b, j;
  if (!u || !x || !C || !valid_probability(p))
    return FM_EINVAL;
  if (!fmi_all_finite(2, x))
    return FM_ENONFINITE;
  xh[0] = x[0];
  xh[1] = x[1];
  xh[2] = 1;
  for (a = 0; a < 3; a++) {
    l[a] = 0;
    for (j = 0; j < 3; j++) {
      int entry = image == 1 ? 3 * a + j : 3 * j + a;
      l[a] += self->F[0][entry] * xh[j];
      J[9 * a + entry] = xh[j];
    }
  }
  norm = sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
  if (!(norm > 0))
    return FM_EDEGENERATE; /* x is the epipole: it has no epipolar line */
  for (a = 0; a < 3; a++)
    l[a] /= norm;
  fmi_propagate(3, 9, J, u->cov_F, raw);
  for (a = 0; a < 3; a++)
    for (b = 0; b < 3; b++)
      P[3 * a + b] = (a == b) - l[a] * l[b];
  fmi_mul3(P, raw, tmp);
  fmi_mul3(tmp, P, cov);
  k2 = chi2_2dof(p);
  for (a = 0; a < 9; a++) {
    cov[a] /= norm * norm;
    C[a] = l[a / 3] * l[a % 3] - k2 * cov[a];
  }
  if (cov_l)
    memcpy(cov_l, cov, sizeof cov);
  return FM_OK;
}

const char *fm_epipole_status_name(fm_epipole_status status)
{
  switch (status) {
  case FM_EPIPOLE_FINITE:
    return "finite";
  case FM_EPIPOLE_NEAR_INFINITY:
    return "near-infinity";
  case FM_EPIPOLE_AT_INFINITY:
    return "at-infinity";
  default:
    return "none";
  }
}
