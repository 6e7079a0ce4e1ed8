/* Method affine, Sect. 5.3: for affine cameras F = [[0, 0, a], [0, 0, b],
 * [c, d, e]] (in libfm's convention as in the review's: the form is its
 * own transpose), so the epipolar equation c x1 + d y1 + a x2 + b y2 + e = 0
 * is a hyperplane in R^4 of the matches (x1, y1, x2, y2). With isotropic
 * Gaussian noise of the same level in both images, the maximum-likelihood
 * estimate is the orthogonal regression: the normal (c, d, a, b) is the
 * eigenvector of the smallest eigenvalue of the 4 x 4 scatter matrix of
 * the centred matches (computed as their smallest right singular vector), and the plane passes through their centroid. The
 * distance of a match to the plane is its exact reprojection error (and
 * its Sampson distance). Four matches at least. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <lapacke.h>

#include "internal.h"

/* Rounding allowance of the rank test, as FMI_ROUNDING_FACTOR of
 * estimate.c. */
#define FMI_AFFINE_ROUNDING 64

/* The centroids of the selected matches and one scale for both images
 * (a scale per image would change the metric, and the orthogonal
 * regression would no longer be the maximum-likelihood estimate):
 * u = s (x - centroid) has unit RMS coordinate. 0 when the matches
 * coincide. */
static int common_normalisation(size_t n, const double *x1, const double *x2,
                                const unsigned char *mask, double T[2][9])
{
  double c[4] = {0, 0, 0, 0}, sum = 0, s;
  size_t i, count = 0;
  int k;
  for (i = 0; i < n; i++)
    if (!mask || mask[i]) {
      c[0] += x1[2 * i]; c[1] += x1[2 * i + 1];
      c[2] += x2[2 * i]; c[3] += x2[2 * i + 1];
      count++;
    }
  if (count == 0)
    return 0;
  for (k = 0; k < 4; k++)
    c[k] /= (double)count;
  for (i = 0; i < n; i++)
    if (!mask || mask[i])
      sum += pow(x1[2 * i] - c[0], 2) + pow(x1[2 * i + 1] - c[1], 2) +
             pow(x2[2 * i] - c[2], 2) + pow(x2[2 * i + 1] - c[3], 2);
  if (!(sum > 0))
    return 0;
  s = 1 / sqrt(sum / (4.0 * (double)count));
  for (k = 0; k < 2; k++) {
    double *t = T[k];
    memset(t, 0, 9 * sizeof *t);
    t[0] = t[4] = s;
    t[2] = -s * c[2 * k];
    t[5] = -s * c[2 * k + 1];
    t[8] = 1;
  }
  return 1;
}

/* The centred, scaled matches (count x 4, column-major) of the selection;
 * largest gets the largest coordinate magnitude. */
static void centred_rows(size_t n, const double *x1, const double *x2,
                         const unsigned char *mask, const fmi_normalized_F *est,
                         size_t count, double *U, double *largest)
{
  size_t i, row = 0;
  int a;
  *largest = 0;
  for (i = 0; i < n; i++) {
    if (mask && !mask[i])
      continue;
    U[row] = est->T1[0] * x1[2 * i] + est->T1[2];
    U[row + count] = est->T1[4] * x1[2 * i + 1] + est->T1[5];
    U[row + 2 * count] = est->T2[0] * x2[2 * i] + est->T2[2];
    U[row + 3 * count] = est->T2[4] * x2[2 * i + 1] + est->T2[5];
    for (a = 0; a < 2; a++)
      *largest = fmax(*largest, fmax(fabs(x1[2 * i + a]), fabs(x2[2 * i + a])));
    row++;
  }
}

fm_status fmi_affine_fit(size_t n, const double *x1, const double *x2,
                         const unsigned char *mask, double rank_tolerance,
                         fmi_normalized_F *est, fmi_affine_report *report)
{
  double s[4], Vt[16], T[2][9], superb[3], rounding, largest, *U;
  size_t i, count = 0;
  for (i = 0; i < n; i++)
    count += !mask || mask[i];
  if (count < 4 || !common_normalisation(n, x1, x2, mask, T))
    return FM_EDEGENERATE;
  memcpy(est->T1, T[0], sizeof est->T1);
  memcpy(est->T2, T[1], sizeof est->T2);
  U = count <= SIZE_MAX / (4 * sizeof *U) ? malloc(4 * count * sizeof *U)
                                          : NULL;
  if (!U)
    return FM_ENOMEM;
  centred_rows(n, x1, x2, mask, est, count, U, &largest);
  /* The SVD of the centred matches, not the eigenvalues of their scatter
   * matrix: those are accurate only to eps times the largest, which puts
   * the rank test at sqrt(eps). */
  if (LAPACKE_dgesvd(LAPACK_COL_MAJOR, 'N', 'A', (lapack_int)count, 4, U,
                     (lapack_int)count, s, NULL, 1, Vt, 4, superb) != 0) {
    free(U);
    return FM_ENUMERIC;
  }
  free(U);
  /* The hyperplane is unique when the centred matches span three
   * dimensions beyond rounding (the errors of the coordinates relative to
   * their spread, and of the decomposition). */
  rounding = FMI_AFFINE_ROUNDING * DBL_EPSILON *
             (sqrt((double)count) + largest * est->T1[0]);
  report->kappa = s[2] > 0 ? (s[0] / s[2]) * (s[0] / s[2]) : HUGE_VAL;
  report->spread = s[2] / sqrt((double)count) / est->T1[0];
  if (!(s[2] > fmax(rank_tolerance, rounding) * s[0]))
    return FM_EDEGENERATE;
  /* The normal (c, d, a, b): the right singular vector of the smallest
   * singular value, row 3 of Vt (column-major: Vt[3 + 4 j]). */
  memset(est->F, 0, sizeof est->F);
  est->F[6] = Vt[3];
  est->F[7] = Vt[7];
  est->F[2] = Vt[11];
  est->F[5] = Vt[15]; /* e = 0: the plane passes through the centroid */
  return FM_OK;
}

fm_status fmi_affine_denormalize(const fmi_normalized_F *est, double F[9])
{
  fm_status status = fmi_denormalize(est->T1, est->T2, est->F, F);
  int k;
  /* Exact zeros (not -0 from the products) where the form has them. */
  for (k = 0; k < 5; k++)
    if (k != 2)
      F[k] = 0;
  return status;
}

fm_status fmi_affine_estimate(fm_estimator *self, fm_result *r,
                              fmi_normalized_F *est)
{
  fmi_affine_report report;
  fm_status status = fmi_affine_fit(
      r->n, r->x1, r->x2, NULL,
      self->options[FMI_EST_RANK_TOLERANCE].real, est, &report);
  if (status == FM_ENUMERIC || status == FM_ENOMEM) {
    fmi_message_set(self->message, status == FM_ENOMEM
                    ? "out of memory" : "LAPACK failed on the matches");
    return status;
  }
  if (status != FM_OK) {
    fmi_message_set(self->message, "the %zu matches leave the affine F "
                    "undetermined: they span fewer than three dimensions of "
                    "R^4 (a scene plane, or too few distinct matches; "
                    "Sect. 5.3)", r->n);
    return status;
  }
  r->kappa = report.kappa;
  r->count = 1;
  if (fmi_affine_denormalize(est, r->F[0]) != FM_OK) {
    fmi_message_set(self->message, "method 'affine' returned F = 0");
    return FM_EDEGENERATE;
  }
  return FM_OK;
}
