/* libFuzzer target: every estimator entry point (fm_estimate,
 * fm_estimate_weighted and the result getters) with any method, arbitrary
 * option settings and arbitrary doubles: raw bit patterns, or a synthetic
 * scene of up to 2000 matches edited with NaN, infinities, huge, tiny and
 * subnormal values, duplicates, collinear points and rescaling.
 * Invariants: a failure gives no result and a message; a success gives a
 * finite F of unit norm with its largest entry positive, and consistent
 * counts. The harness caps the work options (max-iterations,
 * max-evaluations, threads) so that a run takes milliseconds: slowness by
 * request is not a hang. */
#include <float.h>
#include <math.h>

#include "fmatrix.h"
#include "fuzz_input.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define MAX_MATCHES 2000

static const char *const methods[] = {"7point", "8point", "8point-fixed",
                                      "rank2", "nonlinear", "lmeds",
                                      "m-estimator", "ransac"};

/* Text values worth trying for an option: its default, each allowed choice
 * and the ends of its range come from the table; the rest is raw. */
static void set_option(fm_estimator *e, fuzz_input *in)
{
  size_t count = fm_options_count(FM_TABLE_ESTIMATOR);
  const char *name = fm_options_name(FM_TABLE_ESTIMATOR, fuzz_byte(in) % count);
  char text[64];
  switch (fuzz_byte(in) % 3) {
  case 0:
    fuzz_string(in, text, sizeof text);
    fm_estimator_set_string(e, name, text);
    break;
  case 1:
    fm_estimator_set_double(e, name, fuzz_double(in));
    break;
  default:
    fm_estimator_set_int(e, name, fuzz_int(in) % 4096);
  }
}

static void cap_int(fm_estimator *e, const char *name, long long most)
{
  long long v;
  if (fm_estimator_get_int(e, name, &v) == FM_OK && (v > most || v == 0))
    FUZZ_ASSERT(fm_estimator_set_int(e, name, most) == FM_OK);
}

static fm_estimator *configured_estimator(fuzz_input *in)
{
  fm_estimator *e = fm_estimator_new();
  unsigned k, settings;
  FUZZ_ASSERT(e != NULL);
  FUZZ_ASSERT(fm_estimator_set_string(
                  e, "method",
                  methods[fuzz_byte(in) % (sizeof methods / sizeof *methods)]) ==
              FM_OK);
  settings = fuzz_byte(in) % 6;
  for (k = 0; k < settings; k++)
    set_option(e, in);
  cap_int(e, "max-iterations", 3000);
  cap_int(e, "max-evaluations", 300);
  cap_int(e, "threads", 2);
  return e;
}

/* A value that breaks something: the input picks which. */
static double special_value(fuzz_input *in, const double *x, size_t count)
{
  static const double specials[] = {0.0, -0.0, 1e300, -1e300, 1e154, 3e-154,
                                    DBL_MIN, 5e-324, DBL_MAX, 1e8};
  unsigned pick = fuzz_byte(in) % 14;
  if (pick < 10)
    return specials[pick];
  if (pick == 10)
    return NAN;
  if (pick == 11)
    return fuzz_byte(in) & 1 ? INFINITY : -INFINITY;
  if (pick == 12)
    return x[fuzz_u16(in) % count]; /* a duplicate coordinate */
  return fuzz_double(in);
}

/* A scene from fm_synth, then edits chosen by the input. Returns n. */
static size_t synthetic_matches(fuzz_input *in, double *x1, double *x2)
{
  fm_synth *s = fm_synth_new();
  size_t n = fuzz_u16(in) % (MAX_MATCHES + 1), i;
  unsigned edits, k;
  double scale;
  FUZZ_ASSERT(s != NULL);
  if (n == 0)
    n = 1 + fuzz_byte(in) % 12; /* small n: below and at the minimums */
  fm_synth_set_int(s, "n", (long long)n);
  fm_synth_set_double(s, "sigma", (fuzz_byte(in) % 20) / 4.0);
  fm_synth_set_double(s, "outliers", (fuzz_byte(in) % 11) / 10.0);
  fm_synth_set_int(s, "seed", fuzz_byte(in));
  if (fm_synth_generate(s, x1, x2, NULL, NULL, NULL) != FM_OK)
    n = 0;
  fm_synth_free(s);
  if (n == 0)
    return 0;
  switch (fuzz_byte(in) % 5) {
  case 1: /* every match the first one */
    for (i = 1; i < n; i++) {
      memcpy(x1 + 2 * i, x1, 2 * sizeof *x1);
      memcpy(x2 + 2 * i, x2, 2 * sizeof *x2);
    }
    break;
  case 2: /* the points of image 1 on a line */
    for (i = 0; i < n; i++)
      x1[2 * i + 1] = 0.5 * x1[2 * i] + 3;
    break;
  case 3: /* rescaled */
    scale = ldexp(1.0, (int)(fuzz_byte(in) % 200) - 100) *
            (fuzz_byte(in) & 1 ? 1e100 : 1e-100);
    for (i = 0; i < 2 * n; i++) {
      x1[i] *= scale;
      x2[i] *= scale;
    }
    break;
  default:
    break;
  }
  edits = fuzz_byte(in) % 8;
  for (k = 0; k < edits; k++) {
    double *x = fuzz_byte(in) & 1 ? x2 : x1;
    x[fuzz_u16(in) % (2 * n)] = special_value(in, x, 2 * n);
  }
  return n;
}

