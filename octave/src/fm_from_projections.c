/* F = fm_from_projections (P1, P2) */
#include "fm_mex.h"

static const char *const fn = "fm_from_projections";

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  double P1[12], P2[12], F[9];
  fmx_error err;
  fm_status status;
  fmx_check_nargs(fn, nrhs, 2, 2, nlhs, 1, "F = fm_from_projections (P1, P2)");
  fmx_matrix(prhs[0], "P1", 3, 4, P1);
  fmx_matrix(prhs[1], "P2", 3, 4, P2);
  status = fm_from_projections(P1, P2, F);
  if (status != FM_OK) {
    fmx_status_error(&err, status,
                     status == FM_EDEGENERATE
                         ? "a camera has rank below 3 or the centres coincide"
                         : "P1 and P2 must be finite");
    fmx_raise(&err);
  }
  plhs[0] = fmx_create_matrix(F, 3, 3);
}
