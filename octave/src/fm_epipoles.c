/* [e1, e2] = fm_epipoles (F) */
#include "fm_mex.h"

static const char *const fn = "fm_epipoles";

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  double F[9], e1[3], e2[3];
  fmx_error err;
  fm_status status;
  fmx_check_nargs(fn, nrhs, 1, 1, nlhs, 2, "[e1, e2] = fm_epipoles (F)");
  fmx_matrix(prhs[0], "F", 3, 3, F);
  status = fm_epipoles(F, e1, e2);
  if (status != FM_OK) {
    fmx_status_error(&err, status,
                     status == FM_EDEGENERATE ? "F has rank below 2"
                                              : "F must be finite");
    fmx_raise(&err);
  }
  plhs[0] = fmx_create_column(e1, 3);
  if (nlhs > 1)
    plhs[1] = fmx_create_column(e2, 3);
}
