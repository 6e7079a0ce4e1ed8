/* Helpers shared by libfm's MEX functions (MEX API only, so the same files
 * build with Octave's mkoctfile --mex and MATLAB's mex). They use only the
 * public API of libfm.
 *
 * Errors carry identifiers "fmatrix:<id>". Helpers that run while a libfm
 * object is alive never raise: they return 0 and fill an fmx_error, which
 * the caller raises with fmx_raise() after freeing its objects. */
#ifndef FM_MEX_H
#define FM_MEX_H

#include <stddef.h>

#include "mex.h"
#include "fmatrix.h"

typedef struct fmx_error {
  char id[64];
  char message[1024];
} fmx_error;

/* Raises the error (never returns). */
void fmx_raise(const fmx_error *err);
/* Raises "fmatrix:ID" with a formatted message (never returns). */
void fmx_fail(const char *id, const char *fmt, ...);
/* Fills err from a libfm status and the object's message. */
void fmx_status_error(fmx_error *err, fm_status status,
                      const char *message);

/* Checks the argument count (raises fmatrix:usage). */
void fmx_check_nargs(const char *fn, int nrhs, int min, int max, int nlhs,
                     int max_out, const char *usage);

/* An n x 2 real double matrix as an n x 2 row-major copy (mxMalloc'd,
 * freed by MEX at exit); raises fmatrix:invalidInput otherwise. NaN and Inf
 * pass: the library reports them. */
double *fmx_points(const mxArray *a, const char *name,
                   size_t *n);
/* Two such matrices of matched points, x1 and x2, with as many rows each
 * (fmatrix:sizeMismatch otherwise); returns that number. */
size_t fmx_matches(const mxArray *a1, const mxArray *a2, double **x1,
                   double **x2);
/* The same for an n x cols matrix (cols 1..8). */
double *fmx_rows(const mxArray *a, const char *name, size_t cols, size_t *n);
/* A real double matrix of the given size, copied row-major into out. */
void fmx_matrix(const mxArray *a, const char *name,
                size_t rows, size_t cols, double *out);
/* A row-major rows x cols array as a MATLAB matrix. */
mxArray *fmx_create_matrix(const double *in, size_t rows, size_t cols);
/* A column vector of n values. */
mxArray *fmx_create_column(const double *v, size_t n);
/* What a MATLAB value is, for error messages: "a 0x5 double", "a 1x1
 * logical". */
void fmx_describe(const mxArray *a, char *buf, size_t size);
/* A string argument copied into buf (raises fmatrix:invalidInput). */
void fmx_string(const mxArray *a, const char *name, char *buf,
                size_t size);

/* The setters of a libfm object with an options table, and adapters for
 * the two kinds of object. */
typedef struct fmx_options_target {
  fm_option_table table;
  void *object;
  fm_status (*set_string)(void *object, const char *name, const char *value);
  fm_status (*set_double)(void *object, const char *name, double value);
  fm_status (*set_int)(void *object, const char *name, long long value);
  const char *(*message)(const void *object);
} fmx_options_target;

/* Applies the name/value pairs prhs[0..nrhs-1]. Names are the options
 * table's, matched ignoring case, '-' and '_' ('Method', 'enforce-rank2',
 * 'EnforceRank2'). A string value is set as text, a logical scalar as a
 * boolean (for boolean options only), a real numeric scalar as a number.
 * Returns 0 and fills err on failure (fmatrix:invalidOption), saying what
 * was given. */
fmx_options_target fmx_estimator_target(fm_estimator *e);
fmx_options_target fmx_synth_target(fm_synth *s);

int fmx_apply_options(const fmx_options_target *target,
                      int nrhs, const mxArray *prhs[], fmx_error *err);

/* After fmx_apply_options on an estimator: refuses (returns 0 and fills
 * err, fmatrix:invalidOption) an option of the pairs that the estimator's
 * method does not read, naming the methods that do. */
int fmx_check_options_read(const fm_estimator *e, int nrhs,
                           const mxArray *prhs[], fmx_error *err);

#endif /* FM_MEX_H */
