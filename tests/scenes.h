/* Scenes shared by the tests: synthetic matches with their true F. */
#ifndef FM_TEST_SCENES_H
#define FM_TEST_SCENES_H

#include <stddef.h>
#include <string.h>

#include "fmatrix.h"

typedef struct scene {
  size_t n;
  double x1[2 * 2000], x2[2 * 2000];
  unsigned char inlier[2000];
  double F[9], P1[12], P2[12];
} scene;

/* Kinds of camera motion the tests sweep. */
typedef enum scene_kind {
  SCENE_GENERAL,  /* the generator's default: mostly sideways, rotated */
  SCENE_FORWARD,  /* camera 2 moves forward: epipole inside the image */
  SCENE_SIDEWAYS  /* pure sideways translation: epipoles at infinity */
} scene_kind;

/* Fills s with n matches (n <= 2000) of the given kind; returns 0 on
 * failure. */
int make_scene(scene *s, scene_kind kind, size_t n, double sigma,
               double outliers, long long seed);
/* max |A - B| over the nine entries, after aligning the sign of B to A. */
double F_distance(const double A[9], const double B[9]);
/* Estimates F with the given method and normalisation; returns the status
 * and the result in *r (NULL on failure). */
fm_status estimate_with(const char *method, const char *norm, size_t n,
                        const double *x1, const double *x2, fm_result **r);

/* The pixel x of scene point X (camera 1's frame) under the camera P. */
void scene_project(const double P[12], const double X[3], double x[2]);
/* RMS symmetric epipolar distance, under F, of the noise-free matches of
 * a scene: the error of an estimate in pixels. */
double truth_error(const double F[9], const scene *clean);

#endif /* FM_TEST_SCENES_H */
