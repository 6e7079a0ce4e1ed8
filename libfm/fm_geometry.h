/* libfm — fm_geometry.h: epipolar geometry of a known F, and F from cameras.
 *
 * Convention: x2^T F x1 = 0. F is a 3x3 row-major double[9]; points are
 * pixel coordinates, n x 2 row-major; lines are homogeneous (a, b, c) with
 * a x + b y + c = 0.
 */
#ifndef FM_GEOMETRY_H
#define FM_GEOMETRY_H

#include <stddef.h>
#include "fm_base.h"
#include "fm_estimator.h" /* fm_distance */

#ifdef __cplusplus
extern "C" {
#endif

/* Which image a set of points lies in. */
typedef enum fm_image { FM_IMAGE_1 = 1, FM_IMAGE_2 = 2 } fm_image;

/* The epipoles: e1 in image 1 (F e1 = 0) and e2 in image 2 (F^T e2 = 0), as
 * homogeneous unit vectors with a non-negative third coordinate (when it is
 * exactly zero — the epipole at infinity — the first non-zero coordinate is
 * positive). For a pixel position divide by the third coordinate. Either
 * output may be NULL. FM_EINVAL for a NULL or non-finite F, FM_EDEGENERATE
 * when F has rank below 2 (its null space, hence the epipole, is not a
 * point). A rank-3 F is accepted: its nearest null vectors are returned. */
FM_API fm_status fm_epipoles(const double F[9], double e1[3], double e2[3]);

/* Epipolar lines of n points lying in image `image`: for points of image 1
 * the lines F x1 in image 2, for points of image 2 the lines F^T x2 in
 * image 1. lines is n x 3 row-major, each scaled so that a^2 + b^2 = 1 (so
 * that a x + b y + c is a signed distance in pixels); a line that is not
 * defined (a point at an epipole) is written as (0, 0, 0). */
FM_API fm_status fm_epipolar_lines(const double F[9], fm_image image,
                                   size_t n, const double *points,
                                   double *lines);

/* Signed distance of point (x, y) to line l = (a, b, c), Sect. 2.1:
 * (a x + b y + c) / sqrt(a^2 + b^2). NaN when a = b = 0 or a pointer is
 * NULL. */
FM_API double fm_point_line_distance(const double l[3], const double p[2]);

/* Per-match distances (see fm_distance) of n matches under F into d[n].
 * The symmetric and Sampson distances are in pixels; the algebraic residual
 * uses F scaled to unit Frobenius norm. A match lying at an epipole (where
 * its epipolar line is undefined) gets 0. FM_ENONFINITE (nothing written)
 * when a coordinate is NaN or infinite. */
FM_API fm_status fm_distances(const double F[9], fm_distance distance,
                              size_t n, const double *x1, const double *x2,
                              double *d);

/* The name of a distance, as every front end writes it: "algebraic",
 * "symmetric", "sampson", "max-epipolar" ("" for an unknown value). */
FM_API const char *fm_distance_name(fm_distance distance);
/* The distance of a name: one of fm_distance_name's, with '_' accepted for
 * '-', or "epipolar" (the name of the criterion of eq. (15), whose
 * residuals are the symmetric distance). FM_EINVAL for any other name or
 * NULL. */
FM_API fm_status fm_distance_from_name(const char *name,
                                       fm_distance *distance);

/* The singular matrix closest to A in Frobenius norm (Appendix B): with
 * A = U diag(s1, s2, s3) V^T, out = U diag(s1, s2, 0) V^T. out may be A. */
FM_API fm_status fm_closest_singular(const double A[9], double out[9]);

/* F of two cameras with 3x4 row-major projection matrices P1, P2, by the
 * general formula of eqs. (6)-(7): F = [P2 c1]_x P2 P1^+, c1 the null vector
 * of P1 (its centre) and P1^+ its pseudo-inverse. Valid for perspective and
 * affine cameras. FM_EDEGENERATE when a P has rank below 3 or both centres
 * coincide (F = 0). Output normalised as fm_estimate's. */
FM_API fm_status fm_from_projections(const double P1[12], const double P2[12],
                                     double F[9]);

/* F of two pinhole cameras with intrinsics K1, K2 (3x3, upper triangular,
 * invertible) whose coordinates are related by X2 = R X1 + t, eq. (1) in
 * libfm's convention: F = K2^-T [t]_x R K1^-1. FM_EDEGENERATE when t = 0
 * (pure rotation: F undefined) or a K is singular. Output normalised as
 * fm_estimate's. */
FM_API fm_status fm_from_motion(const double K1[9], const double K2[9],
                                const double R[9], const double t[3],
                                double F[9]);

/* Scales F to unit Frobenius norm with the sign rule of fm_estimate (entry
 * of largest magnitude positive). FM_EDEGENERATE for F = 0. */
FM_API fm_status fm_normalize_F(const double F[9], double out[9]);

/* ---- comparing two fundamental matrices, Sect. 4.1 ---------------------- */

/* The review's number of samples, and the most fm_fdiff accepts. */
#define FM_FDIFF_SAMPLES 50000
#define FM_FDIFF_MAX_SAMPLES 1000000000LL

/* The distance between two fundamental matrices in pixels, Sect. 4.1
 * ("Fdiff"), for images 1 and 2 of sizes size1 and size2 ({width,
 * height}, pixels; an image spans [0, width] x [0, height]). A sample
 * draws x1 uniformly in image 1, redrawn until its epipolar line F1 x1
 * crosses image 2, then x2 uniformly on the part of that line inside
 * image 2, and measures the distances of x2 to F2 x1 and of x1 to
 * F2^T x2; then the same with F1 and F2 exchanged. `samples` such samples
 * (the review's N: FM_FDIFF_SAMPLES) give 4 N distances: *mean is their
 * mean (the measure), *spread their standard deviation and *max the
 * largest; any output may be NULL. Sample k is drawn from a random stream
 * of (seed, k) alone, so the measure is symmetric in F1 and F2 to the
 * last bit and does not depend on the order in which samples are taken.
 * It is 0 for F2 = lambda F1 and grows with their difference. Neither F
 * needs rank 2. FM_EINVAL for a NULL or non-finite F, a size that is not
 * positive and finite (or so large that a distance overflows), samples
 * outside [1, FM_FDIFF_MAX_SAMPLES] or a negative seed; FM_EDEGENERATE for F = 0, or when the epipolar lines of
 * one F hardly ever cross the other image (fewer than one in 10^4 points:
 * the views do not overlap under it). */
FM_API fm_status fm_fdiff(const double F1[9], const double F2[9],
                          const double size1[2], const double size2[2],
                          long long samples, long long seed, double *mean,
                          double *spread, double *max);

#ifdef __cplusplus
}
#endif

#endif /* FM_GEOMETRY_H */
