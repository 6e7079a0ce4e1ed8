/* The criteria of the nonlinear methods, per match: residuals and their
 * gradients with respect to the nine entries of F (row-major), in the
 * metric of each match's covariances, so that they read in pixels (or in
 * standard deviations with user covariances) whatever coordinates the
 * optimiser works in.
 *   epipolar:     d1 = r / |h|_1, d2 = r / |g|_2, eqs. (15)-(16)
 *   sampson:      r / sqrt(|h|_1^2 + |g|_2^2), eq. (21)
 *   reprojection: signed distance to the epipolar variety, eqs. (22)-(23)
 * with r = x2^T F x1, h = (F^T x2)_{1,2}, g = (F x1)_{1,2} and
 * |v|_k^2 = v^T Lambda_k v. */
#include <math.h>
#include <string.h>

#include "internal.h"

int fmi_criterion_residual_count(int criterion)
{
  return criterion == FMI_CRIT_EPIPOLAR ? 2 : 1;
}

/* The covariances of match i (xx, xy, yy). */
static void covariances(const fmi_problem *pb, size_t i, double c1[3],
                        double c2[3])
{
  if (pb->cov1) {
    size_t j = fmi_problem_match(pb, i);
    memcpy(c1, &pb->cov1[3 * j], 3 * sizeof *c1);
    memcpy(c2, &pb->cov2[3 * j], 3 * sizeof *c2);
  } else {
    c1[0] = c1[2] = pb->var1;
    c2[0] = c2[2] = pb->var2;
    c1[1] = c2[1] = 0;
  }
}

static double quad(const double c[3], const double v[2], double lv[2])
{
  lv[0] = c[0] * v[0] + c[1] * v[1];
  lv[1] = c[1] * v[0] + c[2] * v[1];
  return v[0] * lv[0] + v[1] * lv[1];
}

/* d(r / sqrt(q)) = dr / sqrt(q) - r dq / (2 q^1.5), for the 9 entries:
 * dr = x2h x1h^T, dq = dqh + dqg with dqh_{jk} = 2 x2h_j (Lambda1 h)_k for
 * k < 2 and dqg_{jk} = 2 (Lambda2 g)_j x1h_k for j < 2. */
static void ratio_gradient(const double x1h[3], const double x2h[3], double r,
                           double q, const double lh[2], double wh,
                           const double lg[2], double wg, double grad[9])
{
  double s = 1 / sqrt(q), t = r / (q * sqrt(q));
  int j, k;
  for (j = 0; j < 3; j++)
    for (k = 0; k < 3; k++) {
      double dq = 0;
      if (k < 2)
        dq += 2 * wh * x2h[j] * lh[k];
      if (j < 2)
        dq += 2 * wg * lg[j] * x1h[k];
      grad[3 * j + k] = x2h[j] * x1h[k] * s - 0.5 * t * dq;
    }
}

int fmi_criterion_residuals(const fmi_problem *pb, const double F[9], size_t i,
                            double res[2], double grad[18])
{
  double x1h[3], x2h[3], c1[3], c2[3], h[2], g[2], lh[2], lg[2], qh, qg, r;
  fmi_problem_points(pb, i, x1h, x2h);
  x1h[2] = x2h[2] = 1;
  covariances(pb, i, c1, c2);
  if (pb->criterion == FMI_CRIT_REPROJECTION) {
    const double x[4] = {x1h[0], x1h[1], x2h[0], x2h[1]};
    double y[4];
    res[0] = fmi_optimal_correction(F, x, c1, c2, y);
    if (grad) {
      /* Envelope theorem: d s / dF = y2h y1h^T / |grad c(y)|, the foot
       * point held fixed. */
      const double y1h[3] = {y[0], y[1], 1}, y2h[3] = {y[2], y[3], 1};
      double gy[2], hy[2], ly[2], my[2], q;
      int j, k;
      hy[0] = F[0] * y2h[0] + F[3] * y2h[1] + F[6];
      hy[1] = F[1] * y2h[0] + F[4] * y2h[1] + F[7];
      gy[0] = F[0] * y1h[0] + F[1] * y1h[1] + F[2];
      gy[1] = F[3] * y1h[0] + F[4] * y1h[1] + F[5];
      q = quad(c1, hy, ly) + quad(c2, gy, my);
      for (j = 0; j < 3; j++)
        for (k = 0; k < 3; k++)
          grad[3 * j + k] = q > 0 ? y2h[j] * y1h[k] / sqrt(q) : 0;
    }
    return 1;
  }
  h[0] = F[0] * x2h[0] + F[3] * x2h[1] + F[6];
  h[1] = F[1] * x2h[0] + F[4] * x2h[1] + F[7];
  g[0] = F[0] * x1h[0] + F[1] * x1h[1] + F[2];
  g[1] = F[3] * x1h[0] + F[4] * x1h[1] + F[5];
  r = x2h[0] * g[0] + x2h[1] * g[1] + F[6] * x1h[0] + F[7] * x1h[1] + F[8];
  qh = quad(c1, h, lh);
  qg = quad(c2, g, lg);
  if (pb->criterion == FMI_CRIT_SAMPSON) {
    double q = qh + qg;
    res[0] = q > 0 ? r / sqrt(q) : 0;
    if (grad) {
      if (q > 0)
        ratio_gradient(x1h, x2h, r, q, lh, 1, lg, 1, grad);
      else
        memset(grad, 0, 9 * sizeof *grad);
    }
    return 1;
  }
  /* Epipolar: distance of x1 to F^T x2, and of x2 to F x1. */
  res[0] = qh > 0 ? r / sqrt(qh) : 0;
  res[1] = qg > 0 ? r / sqrt(qg) : 0;
  if (grad) {
    memset(grad, 0, 18 * sizeof *grad);
    if (qh > 0)
      ratio_gradient(x1h, x2h, r, qh, lh, 1, lg, 0, grad);
    if (qg > 0)
      ratio_gradient(x1h, x2h, r, qg, lh, 0, lg, 1, grad + 9);
  }
  return 2;
}

double fmi_epipolar_weight(const fmi_problem *pb, const double F[9], size_t i)
{
  double x1[2], x2[2], c1[3], c2[3], h[2], g[2], lv[2], qh, qg;
  fmi_problem_points(pb, i, x1, x2);
  covariances(pb, i, c1, c2);
  h[0] = F[0] * x2[0] + F[3] * x2[1] + F[6];
  h[1] = F[1] * x2[0] + F[4] * x2[1] + F[7];
  g[0] = F[0] * x1[0] + F[1] * x1[1] + F[2];
  g[1] = F[3] * x1[0] + F[4] * x1[1] + F[5];
  qh = quad(c1, h, lv);
  qg = quad(c2, g, lv);
  /* A match at an epipole has no line there: it carries no weight. */
  return qh > 0 && qg > 0 ? sqrt(1 / qh + 1 / qg) : 0;
}

double fmi_criterion_cost(const fmi_problem *pb, const double F[9])
{
  double sum = 0, res[2];
  size_t i;
  for (i = 0; i < pb->n; i++) {
    int k, count = fmi_criterion_residuals(pb, F, i, res, NULL);
    for (k = 0; k < count; k++)
      sum += res[k] * res[k];
  }
  return sum;
}
