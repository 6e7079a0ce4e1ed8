/* libfm — internal.h: declarations shared by the library's sources (and the
 * tests), never installed. Internal functions are prefixed fmi_. */
#ifndef FM_INTERNAL_H
#define FM_INTERNAL_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include "fmatrix.h"

/* Room for a detailed message kept on an object that failed. */
#define FMI_MESSAGE_SIZE 256

/* printf into a message buffer (never overflows, always terminated). */
void fmi_message_set(char msg[FMI_MESSAGE_SIZE], const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* ---- options (options.c, options_table.c) ------------------------------- */

typedef struct fmi_option_def {
  const char *name;
  fm_option_type type;
  const char *default_text; /* parsed at run time: one source of truth */
  const char *values_text;  /* "a|b|c" for a choice, "[lo, hi]" for ranges */
  const char *doc;
  /* The values of option "method" that read the option, "a|b", or NULL
   * when every method does (and for tables without methods): the front
   * ends refuse an option given for a method that would ignore it. */
  const char *methods;
} fmi_option_def;

/* A stored value: `real` for doubles, `integer` for ints, booleans and the
 * index of a choice. */
typedef struct fmi_option_value {
  double real;
  long long integer;
} fmi_option_value;

/* Order of the estimator's options in its table. */
enum {
  FMI_EST_METHOD,
  FMI_EST_NORMALIZATION,
  FMI_EST_ENFORCE_RANK2,
  FMI_EST_RANK_TOLERANCE,
  FMI_EST_CRITERION,
  FMI_EST_OPTIMIZER,
  FMI_EST_INITIAL,
  FMI_EST_TOLERANCE,
  FMI_EST_MAX_EVALUATIONS,
  FMI_EST_MAP_SWITCH_RATIO,
  FMI_EST_SEED,
  FMI_EST_THREADS,
  FMI_EST_THRESHOLD,
  FMI_EST_CONFIDENCE,
  FMI_EST_MAX_ITERATIONS,
  FMI_EST_OUTLIER_FRACTION,
  FMI_EST_BUCKETS,
  FMI_EST_INLIER_SIGMAS,
  FMI_EST_WEIGHT,
  FMI_EST_DISTANCE,
  FMI_EST_REFINE,
  FMI_EST_SORTED,
  FMI_EST_UNCERTAINTY,
  FMI_EST_UNCERTAINTY_RUNS,
  FMI_EST_COUNT
};
/* Choices of "method", in table order. */
enum { FMI_METHOD_7POINT, FMI_METHOD_8POINT, FMI_METHOD_8POINT_FIXED,
       FMI_METHOD_RANK2, FMI_METHOD_NONLINEAR, FMI_METHOD_LMEDS,
       FMI_METHOD_M_ESTIMATOR, FMI_METHOD_RANSAC, FMI_METHOD_AFFINE,
       FMI_METHOD_RANSAC_AFFINE };
/* Choices of "weight" (M-estimators, Sect. 3.7.1), in table order. */
enum { FMI_WEIGHT_HUBER, FMI_WEIGHT_CAUCHY, FMI_WEIGHT_FAIR, FMI_WEIGHT_L1_L2,
       FMI_WEIGHT_GEMAN_MCCLURE, FMI_WEIGHT_WELSCH, FMI_WEIGHT_TUKEY,
       FMI_WEIGHT_TRI_WEIGHT };
/* Choices of "distance" (the residual of the robust methods). */
enum { FMI_DIST_SAMPSON, FMI_DIST_SYMMETRIC };
/* Choices of "refine": none, then the criteria in FMI_CRIT_* order. */
enum { FMI_REFINE_NONE, FMI_REFINE_EPIPOLAR, FMI_REFINE_SAMPSON,
       FMI_REFINE_REPROJECTION };
/* Choices of "optimizer" and "initial", in table order. */
enum { FMI_OPTIMIZER_MINPACK, FMI_OPTIMIZER_NLOPT };
enum { FMI_INITIAL_8POINT, FMI_INITIAL_8POINT_FIXED, FMI_INITIAL_RANK2 };
/* Choices of "normalization", in table order. */
enum { FMI_NORM_NONE, FMI_NORM_ISOTROPIC, FMI_NORM_AFFINE,
       FMI_NORM_ISOTROPIC_RMS };
/* Choices of "uncertainty", in table order. */
enum { FMI_UNCERTAINTY_NONE, FMI_UNCERTAINTY_ANALYTIC,
       FMI_UNCERTAINTY_STATISTICAL };

/* Order of the synthetic scene's options in its table. */
enum {
  FMI_SYN_N,
  FMI_SYN_SIGMA,
  FMI_SYN_OUTLIERS,
  FMI_SYN_SEED,
  FMI_SYN_WIDTH,
  FMI_SYN_HEIGHT,
  FMI_SYN_FOCAL,
  FMI_SYN_BASELINE_X,
  FMI_SYN_BASELINE_Y,
  FMI_SYN_BASELINE_Z,
  FMI_SYN_PAN,
  FMI_SYN_TILT,
  FMI_SYN_ROLL,
  FMI_SYN_DEPTH_MIN,
  FMI_SYN_DEPTH_MAX,
  FMI_SYN_PROJECTION,
  FMI_SYN_COUNT
};
/* Choices of the scene's "projection", in table order. */
enum { FMI_PROJ_PERSPECTIVE, FMI_PROJ_WEAK_PERSPECTIVE,
       FMI_PROJ_ORTHOGRAPHIC };

/* The definitions of a table; NULL (and *count = 0) for an unknown one. */
const fmi_option_def *fmi_options_table(fm_option_table table, size_t *count);
/* The name of choice number k of a choice option ("" when out of range). */
/* fm_estimator_reads over stored option values (an estimator's or a
 * result's). */
int fmi_options_read(const fmi_option_value *values, const char *name);
const char *fmi_option_choice_name(const fmi_option_def *def, long long k,
                                   char *buf, size_t size);

void fmi_options_reset(fm_option_table table, fmi_option_value *values);
fm_status fmi_options_set_text(fm_option_table table, fmi_option_value *values,
                               const char *name, const char *text,
                               char msg[FMI_MESSAGE_SIZE]);
fm_status fmi_options_set_double(fm_option_table table,
                                 fmi_option_value *values, const char *name,
                                 double value, char msg[FMI_MESSAGE_SIZE]);
fm_status fmi_options_set_int(fm_option_table table, fmi_option_value *values,
                              const char *name, long long value,
                              char msg[FMI_MESSAGE_SIZE]);
fm_status fmi_options_get_double(fm_option_table table,
                                 const fmi_option_value *values,
                                 const char *name, double *value,
                                 char msg[FMI_MESSAGE_SIZE]);
fm_status fmi_options_get_int(fm_option_table table,
                              const fmi_option_value *values, const char *name,
                              long long *value, char msg[FMI_MESSAGE_SIZE]);
fm_status fmi_options_get_text(fm_option_table table,
                               const fmi_option_value *values,
                               const char *name, char *buf, size_t size,
                               char msg[FMI_MESSAGE_SIZE]);

/* ---- refinement settings and report (see lm.c and friends) -------------- */

typedef struct fmi_refine_config {
  double tolerance;      /* relative tolerance on cost and parameters */
  int max_evaluations;   /* of the criterion, in all */
  double switch_ratio;   /* re-choose the map below this share of the best
                            map's quality (MINPACK backend) */
} fmi_refine_config;

typedef struct fmi_refine_report {
  /* The algorithm that ran when it is not option "optimizer"'s (criterion
   * iterative-linear brings its own), else NULL. */
  const char *algorithm;
  fm_status termination; /* FM_CONVERGED, FM_STOP_* */
  int iterations, evaluations, map_switches;
  double initial_cost, cost; /* of the criterion, before and after */
  int ran; /* 1 once a minimisation filled this report */
  /* When not NULL, the cost at every iteration (up to trace_size). */
  double *trace;
  int trace_size, trace_count;
} fmi_refine_report;

/* ---- the objects (estimator.c, result.c) -------------------------------- */

/* fm_estimate only reads the estimator, so that threads may share one: it
 * runs on a private copy and leaves its message to the calling thread
 * (fmi_estimate_message_keep). `message` holds the setters' messages. */
struct fm_estimator {
  fmi_option_value options[FMI_EST_COUNT];
  char message[FMI_MESSAGE_SIZE];
  fm_progress_fn progress; /* or NULL */
  void *progress_user;
};

/* Keeps the message of an fm_estimate call on self for
 * fm_estimator_message() in the calling thread. */
void fmi_estimate_message_keep(fm_estimator *self, const char *text);

struct fm_result {
  /* The matches (n x 2 each) and their covariances (n x 3, or NULL): the
   * caller's arrays, only read, while the estimate runs; the result's own
   * copies once it is returned (estimate.c). */
  double *x1, *x2;
  double *cov1, *cov2;
  int method;          /* FMI_METHOD_* */
  int linear;          /* the linear method run (the start of nonlinear) */
  int normalization;   /* FMI_NORM_* */
  char method_name[32], normalization_name[32];
  /* The nonlinear refinement: names "" and report zero for linear methods. */
  char criterion_name[32], optimizer_name[32];
  fmi_refine_report refine; /* its trace is NULL */
  size_t n;
  int count;                       /* solutions, 1..FM_MAX_SOLUTIONS */
  double F[FM_MAX_SOLUTIONS][9];   /* F[0] is the estimate */
  double e1[3], e2[3];
  double kappa;
  /* The robust methods (zero, NULL and "" for the others, whose every
   * match is an inlier of weight 1). */
  unsigned char *inliers; /* n flags, or NULL: all inliers */
  double *weights;        /* n weights, or NULL: the inlier flags (all 1
                             when inliers is NULL too) */
  double sigma;           /* robust standard deviation, pixels (NaN: none) */
  long long samples, degenerate_samples;
  char stop_reason[64];
  char warning[FMI_MESSAGE_SIZE];
  /* The options of the estimate, and its wall-clock time (fm_report.h). */
  fmi_option_value options[FMI_EST_COUNT];
  double seconds;
  struct fmi_uncertainty *uncertainty; /* option uncertainty, or NULL */
  /* Model selection between F and a homography (gric.c); NaN: none. */
  double gric_F, gric_H, gric_sigma;
};

/* A monotonic clock, in seconds (NaN without one; report.c). */
double fmi_seconds_now(void);

/* The six option setters and getters of an object type that has members
 * `options` (fmi_option_value[]) and `message` (char[FMI_MESSAGE_SIZE]),
 * written once for fm_estimator and fm_synth. A NULL object gives
 * FM_EINVAL; a setter first calls clear(self), which forgets the object's
 * last message, and explains a failure in `message`. */
#define FMI_DEFINE_OPTION_ACCESSORS(prefix, type, table, clear)               \
  fm_status prefix##_set_double(type *self, const char *name, double value)  \
  {                                                                          \
    if (!self)                                                               \
      return FM_EINVAL;                                                      \
    clear(self);                                                             \
    return fmi_options_set_double(table, self->options, name, value,         \
                                  self->message);                            \
  }                                                                          \
  fm_status prefix##_set_int(type *self, const char *name, long long value)  \
  {                                                                          \
    if (!self)                                                               \
      return FM_EINVAL;                                                      \
    clear(self);                                                             \
    return fmi_options_set_int(table, self->options, name, value,            \
                               self->message);                               \
  }                                                                          \
  fm_status prefix##_set_string(type *self, const char *name,                \
                                const char *value)                           \
  {                                                                          \
    if (!self)                                                               \
      return FM_EINVAL;                                                      \
    clear(self);                                                             \
    return fmi_options_set_text(table, self->options, name, value,           \
                                self->message);                              \
  }                                                                          \
  fm_status prefix##_get_double(const type *self, const char *name,          \
                                double *value)                               \
  {                                                                          \
    char msg[FMI_MESSAGE_SIZE];                                              \
    if (!self)                                                               \
      return FM_EINVAL;                                                      \
    return fmi_options_get_double(table, self->options, name, value, msg);   \
  }                                                                          \
  fm_status prefix##_get_int(const type *self, const char *name,             \
                             long long *value)                               \
  {                                                                          \
    char msg[FMI_MESSAGE_SIZE];                                              \
    if (!self)                                                               \
      return FM_EINVAL;                                                      \
    return fmi_options_get_int(table, self->options, name, value, msg);      \
  }                                                                          \
  fm_status prefix##_get_string(const type *self, const char *name,          \
                                char *buf, size_t size)                      \
  {                                                                          \
    char msg[FMI_MESSAGE_SIZE];                                              \
    if (!self)                                                               \
      return FM_EINVAL;                                                      \
    return fmi_options_get_text(table, self->options, name, buf, size, msg); \
  }

