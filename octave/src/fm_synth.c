/* [x1, x2, F, inlier, P1, P2] = fm_synth (name, value, ...) */
#include "fm_mex.h"

static const char *const fn = "fm_synth";

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  fm_synth *s;
  fmx_options_target target;
  fmx_error err;
  fm_status status;
  double *x1, *x2, F[9], P1[12], P2[12];
  unsigned char *inlier;
  mxLogical *mask;
  size_t n, i;
  fmx_check_nargs(fn, nrhs, 0, -1, nlhs, 6,
                  "[x1, x2, F, inlier, P1, P2] = fm_synth (name, value, ...)");
  if (!(s = fm_synth_new()))
    fmx_fail("outOfMemory", "out of memory");
  target = fmx_synth_target(s);
  if (!fmx_apply_options(&target, nrhs, prhs, &err)) {
    fm_synth_free(s);
    fmx_raise(&err);
  }
  n = fm_synth_match_count(s);
  x1 = mxMalloc(2 * n * sizeof *x1);
  x2 = mxMalloc(2 * n * sizeof *x2);
  inlier = mxMalloc(n ? n : 1);
  status = fm_synth_generate(s, x1, x2, inlier, NULL, F);
  if (status == FM_OK)
    status = fm_synth_cameras(s, P1, P2, NULL);
  if (status != FM_OK) {
    fmx_status_error(&err, status, fm_synth_message(s));
    fm_synth_free(s);
    fmx_raise(&err);
  }
  fm_synth_free(s);
  plhs[0] = fmx_create_matrix(x1, n, 2);
  if (nlhs > 1)
    plhs[1] = fmx_create_matrix(x2, n, 2);
  if (nlhs > 2)
    plhs[2] = fmx_create_matrix(F, 3, 3);
  if (nlhs > 3) {
    plhs[3] = mxCreateLogicalMatrix(n, 1);
    mask = mxGetLogicals(plhs[3]);
    for (i = 0; i < n; i++)
      mask[i] = inlier[i] != 0;
  }
  if (nlhs > 4)
    plhs[4] = fmx_create_matrix(P1, 3, 4);
  if (nlhs > 5)
    plhs[5] = fmx_create_matrix(P2, 3, 4);
}
