/* libfm — fm_report.h: everything a result holds, as named fields.
 *
 * fm_result_report() walks a result's fields in a fixed order and hands
 * each to a callback, so that a front end writes them without listing them
 * itself: `fmatrix --json` writes them as JSON, Octave's fm_estimate as the
 * struct `info`, with the same names. A field added to the report appears
 * in both.
 */
#ifndef FM_REPORT_H
#define FM_REPORT_H

#include <stddef.h>
#include "fm_base.h"
#include "fm_estimator.h"

#ifdef __cplusplus
extern "C" {
#endif

/* What an item is. */
typedef enum fm_report_kind {
  FM_REPORT_BEGIN = 0,   /* an object begins (name NULL for the report) */
  FM_REPORT_END = 1,     /* the innermost object ends */
  FM_REPORT_NULL = 2,    /* no value (an epipole at infinity, no refinement) */
  FM_REPORT_STRING = 3,  /* text */
  FM_REPORT_BOOL = 4,    /* integer: 0 or 1 */
  FM_REPORT_INTEGER = 5, /* integer */
  FM_REPORT_NUMBER = 6,  /* values[0]; NaN or infinite when not a number */
  FM_REPORT_VECTOR = 7,  /* count values (per match: count = n) */
  FM_REPORT_FLAGS = 8,   /* count values, each 0 or 1 */
  FM_REPORT_MATRIX = 9,  /* a 3x3 matrix: values[0..8], row-major */
  FM_REPORT_MATRICES = 10, /* count 3x3 matrices, 9 count values */
  FM_REPORT_SQUARE = 11,   /* a count-by-count matrix, row-major */
  /* The 9x9 covariance of F's entries: values[9 a + b] for the entries a
   * and b of F in row-major order (Octave reorders it to F(:)'s). */
  FM_REPORT_F_COVARIANCE = 12
} fm_report_kind;

typedef struct fm_report_item {
  fm_report_kind kind;
  /* The field's name: lower case, words joined by '_' (also for options,
   * whose table names join words by '-'), NULL for the report itself and
   * for FM_REPORT_END. */
  const char *name;
  const char *text;     /* FM_REPORT_STRING */
  long long integer;    /* FM_REPORT_BOOL, FM_REPORT_INTEGER */
  size_t count;         /* FM_REPORT_VECTOR, _FLAGS, _MATRICES */
  const double *values; /* FM_REPORT_NUMBER, _VECTOR, _FLAGS, _MATRIX,
                           _MATRICES; valid during the call only */
} fm_report_item;

typedef void (*fm_report_visitor)(void *context, const fm_report_item *item);

/* Calls visit(context, item) for every field of result: a BEGIN of the
 * report, its fields (objects nested within BEGIN and END), an END. The
 * fields: version, convention, method, normalization, seed, n, F,
 * solutions, epipoles (image1, image2: homogeneous, and pixel or NULL at
 * infinity), condition_number, refinement (NULL for the linear methods),
 * residuals (algebraic, symmetric, sampson, max_epipolar: mean, rms, max,
 * per_match),
 * inliers, inlier_count, weights, sigma, samples, degenerate_samples,
 * stop_reason, warning, gric (F, homography, sigma, preferred),
 * uncertainty (NULL without option uncertainty:
 * method, sigma, runs, failures, F (covariance, mean: NULL unless
 * statistical), parameters (covariance, map: NULL unless analytic),
 * epipoles (image1, image2: status, covariance (NULL unless finite),
 * homogeneous_covariance, ellipse (probability 0.95, center, axes, angle
 * in radians; NULL unless finite))), options (every estimator option's value as the
 * estimate read it) and timing (estimate_seconds: the wall-clock time of
 * fm_estimate). Returns FM_EINVAL for a NULL argument and FM_ENOMEM (before
 * any call) when out of memory. */
FM_API fm_status fm_result_report(const fm_result *result,
                                  fm_report_visitor visit, void *context);

#ifdef __cplusplus
}
#endif

#endif /* FM_REPORT_H */
