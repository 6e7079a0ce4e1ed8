/* The optimal correction of a match (Sect. 3.6, App. A.3.3): the point pair
 * (y1, y2) nearest to the observation (x1, x2) in the metric of its
 * covariances that satisfies y2^T F y1 = 0 exactly, i.e. the foot point on
 * the epipolar variety in R^4. Its distance is the reprojection error of
 * eq. (22) with the structure optimised out, eq. (23). */
#include <math.h>

#include "internal.h"

/* c = y2^T F y1 and its gradient in (y1, y2): (F^T y2)_{1,2}, (F y1)_{1,2}. */
static double constraint(const double F[9], const double y[4], double grad[4])
{
  double g0 = F[0] * y[0] + F[1] * y[1] + F[2];
  double g1 = F[3] * y[0] + F[4] * y[1] + F[5];
  double g2 = F[6] * y[0] + F[7] * y[1] + F[8];
  grad[0] = F[0] * y[2] + F[3] * y[3] + F[6];
  grad[1] = F[1] * y[2] + F[4] * y[3] + F[7];
  grad[2] = g0;
  grad[3] = g1;
  return y[2] * g0 + y[3] * g1 + g2;
}

/* Lambda grad for the block-diagonal covariance (cov1, cov2 as xx, xy, yy),
 * and grad^T Lambda grad. */
static double metric_apply(const double c1[3], const double c2[3],
                           const double grad[4], double out[4])
{
  out[0] = c1[0] * grad[0] + c1[1] * grad[1];
  out[1] = c1[1] * grad[0] + c1[2] * grad[1];
  out[2] = c2[0] * grad[2] + c2[1] * grad[3];
  out[3] = c2[1] * grad[2] + c2[2] * grad[3];
  return grad[0] * out[0] + grad[1] * out[1] + grad[2] * out[2] +
         grad[3] * out[3];
}

double fmi_optimal_correction(const double F[9], const double x[4],
                              const double c1[3], const double c2[3],
                              int max_iterations, double y[4])
{
  double grad[4], lg[4], q = 0, c;
  int it, k;
  for (k = 0; k < 4; k++)
    y[k] = x[k];
  /* Linearise the constraint at the current y and take the nearest point
   * of the linearised variety to x: the first step is the Sampson
   * correction (analytic), the fixed point satisfies the exact optimality
   * conditions x - y ~ Lambda grad c(y), c(y) = 0. */
  for (it = 0; it < max_iterations; it++) {
    double step = 0, size = 0, mu;
    c = constraint(F, y, grad);
    q = metric_apply(c1, c2, grad, lg);
    if (!(q > 0))
      break;
    mu = (c + grad[0] * (x[0] - y[0]) + grad[1] * (x[1] - y[1]) +
          grad[2] * (x[2] - y[2]) + grad[3] * (x[3] - y[3])) / q;
    for (k = 0; k < 4; k++) {
      double next = x[k] - mu * lg[k];
      step += (next - y[k]) * (next - y[k]);
      size += next * next;
      y[k] = next;
    }
    if (step <= 1e-30 * (1 + size))
      break;
  }
  c = constraint(F, y, grad);
  q = metric_apply(c1, c2, grad, lg);
  /* Signed distance: (x - y) along the normal, in the metric. */
  if (!(q > 0))
    return 0;
  return ((x[0] - y[0]) * grad[0] + (x[1] - y[1]) * grad[1] +
          (x[2] - y[2]) * grad[2] + (x[3] - y[3]) * grad[3]) / sqrt(q);
}
