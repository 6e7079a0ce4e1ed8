/* B = fm_closest_singular (A) */
#include "fm_mex.h"

static const char *const fn = "fm_closest_singular";

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  double A[9], B[9];
  fmx_error err;
  fm_status status;
  fmx_check_nargs(fn, nrhs, 1, 1, nlhs, 1, "B = fm_closest_singular (A)");
  fmx_matrix(prhs[0], "A", 3, 3, A);
  status = fm_closest_singular(A, B);
  if (status != FM_OK) {
    fmx_status_error(&err, status, "A must be finite");
    fmx_raise(&err);
  }
  plhs[0] = fmx_create_matrix(B, 3, 3);
}
