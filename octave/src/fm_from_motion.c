/* F = fm_from_motion (K1, K2, R, t) */
#include "fm_mex.h"

static const char *const fn = "fm_from_motion";

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  double K1[9], K2[9], R[9], t[3], F[9];
  fmx_error err;
  fm_status status;
  fmx_check_nargs(fn, nrhs, 4, 4, nlhs, 1, "F = fm_from_motion (K1, K2, R, t)");
  fmx_matrix(prhs[0], "K1", 3, 3, K1);
  fmx_matrix(prhs[1], "K2", 3, 3, K2);
  fmx_matrix(prhs[2], "R", 3, 3, R);
  if (mxIsDouble(prhs[3]) && mxGetNumberOfElements(prhs[3]) == 3 &&
      !mxIsComplex(prhs[3]) && !mxIsSparse(prhs[3])) {
    const double *p = mxGetPr(prhs[3]);
    t[0] = p[0];
    t[1] = p[1];
    t[2] = p[2];
  } else {
    fmx_fail("invalidInput", "t must be a real 3-vector");
  }
  status = fm_from_motion(K1, K2, R, t, F);
  if (status != FM_OK) {
    fmx_status_error(&err, status,
                     status == FM_EDEGENERATE
                         ? "t = 0 (pure rotation) or a singular K"
                         : "the arguments must be finite");
    fmx_raise(&err);
  }
  plhs[0] = fmx_create_matrix(F, 3, 3);
}
