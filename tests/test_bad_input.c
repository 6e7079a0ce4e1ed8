/* The bad-input matrix: every estimation method against every class of
 * input that does not determine F (or is not an input at all), each with
 * its expected status; on failure no result and a message, never an F.
 * Then the other public functions against NULL, non-finite, huge and tiny
 * arguments. */
#include <float.h>
#include <string.h>

#include "test.h"
#include "scenes.h"

#define N 40

static const char *const methods[] = {"7point", "8point", "8point-fixed",
                                      "rank2", "nonlinear", "lmeds",
                                      "m-estimator", "ransac"};

/* An input class: fills x1, x2 (N matches, from a good scene) and says
 * how many matches to pass. */
typedef size_t (*input_class)(double *x1, double *x2);

static size_t none(double *x1, double *x2) { (void)x1; (void)x2; return 0; }
static size_t six(double *x1, double *x2) { (void)x1; (void)x2; return 6; }

static size_t with_nan(double *x1, double *x2)
{
  (void)x1;
  x2[13] = NAN;
  return N;
}

static size_t with_infinity(double *x1, double *x2)
{
  (void)x2;
  x1[0] = -INFINITY;
  return N;
}

static size_t beyond_range(double *x1, double *x2)
{
  (void)x2;
  x1[4] = 1e300;
  return N;
}

/* Points spread over 1e-200 px: their squares underflow. */
static size_t tiny_spread(double *x1, double *x2)
{
  size_t i;
  for (i = 0; i < 2 * N; i++) {
    x1[i] *= 1e-200;
    x2[i] *= 1e-200;
  }
  return N;
}

static size_t identical(double *x1, double *x2)
{
  size_t i;
  for (i = 1; i < N; i++) {
    memcpy(x1 + 2 * i, x1, 2 * sizeof *x1);
    memcpy(x2 + 2 * i, x2, 2 * sizeof *x2);
  }
  return N;
}

/* Both images' points on lines. */
static size_t collinear(double *x1, double *x2)
{
  size_t i;
  for (i = 0; i < N; i++) {
    x1[2 * i + 1] = 0.5 * x1[2 * i] + 3;
    x2[2 * i + 1] = -0.25 * x2[2 * i] + 100;
  }
  return N;
}

/* x2 = H x1 for every match: a plane, or a camera that only rotates. */
static size_t homography(double *x1, double *x2)
{
  static const double H[9] = {0.9, 0.1, 20, -0.05, 1.1, -7, 1e-4, 2e-4, 1};
  size_t i;
  for (i = 0; i < N; i++) {
    const double *p = x1 + 2 * i;
    double w = H[6] * p[0] + H[7] * p[1] + H[8];
    x2[2 * i] = (H[0] * p[0] + H[1] * p[1] + H[2]) / w;
    x2[2 * i + 1] = (H[3] * p[0] + H[4] * p[1] + H[5]) / w;
  }
  return N;
}

typedef struct matrix_row {
  const char *what;
  input_class make;
  fm_status expected;
} matrix_row;

static const matrix_row rows[] = {
  {"n = 0", none, FM_ETOOFEW},
  {"n = 6, below every method's minimum", six, FM_ETOOFEW},
  {"a NaN", with_nan, FM_ENONFINITE},
  {"an infinity", with_infinity, FM_ENONFINITE},
  {"a coordinate of 1e300", beyond_range, FM_EDEGENERATE},
  {"points spread over 1e-200 px", tiny_spread, FM_EDEGENERATE},
  {"identical matches", identical, FM_EDEGENERATE},
  {"collinear points", collinear, FM_EDEGENERATE},
  {"noise-free homography (plane, pure rotation)", homography, FM_EDEGENERATE},
};

static void check_row(const char *method, const matrix_row *row,
                      const scene *good)
{
  double x1[2 * N], x2[2 * N];
  fm_estimator *e = fm_estimator_new();
  fm_result *r = (fm_result *)&r; /* must come back NULL */
  size_t n;
  fm_status st;
  memcpy(x1, good->x1, sizeof x1);
  memcpy(x2, good->x2, sizeof x2);
  n = row->make(x1, x2);
  CHECK_STATUS(fm_estimator_set_string(e, "method", method), FM_OK);
  st = fm_estimate(e, n, x1, x2, &r);
  if (st != row->expected)
    fprintf(stderr, "%s, %s: status %d (%s), expected %d\n", method,
            row->what, st, fm_estimator_message(e), row->expected);
  CHECK_STATUS(st, row->expected);
  CHECK(r == NULL);
  CHECK(fm_estimator_message(e)[0] != '\0');
  fm_result_free(st == FM_OK ? r : NULL);
  fm_estimator_free(e);
}

