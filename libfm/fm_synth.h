/* libfm — fm_synth.h: synthetic two-view scenes with a known F.
 *
 * A scene has two pinhole cameras with the same intrinsics (focal length in
 * pixels, principal point at the image centre, square pixels). Camera 1 sits
 * at the origin looking down +Z; camera 2's centre is at (baseline-x,
 * baseline-y, baseline-z) in camera 1's frame and it is rotated by pan
 * (about Y), tilt (about X) and roll (about Z), in degrees, applied in that
 * order. Each 3D point is drawn through a uniformly random pixel of image 1
 * at a uniformly random depth in [depth-min, depth-max], and redrawn until
 * it is in front of camera 2 and projects inside image 2. Gaussian noise of
 * standard deviation sigma (pixels) is added to both images, and a fraction
 * `outliers` of the matches have their image-2 point replaced by a uniformly
 * random pixel. Everything comes from the seed: the same options give the
 * same bits on every machine, and match i depends only on (seed, i).
 * Option "projection" replaces the pinhole cameras by affine ones (weak
 * perspective or orthographic, Sect. 5.3): they project parallel to their
 * optical axes, scaled by focal over the depth of the scene's centre, and
 * the rays of image 1 are then parallel to Z.
 *
 * The true F satisfies x2^T F x1 = 0 and is normalised as fm_estimate's.
 */
#ifndef FM_SYNTH_H
#define FM_SYNTH_H

#include <stddef.h>
#include "fm_base.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct fm_synth fm_synth;

/* ---- create and destroy ------------------------------------------------ */
FM_API fm_synth *fm_synth_new(void);
FM_API void fm_synth_free(fm_synth *self); /* NULL is a no-op */

/* ---- set and get options (names from FM_TABLE_SYNTH) ------------------- */
/* Same rules as the fm_estimator_set_* / get_* functions. */
FM_API fm_status fm_synth_set_double(fm_synth *self, const char *name,
                                     double value);
FM_API fm_status fm_synth_set_int(fm_synth *self, const char *name,
                                  long long value);
FM_API fm_status fm_synth_set_string(fm_synth *self, const char *name,
                                     const char *value);
FM_API fm_status fm_synth_get_double(const fm_synth *self, const char *name,
                                     double *value);
FM_API fm_status fm_synth_get_int(const fm_synth *self, const char *name,
                                  long long *value);
FM_API fm_status fm_synth_get_string(const fm_synth *self, const char *name,
                                     char *buf, size_t size);
FM_API const char *fm_synth_message(const fm_synth *self);

/* ---- process ------------------------------------------------------------ */

/* Number of matches fm_synth_generate writes (the option "n"). */
FM_API size_t fm_synth_match_count(const fm_synth *self);

/* The cameras of the scene: 3x4 row-major projection matrices, and the true
 * F = fm_from_projections(P1, P2). Any output may be NULL. FM_EDEGENERATE
 * when the two centres coincide (no F). */
FM_API fm_status fm_synth_cameras(fm_synth *self, double P1[12],
                                  double P2[12], double F[9]);

/* Generates the matches: x1, x2 get n x 2 pixel coordinates, inlier[i] is 1
 * for a true match and 0 for an outlier, points gets the n x 3 scene points
 * (of the true match, also for outliers), F the true F. Any output but x1
 * and x2 may be NULL; n = fm_synth_match_count(self). FM_EDEGENERATE when a
 * point visible in both images cannot be found (the views do not overlap)
 * or the centres coincide. */
FM_API fm_status fm_synth_generate(fm_synth *self, double *x1, double *x2,
                                   unsigned char *inlier, double *points,
                                   double F[9]);

#ifdef __cplusplus
}
#endif

#endif /* FM_SYNTH_H */
