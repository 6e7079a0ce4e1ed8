/* d = fm_distances (F, x1, x2, kind) */
#include "fm_mex.h"

static const char *const fn = "fm_distances";

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  double F[9], *x1, *x2;
  char kind[32] = "symmetric";
  size_t n1, n2;
  fm_distance found;
  fmx_error err;
  fm_status status;
  fmx_check_nargs(fn, nrhs, 3, 4, nlhs, 1, "d = fm_distances (F, x1, x2, kind)");
  fmx_matrix(prhs[0], "F", 3, 3, F);
  x1 = fmx_points(prhs[1], "x1", &n1);
  x2 = fmx_points(prhs[2], "x2", &n2);
  if (n1 != n2)
    fmx_fail("sizeMismatch", "x1 has %zu rows but x2 has %zu", n1, n2);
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
