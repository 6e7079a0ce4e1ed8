/* The criteria of the nonlinear methods: residuals as documented, gradients
 * with respect to F equal to finite differences, and the optimal correction
 * (the reprojection criterion's foot point) feasible and locally optimal. */
#include <string.h>

#include "test.h"
#include "scenes.h"
#include "internal.h"

static const int criteria[] = {FMI_CRIT_EPIPOLAR, FMI_CRIT_SAMPSON,
                               FMI_CRIT_REPROJECTION};

/* A problem over a noisy scene, with or without per-match covariances. */
static void problem_of(const scene *s, int criterion, const double *cov,
                       fmi_problem *pb)
{
  pb->n = s->n;
  pb->x1 = s->x1;
  pb->x2 = s->x2;
  pb->cov1 = cov;
  pb->cov2 = cov ? cov + 3 * s->n : NULL;
  pb->var1 = 1.7;
  pb->var2 = 0.6;
  pb->criterion = criterion;
}

static void gradients_match_finite_differences(const double *cov)
{
  static scene s;
  double F[9];
  size_t i;
  int c, k, e;
  CHECK(make_scene(&s, SCENE_GENERAL, 12, 2, 0, 7));
  memcpy(F, s.F, sizeof F);
  F[4] += 2e-7; /* off the truth, so that residuals are not tiny */
  for (c = 0; c < 3; c++) {
    fmi_problem pb;
    problem_of(&s, criteria[c], cov, &pb);
    for (i = 0; i < s.n; i++) {
      double res[2], grad[18];
      int count = fmi_criterion_residuals(&pb, F, i, res, grad);
      CHECK(count == fmi_criterion_residual_count(criteria[c]));
      for (e = 0; e < 9; e++) {
        double Fp[9], Fm[9], rp[2], rm[2], h = 1e-7 * fmax(fabs(F[e]), 1e-3);
        memcpy(Fp, F, sizeof Fp);
        memcpy(Fm, F, sizeof Fm);
        Fp[e] += h;
        Fm[e] -= h;
        fmi_criterion_residuals(&pb, Fp, i, rp, NULL);
        fmi_criterion_residuals(&pb, Fm, i, rm, NULL);
        for (k = 0; k < count; k++) {
          double fd = (rp[k] - rm[k]) / (2 * h);
          CHECK_NEAR(grad[9 * k + e], fd, 1e-5 * (fabs(fd) + 1));
        }
      }
    }
  }
}

/* With unit covariances the criteria are the documented pixel distances. */
static void residuals_are_distances(void)
{
  static scene s;
  fmi_problem pb;
  size_t i;
  CHECK(make_scene(&s, SCENE_GENERAL, 20, 1.5, 0, 8));
  problem_of(&s, FMI_CRIT_SAMPSON, NULL, &pb);
  pb.var1 = pb.var2 = 1;
  for (i = 0; i < s.n; i++) {
    double res[2], sym;
    fmi_criterion_residuals(&pb, s.F, i, res, NULL);
    CHECK_NEAR(fabs(res[0]), fmi_sampson(s.F, &s.x1[2 * i], &s.x2[2 * i]),
               1e-12);
    pb.criterion = FMI_CRIT_EPIPOLAR;
    fmi_criterion_residuals(&pb, s.F, i, res, NULL);
    sym = fmi_symmetric(s.F, &s.x1[2 * i], &s.x2[2 * i]);
    CHECK_NEAR(sqrt((res[0] * res[0] + res[1] * res[1]) / 2), sym, 1e-12);
    pb.criterion = FMI_CRIT_SAMPSON;
  }
}

/* The foot point lies on the variety, the distance is that of x to it, and
 * no nearby point of the variety is closer. */
static void optimal_correction(void)
{
  static scene s;
  const double c1[3] = {1, 0, 1}, c2[3] = {2.0, 0.3, 0.5};
  size_t i;
  CHECK(make_scene(&s, SCENE_FORWARD, 30, 3, 0, 9));
  for (i = 0; i < s.n; i++) {
    const double x[4] = {s.x1[2 * i], s.x1[2 * i + 1], s.x2[2 * i],
                         s.x2[2 * i + 1]};
    double y[4], d, dist2, det2 = c2[0] * c2[2] - c2[1] * c2[1];
    int trial;
    d = fmi_optimal_correction(s.F, x, c1, c2, 30, y);
    CHECK_NEAR(fmi_algebraic(s.F, &y[0], &y[2]) /
                   hypot(hypot(y[0], y[1]), hypot(y[2], y[3])), 0, 1e-13);
    /* |d|^2 = (x - y)^T W (x - y), W = blockdiag(c1^-1, c2^-1). */
    dist2 = (x[0] - y[0]) * (x[0] - y[0]) + (x[1] - y[1]) * (x[1] - y[1]) +
            ((x[2] - y[2]) * (x[2] - y[2]) * c2[2] -
             2 * c2[1] * (x[2] - y[2]) * (x[3] - y[3]) +
             (x[3] - y[3]) * (x[3] - y[3]) * c2[0]) / det2;
    CHECK_NEAR(d * d, dist2, 1e-9 * (1 + dist2));
    CHECK(d * fmi_algebraic(s.F, &x[0], &x[2]) >= 0); /* the sign of c(x) */
    /* Points of the variety near y: move y, then back onto the variety
     * along image 2 (solve the linear constraint for x2's coordinate). */
    for (trial = 0; trial < 8; trial++) {
      double z[4], g[3], alt;
      memcpy(z, y, sizeof z);
      z[trial % 4] += (trial < 4 ? 1 : -1) * 0.05;
      g[0] = s.F[0] * z[0] + s.F[1] * z[1] + s.F[2];
      g[1] = s.F[3] * z[0] + s.F[4] * z[1] + s.F[5];
      g[2] = s.F[6] * z[0] + s.F[7] * z[1] + s.F[8];
      if (fabs(g[1]) < 1e-12)
        continue;
      z[3] = -(g[0] * z[2] + g[2]) / g[1];
      alt = (x[0] - z[0]) * (x[0] - z[0]) + (x[1] - z[1]) * (x[1] - z[1]) +
            ((x[2] - z[2]) * (x[2] - z[2]) * c2[2] -
             2 * c2[1] * (x[2] - z[2]) * (x[3] - z[3]) +
             (x[3] - z[3]) * (x[3] - z[3]) * c2[0]) / det2;
      CHECK(alt >= dist2 - 1e-9);
    }
  }
}

int main(void)
{
  static double cov[6 * 12];
  size_t i;
  gradients_match_finite_differences(NULL);
  for (i = 0; i < 2 * 12; i++) {
    cov[3 * i] = 0.5 + 0.1 * (double)(i % 5);
    cov[3 * i + 1] = 0.05 * (double)(i % 3) - 0.05;
    cov[3 * i + 2] = 1.5 - 0.07 * (double)(i % 4);
  }
  gradients_match_finite_differences(cov);
  residuals_are_distances();
  optimal_correction();
  return test_finish("test_criteria");
}
