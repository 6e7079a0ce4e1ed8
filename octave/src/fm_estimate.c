/* [F, inliers, info] = fm_estimate (x1, x2, name, value, ...)
 * [F, inliers, info] = fm_estimate (x1, x2, C1, C2, name, value, ...) */
#include <stdio.h>

#include "fm_mex.h"

static const char *const fn = "fm_estimate";

static mxArray *stats_struct(const fm_result *r, fm_distance d)
{
  static const char *fields[] = {"mean", "rms", "max", "per_match"};
  mxArray *s = mxCreateStructMatrix(1, 1, 4, fields);
  size_t n = fm_result_match_count(r);
  double mean, rms, max;
  mxArray *per = mxCreateDoubleMatrix(n, 1, mxREAL);
  fm_result_residual_stats(r, d, &mean, &rms, &max);
  fm_result_get_residuals(r, d, mxGetPr(per));
  mxSetField(s, 0, "mean", mxCreateDoubleScalar(mean));
  mxSetField(s, 0, "rms", mxCreateDoubleScalar(rms));
  mxSetField(s, 0, "max", mxCreateDoubleScalar(max));
  mxSetField(s, 0, "per_match", per);
  return s;
}

/* Method nonlinear: how the minimisation went; [] for linear methods. */
static mxArray *refinement_struct(const fm_result *r)
{
  static const char *fields[] = {"criterion", "optimizer", "termination",
                                 "termination_code", "iterations",
                                 "evaluations", "map_switches",
                                 "initial_cost", "cost"};
  mxArray *s;
  if (!fm_result_criterion(r)[0])
    return mxCreateDoubleMatrix(0, 0, mxREAL);
  s = mxCreateStructMatrix(1, 1, 9, fields);
  mxSetField(s, 0, "criterion", mxCreateString(fm_result_criterion(r)));
  mxSetField(s, 0, "optimizer", mxCreateString(fm_result_optimizer(r)));
  mxSetField(s, 0, "termination",
             mxCreateString(fm_status_string(fm_result_termination(r))));
  mxSetField(s, 0, "termination_code",
             mxCreateDoubleScalar(fm_result_termination(r)));
  mxSetField(s, 0, "iterations", mxCreateDoubleScalar(fm_result_iterations(r)));
  mxSetField(s, 0, "evaluations",
             mxCreateDoubleScalar(fm_result_evaluations(r)));
  mxSetField(s, 0, "map_switches",
             mxCreateDoubleScalar(fm_result_map_switches(r)));
  mxSetField(s, 0, "initial_cost",
             mxCreateDoubleScalar(fm_result_initial_cost(r)));
  mxSetField(s, 0, "cost", mxCreateDoubleScalar(fm_result_cost(r)));
  return s;
}

/* 3 x 3 x k array of the solutions. */
static mxArray *solutions_array(const fm_result *r)
{
  mwSize dims[3] = {3, 3, 0};
  mxArray *a;
  double *out;
  int k, i, j, count = fm_result_solution_count(r);
  dims[2] = (mwSize)count;
  a = mxCreateNumericArray(3, dims, mxDOUBLE_CLASS, mxREAL);
  out = mxGetPr(a);
  for (k = 0; k < count; k++) {
    double F[9];
    fm_result_get_solution(r, k, F);
    for (i = 0; i < 3; i++)
      for (j = 0; j < 3; j++)
        out[9 * k + i + 3 * j] = F[3 * i + j];
  }
  return a;
}

/* n x 1 logical: the inliers of the final F (every match for the
 * non-robust methods). */
static mxArray *inliers_array(const fm_result *r)
{
  size_t i, n = fm_result_match_count(r);
  mxArray *a = mxCreateLogicalMatrix(n, 1);
  mxLogical *out = mxGetLogicals(a);
  unsigned char *mask = mxMalloc(n ? n : 1);
  fm_result_get_inliers(r, mask);
  for (i = 0; i < n; i++)
    out[i] = mask[i] != 0;
  mxFree(mask);
  return a;
}

