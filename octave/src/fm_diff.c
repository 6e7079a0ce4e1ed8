/* [d, spread, dmax] = fm_diff (F1, F2, size1, size2, name, value, ...) */
#include <math.h>
#include <string.h>

#include "fm_mex.h"

static const char *const fn = "fm_diff";
static const char *const synopsis =
    "[d, spread, dmax] = fm_diff (F1, F2, size1, size2, 'Samples', n, "
    "'Seed', s)";

/* A real scalar holding an integer in [lo, hi]. */
static long long integer_value(const mxArray *a, const char *name,
                               long long lo, long long hi)
{
  double v;
  char given[64];
  if (!mxIsDouble(a) || mxIsComplex(a) || mxGetNumberOfElements(a) != 1) {
    fmx_describe(a, given, sizeof given);
    fmx_fail("invalidInput", "%s must be a real scalar, not %s", name, given);
  }
  v = mxGetScalar(a);
  if (!(v >= (double)lo && v <= (double)hi) || v != floor(v))
    fmx_fail("invalidInput", "%s must be an integer in [%lld, %lld], not %g",
             name, lo, hi, v);
  return (long long)v;
}

/* Letters of a and b equal ignoring case. */
static int same_name(const char *a, const char *b)
{
  for (; *a && *b; a++, b++)
    if ((*a | 0x20) != (*b | 0x20))
      return 0;
  return *a == *b;
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  double F1[9], F2[9], size1[2], size2[2], out[3];
  long long samples = FM_FDIFF_SAMPLES, seed = 0;
  int k = 3;
  fmx_error err;
  fm_status status;
  fmx_check_nargs(fn, nrhs, 3, -1, nlhs, 3, synopsis);
  fmx_matrix(prhs[0], "F1", 3, 3, F1);
  fmx_matrix(prhs[1], "F2", 3, 3, F2);
  fmx_matrix(prhs[2], "size1", 1, 2, size1);
  memcpy(size2, size1, sizeof size2);
  if (nrhs > 3 && !mxIsChar(prhs[3]))
    fmx_matrix(prhs[k++], "size2", 1, 2, size2);
  for (; k < nrhs; k += 2) {
    char name[32];
    fmx_string(prhs[k], "an option name", name, sizeof name);
    if (k + 1 >= nrhs)
      fmx_fail("invalidOption", "option '%s' has no value", name);
    if (same_name(name, "samples"))
      samples = integer_value(prhs[k + 1], "Samples", 1, FM_FDIFF_MAX_SAMPLES);
    else if (same_name(name, "seed"))
      seed = integer_value(prhs[k + 1], "Seed", 0, 9007199254740991LL);
    else
      fmx_fail("invalidOption", "unknown option '%s' (fm_diff takes "
               "'Samples' and 'Seed')", name);
  }
  status = fm_fdiff(F1, F2, size1, size2, samples, seed, &out[0], &out[1],
                    &out[2]);
  if (status != FM_OK) {
    fmx_status_error(&err, status,
                     status == FM_EDEGENERATE
                         ? "the distance is not defined: an F is zero, or "
                           "the epipolar lines of one F (almost) never cross "
                           "the other image"
                         : "F1 and F2 must be finite, the sizes positive and "
                           "finite");
    fmx_raise(&err);
  }
  for (k = 0; k < (nlhs > 1 ? nlhs : 1); k++)
    plhs[k] = mxCreateDoubleScalar(out[k]);
}
