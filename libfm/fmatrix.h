/* libfm — fundamental matrix estimation for two uncalibrated views.
 *
 * The one header to include. Convention: x2^T F x1 = 0 (OpenCV, MATLAB,
 * Hartley-Zisserman); the review by Zhang (1996) that defines the methods
 * writes m^T F m' = 0, so its F is the transpose of ours.
 *
 *   fm_base.h       version, export macro, status codes
 *   fm_options.h    listing the options tables
 *   fm_estimator.h  estimating F and reading the result
 *   fm_geometry.h   epipoles, epipolar lines, distances, F from cameras
 *   fm_synth.h      synthetic scenes with known F
 *   fm_report.h     every field of a result, by name (JSON, Octave)
 *   fm_reconstruct.h  cameras from F, triangulation, projective basis
 */
#ifndef FMATRIX_H
#define FMATRIX_H

#include "fm_base.h"
#include "fm_options.h"
#include "fm_estimator.h"
#include "fm_geometry.h"
#include "fm_synth.h"
#include "fm_report.h"
#include "fm_reconstruct.h"

#endif /* FMATRIX_H */
