/* [version, number] = fm_version () */
#include "fm_mex.h"

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  (void)prhs;
  fmx_check_nargs("fm_version", nrhs, 0, 0, nlhs, 2,
                  "[version, number] = fm_version ()");
  plhs[0] = mxCreateString(fm_version_string());
  if (nlhs > 1)
    plhs[1] = mxCreateDoubleScalar(fm_version_number());
}
