/* libfm — fundamental matrix estimation for two uncalibrated views.
 *
 * fm_base.h: what every other header needs — the export macro, the version,
 * and the status codes.
 *
 * Convention used throughout libfm: x2^T F x1 = 0, with x1 a point of image 1
 * and x2 its match in image 2 (homogeneous pixel coordinates). Zhang's review
 * writes m^T F m' = 0, so its F is the transpose of ours.
 */
#ifndef FM_BASE_H
#define FM_BASE_H

#define FM_VERSION_MAJOR 1
#define FM_VERSION_MINOR 0
#define FM_VERSION_PATCH 0
/* MAJOR * 10000 + MINOR * 100 + PATCH, as fm_version_number() returns. */
#define FM_VERSION_NUMBER \
  (FM_VERSION_MAJOR * 10000 + FM_VERSION_MINOR * 100 + FM_VERSION_PATCH)

#if defined(FM_STATIC_DEFINE)
#  define FM_API
#elif defined(_WIN32)
#  if defined(FM_BUILDING_LIBRARY)
#    define FM_API __declspec(dllexport)
#  else
#    define FM_API __declspec(dllimport)
#  endif
#elif defined(__GNUC__) && __GNUC__ >= 4
#  define FM_API __attribute__((visibility("default")))
#else
#  define FM_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes. The values are pinned: they never change between releases.
 * Zero is success, negative values are failures, positive values are
 * successes that say how an iterative minimisation ended (see
 * fm_result_termination). */
typedef enum fm_status {
  FM_CONVERGED = 1,      /* the relative change of the cost or of the
                            parameters fell below "tolerance" */
  FM_STOP_GRADIENT = 2,  /* the residuals became orthogonal to the Jacobian
                            (a stationary point) */
  FM_STOP_MAXEVAL = 3,   /* "max-evaluations" reached before convergence */
  FM_STOP_PRECISION = 4, /* no further progress possible in floating point
                            (converged to machine precision) */
  FM_OK = 0,
  FM_EINVAL = -1,       /* invalid argument, option name or option value */
  FM_ENOMEM = -2,       /* out of memory */
  FM_ETOOFEW = -3,      /* fewer matches than the method needs */
  FM_ENONFINITE = -4,   /* a coordinate is NaN or infinite */
  FM_EDEGENERATE = -5,  /* the data do not determine F (identical, collinear
                           or coplanar points, too few distinct matches) */
  FM_ENUMERIC = -6      /* a numerical routine (LAPACK) failed */
} fm_status;

/* A short English description of a status code ("success", ...). Never NULL;
 * unknown codes give "unknown status". */
FM_API const char *fm_status_string(fm_status status);

/* The version of the library the program runs with, which may differ from
 * the FM_VERSION_* macros it was compiled with. */
FM_API const char *fm_version_string(void);
FM_API int fm_version_number(void);

#ifdef __cplusplus
}
#endif

#endif /* FM_BASE_H */
