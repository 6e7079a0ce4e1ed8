/* Helpers shared by libfm's MEX functions. */
#include <ctype.h>
#include <stdarg.h>
#include <stdint.h>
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

/* Real numeric arrays of every class are read: MATLAB's feature locations
 * are single, and integer pixel positions are common. */
static int is_real_numeric(const mxArray *a)
{
  return mxIsNumeric(a) && !mxIsComplex(a) && !mxIsSparse(a);
}

/* Element k of a real numeric array as a double: exact for every class but
 * (u)int64 beyond 2^53, which rounds. */
static double element(const mxArray *a, size_t k)
{
  const void *p = mxGetData(a);
  switch (mxGetClassID(a)) {
  case mxSINGLE_CLASS: return ((const float *)p)[k];
  case mxINT8_CLASS: return ((const int8_t *)p)[k];
  case mxUINT8_CLASS: return ((const uint8_t *)p)[k];
  case mxINT16_CLASS: return ((const int16_t *)p)[k];
  case mxUINT16_CLASS: return ((const uint16_t *)p)[k];
  case mxINT32_CLASS: return ((const int32_t *)p)[k];
  case mxUINT32_CLASS: return ((const uint32_t *)p)[k];
  case mxINT64_CLASS: return (double)((const int64_t *)p)[k];
  case mxUINT64_CLASS: return (double)((const uint64_t *)p)[k];
  default: return ((const double *)p)[k];
  }
}

void fmx_describe(const mxArray *a, char *buf, size_t size)
{
  const mwSize *dims = mxGetDimensions(a);
  size_t k, used, count = mxGetNumberOfDimensions(a);
  used = (size_t)snprintf(buf, size, "a %s%s", mxIsSparse(a) ? "sparse " : "",
                          mxIsComplex(a) ? "complex " : "");
  for (k = 0; k < count && used < size; k++)
    used += (size_t)snprintf(buf + used, size - used, "%s%lu", k ? "x" : "",
                             (unsigned long)dims[k]);
  if (used < size)
    snprintf(buf + used, size - used, " %s", mxGetClassName(a));
}

/* An n x cols real numeric matrix; [] (0 x 0) counts as no rows. A
 * cols x n matrix is refused with a word on the orientation, never
 * transposed: which way the user meant is not ours to guess. */
static void check_rows(const mxArray *a, const char *name, size_t cols,
                       const char *what)
{
  char given[64];
  int matrix = is_real_numeric(a) && mxGetNumberOfDimensions(a) == 2;
  if (matrix && (mxGetN(a) == cols || (mxGetM(a) == 0 && mxGetN(a) == 0)))
    return;
  fmx_describe(a, given, sizeof given);
  if (matrix && mxGetM(a) == cols)
    fmx_fail("invalidInput", "%s must be an n-by-%zu real matrix%s, one row "
             "per match, not %s: give %s' for %zu-by-n data", name, cols,
             what, given, name, cols);
  fmx_fail("invalidInput", "%s must be an n-by-%zu real matrix%s (double, "
           "single or integer), not %s", name, cols, what, given);
}

double *fmx_rows(const mxArray *a, const char *name, size_t cols, size_t *n)
{
  size_t rows, i, j;
  double *out;
  check_rows(a, name, cols, "");
  rows = mxGetM(a);
  out = mxMalloc((rows ? cols * rows : 1) * sizeof *out);
  for (i = 0; i < rows; i++)
    for (j = 0; j < cols; j++)
      out[cols * i + j] = element(a, i + rows * j);
  *n = rows;
  return out;
}

double *fmx_points(const mxArray *a, const char *name, size_t *n)
{
  check_rows(a, name, 2, " of pixel coordinates");
  return fmx_rows(a, name, 2, n);
}

size_t fmx_matches(const mxArray *a1, const mxArray *a2, double **x1,
                   double **x2)
{
  size_t n1, n2;
  *x1 = fmx_points(a1, "x1", &n1);
  *x2 = fmx_points(a2, "x2", &n2);
  if (n1 != n2)
    fmx_fail("sizeMismatch", "x1 has %zu rows but x2 has %zu", n1, n2);
  return n1;
}

