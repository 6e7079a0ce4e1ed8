/* Every public function takes NULL for any pointer argument without
 * crashing: it returns FM_EINVAL, or the neutral value its header
 * documents, and writes nothing. */
#include <string.h>

#include "test.h"
#include "scenes.h"

static void synth_functions(void)
{
  fm_synth *g = fm_synth_new();
  double P[12], F[9], x[20], v;
  long long k;
  char buf[16];
  CHECK_STATUS(fm_synth_cameras(NULL, P, P, F), FM_EINVAL);
  CHECK_STATUS(fm_synth_cameras(NULL, NULL, NULL, NULL), FM_EINVAL);
  CHECK_STATUS(fm_synth_generate(NULL, x, x, NULL, NULL, NULL), FM_EINVAL);
  CHECK_STATUS(fm_synth_set_double(NULL, "sigma", 1), FM_EINVAL);
  CHECK_STATUS(fm_synth_set_int(NULL, "n", 10), FM_EINVAL);
  CHECK_STATUS(fm_synth_set_string(NULL, "n", "10"), FM_EINVAL);
  CHECK_STATUS(fm_synth_get_double(NULL, "sigma", &v), FM_EINVAL);
  CHECK_STATUS(fm_synth_get_int(NULL, "n", &k), FM_EINVAL);
  CHECK_STATUS(fm_synth_get_string(NULL, "n", buf, sizeof buf), FM_EINVAL);
  CHECK(fm_synth_message(NULL) != NULL);
  CHECK(fm_synth_match_count(NULL) == 0);
  CHECK(g != NULL);
  /* The object given, any other pointer NULL. */
  CHECK_STATUS(fm_synth_cameras(g, NULL, NULL, NULL), FM_OK);
  CHECK_STATUS(fm_synth_set_double(g, NULL, 1), FM_EINVAL);
  CHECK_STATUS(fm_synth_set_int(g, NULL, 1), FM_EINVAL);
  CHECK_STATUS(fm_synth_set_string(g, NULL, "1"), FM_EINVAL);
  CHECK_STATUS(fm_synth_set_string(g, "n", NULL), FM_EINVAL);
  CHECK_STATUS(fm_synth_get_double(g, NULL, &v), FM_EINVAL);
  CHECK_STATUS(fm_synth_get_double(g, "sigma", NULL), FM_EINVAL);
  CHECK_STATUS(fm_synth_get_int(g, NULL, &k), FM_EINVAL);
  CHECK_STATUS(fm_synth_get_int(g, "n", NULL), FM_EINVAL);
  CHECK_STATUS(fm_synth_get_string(g, NULL, buf, sizeof buf), FM_EINVAL);
  CHECK_STATUS(fm_synth_get_string(g, "n", NULL, 16), FM_EINVAL);
  CHECK_STATUS(fm_synth_generate(g, NULL, x, NULL, NULL, NULL), FM_EINVAL);
  CHECK_STATUS(fm_synth_generate(g, x, NULL, NULL, NULL, NULL), FM_EINVAL);
  fm_synth_free(g);
  fm_synth_free(NULL);
}

static void estimator_functions(void)
{
  fm_estimator *e = fm_estimator_new();
  fm_result *r = NULL;
  double x[16] = {0}, v;
  long long k;
  char buf[16];
  CHECK(fm_estimator_copy(NULL) == NULL);
  CHECK(fm_estimator_message(NULL) != NULL);
  CHECK_STATUS(fm_estimator_set_double(NULL, "tolerance", 1e-8), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_int(NULL, "seed", 1), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_string(NULL, "method", "rank2"), FM_EINVAL);
  CHECK_STATUS(fm_estimator_get_double(NULL, "tolerance", &v), FM_EINVAL);
  CHECK_STATUS(fm_estimator_get_int(NULL, "seed", &k), FM_EINVAL);
  CHECK_STATUS(fm_estimator_get_string(NULL, "seed", buf, sizeof buf),
               FM_EINVAL);
  CHECK_STATUS(fm_estimate(NULL, 8, x, x, &r), FM_EINVAL);
  CHECK(r == NULL);
  CHECK_STATUS(fm_estimate_weighted(NULL, 8, x, x, NULL, NULL, &r),
               FM_EINVAL);
  CHECK(e != NULL);
  CHECK_STATUS(fm_estimator_set_double(e, NULL, 1), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_int(e, NULL, 1), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_string(e, NULL, "1"), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_string(e, "method", NULL), FM_EINVAL);
  CHECK_STATUS(fm_estimator_get_double(e, NULL, &v), FM_EINVAL);
  CHECK_STATUS(fm_estimator_get_double(e, "tolerance", NULL), FM_EINVAL);
  CHECK_STATUS(fm_estimator_get_int(e, NULL, &k), FM_EINVAL);
  CHECK_STATUS(fm_estimator_get_int(e, "seed", NULL), FM_EINVAL);
  CHECK_STATUS(fm_estimator_get_string(e, NULL, buf, sizeof buf), FM_EINVAL);
  CHECK_STATUS(fm_estimator_get_string(e, "seed", NULL, 16), FM_EINVAL);
  CHECK_STATUS(fm_estimate(e, 8, NULL, x, &r), FM_EINVAL);
  CHECK_STATUS(fm_estimate(e, 8, x, NULL, &r), FM_EINVAL);
  CHECK_STATUS(fm_estimate(e, 8, x, x, NULL), FM_EINVAL);
  fm_estimator_free(e);
  fm_estimator_free(NULL);
}