/* ---- small dense linear algebra (linalg.c) ------------------------------- */

/* The 3 x 3 identity, row-major. */
extern const double fmi_identity3[9];

double fmi_det3(const double A[9]);
void fmi_mul3(const double A[9], const double B[9], double C[9]);
/* out = J C J^T (rows x rows) for J rows x cols and C cols x cols, all
 * row-major, rows and cols at most 9: a covariance propagated to first
 * order. */
void fmi_propagate(int rows, int cols, const double *J, const double *C,
                   double *out);
void fmi_transpose3(const double A[9], double At[9]);
void fmi_mul3v(const double A[9], const double v[3], double out[3]);
/* The cofactors C_ij of a 3x3 matrix, which are also d det / d A_ij. */
void fmi_cofactor3(const double A[9], double C[9]);
/* Inverse of a 3x3 matrix; FM_EDEGENERATE when it is singular. */
fm_status fmi_inverse3(const double A[9], double Ainv[9]);
void fmi_skew(const double v[3], double S[9]); /* S x = v cross x */
/* SVD of a 3x3 row-major A = U diag(s) Vt, s non-increasing. */
fm_status fmi_svd3(const double A[9], double U[9], double s[3], double Vt[9]);
/* Singular values s[9] and right singular vectors of a 9x9 column-major
 * matrix: row k of Vt (Vt[k + 9 j], j = 0..8) goes with s[k]. */