void fmx_matrix(const mxArray *a, const char *name,
                size_t rows, size_t cols, double *out)
{
  size_t i, j;
  char given[64];
  if (!is_real_numeric(a) || mxGetNumberOfDimensions(a) != 2 ||
      mxGetM(a) != rows || mxGetN(a) != cols) {
    fmx_describe(a, given, sizeof given);
    fmx_fail("invalidInput", "%s must be a %zu-by-%zu real matrix, not %s",
             name, rows, cols, given);
  }
  for (i = 0; i < rows; i++)
    for (j = 0; j < cols; j++)
      out[cols * i + j] = element(a, i + rows * j);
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

/* A string: a char array of one row (or ''). */
static int is_string(const mxArray *a)
{
  return mxIsChar(a) && mxGetNumberOfDimensions(a) == 2 && mxGetM(a) <= 1;
}

void fmx_string(const mxArray *a, const char *name, char *buf,
                size_t size)
{
  char given[64];
  if (!is_string(a)) {
    fmx_describe(a, given, sizeof given);
    fmx_fail("invalidInput", "%s must be a string, not %s", name, given);
  }
  if (mxGetNumberOfElements(a) >= size)
    fmx_fail("invalidInput", "%s is %lu characters long: no value is longer "
             "than %lu", name, (unsigned long)mxGetNumberOfElements(a),
             (unsigned long)(size - 1));
  mxGetString(a, buf, (mwSize)size);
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

/* The index in table of a user's option name, or -1. */
static int find_option(fm_option_table table, const char *user)
{
  char want[64], have[64];
  size_t i, count = fm_options_count(table);
  canonical(user, want, sizeof want);
  for (i = 0; i < count; i++) {
    canonical(fm_options_name(table, i), have, sizeof have);
    if (strcmp(want, have) == 0)
      return (int)i;
  }
  return -1;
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

/* A user's text quoted for a message, cut (with its length) when long. */
static void quote(const char *text, char *buf, size_t size)
{
  size_t len = strlen(text);
  if (len <= 40)
    snprintf(buf, size, "'%s'", text);
  else
    snprintf(buf, size, "'%.40s...' (%lu characters)", text,
             (unsigned long)len);
}

/* What option number index takes, for messages. */
static void takes(const fmx_options_target *t, size_t index, char *buf,
                  size_t size)
{
  const char *values = fm_options_values(t->table, index);
  switch (fm_options_type(t->table, index)) {
  case FM_OPTION_DOUBLE:
    snprintf(buf, size, "a real scalar in %s", values);
    return;
  case FM_OPTION_INT:
    snprintf(buf, size, "an integer in %s", values);
    return;
  case FM_OPTION_BOOL:
    snprintf(buf, size, "a logical scalar, 0, 1, 'true' or 'false'");
    return;
  case FM_OPTION_CHOICE:
    snprintf(buf, size, "a string, one of %s", values);
    return;
  }
  buf[0] = '\0';
}

/* " (true)", " (3)": the value of a logical or real numeric scalar, for
 * messages; "" for other values. */
static void scalar_value(const mxArray *v, char *buf, size_t size)
{
  buf[0] = '\0';
  if (mxGetNumberOfElements(v) != 1 || mxIsComplex(v) || mxIsSparse(v))
    return;
  if (mxIsLogical(v))
    snprintf(buf, size, " (%s)", mxIsLogicalScalarTrue(v) ? "true" : "false");
  else if (mxIsNumeric(v))
    snprintf(buf, size, " (%.17g)", mxGetScalar(v));
}

/* A value that is not a string fits the option's type: a real numeric
 * scalar for a number, a logical scalar only for a boolean (true is no
 * count of evaluations). */
static int is_scalar_for(fm_option_type type, const mxArray *v)
{
  if (mxGetNumberOfElements(v) != 1 || mxIsComplex(v) || mxIsSparse(v))
    return 0;
  if (mxIsLogical(v))
    return type == FM_OPTION_BOOL;
  return mxIsNumeric(v) && type != FM_OPTION_CHOICE;
}

/* Sets option number index from the MATLAB value v; returns 0 and fills
 * err->message otherwise. */
static int set_value(const fmx_options_target *t, size_t index,
                     const char *user, const mxArray *v, fmx_error *err)
{
  const char *name = fm_options_name(t->table, index);
  fm_option_type type = fm_options_type(t->table, index);
  char given[96], wanted[160], value[48];
  fm_status status;
  takes(t, index, wanted, sizeof wanted);
  if (is_string(v)) {
    char *text = mxArrayToString(v);
    if (!text) {
      snprintf(err->message, sizeof err->message, "out of memory");
      return 0;
    }
    status = t->set_string(t->object, name, text);
    if (status != FM_OK && strlen(text) > 40) {
      /* The library's message would cut the value at its end. */
      quote(text, given, sizeof given);
      snprintf(err->message, sizeof err->message, "option '%s' takes %s, "
               "not %s", user, wanted, given);
      mxFree(text);
      return 0;
    }
    mxFree(text);
  } else if (!is_scalar_for(type, v)) {
    fmx_describe(v, given, sizeof given);
    scalar_value(v, value, sizeof value);
    snprintf(err->message, sizeof err->message, "option '%s' takes %s, "
             "not %s%s", user, wanted, given, value);
    return 0;
  } else if (mxIsLogical(v)) {
    status = t->set_int(t->object, name, mxIsLogicalScalarTrue(v) ? 1 : 0);
  } else {
    status = t->set_double(t->object, name, mxGetScalar(v));
  }
  if (status != FM_OK) {
    snprintf(err->message, sizeof err->message, "%s", t->message(t->object));
    return 0;
  }
  return 1;
}

/* The option named by prhs (a string), or -1 with err->message filled. */
static int option_named(const fmx_options_target *t, const mxArray *a,
                        int pair, fmx_error *err)
{
  char given[96], list[256], *user;
  int index;
  if (!is_string(a)) {
    fmx_describe(a, given, sizeof given);
    snprintf(err->message, sizeof err->message, "option names must be "
             "strings: name/value pair %d has %s as its name", pair, given);
    return -1;
  }
  if (!(user = mxArrayToString(a))) {
    snprintf(err->message, sizeof err->message, "out of memory");
    return -1;
  }
  if ((index = find_option(t->table, user)) < 0) {
    quote(user, given, sizeof given);
    option_list(t->table, list, sizeof list);
    snprintf(err->message, sizeof err->message,
             "unknown option %s (options: %s)", given, list);
  }
  mxFree(user);
  return index;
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
    int index = option_named(t, prhs[k], k / 2 + 1, err);
    if (index < 0)
      return 0;
    /* The user's spelling for messages (cut if padded with '-' or '_'). */
    mxGetString(prhs[k], user, sizeof user);
    if (!set_value(t, (size_t)index, user, prhs[k + 1], err))
      return 0;
  }
  return 1;
}

int fmx_check_options_read(const fm_estimator *e, int nrhs,
                           const mxArray *prhs[], fmx_error *err)
{
  char method[64];
  int k;
  snprintf(err->id, sizeof err->id, "fmatrix:invalidOption");
  fm_estimator_get_string(e, "method", method, sizeof method);
  /* The pairs were applied: every name is a string of a known option. */
  for (k = 0; k + 1 < nrhs; k += 2) {
    char user[64];
    int index;
    mxGetString(prhs[k], user, sizeof user);
    index = find_option(FM_TABLE_ESTIMATOR, user);
    if (index >= 0 &&
        fm_estimator_reads(e, fm_options_name(FM_TABLE_ESTIMATOR,
                                              (size_t)index)) == 0) {
      const char *readers = fm_options_methods(FM_TABLE_ESTIMATOR,
                                               (size_t)index);
      if (!readers[0])
        snprintf(err->message, sizeof err->message, "option '%s' is not "
                 "read with these settings (see help fm_estimate)", user);
      else
        snprintf(err->message, sizeof err->message, "option '%s' is not "
                 "read by method %s, only by %s (choose one with 'Method')",
                 user, method, readers);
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