static void result_functions(void)
{
  double F[9] = {0}, e1[3] = {0}, e2[3] = {0}, out[4], m, rms, mx;
  fm_result_free(NULL);
  fm_result_get_F(NULL, F);
  fm_result_get_epipoles(NULL, e1, e2);
  CHECK(fm_result_solution_count(NULL) == 0);
  CHECK_STATUS(fm_result_get_solution(NULL, 0, F), FM_EINVAL);
  CHECK(fm_result_match_count(NULL) == 0);
  CHECK_STATUS(fm_result_get_residuals(NULL, FM_DISTANCE_SAMPSON, out),
               FM_EINVAL);
  CHECK_STATUS(fm_result_residual_stats(NULL, FM_DISTANCE_SAMPSON, &m, &rms,
                                        &mx), FM_EINVAL);
  CHECK(isnan(fm_result_condition_number(NULL)));
  CHECK(fm_result_method(NULL) != NULL && fm_result_normalization(NULL));
  CHECK(fm_result_criterion(NULL) != NULL && fm_result_optimizer(NULL));
  CHECK_STATUS(fm_result_termination(NULL), FM_EINVAL);
  CHECK(fm_result_iterations(NULL) == 0 && fm_result_evaluations(NULL) == 0);
  CHECK(fm_result_map_switches(NULL) == 0);
  CHECK(isnan(fm_result_initial_cost(NULL)) && isnan(fm_result_cost(NULL)));
  {
    scene s;
    fm_result *r = NULL;
    CHECK(make_scene(&s, SCENE_GENERAL, 20, 0.5, 0, 1));
    CHECK_STATUS(estimate_with("8point", "isotropic", s.n, s.x1, s.x2, &r),
                 FM_OK);
    fm_result_get_F(r, NULL);
    fm_result_get_epipoles(r, NULL, NULL);
    CHECK_STATUS(fm_result_get_solution(r, 0, NULL), FM_EINVAL);
    CHECK_STATUS(fm_result_get_residuals(r, FM_DISTANCE_SAMPSON, NULL),
                 FM_EINVAL);
    CHECK_STATUS(fm_result_residual_stats(r, FM_DISTANCE_SAMPSON, NULL, NULL,
                                          NULL), FM_OK);
    fm_result_free(r);
  }
}

static void geometry_functions(void)
{
  const double F[9] = {0, 0, 0, 0, 0, -1, 0, 1, 0}, p[2] = {1, 2};
  const double K[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, t[3] = {1, 0, 0};
  double out[12], e[3];
  CHECK_STATUS(fm_epipoles(NULL, e, e), FM_EINVAL);
  CHECK_STATUS(fm_epipoles(F, NULL, NULL), FM_OK);
  CHECK_STATUS(fm_epipolar_lines(NULL, FM_IMAGE_1, 1, p, out), FM_EINVAL);
  CHECK_STATUS(fm_epipolar_lines(F, FM_IMAGE_1, 1, NULL, out), FM_EINVAL);
  CHECK_STATUS(fm_epipolar_lines(F, FM_IMAGE_1, 1, p, NULL), FM_EINVAL);
  CHECK(isnan(fm_point_line_distance(NULL, p)));
  CHECK(isnan(fm_point_line_distance(t, NULL)));
  CHECK_STATUS(fm_distances(NULL, FM_DISTANCE_SAMPSON, 1, p, p, out),
               FM_EINVAL);
  CHECK_STATUS(fm_distances(F, FM_DISTANCE_SAMPSON, 1, NULL, p, out),
               FM_EINVAL);
  CHECK_STATUS(fm_distances(F, FM_DISTANCE_SAMPSON, 1, p, NULL, out),
               FM_EINVAL);
  CHECK_STATUS(fm_distances(F, FM_DISTANCE_SAMPSON, 1, p, p, NULL),
               FM_EINVAL);
  CHECK_STATUS(fm_closest_singular(NULL, out), FM_EINVAL);
  CHECK_STATUS(fm_closest_singular(F, NULL), FM_EINVAL);
  CHECK_STATUS(fm_from_projections(NULL, out, out), FM_EINVAL);
  CHECK_STATUS(fm_from_projections(out, NULL, out), FM_EINVAL);
  CHECK_STATUS(fm_from_projections(out, out, NULL), FM_EINVAL);
  CHECK_STATUS(fm_from_motion(NULL, K, K, t, out), FM_EINVAL);
  CHECK_STATUS(fm_from_motion(K, NULL, K, t, out), FM_EINVAL);
  CHECK_STATUS(fm_from_motion(K, K, NULL, t, out), FM_EINVAL);
  CHECK_STATUS(fm_from_motion(K, K, K, NULL, out), FM_EINVAL);
  CHECK_STATUS(fm_from_motion(K, K, K, t, NULL), FM_EINVAL);
  CHECK_STATUS(fm_normalize_F(NULL, out), FM_EINVAL);
  CHECK_STATUS(fm_normalize_F(F, NULL), FM_EINVAL);
}

static void option_functions(void)
{
  CHECK(fm_options_find(FM_TABLE_ESTIMATOR, NULL) == -1);
  CHECK(fm_options_find(FM_TABLE_SYNTH, NULL) == -1);
  CHECK(fm_status_string(FM_OK) != NULL);
  CHECK(fm_version_string() != NULL);
}

int main(void)
{
  synth_functions();
  estimator_functions();
  result_functions();
  geometry_functions();
  option_functions();
  return test_finish("test_null");
}
