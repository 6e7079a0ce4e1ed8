/* Helpers shared by libfm's MEX functions. */
#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "fm_mex.h"

void fmx_raise(const fmx_error *err)
{
  mexErrMsgIdAndTxt(err->id, "%s", err->message);
}

void fmx_fail(const char *id, const char *fmt, ...)
{
  fmx_error err;
  va_list args;
  snprintf(err.id, sizeof err.id, "fmatrix:%s", id);
  va_start(args, fmt);
  vsnprintf(err.message, sizeof err.message, fmt, args);
  va_end(args);
  fmx_raise(&err);
}

/* The identifier of each failure status. */
static const char *status_id(fm_status status)
{
  switch (status) {
  case FM_OK: case FM_CONVERGED: case FM_STOP_GRADIENT: case FM_STOP_MAXEVAL:
  case FM_STOP_PRECISION: return "ok";
  case FM_EINVAL: return "invalidInput";
  case FM_ENOMEM: return "outOfMemory";
  case FM_ETOOFEW: return "tooFewMatches";
  case FM_ENONFINITE: return "nonFinite";
  case FM_EDEGENERATE: return "degenerate";
  case FM_ENUMERIC: return "numericalFailure";
  }
  return "unknown";
}

void fmx_status_error(fmx_error *err, fm_status status,
                      const char *message)
{
  snprintf(err->id, sizeof err->id, "fmatrix:%s", status_id(status));
  if (message && message[0])
    snprintf(err->message, sizeof err->message, "%s (%s)", message,
             fm_status_string(status));
  else
    snprintf(err->message, sizeof err->message, "%s",
             fm_status_string(status));
}

void fmx_check_nargs(const char *fn, int nrhs, int min, int max, int nlhs,
                     int max_out, const char *usage)
{
  if (nrhs < min || (max >= 0 && nrhs > max) || nlhs > max_out)
    fmx_fail("usage", "usage: %s (see help %s)", usage, fn);
}

static int is_real_double(const mxArray *a)
{
  return mxIsDouble(a) && !mxIsComplex(a) && !mxIsSparse(a);
}

double *fmx_rows(const mxArray *a, const char *name, size_t cols, size_t *n)
{
  size_t rows, i, j;
  const double *in;
  double *out;
  if (!is_real_double(a) || mxGetNumberOfDimensions(a) != 2 ||
      (mxGetN(a) != cols && !mxIsEmpty(a)))
    fmx_fail("invalidInput", "%s must be an n-by-%zu real double matrix",
             name, cols);
  rows = mxIsEmpty(a) ? 0 : mxGetM(a);
  in = mxGetPr(a);
  out = mxMalloc((rows ? cols * rows : 1) * sizeof *out);
  for (i = 0; i < rows; i++)
    for (j = 0; j < cols; j++)
      out[cols * i + j] = in[i + rows * j];
  *n = rows;
  return out;
}

double *fmx_points(const mxArray *a, const char *name, size_t *n)
{
  if (!is_real_double(a) || (mxGetN(a) != 2 && !mxIsEmpty(a)))
    fmx_fail("invalidInput", "%s must be an n-by-2 real double matrix of "
             "pixel coordinates", name);
  return fmx_rows(a, name, 2, n);
}

void fmx_matrix(const mxArray *a, const char *name,
                size_t rows, size_t cols, double *out)
{
  const double *in;
  size_t i, j;
  if (!is_real_double(a) || mxGetNumberOfDimensions(a) != 2 ||
      mxGetM(a) != rows || mxGetN(a) != cols)
    fmx_fail("invalidInput", "%s must be a %zu-by-%zu real double "
             "matrix", name, rows, cols);
  in = mxGetPr(a);
  for (i = 0; i < rows; i++)
    for (j = 0; j < cols; j++)
      out[cols * i + j] = in[i + rows * j];
}

mxArray *fmx_create_matrix(const double *in, size_t rows, size_t cols)
{
  mxArray *a = mxCreateDoubleMatrix(rows, cols, mxREAL);
  double *out = mxGetPr(a);
  size_t i, j;
  for (i = 0; i < rows; i++)
    for (j = 0; j < cols; j++)
      out[i + rows * j] = in[cols * i + j];
  return a;
}

mxArray *fmx_create_column(const double *v, size_t n)
{
  mxArray *a = mxCreateDoubleMatrix(n, 1, mxREAL);
  if (n > 0)
    memcpy(mxGetPr(a), v, n * sizeof *v);
  return a;
}

void fmx_string(const mxArray *a, const char *name, char *buf,
                size_t size)
{
  if (!mxIsChar(a) || mxGetM(a) > 1 ||
      mxGetString(a, buf, (mwSize)size) != 0)
    fmx_fail("invalidInput", "%s must be a string", name);
}

