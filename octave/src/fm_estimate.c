/* [F, inliers, info] = fm_estimate (x1, x2, name, value, ...)
 * [F, inliers, info] = fm_estimate (x1, x2, C1, C2, name, value, ...) */

#include "fm_mex.h"

static const char *const fn = "fm_estimate";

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

/* info: the fields of the result's report, as `fmatrix --json` writes
 * them, with the same names: objects as structs, vectors as columns, flags
 * as logical columns, F as 3 x 3, the solutions as 3 x 3 x k, null as [],
 * non-finite numbers as NaN or Inf. */
#define INFO_MAX_DEPTH 16

typedef struct info_builder {
  mxArray *stack[INFO_MAX_DEPTH]; /* the structs open, the report first */
  int depth;
} info_builder;

/* a 3 x 3 x count array of row-major 3 x 3 matrices */
static mxArray *matrices_array(size_t count, const double *values)
{
  mwSize dims[3] = {3, 3, 0};
  mxArray *a;
  double *out;
  size_t k, i, j;
  dims[2] = (mwSize)count;
  a = mxCreateNumericArray(3, dims, mxDOUBLE_CLASS, mxREAL);
  out = mxGetPr(a);
  for (k = 0; k < count; k++)
    for (i = 0; i < 3; i++)
      for (j = 0; j < 3; j++)
        out[9 * k + i + 3 * j] = values[9 * k + 3 * i + j];
  return a;
}

static mxArray *flags_array(size_t n, const double *values)
{
  mxArray *a = mxCreateLogicalMatrix(n, 1);
  mxLogical *out = mxGetLogicals(a);
  size_t i;
  for (i = 0; i < n; i++)
    out[i] = values[i] != 0;
  return a;
}

/* The covariance of F in the order of F(:) (column-major), Octave's own:
 * entry (i + 3 j, k + 3 l) is the report's (3 i + j, 3 k + l). */
static mxArray *F_covariance_array(const double cov[81])
{
  mxArray *a = mxCreateDoubleMatrix(9, 9, mxREAL);
  double *out = mxGetPr(a);
  int i, j, k, l;
  for (i = 0; i < 3; i++)
    for (j = 0; j < 3; j++)
      for (k = 0; k < 3; k++)
        for (l = 0; l < 3; l++)
          out[(i + 3 * j) + 9 * (k + 3 * l)] = cov[9 * (3 * i + j) + 3 * k + l];
  return a;
}

static mxArray *item_value(const fm_report_item *item)
{
  switch (item->kind) {
  case FM_REPORT_STRING: return mxCreateString(item->text);
  case FM_REPORT_BOOL: return mxCreateLogicalScalar(item->integer != 0);
  case FM_REPORT_INTEGER: return mxCreateDoubleScalar((double)item->integer);
  case FM_REPORT_NUMBER: return mxCreateDoubleScalar(item->values[0]);
  case FM_REPORT_VECTOR: return fmx_create_column(item->values, item->count);
  case FM_REPORT_FLAGS: return flags_array(item->count, item->values);
  case FM_REPORT_MATRIX: return fmx_create_matrix(item->values, 3, 3);
  case FM_REPORT_MATRICES: return matrices_array(item->count, item->values);
  case FM_REPORT_SQUARE:
    return fmx_create_matrix(item->values, item->count, item->count);
  case FM_REPORT_F_COVARIANCE: return F_covariance_array(item->values);
  default: return mxCreateDoubleMatrix(0, 0, mxREAL);
  }
}

static void add_field(info_builder *b, const char *name, mxArray *value)
{
  mxArray *parent = b->stack[b->depth - 1];
  int k = mxAddField(parent, name);
  mxSetFieldByNumber(parent, 0, k, value);
}

static void info_visit(void *context, const fm_report_item *item)
{
  info_builder *b = context;
  mxArray *s;
  switch (item->kind) {
  case FM_REPORT_BEGIN:
    s = mxCreateStructMatrix(1, 1, 0, NULL);
    if (b->depth > 0)
      add_field(b, item->name, s);
    if (b->depth < INFO_MAX_DEPTH)
      b->stack[b->depth++] = s;
    return;
  case FM_REPORT_END:
    if (b->depth > 1)
      b->depth--;
    return;
  default:
    add_field(b, item->name, item_value(item));
  }
}

/* The report of r as a struct; NULL when out of memory. */
static mxArray *info_struct(const fm_result *r)
{
  info_builder b;
  b.depth = 0;
  if (fm_result_report(r, info_visit, &b) != FM_OK || b.depth == 0)
    return NULL;
  return b.stack[0];
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  size_t n1, nc1, nc2;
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
  n1 = fmx_matches(prhs[0], prhs[1], &x1, &x2);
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
                         &err) ||
      !fmx_check_options_read(e, nrhs - first_option, prhs + first_option,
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
  if (nlhs > 2 && !(plhs[2] = info_struct(r))) {
    fm_result_free(r);
    fm_estimator_free(e);
    fmx_fail("outOfMemory", "out of memory");
  }
  fm_result_free(r);
  fm_estimator_free(e);
}