fm_status fmi_svd9(const double A[81], double s[9], double Vt[81]);
/* Reduces the rows x 9 matrix A (rows <= 9, row-major) to reduced row
 * echelon form by Gauss-Jordan elimination with partial pivoting; pivot[r]
 * gets the column of row r's pivot. Returns the rank, pivots below 1e-10
 * of the largest entry counting as zero. A small exact solver for the
 * minimal samples, where a LAPACK call would cost more than the work. */
int fmi_row_reduce9(double (*A)[9], int rows, int pivot[]);
/* The null vector of a reduced A of that rank whose entry free_col (a
 * non-pivot column) is 1 and whose other non-pivot entries are 0. */
void fmi_null_vector9(double (*A)[9], int rank, const int pivot[],
                      int free_col, double f[9]);
/* Least squares min ||A x - B|| for a column-major m x k matrix A (m >= k)
 * and nrhs right-hand sides B (m x nrhs, overwritten: the solution is in its
 * first k rows). Sets *rank with relative tolerance rcond. */
fm_status fmi_lstsq(int m, int k, int nrhs, double *A, double *B,
                    double rcond, int *rank);

/* ---- normalisation of image coordinates (normalize.c), Sect. 3.2.5 ------ */

/* Centroid, 2x2 scatter (covariance: sxx, sxy, syy), mean distance to the
 * centroid and the standard deviations along the principal axes of a point
 * set (both zero when the points coincide, the minor one zero when they
 * are collinear; each accurate to rounding errors of the coordinates), and
 * the largest coordinate magnitude, in a few passes. */
typedef struct fmi_point_stats {
  double centroid[2];
  double scatter[3];
  double mean_distance;
  double spread_major, spread_minor;
  double major_axis[2]; /* unit vector */
  double max_coordinate;
} fmi_point_stats;

void fmi_point_stats_compute(size_t n, const double *x, fmi_point_stats *st);
/* A matrix divided by its entry of largest magnitude (a homogeneous
 * transformation is defined up to scale; products of scaled ones cannot
 * overflow). The zero matrix is copied. */
void fmi_scale_to_unit_max(const double A[9], double out[9]);
/* An estimate in the normalised coordinates it was computed in:
 * x_n = T1 x1, T2 x2 and F = T2^T Fn T1 in pixels. */
typedef struct fmi_normalized_F {
  double T1[9], T2[9], F[9];
} fmi_normalized_F;
/* F = T2^T Fn T1 (Sect. 3.2.5 in libfm's convention) in pixels, unit
 * norm, for an Fn found in the coordinates x_n = T x. */
fm_status fmi_denormalize(const double T1[9], const double T2[9],
                          const double Fn[9], double F[9]);
/* T (pixels to normalised coordinates) of normalisation `kind`;
 * FM_EDEGENERATE when the points do not allow it. */
fm_status fmi_normalization(int kind, const fmi_point_stats *st, double T[9]);

/* ---- design matrix and linear methods (linear.c) ------------------------- */

/* Row u of eq. (8) in libfm's convention, u . f = x2^T F x1 with f = F
 * row-major, for the points p1, p2 (already normalised). */
void fmi_design_row(const double p1[2], const double p2[2], double u[9]);
/* Builds U_n for the n matches normalised by T1 and T2 (row i = u_i of
 * eq. (8) in our convention, u_i^T f = x2^T F x1 with f = F row-major, times
 * weights[i] when weights is not NULL, Sect. 3.4.1) and reduces it by
 * Householder QR to the 9x9 upper-triangular R with ||U_n f|| = ||R f|| for
 * every f. R is column-major. */
void fmi_design_reduce(size_t n, const double *x1, const double *x2,
                       const double T1[9], const double T2[9],
                       const double *weights, double R[81]);
/* Eigen analysis, Sect. 3.2.2: f = the right singular vector of the
 * smallest singular value (row 8 of Vt). */
void fmi_eight_point(const double Vt[81], double F[9]);
/* ||R f|| = ||U_n f|| for the reduced design matrix R. */
double fmi_residual_norm(const double R[81], const double f[9]);
/* Candidate selection of Sect. 3.2.1 and 3.3: when ||R f|| / ||f|| is below
 * *best, stores it there, copies f into F and returns 1. */
int fmi_keep_best(const double R[81], const double f[9], double *best,
                  double F[9]);
/* Fixed coefficient, Sect. 3.2.1. */
fm_status fmi_eight_point_fixed(const double R[81], double rcond, double F[9]);

/* ---- cubic equations (polynomial.c) -------------------------------------- */

/* Real roots (lambda_k, mu_k) up to scale of the homogeneous cubic
 * c[3] l^3 + c[2] l^2 m + c[1] l m^2 + c[0] m^3 = 0, the larger of |lambda|,
 * |mu| equal to 1. Returns the number of roots counted with multiplicity
 * (1 or 3; a double root appears twice, also one that rounding has made a
 * complex pair), or 0 when all coefficients vanish (every ratio is a
 * root). */
int fmi_homogeneous_cubic_roots(const double c[4], double lambda[3],
                                double mu[3]);
/* The real parts of the degree (1..6) complex roots of the polynomial
 * a[degree] t^degree + ... + a[0] (a[degree] != 0), from the eigenvalues of
 * its companion matrix. Returns their count, 0 when LAPACK fails. */
int fmi_polynomial_real_parts(int degree, const double *a, double *re);
/* Coefficients c of det(l A + m B) as above. */
void fmi_det_pencil(const double A[9], const double B[9], double c[4]);

/* ---- rank-2 methods (sevenpoint.c, rank2.c) ------------------------------ */

/* Sect. 3.1: the 1 to 3 singular F in the pencil spanned by the two last
 * right singular vectors. Returns the count, or 0 when the pencil is
 * entirely singular (degenerate). */
int fmi_seven_point(const double Vt[81], double F[FM_MAX_SOLUTIONS][9]);
/* The 1 to 3 singular members l F1 + m F2 of a pencil (det = 0 is a cubic
 * in (l, m)); 0 when the whole pencil is singular. */
int fmi_singular_pencil(const double F1[9], const double F2[9],
                        double F[FM_MAX_SOLUTIONS][9]);
/* Sect. 3.3: F with det F = 0 minimising ||R f||, ||f|| = 1. */
fm_status fmi_rank2_analytic(const double R[81], double rcond, double F[9]);

