/* Scenes shared by the tests. */
#include <math.h>

#include "scenes.h"
#include "internal.h"

/* Fills s with n matches (n <= 2000) of the given kind; returns 0 on
 * failure. */
int make_scene(scene *s, scene_kind kind, size_t n, double sigma,
                      double outliers, long long seed)
{
  fm_synth *g = fm_synth_new();
  int ok;
  if (!g)
    return 0;
  fm_synth_set_int(g, "n", (long long)n);
  fm_synth_set_double(g, "sigma", sigma);
  fm_synth_set_double(g, "outliers", outliers);
  fm_synth_set_int(g, "seed", seed);
  if (kind == SCENE_FORWARD) {
    fm_synth_set_double(g, "baseline-x", 0.15);
    fm_synth_set_double(g, "baseline-y", -0.1);
    fm_synth_set_double(g, "baseline-z", 1.0);
    fm_synth_set_double(g, "pan", 2);
  } else if (kind == SCENE_SIDEWAYS) {
    fm_synth_set_double(g, "baseline-x", 1);
    fm_synth_set_double(g, "baseline-y", 0);
    fm_synth_set_double(g, "baseline-z", 0);
    fm_synth_set_double(g, "pan", 0);
    fm_synth_set_double(g, "tilt", 0);
    fm_synth_set_double(g, "roll", 0);
  }
  s->n = n;
  ok = n <= 2000 &&
       fm_synth_generate(g, s->x1, s->x2, s->inlier, NULL, s->F) == FM_OK &&
       fm_synth_cameras(g, s->P1, s->P2, NULL) == FM_OK;
  fm_synth_free(g);
  return ok;
}

/* max |A - B| over the nine entries, after aligning the sign of B to A
 * (both unit norm). */
double F_distance(const double A[9], const double B[9])
{
  double plus = 0, minus = 0;
  int i;
  for (i = 0; i < 9; i++) {
    double dp = fabs(A[i] - B[i]), dm = fabs(A[i] + B[i]);
    if (dp > plus)
      plus = dp;
    if (dm > minus)
      minus = dm;
  }
  return plus < minus ? plus : minus;
}

/* Estimates F with the given method and normalisation; returns the status
 * and the result in *r (NULL on failure). */
fm_status estimate_with(const char *method, const char *norm,
                               size_t n, const double *x1, const double *x2,
                               fm_result **r)
{
  fm_estimator *e = fm_estimator_new();
  fm_status s;
  if (!e)
    return FM_ENOMEM;
  fm_estimator_set_string(e, "method", method);
  fm_estimator_set_string(e, "normalization", norm);
  s = fm_estimate(e, n, x1, x2, r);
  fm_estimator_free(e);
  return s;
}

double truth_error(const double F[9], const scene *clean)
{
  double sum = 0;
  size_t i;
  for (i = 0; i < clean->n; i++) {
    double d = fmi_symmetric(F, &clean->x1[2 * i], &clean->x2[2 * i]);
    sum += d * d;
  }
  return sqrt(sum / (double)clean->n);
}

void scene_project(const double P[12], const double X[3], double x[2])
{
  double h[3];
  int i;
  for (i = 0; i < 3; i++)
    h[i] = P[4 * i] * X[0] + P[4 * i + 1] * X[1] + P[4 * i + 2] * X[2] +
           P[4 * i + 3];
  x[0] = h[0] / h[2];
  x[1] = h[1] / h[2];
}