/* Raw doubles: whatever the rest of the input holds, 32 bytes a match. */
static size_t raw_matches(fuzz_input *in, double *x1, double *x2)
{
  size_t n = fuzz_left(in) / 32, i;
  if (n > MAX_MATCHES)
    n = MAX_MATCHES;
  for (i = 0; i < n; i++) {
    x1[2 * i] = fuzz_double(in);
    x1[2 * i + 1] = fuzz_double(in);
    x2[2 * i] = fuzz_double(in);
    x2[2 * i + 1] = fuzz_double(in);
  }
  return n;
}

static void check_F(const double F[9])
{
  double norm = 0, largest = 0;
  int i;
  for (i = 0; i < 9; i++) {
    FUZZ_ASSERT(isfinite(F[i]));
    norm += F[i] * F[i];
    if (fabs(F[i]) > fabs(largest))
      largest = F[i];
  }
  FUZZ_ASSERT(fabs(sqrt(norm) - 1) < 1e-9 && largest > 0);
}

/* Every getter of a result, checked where the API promises something. */
static void check_result(const fm_result *r, size_t n)
{
  double F[9], e1[3], e2[3], mean, rms, max;
  double *values = malloc((n ? n : 1) * sizeof *values);
  unsigned char *mask = malloc(n ? n : 1);
  int k, count = fm_result_solution_count(r);
  FUZZ_ASSERT(values && mask);
  fm_result_get_F(r, F);
  check_F(F);
  FUZZ_ASSERT(count >= 1 && count <= FM_MAX_SOLUTIONS);
  for (k = 0; k < count; k++) {
    FUZZ_ASSERT(fm_result_get_solution(r, k, F) == FM_OK);
    check_F(F);
  }
  FUZZ_ASSERT(fm_result_get_solution(r, count, F) == FM_EINVAL);
  fm_result_get_epipoles(r, e1, e2);
  FUZZ_ASSERT(fm_result_match_count(r) == n);
  for (k = 0; k < 3; k++) {
    FUZZ_ASSERT(fm_result_get_residuals(r, (fm_distance)k, values) == FM_OK);
    FUZZ_ASSERT(fm_result_residual_stats(r, (fm_distance)k, &mean, &rms,
                                         &max) == FM_OK);
  }
  FUZZ_ASSERT(fm_result_get_inliers(r, mask) == FM_OK);
  FUZZ_ASSERT(fm_result_inlier_count(r) <= n);
  FUZZ_ASSERT(fm_result_get_weights(r, values) == FM_OK);
  FUZZ_ASSERT(fm_result_samples(r) >= fm_result_degenerate_samples(r));
  fm_result_condition_number(r);
  FUZZ_ASSERT(fm_result_method(r) && fm_result_normalization(r) &&
              fm_result_criterion(r) && fm_result_optimizer(r) &&
              fm_result_stop_reason(r) && fm_result_warning(r));
  fm_result_termination(r);
  fm_result_iterations(r);
  fm_result_evaluations(r);
  fm_result_map_switches(r);
  fm_result_initial_cost(r);
  fm_result_cost(r);
  fm_result_sigma(r);
  free(values);
  free(mask);
}

/* Covariances: a fixed positive definite one with raw edits. */
static void covariances(fuzz_input *in, size_t n, double *cov)
{
  size_t i;
  unsigned edits = fuzz_byte(in) % 4, k;
  for (i = 0; i < n; i++) {
    cov[3 * i] = 1;
    cov[3 * i + 1] = 0.25;
    cov[3 * i + 2] = 2;
  }
  for (k = 0; k < edits && n > 0; k++)
    cov[fuzz_u16(in) % (3 * n)] = special_value(in, cov, 3 * n);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  static double x1[2 * MAX_MATCHES], x2[2 * MAX_MATCHES];
  static double cov1[3 * MAX_MATCHES], cov2[3 * MAX_MATCHES];
  fuzz_input in = fuzz_input_of(data, size);
  fm_estimator *e = configured_estimator(&in);
  fm_result *r = NULL;
  unsigned mode = fuzz_byte(&in);
  size_t n = mode & 1 ? raw_matches(&in, x1, x2)
                      : synthetic_matches(&in, x1, x2);
  fm_status st;
  if (mode & 2) {
    covariances(&in, n, cov1);
    covariances(&in, n, cov2);
    st = fm_estimate_weighted(e, n, x1, x2, cov1, cov2, &r);
  } else {
    st = fm_estimate(e, n, x1, x2, &r);
  }
  if (st < 0) {
    FUZZ_ASSERT(r == NULL);
    FUZZ_ASSERT(fm_estimator_message(e)[0] != '\0');
  } else {
    FUZZ_ASSERT(r != NULL);
    check_result(r, n);
  }
  fm_result_free(r);
  fm_estimator_free(e);
  return 0;
}