/* ---- the 36-map parameterisation (param.c), Sect. 3.4.2 ----------------- */

/* A map: the row i0 and column j0 that depend on the others, and which of
 * (a, b, c, d) is fixed to 1 (0..3). */
typedef struct fmi_map {
  int i0, j0, fixed;
} fmi_map;

/* The best map for F (largest quality, Sect. 3.4.2); FM_EDEGENERATE when F
 * has rank below 2. *quality may be NULL. */
fm_status fmi_map_choose(const double F[9], fmi_map *map, double *quality);
/* The quality of a given map, with its fixed coefficient, for F (0 when
 * it cannot represent F). */
double fmi_map_quality(const double F[9], const fmi_map *map);
/* That quality over the best map's, in [0, 1] (0 for F of rank below 2). */
double fmi_map_quality_ratio(const double F[9], const fmi_map *map);
/* Parameters p (7) of a rank-2 F in a map, and back (F up to scale). */
fm_status fmi_map_from_F(const fmi_map *map, const double F[9], double p[7]);
void fmi_map_to_F(const fmi_map *map, const double p[7], double F[9]);
/* dF/dp: J[7 e + k] = d F_e / d p_k with F row-major (9 x 7). */
void fmi_map_jacobian(const fmi_map *map, const double p[7], double J[63]);

/* ---- criteria of the nonlinear methods (criteria.c, correction.c) ------ */

/* Choices of "criterion", in table order. */
enum { FMI_CRIT_EPIPOLAR, FMI_CRIT_SAMPSON, FMI_CRIT_REPROJECTION,
       FMI_CRIT_ITERATIVE_LINEAR };

/* Matches in the coordinates the optimiser works in, with the covariance
 * of each point in those coordinates: cov1, cov2 (n x 3: xx, xy, yy), or
 * when NULL var1 I and var2 I for every match. Distances are measured in
 * the inverse of that metric: pixels for pixel-unit covariances. Match k
 * of the problem is match idx[k] of x1, x2 (k itself when idx is NULL:
 * the robust methods refine over their inliers without copying them), its
 * points T1 x1 and T2 x2 (similarities, applied when read; x1 and x2
 * themselves when NULL). Criterion iterative-linear takes no idx. */
typedef struct fmi_problem {
  size_t n;
  const double *x1, *x2;
  const size_t *idx;
  const double *T1, *T2;
  const double *cov1, *cov2;
  double var1, var2;
  int criterion;
} fmi_problem;

/* The index in x1, x2 (and cov1, cov2) of match k of pb. */
static inline size_t fmi_problem_match(const fmi_problem *pb, size_t k)
{
  return pb->idx ? pb->idx[k] : k;
}

/* The points of match k of pb in the optimiser's coordinates. */
static inline void fmi_problem_points(const fmi_problem *pb, size_t k,
                                      double p1[2], double p2[2])
{
  size_t i = fmi_problem_match(pb, k);
  const double *x1 = &pb->x1[2 * i], *x2 = &pb->x2[2 * i];
  if (pb->T1) {
    p1[0] = pb->T1[0] * x1[0] + pb->T1[2];
    p1[1] = pb->T1[4] * x1[1] + pb->T1[5];
    p2[0] = pb->T2[0] * x2[0] + pb->T2[2];
    p2[1] = pb->T2[4] * x2[1] + pb->T2[5];
  } else {
    memcpy(p1, x1, 2 * sizeof *p1);
    memcpy(p2, x2, 2 * sizeof *p2);
  }
}

/* Residuals per match of a criterion (2 for epipolar, else 1). */
int fmi_criterion_residual_count(int criterion);
/* The residuals of match i under F into res, and, when grad is not NULL,
 * their gradients with respect to F (9 per residual). Returns the count. */
int fmi_criterion_residuals(const fmi_problem *pb, const double F[9], size_t i,
                            double res[2], double grad[18]);
/* w_i of eq. (16): (1 / |h|^2 + 1 / |g|^2)^(1/2), so that w_i r_i gives
 * the epipolar criterion; 0 for a match at an epipole. */
double fmi_epipolar_weight(const fmi_problem *pb, const double F[9], size_t i);
/* Sum of the squared residuals over the matches. */
double fmi_criterion_cost(const fmi_problem *pb, const double F[9]);
/* The optimal correction y of match x = (x1, y1, x2, y2) under F with the
 * point covariances c1, c2 (xx, xy, yy, positive definite): the globally
 * nearest point of the variety y2^T F y1 = 0 in their metric. Returns the
 * signed distance from x to it (positive where x2^T F x1 > 0). */
double fmi_optimal_correction(const double F[9], const double x[4],
                              const double c1[3], const double c2[3],
                              double y[4]);

/* ---- refinement: minimising a criterion (lm.c, nlopt_min.c, iterative.c) */

/* Each minimises pb's criterion starting from F (a rank-2 matrix in pb's
 * coordinates) and writes the minimiser back into F, never one of higher
 * cost than the start. Failures: FM_ENOMEM, FM_ENUMERIC, FM_EDEGENERATE
 * (F of rank below 2), each with msg set. */
fm_status fmi_refine_minpack(const fmi_problem *pb,
                             const fmi_refine_config *cfg, double F[9],
                             fmi_refine_report *report,
                             char msg[FMI_MESSAGE_SIZE]);
/* The same from a given map (tests use it to force a poor one). */
fm_status fmi_refine_minpack_from(const fmi_problem *pb,
                                  const fmi_refine_config *cfg,
                                  const fmi_map *start, double F[9],
                                  fmi_refine_report *report,
                                  char msg[FMI_MESSAGE_SIZE]);
fm_status fmi_refine_nlopt(const fmi_problem *pb, const fmi_refine_config *cfg,
                           double F[9], fmi_refine_report *report,
                           char msg[FMI_MESSAGE_SIZE]);
/* Sect. 3.4.1: the 8-point method reweighted by eq. (16) until F settles,
 * the review's scheme; its fixed point is near the minimiser of the
 * epipolar criterion, not on it (see iterative.c). The result is the
 * iterate of lowest epipolar cost. */
fm_status fmi_refine_iterative(const fmi_problem *pb,
                               const fmi_refine_config *cfg, double F[9],
                               fmi_refine_report *report,
                               char msg[FMI_MESSAGE_SIZE]);

/* ---- geometry helpers (geometry.c) --------------------------------------- */

/* Sampson and symmetric epipolar distance of one match under F. */
double fmi_sampson(const double F[9], const double x1[2], const double x2[2]);
double fmi_symmetric(const double F[9], const double x1[2], const double x2[2]);
double fmi_algebraic(const double F[9], const double x1[2], const double x2[2]);
/* max(d1, d2) of one match: its larger distance to an epipolar line (0
 * when neither line is defined). */
