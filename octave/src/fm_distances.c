/* d = fm_distances (F, x1, x2, kind) */
#include "fm_mex.h"

static const char *const fn = "fm_distances";

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  double F[9], *x1, *x2;
  char kind[32] = "symmetric";
  size_t n1;
  fm_distance found;
  fmx_error err;
  fm_status status;
  fmx_check_nargs(fn, nrhs, 3, 4, nlhs, 1, "d = fm_distances (F, x1, x2, kind)");
  fmx_matrix(prhs[0], "F", 3, 3, F);
  n1 = fmx_matches(prhs[1], prhs[2], &x1, &x2);
  if (nrhs > 3)
    fmx_string(prhs[3], "kind", kind, sizeof kind);
  if (fm_distance_from_name(kind, &found) != FM_OK)
    fmx_fail("invalidInput", "kind must be 'symmetric' (or 'epipolar'), "
             "'sampson', 'max-epipolar' or 'algebraic', not '%s'", kind);
  plhs[0] = mxCreateDoubleMatrix(n1, 1, mxREAL);
  status = fm_distances(F, found, n1, x1, x2, mxGetPr(plhs[0]));
  if (status != FM_OK) {
    mxDestroyArray(plhs[0]);
    fmx_status_error(&err, status,
                     status == FM_EDEGENERATE ? "F is zero" : "bad F");
    fmx_raise(&err);
  }
}
