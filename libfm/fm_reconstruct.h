/* libfm — fm_reconstruct.h: projective reconstruction from F (Appendix A of
 * Zhang's review).
 *
 * From F alone the scene is recovered up to a 4 x 4 projective
 * transformation (A.1). Camera matrices are 3 x 4 row-major double[12];
 * scene points are homogeneous 4-vectors, n x 4 row-major, written with
 * unit norm and a non-negative fourth coordinate (when it is exactly zero,
 * the first non-zero coordinate positive). Convention: x2^T F x1 = 0.
 */
#ifndef FM_RECONSTRUCT_H
#define FM_RECONSTRUCT_H

#include <stddef.h>
#include "fm_base.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ---- cameras from F (A.2.1) -------------------------------------------- */

/* A camera pair of F from the general family P1 = [I | 0],
 * P2 = [[e2]_x F + e2 v^T | lambda e2], e2 the unit epipole of image 2
 * (F^T e2 = 0, as fm_epipoles gives it). v NULL stands for (0, 0, 0);
 * v = 0 and lambda = 1 is the canonical pair. The F of the pair
 * (fm_from_projections) is F again when F has rank 2; a rank-3 F is
 * accepted (as fm_epipoles accepts it) and the pair's F is then the
 * closest rank-2 matrix to F (Sect. 3.2.3), not F. FM_EINVAL for NULL
 * outputs, a non-finite F, v or lambda, or lambda = 0; FM_EDEGENERATE when
 * F has rank below 2. */
FM_API fm_status fm_cameras_from_F(const double F[9], const double v[3],
                                   double lambda, double P1[12],
                                   double P2[12]);
/* The canonical pair: fm_cameras_from_F(F, NULL, 1, P1, P2). */
FM_API fm_status fm_cameras_canonical(const double F[9], double P1[12],
                                      double P2[12]);
/* P2 is defined up to sign, and its sign decides which points count as in
 * front of both cameras. This changes the sign of P2 when that makes more of
 * the n matches triangulate in front of both (w1 w2 > 0, see
 * fm_triangulate), so that points flagged FM_POINT_BEHIND are those that no
 * reconstruction puts in front of both cameras. Ties keep P2. */
FM_API fm_status fm_cameras_orient(const double P1[12], double P2[12],
                                   size_t n, const double *x1,
                                   const double *x2);

/* ---- a projective basis of five points (A.2.2) ------------------------- */

/* H (4 x 4 row-major) maps the five points X[0..4] (5 x 4 row-major) to the
 * standard basis: H X_k ~ E_k for k = 0..3 and H X_4 ~ (1, 1, 1, 1); Hinv
 * its inverse (either output may be NULL). The reconstruction in that
 * frame is H X for points and P Hinv for cameras (fm_transform_points,
 * fm_transform_camera): a frame defined by the scene itself, the same for
 * every reconstruction of it. FM_EDEGENERATE when four of the points are
 * coplanar (no basis). */
FM_API fm_status fm_projective_basis(const double X[20], double H[16],
                                     double Hinv[16]);
/* Y = H X for n points (n x 4), normalised as above; Y may be X. */
FM_API fm_status fm_transform_points(const double H[16], size_t n,
                                     const double *X, double *Y);
/* Q = P Hinv for a camera of the old frame; Q may be P. */
FM_API fm_status fm_transform_camera(const double P[12], const double Hinv[16],
                                     double Q[12]);

/* ---- triangulation (A.3) ------------------------------------------------ */

/* Triangulation methods. */
typedef enum fm_triangulation {
  FM_TRIANGULATE_LINEAR = 0,    /* the four equations of s x = P X by SVD,
                                   A.3.1 */
  FM_TRIANGULATE_ITERATIVE = 1, /* the same reweighted by 1 / (p3^T X) until
                                   the residuals are image distances,
                                   A.3.2 */
  FM_TRIANGULATE_NONLINEAR = 2, /* the reprojection error minimised by
                                   Levenberg-Marquardt from the linear
                                   solution, A.3.3 */
  FM_TRIANGULATE_OPTIMAL = 3    /* Hartley-Sturm: the match corrected to the
                                   nearest pair that satisfies the epipolar
                                   constraint (a degree-6 polynomial), then
                                   triangulated exactly: the global minimum
                                   of the reprojection error */
} fm_triangulation;

/* Per-point flags of fm_triangulate (bits). */
#define FM_POINT_AT_INFINITY 1u /* |X4| <= 1e-12 ||X||: on the plane at
                                   infinity of the cameras' frame */
#define FM_POINT_BEHIND 2u      /* w1 w2 < 0, w_i = (P_i X)_3: behind exactly
                                   one of the two cameras (a point behind
                                   both is in front of both in another
                                   frame) */
#define FM_POINT_UNDETERMINED 4u /* the two rays coincide (a match at the
                                    epipoles, on the baseline): X is one
                                    point of that line */

/* The name of a method ("linear", "iterative", "nonlinear", "optimal"),
 * "" when unknown; and the method of a name (FM_EINVAL when unknown). */
FM_API const char *fm_triangulation_name(fm_triangulation method);
FM_API fm_status fm_triangulation_from_name(const char *name,
                                            fm_triangulation *method);

/* Triangulates n matches x1[i] <-> x2[i] (n x 2, pixels) seen by cameras
 * P1 and P2: X gets n x 4 homogeneous points. errors (n x 2, or NULL) gets
 * the reprojection errors, pixels: the distances of x1 to the projection
 * P1 X and of x2 to P2 X (infinite for a point that projects to
 * infinity). flags (n, or NULL) gets FM_POINT_* bits, 0 for a point in
 * front of both cameras at a finite distance. Failures: FM_EINVAL (NULL
 * pointers, unknown method), FM_ENONFINITE (a coordinate or camera entry
 * NaN or infinite), FM_EDEGENERATE (a camera of rank below 3, or both
 * centres the same: no epipolar geometry), FM_ENUMERIC (the linear system
 * of a point could not be solved, or gave no finite point). n = 0 is
 * FM_OK. */
FM_API fm_status fm_triangulate(const double P1[12], const double P2[12],
                                fm_triangulation method, size_t n,
                                const double *x1, const double *x2, double *X,
                                double *errors, unsigned char *flags);
/* The reprojection errors (n x 2, pixels) and flags (n, or NULL) of given
 * points X (n x 4) under P1, P2, as fm_triangulate writes them. */
FM_API fm_status fm_reprojection_errors(const double P1[12],
                                        const double P2[12], size_t n,
                                        const double *X, const double *x1,
                                        const double *x2, double *errors,
                                        unsigned char *flags);

#ifdef __cplusplus
}
#endif

#endif /* FM_RECONSTRUCT_H */