double fmi_max_epipolar(const double F[9], const double x1[2],
                        const double x2[2]);
int fmi_all_finite(size_t count, const double *v);
/* Scales the homogeneous point e to unit length with the sign rule of
 * fm_epipoles; 0 when it is zero or not finite. */
int fmi_unit_point(double e[3]);

/* ---- counter-based random numbers (rng.c) -------------------------------- */

/* The k-th number of stream `stream` under `seed` is a fixed function of
 * (seed, stream, k): streams never share state, so results do not depend on
 * the order or the thread in which streams are consumed. */
typedef struct fmi_rng {
  uint64_t key;
  uint64_t counter;
} fmi_rng;

void fmi_rng_init(fmi_rng *rng, uint64_t seed, uint64_t stream);
uint64_t fmi_rng_next(fmi_rng *rng);
double fmi_rng_uniform(fmi_rng *rng);  /* in [0, 1), 53 random bits */
double fmi_rng_gaussian(fmi_rng *rng); /* standard normal */

/* ---- robust estimation: matches, samplers, scores, the search ----------- */

/* Matches in pixels and in isotropically normalised coordinates
 * u = T x = s x + c (s1 = T1[0], s2 = T2[0]), in which the robust methods
 * compute: their hypotheses F are those of the normalised coordinates, and
 * distances are turned back into pixels through s1 and s2, so that far-off
 * or huge coordinates lose no precision. The normalised coordinates are
 * computed when read (fmi_match_u), not stored: two multiplications and
 * additions a point, against 32 bytes a match for a copy. */
typedef struct fmi_matches {
  size_t n;
  const double *x1, *x2;
  double T1[9], T2[9];
  double s1, s2;
} fmi_matches;

/* m for the matches of r (m reads r->x1 and r->x2); FM_EDEGENERATE when
 * they cannot be normalised. */
fm_status fmi_matches_init(fmi_matches *m, const fm_result *r);
/* The normalised coordinates u1 = T1 x1 and u2 = T2 x2 of match i. */
static inline void fmi_match_u(const fmi_matches *m, size_t i, double u1[2],
                               double u2[2])
{
  u1[0] = m->T1[0] * m->x1[2 * i] + m->T1[2];
  u1[1] = m->T1[4] * m->x1[2 * i + 1] + m->T1[5];
  u2[0] = m->T2[0] * m->x2[2 * i] + m->T2[2];
  u2[1] = m->T2[4] * m->x2[2 * i + 1] + m->T2[5];
}
/* A contrario tests (contrario.c, Moisan and Stival 2004). A false match
 * falls within the band of a model as densely as beside it, between one
 * and FMI_CHANCE_BESIDE bands away. fmi_log_false_alarms: the log of the
 * expected number of models, each from one of the C(n, sample) samples
 * with up to `solutions` solutions, that gather count of the n matches in
 * their band by chance, when `beside` matches lie beside it and a match
 * lands in the band with probability at least `least`.
 * fmi_log_false_alarms_F: the same for the 7-point F (normalised
 * coordinates) whose band is set by its inliers (mask), count of them
 * independent events (fmi_independent_inliers), n > 7. The density
 * beside the band leaves out the matches flagged in ignore (or NULL):
 * another candidate for an inlier's point, say, lies by it and along its
 * line whatever the geometry, and says nothing of where chance matches
 * fall.
 * They still count among the n matches that chance could have put in
 * the band (a point with k candidates has k chances to land there).
 * scratch: n doubles. */
#define FMI_CHANCE_BESIDE 5.0
double fmi_log_false_alarms(size_t n, int sample, double solutions,
                            size_t count, size_t beside, double least);
double fmi_log_false_alarms_F(const fmi_matches *m, const double F[9],
                              const unsigned char *mask,
                              const unsigned char *ignore, size_t count,
                              double *scratch);
/* The scale of the images' content, pixels: 1 / T[0], the points' mean
 * distance to their centroid over sqrt(2) (the smaller image's). */
double fmi_matches_scale(const fmi_matches *m);
/* A noise level above this share of the images' scale is implausible (no
 * feature matcher has it): the robust methods treat it so. */
#define FMI_IMPLAUSIBLE_NOISE 0.05

/* The minimal subsample, Sect. 3.1 and 3.7.2. */
#define FMI_SAMPLE_SIZE 7

/* The 1 to 3 F (normalised coordinates) through the matches idx[0..6] of
 * u1, u2; 0 when the sample is degenerate (minimal.c). */
int fmi_seven_point_sample(const double *u1, const double *u2,
                           const size_t idx[FMI_SAMPLE_SIZE],
                           double F[FM_MAX_SOLUTIONS][9]);
/* The same for the matches idx[0..6] of m. */
int fmi_seven_point_matches(const fmi_matches *m,
                            const size_t idx[FMI_SAMPLE_SIZE],
                            double F[FM_MAX_SOLUTIONS][9]);

enum { FMI_SAMPLER_UNIFORM, FMI_SAMPLER_BUCKETED, FMI_SAMPLER_PROSAC };
typedef struct fmi_sampler {
  int kind;
  size_t n;
  /* bucketed: members of bucket b are members[first[b] .. first[b+1]-1];
   * cumulative[b] is the share of matches in buckets 0..b. */
  size_t buckets, *members, *first;
  double *cumulative;
  long long *growth; /* PROSAC: T'_size for size = 0..n */
  int size;          /* matches per subsample, 1..FMI_SAMPLE_SIZE */
} fmi_sampler;

/* x1: the image-1 points (bucketing); buckets: b of the b x b grid;
 * horizon: the number of subsamples after which PROSAC samples uniformly. */
fm_status fmi_sampler_init(fmi_sampler *s, int kind, size_t n,
                           const double *x1, int buckets, long long horizon);
/* The same for subsamples of `size` matches (a minimal solver other than
 * the 7-point's); idx then gets size indices. */
fm_status fmi_sampler_init_sized(fmi_sampler *s, int kind, size_t n,
                                 const double *x1, int buckets,
                                 long long horizon, int size);
void fmi_sampler_free(fmi_sampler *s);
/* The matches of subsample k: a pure function of (seed, k). */
void fmi_sampler_draw(const fmi_sampler *s, uint64_t seed, long long k,
                      size_t idx[FMI_SAMPLE_SIZE]);

/* Squared residuals of a match (pixels^2) from points p1, p2 in
 * coordinates u = s x + c of scales s1, s2 and the F of those coordinates
 * (p2^T F p1 is the pixel residual x2^T F_pixel x1; its gradient with
 * respect to the pixels is s times that with respect to u). Pixel points
 * and a pixel F take s1 = s2 = 1. */
enum { FMI_RES_SAMPSON,        /* Sampson distance, eq. (21) */
       FMI_RES_SYMMETRIC,      /* (d1^2 + d2^2) / 2 */
       FMI_RES_SYMMETRIC_SUM   /* d1^2 + d2^2, the residual of 3.7.2 */ };

