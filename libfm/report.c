/* The report of a result: its fields, in one list that every front end
 * writes (fmatrix --json, Octave's info), and the clock that times
 * fm_estimate. */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "internal.h"

double fmi_seconds_now(void)
{
  struct timespec t;
  if (clock_gettime(CLOCK_MONOTONIC, &t) != 0)
    return NAN;
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* The visitor, and room for per-match values (n doubles). */
typedef struct report {
  fm_report_visitor visit;
  void *context;
  double *buffer;
} report;

static void emit(const report *rep, fm_report_kind kind, const char *name,
                 const char *text, long long integer, size_t count,
                 const double *values)
{
  fm_report_item item;
  item.kind = kind;
  item.name = name;
  item.text = text;
  item.integer = integer;
  item.count = count;
  item.values = values;
  rep->visit(rep->context, &item);
}

static void begin(const report *rep, const char *name)
{
  emit(rep, FM_REPORT_BEGIN, name, NULL, 0, 0, NULL);
}

static void end(const report *rep)
{
  emit(rep, FM_REPORT_END, NULL, NULL, 0, 0, NULL);
}

static void string(const report *rep, const char *name, const char *text)
{
  emit(rep, FM_REPORT_STRING, name, text, 0, 0, NULL);
}

static void integer(const report *rep, const char *name, long long value)
{
  emit(rep, FM_REPORT_INTEGER, name, NULL, value, 0, NULL);
}

static void number(const report *rep, const char *name, double value)
{
  emit(rep, FM_REPORT_NUMBER, name, NULL, 0, 1, &value);
}

static void vector(const report *rep, fm_report_kind kind, const char *name,
                   size_t count, const double *values)
{
  emit(rep, kind, name, NULL, 0, count, values);
}

/* A homogeneous epipole and its pixel position (none at infinity). */
static void epipole(const report *rep, const char *name, const double e[3])
{
  begin(rep, name);
  vector(rep, FM_REPORT_VECTOR, "homogeneous", 3, e);
  if (e[2] != 0) {
    const double p[2] = {e[0] / e[2], e[1] / e[2]};
    vector(rep, FM_REPORT_VECTOR, "pixel", 2, p);
  } else {
    emit(rep, FM_REPORT_NULL, "pixel", NULL, 0, 0, NULL);
  }
  end(rep);
}

/* How the minimisation went (method nonlinear, and the final refinement
 * of lmeds and ransac). */
static void refinement(const report *rep, const fm_result *r)
{
  if (!fm_result_criterion(r)[0]) {
    emit(rep, FM_REPORT_NULL, "refinement", NULL, 0, 0, NULL);
    return;
  }
  begin(rep, "refinement");
  string(rep, "criterion", fm_result_criterion(r));
  string(rep, "optimizer", fm_result_optimizer(r));
  string(rep, "termination", fm_status_string(fm_result_termination(r)));
  integer(rep, "termination_code", (long long)fm_result_termination(r));
  integer(rep, "iterations", fm_result_iterations(r));
  integer(rep, "evaluations", fm_result_evaluations(r));
  integer(rep, "map_switches", fm_result_map_switches(r));
  number(rep, "initial_cost", fm_result_initial_cost(r));
  number(rep, "cost", fm_result_cost(r));
  end(rep);
}

/* Every distance of fm_distance, by its name with '_' for '-'. */
static void residuals(const report *rep, const fm_result *r)
{
  int k;
  begin(rep, "residuals");
  for (k = 0; k < FM_DISTANCE_COUNT; k++) {
    double mean, rms, max;
    char name[32], *p;
    snprintf(name, sizeof name, "%s", fm_distance_name((fm_distance)k));
    for (p = name; *p; p++)
      if (*p == '-')
        *p = '_';
    fm_result_residual_stats(r, (fm_distance)k, &mean, &rms, &max);
    fm_result_get_residuals(r, (fm_distance)k, rep->buffer);
    begin(rep, name);
    number(rep, "mean", mean);
    number(rep, "rms", rms);
    number(rep, "max", max);
    vector(rep, FM_REPORT_VECTOR, "per_match", r->n, rep->buffer);
    end(rep);
  }
  end(rep);
}

/* The robust methods' outputs (every match an inlier of weight 1 for the
 * others). */
static void robust(const report *rep, const fm_result *r)
{
  size_t i;
  for (i = 0; i < r->n; i++)
    rep->buffer[i] = r->inliers ? r->inliers[i] != 0 : 1;
  vector(rep, FM_REPORT_FLAGS, "inliers", r->n, rep->buffer);
  integer(rep, "inlier_count", (long long)fm_result_inlier_count(r));
  fm_result_get_weights(r, rep->buffer);
  vector(rep, FM_REPORT_VECTOR, "weights", r->n, rep->buffer);
  number(rep, "sigma", r->sigma);
  integer(rep, "samples", r->samples);
  integer(rep, "degenerate_samples", r->degenerate_samples);
  string(rep, "stop_reason", r->stop_reason);
  string(rep, "warning", r->warning);
}

/* The degeneracy diagnosis (Sect. 5.2): GRIC of F and of a homography. */
static void gric(const report *rep, const fm_result *r)
{
  double gric_F, gric_H, sigma;
  fm_result_get_gric(r, &gric_F, &gric_H, &sigma);
  begin(rep, "gric");
  number(rep, "F", gric_F);
  number(rep, "homography", gric_H);
  number(rep, "sigma", sigma);
  string(rep, "preferred", fm_result_prefers_homography(r) ? "homography"
                                                           : "F");
  end(rep);
}

static void null_field(const report *rep, const char *name)
{
  emit(rep, FM_REPORT_NULL, name, NULL, 0, 0, NULL);
}

/* One epipole's status, covariances and 95 % ellipse (Sect. 3.8). */
static void epipole_uncertainty(const report *rep, const fm_result *r,
                                const char *name, int image)
{
  double c[4], h[9], centre[2], axes[2], angle;
  begin(rep, name);
  string(rep, "status",
         fm_epipole_status_name(fm_result_epipole_status(r, image)));
  if (fm_result_get_epipole_covariance(r, image, c) == FM_OK)
    vector(rep, FM_REPORT_SQUARE, "covariance", 2, c);
  else
    null_field(rep, "covariance");
  fm_result_get_epipole_covariance_homogeneous(r, image, h);
  vector(rep, FM_REPORT_SQUARE, "homogeneous_covariance", 3, h);
  if (fm_result_epipole_ellipse(r, image, 0.95, centre, axes, &angle) ==
      FM_OK) {
    begin(rep, "ellipse");
    number(rep, "probability", 0.95);
    vector(rep, FM_REPORT_VECTOR, "center", 2, centre);
    vector(rep, FM_REPORT_VECTOR, "axes", 2, axes);
    number(rep, "angle", angle);
    end(rep);
  } else {
    null_field(rep, "ellipse");
  }
  end(rep);
}

/* Option uncertainty (Sect. 3.8): NULL without it. */
static void uncertainty(const report *rep, const fm_result *r)
{
  double cov[81], mean[9], cov_p[49];
  int map[3];
  if (fm_result_get_F_covariance(r, cov, mean) != FM_OK) {
    null_field(rep, "uncertainty");
    return;
  }
  begin(rep, "uncertainty");
  string(rep, "method", fm_result_uncertainty(r));
  number(rep, "sigma", fm_result_uncertainty_sigma(r));
  integer(rep, "runs", fm_result_uncertainty_runs(r));
  integer(rep, "failures", fm_result_uncertainty_failures(r));
  begin(rep, "F");
  vector(rep, FM_REPORT_F_COVARIANCE, "covariance", 81, cov);
  if (fm_result_uncertainty_runs(r) > 0)
    vector(rep, FM_REPORT_MATRIX, "mean", 1, mean);
  else
    null_field(rep, "mean");
  end(rep);
  if (fm_result_get_parameter_covariance(r, cov_p, map) == FM_OK) {
    const double m[3] = {map[0], map[1], map[2]};
    begin(rep, "parameters");
    vector(rep, FM_REPORT_SQUARE, "covariance", 7, cov_p);
    vector(rep, FM_REPORT_VECTOR, "map", 3, m);
    end(rep);
  } else {
    null_field(rep, "parameters");
  }
  begin(rep, "epipoles");
  epipole_uncertainty(rep, r, "image1", 1);
  epipole_uncertainty(rep, r, "image2", 2);
  end(rep);
  end(rep);
}

/* Every option as the estimate read it, named with '_' for '-'. */
static void options(const report *rep, const fm_result *r)
{
  size_t count, i;
  const fmi_option_def *defs = fmi_options_table(FM_TABLE_ESTIMATOR, &count);
  begin(rep, "options");
  for (i = 0; i < count; i++) {
    const fmi_option_value *v = &r->options[i];
    char name[64], choice[64], *p;
    snprintf(name, sizeof name, "%s", defs[i].name);
    for (p = name; *p; p++)
      if (*p == '-')
        *p = '_';
    switch (defs[i].type) {
    case FM_OPTION_CHOICE:
      string(rep, name, fmi_option_choice_name(&defs[i], v->integer, choice,
                                               sizeof choice));
      break;
    case FM_OPTION_BOOL:
      emit(rep, FM_REPORT_BOOL, name, NULL, v->integer != 0, 0, NULL);
      break;
    case FM_OPTION_INT:
      integer(rep, name, v->integer);
      break;
    case FM_OPTION_DOUBLE:
      number(rep, name, v->real);
      break;
    }
  }
  end(rep);
}

/* The fields, in the order of the report: the one list to extend. */
static void fields(const report *rep, const fm_result *r)
{
  begin(rep, NULL);
  string(rep, "version", fm_version_string());
  string(rep, "convention", "x2^T F x1 = 0");
  string(rep, "method", r->method_name);
  string(rep, "normalization", r->normalization_name);
  integer(rep, "seed", r->options[FMI_EST_SEED].integer);
  integer(rep, "n", (long long)r->n);
  vector(rep, FM_REPORT_MATRIX, "F", 1, r->F[0]);
  vector(rep, FM_REPORT_MATRICES, "solutions", (size_t)r->count, r->F[0]);
  begin(rep, "epipoles");
  epipole(rep, "image1", r->e1);
  epipole(rep, "image2", r->e2);
  end(rep);
  number(rep, "condition_number", r->kappa);
  refinement(rep, r);
  residuals(rep, r);
  robust(rep, r);
  gric(rep, r);
  uncertainty(rep, r);
  options(rep, r);
  begin(rep, "timing");
  number(rep, "estimate_seconds", r->seconds);
  end(rep);
  end(rep);
}

fm_status fm_result_report(const fm_result *result, fm_report_visitor visit,
                           void *context)
{
  report rep;
  if (!result || !visit)
    return FM_EINVAL;
  rep.visit = visit;
  rep.context = context;
  rep.buffer = malloc((result->n ? result->n : 1) * sizeof *rep.buffer);
  if (!rep.buffer)
    return FM_ENOMEM;
  fields(&rep, result);
  free(rep.buffer);
  return FM_OK;
}
