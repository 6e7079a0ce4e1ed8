/* [X, err, flags] = fm_triangulate (P1, P2, x1, x2, method) */
#include "fm_mex.h"

static const char *const fn = "fm_triangulate";

static const char *failure(fm_status status)
{
  switch (status) {
  case FM_ENONFINITE:
    return "the cameras and points must be finite";
  case FM_EDEGENERATE:
    return "a camera has rank below 3 or the centres coincide";
  case FM_ENOMEM:
    return "out of memory";
  default:
    return "the triangulation failed";
  }
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  double P1[12], P2[12], *x1, *x2, *X, *errors, *column;
  unsigned char *flags;
  char name[32] = "optimal";
  fm_triangulation method;
  size_t n1, i;
  fmx_error err;
  fm_status status;
  fmx_check_nargs(fn, nrhs, 4, 5, nlhs, 3,
                  "[X, err, flags] = fm_triangulate (P1, P2, x1, x2, method)");
  fmx_matrix(prhs[0], "P1", 3, 4, P1);
  fmx_matrix(prhs[1], "P2", 3, 4, P2);
  n1 = fmx_matches(prhs[2], prhs[3], &x1, &x2);
  if (nrhs > 4)
    fmx_string(prhs[4], "method", name, sizeof name);
  if (fm_triangulation_from_name(name, &method) != FM_OK)
    fmx_fail("invalidInput", "method must be 'linear', 'iterative', "
             "'nonlinear' or 'optimal', not '%s'", name);
  X = mxMalloc((n1 ? n1 : 1) * 4 * sizeof *X);
  errors = mxMalloc((n1 ? n1 : 1) * 2 * sizeof *errors);
  flags = mxMalloc(n1 ? n1 : 1);
  status = fm_triangulate(P1, P2, method, n1, x1, x2, X, errors, flags);
  if (status != FM_OK) {
    fmx_status_error(&err, status, failure(status));
    fmx_raise(&err);
  }
  plhs[0] = fmx_create_matrix(X, n1, 4);
  if (nlhs > 1)
    plhs[1] = fmx_create_matrix(errors, n1, 2);
  if (nlhs > 2) {
    plhs[2] = mxCreateDoubleMatrix(n1, 1, mxREAL);
    column = mxGetPr(plhs[2]);
    for (i = 0; i < n1; i++)
      column[i] = flags[i];
  }
}