static inline double fmi_squared_residual(int kind, const double F[9],
                                          const double p1[2],
                                          const double p2[2], double s1,
                                          double s2)
{
  /* l2 = F x1 (line in image 2), l1 = F^T x2 (line in image 1). */
  double a2 = F[0] * p1[0] + F[1] * p1[1] + F[2];
  double b2 = F[3] * p1[0] + F[4] * p1[1] + F[5];
  double c2 = F[6] * p1[0] + F[7] * p1[1] + F[8];
  double a1 = F[0] * p2[0] + F[3] * p2[1] + F[6];
  double b1 = F[1] * p2[0] + F[4] * p2[1] + F[7];
  double r = a2 * p2[0] + b2 * p2[1] + c2;
  double n2 = s2 * s2 * (a2 * a2 + b2 * b2);
  double n1 = s1 * s1 * (a1 * a1 + b1 * b1);
  switch (kind) {
  case FMI_RES_SAMPSON:
    return n1 + n2 > 0 ? r * r / (n1 + n2) : 0;
  case FMI_RES_SYMMETRIC:
    return (n1 > 0 && n2 > 0) ? 0.5 * r * r * (1 / n1 + 1 / n2)
                              : (r == 0 ? 0 : HUGE_VAL);
  default:
    return (n1 > 0 && n2 > 0) ? r * r * (1 / n1 + 1 / n2)
                              : (r == 0 ? 0 : HUGE_VAL);
  }
}

/* The squared residual of match i of m under the normalised-coordinate
 * F. */
static inline double fmi_match_residual(int kind, const fmi_matches *m,
                                        const double F[9], size_t i)
{
  double u1[2], u2[2];
  fmi_match_u(m, i, u1, u2);
  return fmi_squared_residual(kind, F, u1, u2, m->s1, m->s2);
}

/* How a hypothesis is scored (score.c); lower scores are better. */
enum { FMI_SCORER_MEDIAN,   /* LMedS: the median squared residual */
       FMI_SCORER_MARGINAL  /* the truncated quadratic marginalised over a
                               threshold uniform on (0, threshold] */ };
typedef struct fmi_score_config {
  int scorer, residual;
  double threshold; /* pixels, marginal scorer */
  /* Early rejection by Wald's sequential probability ratio test
   * (Chum-Matas 2008), marginal scorer: on when sprt_A > 1. */
  double sprt_A, sprt_delta, sprt_epsilon;
  const size_t *order; /* order in which the matches are verified */
} fmi_score_config;

typedef struct fmi_score_tally {
  long long verified, consistent; /* matches tested, within threshold */
  int rejected;                   /* 1 when rejected before the end */
} fmi_score_tally;

/* The score of F (normalised coordinates) over every match, or HUGE_VAL as soon as it is
 * known to exceed `bound` or the SPRT rejects it. scratch: n doubles
 * (median scorer). *support: matches within the threshold (marginal) or
 * at or below the median (median). */
double fmi_score(const fmi_score_config *c, const fmi_matches *m,
                 const double F[9], double bound, double *scratch,
                 size_t *support, fmi_score_tally *tally);
/* h of LMedS's h-th smallest squared residual for n matches (n >= 8). */
size_t fmi_lmeds_rank(size_t n);
/* The per-match loss of the marginal scorer, and its IRLS weight
 * psi(r) / (2 r) (1 at r = 0, 0 from the threshold on). */
double fmi_marginal_loss(double r2, double threshold);
double fmi_marginal_weight(double r2, double threshold);
/* The k-th smallest of v[0..n-1] (0-based; v is reordered). */
double fmi_select(double *v, size_t n, size_t k);

/* A scored hypothesis: F in normalised coordinates, and the subsample that produced it
 * (ties between equal scores go to the earlier subsample). */
typedef struct fmi_hypothesis {
  double F[9];
  double score;
  size_t support;
  long long sample;
  int solution;
} fmi_hypothesis;

enum { FMI_STOP_NONE, FMI_STOP_ALL_DRAWN, FMI_STOP_CONFIDENCE,
       FMI_STOP_MAX_ITERATIONS, FMI_STOP_ALL_DEGENERATE };

/* Matches that share a point (subsets.c): group[k][i] is the group of
 * match i's point in image k + 1 (matches of one point share it), and
 * group[2][i] that of the whole match (repeated in both images); NULL
 * when none repeats; count[k] groups; members is scratch for as many
 * counts as the most groups. */
typedef struct fmi_point_groups {
  size_t *group[3], count[3], *members;
} fmi_point_groups;
typedef struct fmi_search_config {
  fmi_score_config score;
  const fmi_sampler *sampler;
  uint64_t seed;
  long long max_samples;
  int adaptive;      /* stop at `confidence` from the best support */
  double confidence;
  int threads;
  /* The matches' shared points, NULL when no point repeats (or when not
   * known): the stopping rule then takes every subsample of inliers to be
   * usable. */
  fmi_point_groups *groups;
  /* Called after a batch of subsamples that changed the best hypothesis
   * (local optimisation); may replace it by a better one. */
  void (*improve)(void *context, fmi_hypothesis *best);
  /* With improve, called on the runner-up (the second best of the
   * hypotheses drawn since the last improve, never one improved before;
   * NULL: none); the better of the two becomes the best. */
  void (*improve_runner)(void *context, fmi_hypothesis *runner);
  void *context;
  /* The minimal solver: NULL for the 7-point kernel (with the oriented
   * epipolar test), else one that turns the sample_size matches idx of m
   * (normalised coordinates) into its hypotheses and returns their count
   * (0 for a degenerate sample); the sampler must draw sample_size. */
  int (*solve)(const fmi_matches *m, const size_t *idx,
               double F[FM_MAX_SOLUTIONS][9]);
  int sample_size;
} fmi_search_config;

typedef struct fmi_search_report {
  fmi_hypothesis best;      /* score HUGE_VAL when nothing was found */
  fmi_hypothesis runner;    /* the runner-up since the last improve */
  long long drawn, degenerate;
  int stop;                 /* FMI_STOP_* */
} fmi_search_report;

/* The sampling loop (search.c): batches of subsamples split over threads,
 * the best hypothesis merged after each batch. */
fm_status fmi_search(const fmi_matches *m, const fmi_search_config *cfg,
                     fmi_search_report *out);
/* The best plane-and-parallax hypothesis F = [e2]x H of the dominant
 * homography, scored by `score` (planar.c); 0 when there is none or the
 * homography holds fewer than `least` matches. scratch: n doubles, pool: n
 * indices. */
int fmi_plane_parallax(const fmi_matches *m, const fmi_score_config *score,
                       uint64_t seed, size_t least, double *scratch,
                       size_t *pool, fmi_hypothesis *out);