/* name without '-' and '_', in lower case. */
static void canonical(const char *name, char *out, size_t size)
{
  size_t k = 0;
  for (; *name && k + 1 < size; name++)
    if (*name != '-' && *name != '_')
      out[k++] = (char)tolower((unsigned char)*name);
  out[k] = '\0';
}

/* The table's spelling of a user's option name, or NULL. */
static const char *find_option(fm_option_table table, const char *user)
{
  char want[64], have[64];
  size_t i, count = fm_options_count(table);
  canonical(user, want, sizeof want);
  for (i = 0; i < count; i++) {
    canonical(fm_options_name(table, i), have, sizeof have);
    if (strcmp(want, have) == 0)
      return fm_options_name(table, i);
  }
  return NULL;
}

/* "method, normalization, ..." for error messages. */
static void option_list(fm_option_table table, char *buf, size_t size)
{
  size_t i, used = 0, count = fm_options_count(table);
  buf[0] = '\0';
  for (i = 0; i < count && used < size; i++)
    used += (size_t)snprintf(buf + used, size - used, "%s%s", i ? ", " : "",
                             fm_options_name(table, i));
}

static int set_value(const fmx_options_target *t, const char *name,
                     const mxArray *v)
{
  char text[256];
  if (mxIsChar(v)) {
    if (mxGetM(v) > 1 || mxGetString(v, text, sizeof text) != 0)
      return -1;
    return t->set_string(t->object, name, text) == FM_OK;
  }
  if (mxGetNumberOfElements(v) != 1 || mxIsComplex(v) || mxIsSparse(v))
    return -1;
  if (mxIsLogical(v))
    return t->set_int(t->object, name, mxIsLogicalScalarTrue(v) ? 1 : 0) ==
           FM_OK;
  if (!mxIsNumeric(v))
    return -1;
  return t->set_double(t->object, name, mxGetScalar(v)) == FM_OK;
}

int fmx_apply_options(const fmx_options_target *t, int nrhs,
                      const mxArray *prhs[], fmx_error *err)
{
  int k;
  snprintf(err->id, sizeof err->id, "fmatrix:invalidOption");
  if (nrhs % 2 != 0) {
    snprintf(err->message, sizeof err->message,
             "options come in name/value pairs");
    return 0;
  }
  for (k = 0; k < nrhs; k += 2) {
    char user[64];
    const char *name;
    int ok;
    if (!mxIsChar(prhs[k]) || mxGetM(prhs[k]) > 1 ||
        mxGetString(prhs[k], user, sizeof user) != 0) {
      snprintf(err->message, sizeof err->message,
               "option names must be strings");
      return 0;
    }
    if (!(name = find_option(t->table, user))) {
      char list[256];
      option_list(t->table, list, sizeof list);
      snprintf(err->message, sizeof err->message,
               "unknown option '%s' (options: %s)", user, list);
      return 0;
    }
    ok = set_value(t, name, prhs[k + 1]);
    if (ok < 0) {
      snprintf(err->message, sizeof err->message,
               "option '%s' takes a string, a logical or a real scalar", user);
      return 0;
    }
    if (!ok) {
      snprintf(err->message, sizeof err->message, "%s",
               t->message(t->object));
      return 0;
    }
  }
  return 1;
}

/* ---- adapters from the typed setters to fmx_options_target ------------- */

static fm_status est_string(void *o, const char *n, const char *v)
{
  return fm_estimator_set_string(o, n, v);
}
static fm_status est_double(void *o, const char *n, double v)
{
  return fm_estimator_set_double(o, n, v);
}
static fm_status est_int(void *o, const char *n, long long v)
{
  return fm_estimator_set_int(o, n, v);
}
static const char *est_message(const void *o) { return fm_estimator_message(o); }

fmx_options_target fmx_estimator_target(fm_estimator *e)
{
  fmx_options_target t = {FM_TABLE_ESTIMATOR, NULL, est_string, est_double,
                          est_int, est_message};
  t.object = e;
  return t;
}

static fm_status syn_string(void *o, const char *n, const char *v)
{
  return fm_synth_set_string(o, n, v);
}
static fm_status syn_double(void *o, const char *n, double v)
{
  return fm_synth_set_double(o, n, v);
}
static fm_status syn_int(void *o, const char *n, long long v)
{
  return fm_synth_set_int(o, n, v);
}
static const char *syn_message(const void *o) { return fm_synth_message(o); }

fmx_options_target fmx_synth_target(fm_synth *s)
{
  fmx_options_target t = {FM_TABLE_SYNTH, NULL, syn_string, syn_double,
                          syn_int, syn_message};
  t.object = s;
  return t;
}
