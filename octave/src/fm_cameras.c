/* [P1, P2] = fm_cameras (F, v, lambda, x1, x2) */
#include "fm_mex.h"

static const char *const fn = "fm_cameras";

/* v: [] (zero) or three reals. */
static void read_v(const mxArray *a, double v[3])
{
  char given[64];
  if (mxIsDouble(a) && !mxIsComplex(a) && !mxIsSparse(a) &&
      mxGetNumberOfElements(a) == 0) {
    v[0] = v[1] = v[2] = 0;
    return;
  }
  if (mxIsDouble(a) && !mxIsComplex(a) && !mxIsSparse(a) &&
      mxGetNumberOfElements(a) == 3) {
    const double *p = mxGetPr(a);
    v[0] = p[0]; v[1] = p[1]; v[2] = p[2];
    return;
  }
  fmx_describe(a, given, sizeof given);
  fmx_fail("invalidInput", "v must be [] or a real 3-vector, not %s", given);
}

static double read_lambda(const mxArray *a)
{
  char given[64];
  if (mxIsDouble(a) && !mxIsComplex(a) && !mxIsSparse(a) &&
      mxGetNumberOfElements(a) == 1)
    return mxGetScalar(a);
  fmx_describe(a, given, sizeof given);
  fmx_fail("invalidInput", "lambda must be a real scalar, not %s", given);
  return 0;
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  double F[9], v[3] = {0, 0, 0}, lambda = 1, P1[12], P2[12];
  fmx_error err;
  fm_status status;
  fmx_check_nargs(fn, nrhs, 1, 5, nlhs, 2,
                  "[P1, P2] = fm_cameras (F, v, lambda, x1, x2)");
  if (nrhs == 4)
    fmx_fail("usage", "fm_cameras: give both x1 and x2");
  fmx_matrix(prhs[0], "F", 3, 3, F);
  if (nrhs > 1)
    read_v(prhs[1], v);
  if (nrhs > 2)
    lambda = read_lambda(prhs[2]);
  status = fm_cameras_from_F(F, v, lambda, P1, P2);
  if (status == FM_OK && nrhs == 5) {
    double *x1, *x2;
    size_t n1 = fmx_matches(prhs[3], prhs[4], &x1, &x2);
    status = fm_cameras_orient(P1, P2, n1, x1, x2);
    if (status == FM_ENONFINITE) {
      fmx_status_error(&err, status, "x1 and x2 must be finite");
      fmx_raise(&err);
    }
  }
  if (status != FM_OK) {
    fmx_status_error(&err, status,
                     status == FM_EDEGENERATE
                         ? "F has rank below 2 (no epipole)"
                         : "F, v and lambda must be finite, lambda non-zero");
    fmx_raise(&err);
  }
  plhs[0] = fmx_create_matrix(P1, 3, 4);
  if (nlhs > 1)
    plhs[1] = fmx_create_matrix(P2, 3, 4);
}