/* Of the matches pool[0..count-1], how many lie farther than band
 * (pixels, image-2 transfer error) from their dominant homography, which
 * goes to H (planar.c). */
size_t fmi_parallax_count(const fmi_matches *m, const size_t *pool,
                          size_t count, double band, uint64_t seed,
                          double H[9]);
/* How many of pool[0..count-1] one F of H's family [e2]x H can gather
 * within band (image-2 distance to their epipolar lines) by chance. */
size_t fmi_parallax_chance(const fmi_matches *m, const double H[9],
                           const size_t *pool, size_t count, double band,
                           uint64_t seed);
/* Subsamples needed to draw one outlier-free sample with probability
 * `confidence` when a fraction `inlier_ratio` are inliers, eq. (30). */
long long fmi_samples_needed(double inlier_ratio, double confidence,
                             long long cap);
/* The same for subsamples of `size` matches. */
long long fmi_samples_needed_sized(double inlier_ratio, double confidence,
                                   long long cap, int size);
/* The same from the probability `good` that one subsample is good. */
long long fmi_samples_needed_for(double good, double confidence,
                                 long long cap);
fm_status fmi_point_groups_init(fmi_point_groups *g, const fmi_matches *m);
/* The number of distinct matches of n (exact repeats counted once, -0 as
 * 0), or 0 when out of memory or n is 0 (subsets.c). */
size_t fmi_distinct_matches(size_t n, const double *x1, const double *x2);
void fmi_point_groups_free(fmi_point_groups *g);
/* The probability that a uniform subsample of `size` of the n matches
 * holds only inliers (inlier[i] != 0, `inliers` of them) and no point
 * twice in either image; with inlier or g NULL, only the first. */
double fmi_good_sample_probability(fmi_point_groups *g,
                                   const unsigned char *inlier, size_t n,
                                   size_t inliers, int size);
/* Of the flagged matches (mask), at most one per point: a point has one
 * true match, so in each group of matches that share an image-1 or an
 * image-2 point only the one of least residual r (the first listed on a
 * tie, as among exact repeats) keeps its flag, nearest first. *count gets
 * the flags left; nothing changes when g is NULL or no point repeats.
 * FM_ENOMEM (mask unchanged) when out of memory. */
fm_status fmi_one_match_per_point(fmi_point_groups *g, const double *r,
                                  unsigned char *mask, size_t n,
                                  size_t *count);
/* The inliers (mask) as independent events into *count: the connected
 * groups of matches, linked by the points they share in either image
 * through the inliers and the matches flagged in link (NULL: every
 * match), that hold an inlier. Candidates of one point, or a cluster of
 * points each matched to each of a few others, land near their lines
 * together under an F that fits one of them; they are one event. (A
 * false candidate far from its line that happens to be another point's
 * match links nothing: hence link, the matches near their lines.) The
 * flagged matches when g is NULL or no point repeats. FM_ENOMEM when out
 * of memory. */
fm_status fmi_independent_inliers(fmi_point_groups *g,
                                  const unsigned char *mask,
                                  const unsigned char *link, size_t n,
                                  size_t *count);
/* Flags into sharer (n bytes) the matches not flagged in mask that share
 * a point with one that is (another candidate for an inlier's point, or
 * an inlier listed twice): none when g is NULL. FM_ENOMEM when out of
 * memory. */
fm_status fmi_point_sharers(fmi_point_groups *g, const unsigned char *mask,
                            size_t n, unsigned char *sharer);
/* Local optimisation (local_opt.c): the context the search's `improve`
 * callback fmi_local_optimisation gets. */
typedef struct fmi_lo_context {
  const fmi_matches *m;
  const fmi_score_config *score;
  uint64_t seed;
  double *scratch; /* n */
  /* The reweighted fits' rows of nonzero weight: their weights and
   * points, fmi_lo_row_count(n) and 4 times that (at most 2 FMI_LO_ROWS
   * and 8 FMI_LO_ROWS, whatever n). */
  double *weights, *rows;
  size_t *pool; /* n: the inliers of the hypothesis */
} fmi_lo_context;
void fmi_local_optimisation(void *context, fmi_hypothesis *best);
/* Its reweighting alone, from *best: cheaper, for a runner-up. */
void fmi_reweighted_optimisation(void *context, fmi_hypothesis *best);
/* The most rows a reweighted fit of local_opt.c takes of n matches. */
size_t fmi_lo_row_count(size_t n);

/* The mixture fit of the Sampson distances r[0..n-1] under an F
 * (mixture.c): inliers half-normal with standard deviation sigma, outliers
 * uniform over the images' extent, by EM from sigma0 and inlier ratio
 * gamma0. Only the matches flagged in eligible (NULL: every match) may be
 * inliers; the others are outliers by construction. mask (or NULL; it may
 * be eligible itself) gets the matches whose posterior of being inliers
 * is at least 1/2, *count their number, *loglik the mixture's
 * log-likelihood. Returns sigma, at most FMI_IMPLAUSIBLE_NOISE of the
 * images' scale. */
double fmi_mixture_inliers(const fmi_matches *m, const double *r,
                           const unsigned char *eligible, double sigma0,
                           double gamma0, unsigned char *mask, size_t *count,
                           double *loglik);
/* The Sampson distances (pixels) of every match under F. */
void fmi_sampson_distances(const fmi_matches *m, const double F[9],
                           double *r);

/* 1 when F has rank below 2 (to relative rounding level). */
int fmi_rank_below_two(const double F[9]);
/* The SPRT's decision threshold A for delta and epsilon (Chum-Matas). */
double fmi_sprt_threshold(double delta, double epsilon);
/* Subsamples after which sampling stops when all were degenerate. */
long long fmi_samples_degenerate_limit(double confidence);
/* Threads to use for option value `threads` (0: every core). */
int fmi_thread_count(long long threads);

/* The robust methods (robust.c, mestimator.c): fill r->F[0], the robust
 * outputs of r, and est (the estimate in normalised coordinates, from which
 * the epipoles are found). */
fm_status fmi_robust_estimate(fm_estimator *self, fm_result *r,
                              fmi_normalized_F *est);
fm_status fmi_m_estimate(fm_estimator *self, fm_result *r,
                         fmi_normalized_F *est);

/* Method nonlinear (refine.c): refines the linear start est (normalised
 * coordinates, so that large or far-off coordinates lose no precision) by
 * the options of self; the result in pixels into r->F[0], in the
 * optimiser's normalised coordinates into est. The matches are
 * idx[0..r->n-1] of r->x1, r->x2 (the first r->n when idx is NULL), st1
 * and st2 their point statistics. */
fm_status fmi_refine_result(fm_estimator *self, fm_result *r,
                            const size_t *idx, const fmi_point_stats *st1,
                            const fmi_point_stats *st2,
                            fmi_normalized_F *est);
