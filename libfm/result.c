/* Reading a result. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

void fm_result_free(fm_result *self)
{
  if (!self)
    return;
  free(self->x1);
  free(self->x2);
  free(self->cov1);
  free(self->cov2);
  free(self->inliers);
  free(self->weights);
  free(self->uncertainty);
  free(self);
}

void fm_result_get_F(const fm_result *self, double F[9])
{
  if (self && F)
    memcpy(F, self->F[0], 9 * sizeof *F);
}

int fm_result_solution_count(const fm_result *self)
{
  return self ? self->count : 0;
}

fm_status fm_result_get_solution(const fm_result *self, int k, double F[9])
{
  if (!self || !F || k < 0 || k >= self->count)
    return FM_EINVAL;
  memcpy(F, self->F[k], 9 * sizeof *F);
  return FM_OK;
}

void fm_result_get_epipoles(const fm_result *self, double e1[3], double e2[3])
{
  if (self && e1)
    memcpy(e1, self->e1, 3 * sizeof *e1);
  if (self && e2)
    memcpy(e2, self->e2, 3 * sizeof *e2);
}

size_t fm_result_match_count(const fm_result *self)
{
  return self ? self->n : 0;
}

/* Distance of match i under the estimate; the set of kinds was checked. */
static double residual(const fm_result *self, fm_distance d, size_t i)
{
  const double *p1 = &self->x1[2 * i], *p2 = &self->x2[2 * i];
  switch (d) {
  case FM_DISTANCE_ALGEBRAIC: return fmi_algebraic(self->F[0], p1, p2);
  case FM_DISTANCE_SYMMETRIC: return fmi_symmetric(self->F[0], p1, p2);
  case FM_DISTANCE_MAX_EPIPOLAR: return fmi_max_epipolar(self->F[0], p1, p2);
  case FM_DISTANCE_SAMPSON: break;
  }
  return fmi_sampson(self->F[0], p1, p2);
}

static int valid_distance(fm_distance d)
{
  return (int)d >= 0 && (int)d < FM_DISTANCE_COUNT;
}

fm_status fm_result_get_residuals(const fm_result *self, fm_distance distance,
                                  double *out)
{
  size_t i;
  if (!self || !out || !valid_distance(distance))
    return FM_EINVAL;
  for (i = 0; i < self->n; i++)
    out[i] = residual(self, distance, i);
  return FM_OK;
}

fm_status fm_result_residual_stats(const fm_result *self,
                                   fm_distance distance, double *mean,
                                   double *rms, double *max)
{
  double sum = 0, sum2 = 0, big = 0;
  size_t i;
  if (!self || !valid_distance(distance))
    return FM_EINVAL;
  for (i = 0; i < self->n; i++) {
    double a = fabs(residual(self, distance, i));
    sum += a;
    sum2 += a * a;
    if (a > big)
      big = a;
  }
  if (mean)
    *mean = self->n ? sum / (double)self->n : 0;
  if (rms)
    *rms = self->n ? sqrt(sum2 / (double)self->n) : 0;
  if (max)
    *max = big;
  return FM_OK;
}

double fm_result_condition_number(const fm_result *self)
{
  return self ? self->kappa : NAN;
}

const char *fm_result_method(const fm_result *self)
{
  return self ? self->method_name : "";
}

const char *fm_result_normalization(const fm_result *self)
{
  return self ? self->normalization_name : "";
}

int fm_result_option_read(const fm_result *self, const char *name)
{
  return self && name ? fmi_options_read(self->options, name) : -1;
}

const char *fm_result_criterion(const fm_result *self)
{
  return self ? self->criterion_name : "";
}

const char *fm_result_optimizer(const fm_result *self)
{
  if (!self)
    return "";
  return self->refine.algorithm ? self->refine.algorithm : self->optimizer_name;
}

/* Whether the result holds a minimisation's report: method nonlinear's,
 * or the robust methods' refinement of their inliers. */
static int refined(const fm_result *self)
{
  return self->method == FMI_METHOD_NONLINEAR || self->refine.ran;
}

fm_status fm_result_termination(const fm_result *self)
{
  if (!self)
    return FM_EINVAL;
  return refined(self) ? self->refine.termination : FM_OK;
}

int fm_result_iterations(const fm_result *self)
{
  return self ? self->refine.iterations : 0;
}

int fm_result_evaluations(const fm_result *self)
{
  return self ? self->refine.evaluations : 0;
}

int fm_result_map_switches(const fm_result *self)
{
  return self ? self->refine.map_switches : 0;
}

double fm_result_initial_cost(const fm_result *self)
{
  return self && refined(self) ? self->refine.initial_cost : NAN;
}

double fm_result_cost(const fm_result *self)
{
  return self && refined(self) ? self->refine.cost : NAN;
}

/* ---- the robust methods ------------------------------------------------ */

fm_status fm_result_get_inliers(const fm_result *self, unsigned char *mask)
{
  size_t i;
  if (!self || (!mask && self->n > 0))
    return FM_EINVAL;
  for (i = 0; i < self->n; i++)
    mask[i] = self->inliers ? self->inliers[i] : 1;
  return FM_OK;
}

size_t fm_result_inlier_count(const fm_result *self)
{
  size_t i, count = 0;
  if (!self)
    return 0;
  for (i = 0; i < self->n; i++)
    count += self->inliers ? self->inliers[i] : 1;
  return count;
}

fm_status fm_result_get_weights(const fm_result *self, double *weights)
{
  size_t i;
  if (!self || (!weights && self->n > 0))
    return FM_EINVAL;
  for (i = 0; i < self->n; i++)
    weights[i] = self->weights ? self->weights[i]
                 : self->inliers ? self->inliers[i] : 1;
  return FM_OK;
}

double fm_result_sigma(const fm_result *self)
{
  return self ? self->sigma : NAN;
}

long long fm_result_samples(const fm_result *self)
{
  return self ? self->samples : 0;
}

long long fm_result_degenerate_samples(const fm_result *self)
{
  return self ? self->degenerate_samples : 0;
}

const char *fm_result_stop_reason(const fm_result *self)
{
  return self ? self->stop_reason : "";
}

const char *fm_result_warning(const fm_result *self)
{
  return self ? self->warning : "";
}
