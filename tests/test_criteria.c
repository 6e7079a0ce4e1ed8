/* The criteria of the nonlinear methods: residuals as documented, gradients
 * with respect to F equal to finite differences, and the optimal correction
 * (the reprojection criterion's foot point) feasible, locally optimal and
 * globally optimal against a brute-force search. */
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
  pb->idx = NULL;
  pb->T1 = pb->T2 = NULL;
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
    d = fmi_optimal_correction(s.F, x, c1, c2, y);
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

/* ---- brute force: the nearest pair of corresponding epipolar lines ------ */

/* Squared distance of x to the line l in the metric of covariance c:
 * (l^T x)^2 / (n^T c n) with n the line's normal. */
static double line_distance2(const double l[3], const double x[2],
                             const double c[3])
{
  double v = l[0] * x[0] + l[1] * x[1] + l[2];
  return v * v / (c[0] * l[0] * l[0] + 2 * c[1] * l[0] * l[1] +
                  c[2] * l[1] * l[1]);
}

/* The squared distance of the match to the pair of corresponding epipolar
 * lines whose line in image `image` passes through its epipole e and the
 * point m at angle theta on the circle of radius rho about the match's
 * point there: e x m and F m (image 1), or F^T m and e x m (image 2). */
static double pair_cost(const double F[9], const double e[3], int image,
                        double theta, double rho, const double x[4],
                        const double c1[3], const double c2[3])
{
  const double *p = image == 1 ? &x[0] : &x[2];
  const double m[3] = {p[0] + rho * cos(theta), p[1] + rho * sin(theta), 1};
  double own[3], other[3], Ft[9];
  own[0] = e[1] * m[2] - e[2] * m[1];
  own[1] = e[2] * m[0] - e[0] * m[2];
  own[2] = e[0] * m[1] - e[1] * m[0];
  if (image == 1) {
    fmi_mul3v(F, m, other);
    return line_distance2(own, &x[0], c1) + line_distance2(other, &x[2], c2);
  }
  fmi_transpose3(F, Ft);
  fmi_mul3v(Ft, m, other);
  return line_distance2(other, &x[0], c1) + line_distance2(own, &x[2], c2);
}

/* The minimum over the pencil of the pairs of lines that pass within
 * distance bound (in the metric) of both points, which holds the global
 * minimum when it is below bound^2: a grid over the circle of radius
 * rho >= bound about the point, in each image (one pencil is a projective
 * image of the other, so a narrow basin in one is wide in the other), and
 * golden-section search in every grid minimum. */
#define GRID 720
static double brute_force_distance2(const double F[9], const double x[4],
                                    const double c1[3], const double c2[3],
                                    double bound)
{
  const double two_pi = 6.28318530717958647692, h = two_pi / GRID;
  const double golden = 0.38196601125010515;
  double e1[3], e2[3], cost[GRID], best = HUGE_VAL;
  int image, k, it;
  if (fm_epipoles(F, e1, e2) != FM_OK)
    return NAN;
  for (image = 1; image <= 2; image++) {
    const double *e = image == 1 ? e1 : e2, *c = image == 1 ? c1 : c2;
    /* sqrt of a bound on the covariance's largest eigenvalue. */
    double rho = bound * sqrt(fmax(c[0], c[2]) + fabs(c[1]));
    for (k = 0; k < GRID; k++)
      cost[k] = pair_cost(F, e, image, k * h, rho, x, c1, c2);
    for (k = 0; k < GRID; k++) {
      double a = (k - 1) * h, b = (k + 1) * h, u, v, fu, fv;
      if (!(cost[k] < cost[(k + GRID - 1) % GRID] &&
            cost[k] <= cost[(k + 1) % GRID]))
        continue;
      u = a + golden * (b - a);
      v = b - golden * (b - a);
      fu = pair_cost(F, e, image, u, rho, x, c1, c2);
      fv = pair_cost(F, e, image, v, rho, x, c1, c2);
      for (it = 0; it < 60; it++)
        if (fu < fv) {
          b = v; v = u; fv = fu;
          u = a + golden * (b - a);
          fu = pair_cost(F, e, image, u, rho, x, c1, c2);
        } else {
          a = u; u = v; fu = fv;
          v = b - golden * (b - a);
          fv = pair_cost(F, e, image, v, rho, x, c1, c2);
        }
      best = fmin(best, fmin(fmin(fu, fv), cost[k]));
    }
  }
  return best;
}

/* (u - v)^T c^-1 (u - v) for 2-vectors. */
static double mahalanobis2(const double u[2], const double v[2],
                           const double c[3])
{
  double dx = u[0] - v[0], dy = u[1] - v[1];
  return (c[2] * dx * dx - 2 * c[1] * dx * dy + c[0] * dy * dy) /
         (c[0] * c[2] - c[1] * c[1]);
}

/* The correction's distance equals the brute-force minimum on 24 000
 * matches of three motions, from small noise to outliers (residuals of
 * hundreds of pixels), with isotropic and anisotropic covariances, and is
 * the distance to its foot point, which lies on the variety. */
static void correction_is_global(void)
{
  static scene s;
  const double sigmas[4] = {1, 30, 100, 10}, outliers[4] = {0, 0.3, 0.5, 1};
  int kind, config, failures = 0, total = 0;
  double worst = 0;
  for (kind = 0; kind < 3; kind++)
    for (config = 0; config < 4; config++) {
      size_t i;
      CHECK(make_scene(&s, (scene_kind)kind, 2000, sigmas[config],
                       outliers[config], 100 + 4 * kind + config));
      for (i = 0; i < s.n; i++) {
        const double x[4] = {s.x1[2 * i], s.x1[2 * i + 1], s.x2[2 * i],
                             s.x2[2 * i + 1]};
        const double iso[3] = {1, 0, 1};
        const double aniso[3] = {0.5 + (double)(i % 7), 0.3 * (double)(i % 3),
                                 4 - 0.4 * (double)(i % 5)};
        const double *c1 = i % 2 ? aniso : iso, *c2 = i % 3 ? iso : aniso;
        double y[4], d = fmi_optimal_correction(s.F, x, c1, c2, y);
        double ref = brute_force_distance2(s.F, x, c1, c2,
                                           2 * fabs(d) + 1e-9);
        double excess = (d * d - ref) / fmax(ref, 1e-12);
        double foot = mahalanobis2(&x[0], &y[0], c1) +
                      mahalanobis2(&x[2], &y[2], c2);
        total++;
        if (!(fabs(excess) <= 1e-7) ||
            !(fabs(foot - d * d) <= 1e-7 * d * d + 1e-20) ||
            !(fabs(fmi_algebraic(s.F, &y[0], &y[2])) <=
              1e-12 * (1 + y[0] * y[0] + y[1] * y[1] + y[2] * y[2] +
                       y[3] * y[3])))
          failures++;
        if (excess > worst)
          worst = excess;
      }
    }
  if (failures)
    fprintf(stderr, "correction: %d of %d matches away from the global "
            "minimum, up to %.3g %% above it\n", failures, total,
            100 * worst);
  CHECK(total >= 20000);
  CHECK(failures == 0);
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
  correction_is_global();
  return test_finish("test_criteria");
}