/* The robust methods' outputs, as in `fmatrix --json`. */
static void set_robust_fields(mxArray *info, const fm_result *r)
{
  mxArray *weights = mxCreateDoubleMatrix(fm_result_match_count(r), 1,
                                          mxREAL);
  fm_result_get_weights(r, mxGetPr(weights));
  mxSetField(info, 0, "inlier_count",
             mxCreateDoubleScalar((double)fm_result_inlier_count(r)));
  mxSetField(info, 0, "weights", weights);
  mxSetField(info, 0, "sigma", mxCreateDoubleScalar(fm_result_sigma(r)));
  mxSetField(info, 0, "samples",
             mxCreateDoubleScalar((double)fm_result_samples(r)));
  mxSetField(info, 0, "degenerate_samples",
             mxCreateDoubleScalar((double)fm_result_degenerate_samples(r)));
  mxSetField(info, 0, "stop_reason",
             mxCreateString(fm_result_stop_reason(r)));
  mxSetField(info, 0, "warning", mxCreateString(fm_result_warning(r)));
}

/* The degeneracy diagnosis, as in `fmatrix --json`. */
static mxArray *gric_struct(const fm_result *r)
{
  static const char *fields[] = {"F", "homography", "sigma", "preferred"};
  mxArray *s = mxCreateStructMatrix(1, 1, 4, fields);
  double gric_F, gric_H, sigma;
  fm_result_get_gric(r, &gric_F, &gric_H, &sigma);
  mxSetField(s, 0, "F", mxCreateDoubleScalar(gric_F));
  mxSetField(s, 0, "homography", mxCreateDoubleScalar(gric_H));
  mxSetField(s, 0, "sigma", mxCreateDoubleScalar(sigma));
  mxSetField(s, 0, "preferred",
             mxCreateString(fm_result_prefers_homography(r) ? "homography"
                                                            : "F"));
  return s;
}

/* The same fields as `fmatrix --json` (the inliers are the second
 * output). */