/* NULL where the API documents it invalid. */
static void null_arguments(const scene *good)
{
  fm_estimator *e = fm_estimator_new();
  fm_result *r = NULL;
  double cov[3 * N];
  size_t i;
  for (i = 0; i < N; i++) {
    cov[3 * i] = cov[3 * i + 2] = 1;
    cov[3 * i + 1] = 0;
  }
  CHECK_STATUS(fm_estimate(NULL, N, good->x1, good->x2, &r), FM_EINVAL);
  CHECK_STATUS(fm_estimate(e, N, NULL, good->x2, &r), FM_EINVAL);
  CHECK_STATUS(fm_estimate(e, N, good->x1, NULL, &r), FM_EINVAL);
  CHECK_STATUS(fm_estimate(e, N, good->x1, good->x2, NULL), FM_EINVAL);
  /* covariances are read by method nonlinear only */
  CHECK_STATUS(fm_estimate_weighted(e, N, good->x1, good->x2, cov, cov, &r),
               FM_EINVAL);
  CHECK(r == NULL);
  CHECK_STATUS(fm_estimator_set_string(e, "method", "nonlinear"), FM_OK);
  cov[4] = -1;
  CHECK_STATUS(fm_estimate_weighted(e, N, good->x1, good->x2, cov, cov, &r),
               FM_EINVAL);
  CHECK(r == NULL);
  CHECK_STATUS(fm_estimator_set_string(NULL, "method", "8point"), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_string(e, NULL, "8point"), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_string(e, "method", NULL), FM_EINVAL);
  CHECK(fm_estimator_copy(NULL) == NULL);
  fm_estimator_free(NULL);
  fm_result_free(NULL);
  fm_estimator_free(e);
}

/* Geometry with NULL, non-finite and extreme matrices. */
static void geometry(void)
{
  static const double zero[9];
  const double nan_F[9] = {NAN, 0, 0, 0, 1, 0, 0, 0, 1};
  const double rank1[9] = {1, 2, 3, 2, 4, 6, 3, 6, 9};
  /* entries of a few hundred times the smallest double: 1 / max overflows */
  const double subnormal[9] = {8e-320, 8.1e-320, 8e-320, 8.1e-320, 8.1e-320,
                               8e-320, 0, 0, 2.4e-319};
  double out[9], e1[3], e2[3], norm = 0;
  int i;
  CHECK_STATUS(fm_epipoles(NULL, e1, e2), FM_EINVAL);
  CHECK_STATUS(fm_epipoles(nan_F, e1, e2), FM_EINVAL);
  CHECK_STATUS(fm_epipoles(rank1, e1, e2), FM_EDEGENERATE);
  CHECK_STATUS(fm_normalize_F(zero, out), FM_EDEGENERATE);
  CHECK_STATUS(fm_normalize_F(nan_F, out), FM_EINVAL);
  CHECK_STATUS(fm_normalize_F(subnormal, out), FM_OK);
  for (i = 0; i < 9; i++) {
    CHECK(isfinite(out[i]));
    norm += out[i] * out[i];
  }
  CHECK_NEAR(norm, 1, 1e-12);
  CHECK_STATUS(fm_closest_singular(NULL, out), FM_EINVAL);
  CHECK_STATUS(fm_closest_singular(nan_F, out), FM_EINVAL);
  CHECK_STATUS(fm_distances(nan_F, FM_DISTANCE_SAMPSON, 0, NULL, NULL, NULL),
               FM_EINVAL);
  CHECK(isnan(fm_point_line_distance(NULL, NULL)));
  CHECK(strcmp(fm_status_string((fm_status)12345), "unknown status") == 0);
}

/* Option values: every accepted value reads back as text that sets it
 * again, a subnormal one included. */
static void option_values(void)
{
  fm_estimator *e = fm_estimator_new();
  char text[64];
  double v;
  CHECK_STATUS(fm_estimator_set_double(e, "rank-tolerance", 1.4e-309), FM_OK);
  CHECK_STATUS(fm_estimator_get_string(e, "rank-tolerance", text, sizeof text),
               FM_OK);
  CHECK_STATUS(fm_estimator_set_string(e, "rank-tolerance", text), FM_OK);
  CHECK_STATUS(fm_estimator_get_double(e, "rank-tolerance", &v), FM_OK);
  CHECK(v == 1.4e-309);
  /* text that underflows to zero or overflows stays refused */
  CHECK_STATUS(fm_estimator_set_string(e, "rank-tolerance", "1e-400"),
               FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_string(e, "threshold", "1e400"), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_double(e, "threshold", NAN), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_string(e, "no-such-option", "1"), FM_EINVAL);
  fm_estimator_free(e);
}

int main(void)
{
  static scene good;
  size_t m, k;
  if (!make_scene(&good, SCENE_GENERAL, N, 0.5, 0, 3))
    return EXIT_FAILURE;
  for (m = 0; m < sizeof methods / sizeof *methods; m++)
    for (k = 0; k < sizeof rows / sizeof *rows; k++)
      check_row(methods[m], &rows[k], &good);
  null_arguments(&good);
  geometry();
  option_values();
  return test_finish("test_bad_input");
}
