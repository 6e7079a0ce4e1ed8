/* Camera matrices from F, Appendix A.2.1 of the review in libfm's
 * convention x2^T F x1 = 0: P1 = [I | 0] and
 * P2 = [[e2]_x F + e2 v^T | lambda e2] with F^T e2 = 0. Every pair of the
 * family has F as its fundamental matrix; the family is the projective
 * ambiguity of A.1 (12 - 1 parameters of a 4 x 4 homography minus those
 * that fix P1). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

fm_status fm_cameras_from_F(const double F[9], const double v[3],
                            double lambda, double P1[12], double P2[12])
{
  const double zero[3] = {0, 0, 0};
  double e2[3], S[9], M[9];
  int i, j;
  if (!F || !P1 || !P2)
    return FM_EINVAL;
  if (!v)
    v = zero;
  if (!fmi_all_finite(9, F) || !fmi_all_finite(3, v) || !isfinite(lambda) ||
      lambda == 0)
    return FM_EINVAL;
  if (fm_epipoles(F, NULL, e2) != FM_OK)
    return FM_EDEGENERATE;
  fmi_skew(e2, S);
  fmi_mul3(S, F, M);
  for (i = 0; i < 3; i++) {
    for (j = 0; j < 3; j++) {
      P1[4 * i + j] = i == j;
      P2[4 * i + j] = M[3 * i + j] + e2[i] * v[j];
    }
    P1[4 * i + 3] = 0;
    P2[4 * i + 3] = lambda * e2[i];
  }
  return FM_OK;
}

fm_status fm_cameras_canonical(const double F[9], double P1[12],
                               double P2[12])
{
  return fm_cameras_from_F(F, NULL, 1, P1, P2);
}

fm_status fm_cameras_orient(const double P1[12], double P2[12], size_t n,
                            const double *x1, const double *x2)
{
  unsigned char *flags;
  double *X;
  size_t i, behind = 0, front = 0;
  fm_status status;
  int k;
  if (!P1 || !P2 || (n > 0 && (!x1 || !x2)))
    return FM_EINVAL;
  if (n > SIZE_MAX / (4 * sizeof *X))
    return FM_ENOMEM;
  X = malloc((n ? n : 1) * 4 * sizeof *X);
  flags = malloc(n ? n : 1);
  status = X && flags ? fm_triangulate(P1, P2, FM_TRIANGULATE_LINEAR, n, x1,
                                       x2, X, NULL, flags)
                      : FM_ENOMEM;
  for (i = 0; status == FM_OK && i < n; i++) {
    if (flags[i] & FM_POINT_UNDETERMINED)
      continue;
    if (flags[i] & FM_POINT_BEHIND)
      behind++;
    else
      front++;
  }
  if (status == FM_OK && behind > front)
    for (k = 0; k < 12; k++)
      P2[k] = -P2[k];
  free(X);
  free(flags);
  return status;
}