static mxArray *info_struct(const fm_estimator *e, const fm_result *r)
{
  static const char *fields[] = {"method", "normalization", "seed", "n",
                                 "solutions", "epipoles", "condition_number",
                                 "refinement", "residuals", "inlier_count",
                                 "weights", "sigma", "samples",
                                 "degenerate_samples", "stop_reason",
                                 "warning", "options", "gric"};
  static const char *epipole_fields[] = {"image1", "image2"};
  static const char *residual_fields[] = {"algebraic", "symmetric",
                                          "sampson", "max_epipolar"};
  mxArray *info = mxCreateStructMatrix(
      1, 1, (int)(sizeof fields / sizeof *fields), fields);
  mxArray *ep = mxCreateStructMatrix(1, 1, 2, epipole_fields);
  mxArray *res = mxCreateStructMatrix(1, 1, 4, residual_fields);
  size_t i, count = fm_options_count(FM_TABLE_ESTIMATOR);
  const char **names = mxMalloc(count * sizeof *names);
  mxArray *opts;
  double e1[3], e2[3];
  long long seed = 0;
  for (i = 0; i < count; i++)
    names[i] = fm_options_name(FM_TABLE_ESTIMATOR, i);
  fm_estimator_get_int(e, "seed", &seed);
  fm_result_get_epipoles(r, e1, e2);
  mxSetField(ep, 0, "image1", fmx_create_column(e1, 3));
  mxSetField(ep, 0, "image2", fmx_create_column(e2, 3));
  mxSetField(res, 0, "algebraic", stats_struct(r, FM_DISTANCE_ALGEBRAIC));
  mxSetField(res, 0, "symmetric", stats_struct(r, FM_DISTANCE_SYMMETRIC));
  mxSetField(res, 0, "sampson", stats_struct(r, FM_DISTANCE_SAMPSON));
  mxSetField(res, 0, "max_epipolar",
             stats_struct(r, FM_DISTANCE_MAX_EPIPOLAR));
  /* Options by their table names; '-' is not allowed in a field name. */
  opts = mxCreateStructMatrix(1, 1, 0, NULL);
  for (i = 0; i < count; i++) {
    char field[64], value[64], *p;
    long long flag = 0;
    double number = 0;
    int k;
    snprintf(field, sizeof field, "%s", names[i]);
    for (p = field; *p; p++)
      if (*p == '-')
        *p = '_';
    k = mxAddField(opts, field);
    switch (fm_options_type(FM_TABLE_ESTIMATOR, i)) {
    case FM_OPTION_CHOICE:
      fm_estimator_get_string(e, names[i], value, sizeof value);
      mxSetFieldByNumber(opts, 0, k, mxCreateString(value));
      break;
    case FM_OPTION_BOOL:
      fm_estimator_get_int(e, names[i], &flag);
      mxSetFieldByNumber(opts, 0, k, mxCreateLogicalScalar(flag != 0));
      break;
    default:
      fm_estimator_get_double(e, names[i], &number);
      mxSetFieldByNumber(opts, 0, k, mxCreateDoubleScalar(number));
      break;
    }
  }
  mxSetField(info, 0, "method", mxCreateString(fm_result_method(r)));
  mxSetField(info, 0, "normalization",
             mxCreateString(fm_result_normalization(r)));
  mxSetField(info, 0, "seed", mxCreateDoubleScalar((double)seed));
  mxSetField(info, 0, "n", mxCreateDoubleScalar((double)fm_result_match_count(r)));
  mxSetField(info, 0, "solutions", solutions_array(r));
  mxSetField(info, 0, "epipoles", ep);
  mxSetField(info, 0, "condition_number",
             mxCreateDoubleScalar(fm_result_condition_number(r)));
  mxSetField(info, 0, "refinement", refinement_struct(r));
  mxSetField(info, 0, "residuals", res);
  set_robust_fields(info, r);
  mxSetField(info, 0, "options", opts);
  mxSetField(info, 0, "gric", gric_struct(r));
  return info;
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  size_t n1, n2, nc1, nc2;
  double *x1, *x2, *cov1 = NULL, *cov2 = NULL, F[9];
  int first_option = 2;
  fm_estimator *e;
  fm_result *r = NULL;
  fmx_options_target target;
  fmx_error err;
  fm_status status;
  fmx_check_nargs(fn, nrhs, 2, -1, nlhs, 3,
                  "[F, inliers, info] = fm_estimate (x1, x2, [C1, C2,] "
                  "name, value, ...)");
  x1 = fmx_points(prhs[0], "x1", &n1);
  x2 = fmx_points(prhs[1], "x2", &n2);
  if (n1 != n2)
    fmx_fail("sizeMismatch", "x1 has %zu rows but x2 has %zu", n1, n2);
  if (nrhs >= 4 && !mxIsChar(prhs[2])) {
    /* Per-match covariances, n x 3 (var_x, cov_xy, var_y) per image. */
    cov1 = fmx_rows(prhs[2], "C1", 3, &nc1);
    cov2 = fmx_rows(prhs[3], "C2", 3, &nc2);
    if (nc1 != n1 || nc2 != n1)
      fmx_fail("sizeMismatch", "C1 and C2 must have a row per match (%zu)",
               n1);
    first_option = 4;
  }
  if (!(e = fm_estimator_new()))
    fmx_fail("outOfMemory", "out of memory");
  target = fmx_estimator_target(e);
  if (!fmx_apply_options(&target, nrhs - first_option, prhs + first_option,
                         &err)) {
    fm_estimator_free(e);
    fmx_raise(&err);
  }
  status = fm_estimate_weighted(e, n1, x1, x2, cov1, cov2, &r);
  if (status != FM_OK) {
    fmx_status_error(&err, status, fm_estimator_message(e));
    fm_estimator_free(e);
    fmx_raise(&err);
  }
  if (fm_result_termination(r) == FM_STOP_MAXEVAL)
    mexWarnMsgIdAndTxt("fmatrix:notConverged", "the minimisation stopped at "
                       "the evaluation limit (%d); F may not be the minimum "
                       "(raise 'MaxEvaluations')", fm_result_evaluations(r));
  if (fm_result_warning(r)[0])
    mexWarnMsgIdAndTxt("fmatrix:robustWarning", "%s", fm_result_warning(r));
  fm_result_get_F(r, F);
  plhs[0] = fmx_create_matrix(F, 3, 3);
  if (nlhs > 1)
    plhs[1] = inliers_array(r);
  if (nlhs > 2)
    plhs[2] = info_struct(e, r);
  fm_result_free(r);
  fm_estimator_free(e);
}