/* est's F in the coordinates of T1, T2 instead of est's own, unit norm. */
fm_status fmi_normalized_F_in(const fmi_normalized_F *est, const double T1[9],
                              const double T2[9], double Fn[9]);

/* ---- uncertainty of F and of the epipoles (uncertainty.c, monte_carlo.c,
 * confidence.c), Sect. 3.8 ------------------------------------------------ */

typedef struct fmi_uncertainty {
  int kind;                /* FMI_UNCERTAINTY_ANALYTIC or _STATISTICAL */
  double sigma;            /* the noise level assumed, pixels */
  double cov_F[81];        /* of the unit-norm F in pixels, row-major */
  double mean_F[9];        /* statistical: the mean of the aligned runs */
  int has_parameters;      /* analytic: cov_p and map are set */
  double cov_p[49];
  fmi_map map;
  double cov_e_h[2][9];    /* of the unit homogeneous epipoles e1, e2 */
  double cov_e[2][4];      /* of their pixel positions (x, y) */
  int epipole_status[2];   /* FM_EPIPOLE_* */
  long long runs, failures;
} fmi_uncertainty;

/* Computes option uncertainty for the finished result r into
 * r->uncertainty (left NULL for "none"). */
fm_status fmi_uncertainty_compute(fm_estimator *self, fm_result *r);
/* The noise level of the matches of nonzero weight (fmi_result_weight)
 * under r->F[0]: from their Sampson distances with p = 7 degrees of
 * freedom (4 for the affine methods; Sect. 3.8.2), by eq. (29)'s median
 * rule for the falling weights of an M-estimator; 1 when the matches have
 * covariances (taken as given). NaN when no more than p matches carry
 * weight. */
double fmi_uncertainty_sigma(const fm_result *r);
/* The weight of match i in the criterion r->F[0] minimises (1 for the
 * methods that weight every match alike). */
double fmi_result_weight(const fm_result *r, size_t i);
/* Statistical covariance, Sect. 3.8.1 (monte_carlo.c). */
fm_status fmi_uncertainty_statistical(fm_estimator *self, fm_result *r,
                                      fmi_uncertainty *u);
/* The epipoles' covariances of u from u->cov_F (first order) and their
 * statuses (confidence.c). */
fm_status fmi_epipole_covariances(const fm_result *r, fmi_uncertainty *u);
/* The status of epipole e (unit, homogeneous) of covariance cov_h. */
int fmi_epipole_status(const double e[3], const double cov_h[9]);
/* The pixel covariance of unit homogeneous e from cov_h (NaN at
 * infinity). */
void fmi_epipole_pixel_covariance(const double e[3], const double cov_h[9],
                                  double cov[4]);
/* H (normalised coordinates, u2 = H u1) through the matches idx[0..k-1],
 * exactly for k = 4, else in the least-squares sense of the DLT; 0 when
 * they do not determine it (planar.c). */
int fmi_fit_homography(const fmi_matches *m, const size_t *idx, size_t k,
                       double H[9]);
/* The dominant homography of m by `samples` draws of 4 matches (streams
 * of seed), scored by the marginal loss of image-2 transfer errors up to
 * threshold (pixels), then refitted to its inliers; *held gets its inlier
 * count. pool: n indices of room. Returns 0 when none holding `least`
 * matches or more was found (planar.c). */
int fmi_dominant_homography(const fmi_matches *m, double threshold,
                            size_t samples, uint64_t seed, size_t least,
                            size_t *pool, double H[9], size_t *held);

/* ---- degeneracy diagnosis (gric.c), Sect. 5.2 ---------------------------- */

/* Scores F (est, with the inliers of r) against the least-squares
 * homography of the same matches by GRIC (Torr 1997): r->gric_F,
 * r->gric_H and r->gric_sigma, NaN when they cannot be compared (fewer
 * than 8 inliers, no homography through them, an implausible noise
 * level); a warning in r when the homography wins. Its sampling has
 * streams of its own, whatever option seed: the diagnosis of the same
 * inliers is the same for every method. FM_ENOMEM is the only failure. */
fm_status fmi_gric_diagnose(fm_result *r, const fmi_normalized_F *est);

/* ---- comparing two F (fdiff.c), Sect. 4.1 -------------------------------- */

/* The four distances (pixels) of sample k of fm_fdiff(F1, F2, ...): x1 to
 * its line in image 1 and x2 to its line in image 2 for the points drawn
 * under the first matrix of the canonical order, then those drawn under
 * the second. A pure function of its arguments. */
fm_status fmi_fdiff_sample(const double F1[9], const double F2[9],
                           const double size1[2], const double size2[2],
                           long long seed, long long k, double d[4]);
/* ---- projective reconstruction (basis.c) -------------------------------- */

/* Scales the homogeneous scene point X to unit norm with X4 >= 0 (when
 * X4 = 0, the first non-zero coordinate positive), whatever its scale; 0
 * when it is zero or not finite. */
int fmi_unit_point4(double X[4]);

/* ---- affine cameras (affine.c, affine_ransac.c), Sect. 5.3 ------------- */

typedef struct fmi_affine_report {
  double kappa;  /* largest over second smallest eigenvalue of the 4 x 4
                    scatter matrix of the centred matches */
  double spread; /* RMS spread of the matches along the direction of that
                    second smallest eigenvalue, pixels */
} fmi_affine_report;

/* The orthogonal regression of the matches selected by mask (NULL: all):
 * est gets T1, T2 (one scale for both images) and the affine F of those
 * coordinates. FM_EDEGENERATE when the matches span fewer than three
 * dimensions of R^4 beyond rank_tolerance (relative singular value) or
 * rounding, or are fewer than 4; FM_ENUMERIC, FM_ENOMEM. */
fm_status fmi_affine_fit(size_t n, const double *x1, const double *x2,
                         const unsigned char *mask, double rank_tolerance,
                         fmi_normalized_F *est, fmi_affine_report *report);
/* est's affine F in pixels, unit norm, with exact zeros in its form. */
fm_status fmi_affine_denormalize(const fmi_normalized_F *est, double F[9]);
/* Method affine: r->F[0] in pixels, est as fmi_affine_fit's. */
fm_status fmi_affine_estimate(fm_estimator *self, fm_result *r,
                              fmi_normalized_F *est);
/* Method ransac-affine, the same outputs and the robust ones of r. */
fm_status fmi_affine_robust(fm_estimator *self, fm_result *r,
                            fmi_normalized_F *est);
/* The text of FMI_STOP_* into r->stop_reason (robust.c). */
void fmi_set_stop_reason(fm_result *r, int stop);
/* After fmi_search returned status into rep: the counts and stop reason in
 * r, and the message of a failure (out of memory, or every subsample
 * degenerate: "the matches do not determine MODEL"). */
fm_status fmi_search_outcome(fm_estimator *self, fm_result *r,
                             const fmi_search_report *rep, fm_status status,
                             const char *model);

#endif /* FM_INTERNAL_H */
