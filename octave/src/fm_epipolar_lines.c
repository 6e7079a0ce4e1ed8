/* lines = fm_epipolar_lines (F, x, image) */
#include "fm_mex.h"

static const char *const fn = "fm_epipolar_lines";

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  double F[9], *x, *lines, image;
  size_t n;
  fmx_error err;
  fm_status status;
  fmx_check_nargs(fn, nrhs, 3, 3, nlhs, 1,
                  "lines = fm_epipolar_lines (F, x, image)");
  fmx_matrix(prhs[0], "F", 3, 3, F);
  x = fmx_points(prhs[1], "x", &n);
  if (!mxIsNumeric(prhs[2]) || mxGetNumberOfElements(prhs[2]) != 1 ||
      ((image = mxGetScalar(prhs[2])) != 1 && image != 2))
    fmx_fail("invalidInput", "image must be 1 or 2 (the image the "
             "points lie in)");
  lines = mxMalloc((n ? 3 * n : 1) * sizeof *lines);
  status = fm_epipolar_lines(F, image == 1 ? FM_IMAGE_1 : FM_IMAGE_2, n, x,
                             lines);
  if (status != FM_OK) {
    fmx_status_error(&err, status, "F must be finite");
    fmx_raise(&err);
  }
  plhs[0] = fmx_create_matrix(lines, n, 3);
}
