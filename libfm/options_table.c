/* The options tables: every tunable of libfm, written once. The C setters,
 * the CLI flags, the Octave name/value pairs, the help texts and the man
 * pages all take their names, defaults and ranges from here. */
#include "internal.h"

/* 2^53 - 1: every seed up to it is exactly representable as a double, so
 * the Octave and CLI front ends can pass any seed unchanged. */
#define FMI_SEED_RANGE "[0, 9007199254740991]"

/* The last field of an estimator option: the methods that read it (NULL:
 * every method). The front ends refuse an option given for any other
 * method, so a new option declares its readers here, and a new method is
 * added to the lists of the options it reads. The sampling methods draw
 * subsamples; the refining ones iterate to a tolerance (lmeds and ransac in
 * their final refinement, the M-estimator in its reweighting). */
#define FMI_SAMPLING_METHODS "lmeds|ransac|ransac-affine"
#define FMI_REFINING_METHODS "nonlinear|lmeds|m-estimator|ransac"

static const fmi_option_def estimator_options[FMI_EST_COUNT] = {
  [FMI_EST_METHOD] = {
    "method", FM_OPTION_CHOICE, "ransac",
    "7point|8point|8point-fixed|rank2|nonlinear|lmeds|m-estimator|ransac|"
    "affine|ransac-affine",
    "estimation method: 7-point (Sect. 3.1), eigen 8-point (3.2.2), "
    "fixed-coefficient 8-point (3.2.1), analytic rank-2 (3.3), nonlinear "
    "minimisation of a criterion (3.4-3.6), least median of squares (3.7.2), "
    "M-estimator (3.7.1), or the default: robust sampling with a "
    "threshold-marginalised score, local optimisation, a plane degeneracy "
    "test and a maximum-likelihood refinement of the inliers; for affine "
    "cameras (5.3), orthogonal regression and its robust variant", NULL},
  [FMI_EST_NORMALIZATION] = {
    "normalization", FM_OPTION_CHOICE, "isotropic",
    "none|isotropic|affine|isotropic-rms",
    "coordinate normalisation before solving (Sect. 3.2.5): none, Hartley's "
    "isotropic scaling to mean distance sqrt(2) from the centroid (as the "
    "review and OpenCV), affine to unit principal moments, or isotropic "
    "scaling to RMS distance sqrt(2) (as COLMAP and MATLAB)",
    "7point|8point|8point-fixed|rank2|nonlinear|m-estimator"},
  [FMI_EST_ENFORCE_RANK2] = {
    "enforce-rank2", FM_OPTION_BOOL, "true", "true|false",
    "replace the linear 8-point solution by the closest rank-2 matrix "
    "(Sect. 3.2.3); false returns the raw least-squares F",
    "8point|8point-fixed|nonlinear|m-estimator"},
  [FMI_EST_RANK_TOLERANCE] = {
    "rank-tolerance", FM_OPTION_DOUBLE, "1e-10", "[0, 0.1]",
    "relative singular value of the normalised U_n below which the linear "
    "system is rank deficient and the data degenerate (Sect. 5.2); never "
    "below the rounding level of the data, so that 0 still refuses data "
    "that do not determine F", NULL},
  [FMI_EST_CRITERION] = {
    "criterion", FM_OPTION_CHOICE, "sampson",
    "epipolar|sampson|reprojection|iterative-linear",
    "what method nonlinear minimises: distances to epipolar lines in both "
    "images (eq. 15), the gradient-weighted Sampson distance (eq. 21), the "
    "reprojection error with the structure optimised out (eqs. 22-23), or "
    "the reweighted 8-point iterations of 3.4.1, whose fixed point is near "
    "eq. 15's minimiser but not on it",
    "nonlinear"},
  [FMI_EST_OPTIMIZER] = {
    "optimizer", FM_OPTION_CHOICE, "minpack", "minpack|nlopt",
    "minimiser of method nonlinear: MINPACK Levenberg-Marquardt over the "
    "36-map parameterisation (Sect. 3.4.2), or NLopt SLSQP over the unit "
    "9-vector with det F = 0",
    "nonlinear"},
  [FMI_EST_INITIAL] = {
    "initial", FM_OPTION_CHOICE, "8point", "8point|8point-fixed|rank2",
    "linear method giving the starting point of method nonlinear",
    "nonlinear"},
  [FMI_EST_TOLERANCE] = {
    "tolerance", FM_OPTION_DOUBLE, "1e-10", "[1e-15, 0.1]",
    "relative change of the cost and of the parameters at which method "
    "nonlinear stops",
    FMI_REFINING_METHODS},
  [FMI_EST_MAX_EVALUATIONS] = {
    "max-evaluations", FM_OPTION_INT, "1000", "[1, 100000000]",
    "most evaluations of the criterion (iterations of iterative-linear) "
    "method nonlinear makes",
    FMI_REFINING_METHODS},
  [FMI_EST_MAP_SWITCH_RATIO] = {
    "map-switch-ratio", FM_OPTION_DOUBLE, "0.5", "[0, 1]",
    "re-choose the parameterisation map (Sect. 3.4.2) when the current one's "
    "quality falls below this share of the best map's; 0 never switches",
    "nonlinear|lmeds|ransac"},
  [FMI_EST_SEED] = {
    "seed", FM_OPTION_INT, "0", FMI_SEED_RANGE,
    "seed of the random streams of the robust methods (lmeds, ransac, "
    "ransac-affine) and of uncertainty statistical (with every method); "
    "the rest is deterministic",
    FMI_SAMPLING_METHODS},
  [FMI_EST_THREADS] = {
    "threads", FM_OPTION_INT, "1", "[0, 1024]",
    "threads the robust methods sample with (and uncertainty statistical "
    "re-estimates with, with every method); 0 uses every core. Results are "
    "bit-identical for every value",
    FMI_SAMPLING_METHODS},
  [FMI_EST_THRESHOLD] = {
    "threshold", FM_OPTION_DOUBLE, "3", "[1e-9, 1e9]",
    "method ransac: largest residual, pixels (on option distance), that an "
    "inlier may have; the score marginalises over every threshold below it. "
    "Method ransac-affine: the same on the orthogonal distance of Sect. 5.3, "
    "and its inliers are the matches within it",
    "ransac|ransac-affine"},
  [FMI_EST_CONFIDENCE] = {
    "confidence", FM_OPTION_DOUBLE, "0.99", "[0.5, 0.999999]",
    "probability that at least one subsample is free of outliers (eq. 30): "
    "sets the number of subsamples of lmeds, and when ransac stops",
    FMI_SAMPLING_METHODS},
  [FMI_EST_MAX_ITERATIONS] = {
    "max-iterations", FM_OPTION_INT, "1000000", "[1, 1000000000]",
    "most subsamples the robust methods draw",
    FMI_SAMPLING_METHODS},
  [FMI_EST_OUTLIER_FRACTION] = {
    "outlier-fraction", FM_OPTION_DOUBLE, "0.4", "[0, 0.99]",
    "method lmeds: the fraction of outliers the number of subsamples of "
    "eq. (30) allows for (the review's 40 %)",
    "lmeds"},
  [FMI_EST_BUCKETS] = {
    "buckets", FM_OPTION_INT, "8", "[0, 1000]",
    "method lmeds: subsamples take matches from distinct cells of a "
    "buckets x buckets grid over image 1 (Sect. 3.7.2); 0 samples uniformly",
    "lmeds"},
  [FMI_EST_INLIER_SIGMAS] = {
    "inlier-sigmas", FM_OPTION_DOUBLE, "2.5", "[0.5, 100]",
    "methods lmeds and m-estimator: a match is an inlier when its residual "
    "is at most this many robust standard deviations (eq. 29; the review's "
    "2.5)",
    "lmeds|m-estimator"},
  [FMI_EST_WEIGHT] = {
    "weight", FM_OPTION_CHOICE, "tukey",
    "huber|cauchy|fair|l1-l2|geman-mcclure|welsch|tukey|tri-weight",
    "method m-estimator: the weight function w(r / sigma) of the "
    "reweighted least squares, eq. (28); tukey has c = 4.6851 (Sect. 4)",
    "m-estimator"},
  [FMI_EST_DISTANCE] = {
    "distance", FM_OPTION_CHOICE, "sampson", "sampson|symmetric",
    "methods m-estimator and ransac: the residual of a match, in pixels: "
    "the Sampson distance (eq. 21) or the symmetric epipolar distance "
    "sqrt((d1^2 + d2^2) / 2)",
    "m-estimator|ransac"},
  [FMI_EST_REFINE] = {
    "refine", FM_OPTION_CHOICE, "sampson",
    "none|epipolar|sampson|reprojection",
    "methods lmeds and ransac: the criterion of method nonlinear minimised "
    "over the inliers at the end, or none; sampson, the maximum-likelihood "
    "criterion to first order, gives the estimates of reprojection (the "
    "exact one) to 1e-5 px at a fraction of the cost",
    "lmeds|ransac"},
  [FMI_EST_SORTED] = {
    "sorted", FM_OPTION_BOOL, "false", "true|false",
    "methods ransac and ransac-affine: the matches come best first (e.g. by "
    "descriptor distance); sample the best ones first (PROSAC)",
    "ransac|ransac-affine"},
  [FMI_EST_UNCERTAINTY] = {
    "uncertainty", FM_OPTION_CHOICE, "none", "none|analytic|statistical",
    "covariance of F and of the epipoles (Sect. 3.8): none, analytic "
    "(first-order propagation through the minimised criterion, 3.8.2; "
    "method nonlinear with any criterion except iterative-linear, and "
    "lmeds and ransac with a refine criterion, over their inliers; not the "
    "reweighted 8-point solves, which stop near a minimum, not on it) or "
    "statistical "
    "(the estimate repeated on uncertainty-runs perturbations of the "
    "matches, 3.8.1; every method)",
    NULL},
  [FMI_EST_UNCERTAINTY_RUNS] = {
    "uncertainty-runs", FM_OPTION_INT, "1000", "[10, 10000000]",
    "uncertainty statistical: the number of perturbed re-estimations", NULL},
};

static const fmi_option_def synth_options[FMI_SYN_COUNT] = {
  [FMI_SYN_N] = {"n", FM_OPTION_INT, "100", "[1, 100000000]",
                 "number of matches", NULL},
  [FMI_SYN_SIGMA] = {"sigma", FM_OPTION_DOUBLE, "0", "[0, 1e6]",
                     "standard deviation of the Gaussian noise added to each "
                     "coordinate, pixels", NULL},
  [FMI_SYN_OUTLIERS] = {"outliers", FM_OPTION_DOUBLE, "0", "[0, 1]",
                        "fraction of matches whose image-2 point is replaced "
                        "by a uniformly random pixel", NULL},
  [FMI_SYN_SEED] = {"seed", FM_OPTION_INT, "0", FMI_SEED_RANGE,
                    "seed of the scene's random streams", NULL},
  [FMI_SYN_WIDTH] = {"width", FM_OPTION_INT, "640", "[1, 1000000]",
                     "image width, pixels (both images)", NULL},
  [FMI_SYN_HEIGHT] = {"height", FM_OPTION_INT, "480", "[1, 1000000]",
                      "image height, pixels (both images)", NULL},
  [FMI_SYN_FOCAL] = {"focal", FM_OPTION_DOUBLE, "800", "[1e-6, 1e9]",
                     "focal length of both cameras, pixels (principal point "
                     "at the image centre)", NULL},
  [FMI_SYN_BASELINE_X] = {"baseline-x", FM_OPTION_DOUBLE, "1", "[-1e9, 1e9]",
                          "X of camera 2's centre in camera 1's frame", NULL},
  [FMI_SYN_BASELINE_Y] = {"baseline-y", FM_OPTION_DOUBLE, "0.1", "[-1e9, 1e9]",
                          "Y of camera 2's centre in camera 1's frame", NULL},
  [FMI_SYN_BASELINE_Z] = {"baseline-z", FM_OPTION_DOUBLE, "0.2", "[-1e9, 1e9]",
                          "Z of camera 2's centre in camera 1's frame", NULL},
  [FMI_SYN_PAN] = {"pan", FM_OPTION_DOUBLE, "-8", "[-180, 180]",
                   "rotation of camera 2 about its Y axis, degrees (positive "
                   "turns it towards +X)", NULL},
  [FMI_SYN_TILT] = {"tilt", FM_OPTION_DOUBLE, "2", "[-180, 180]",
                    "rotation of camera 2 about its X axis, degrees", NULL},
  [FMI_SYN_ROLL] = {"roll", FM_OPTION_DOUBLE, "3", "[-180, 180]",
                    "rotation of camera 2 about its optical axis, degrees",
    NULL},
  [FMI_SYN_DEPTH_MIN] = {"depth-min", FM_OPTION_DOUBLE, "4", "[1e-9, 1e9]",
                         "nearest depth of the scene points from camera 1",
    NULL},
  [FMI_SYN_DEPTH_MAX] = {"depth-max", FM_OPTION_DOUBLE, "8", "[1e-9, 1e9]",
                         "farthest depth of the scene points from camera 1",
    NULL},
  [FMI_SYN_PROJECTION] = {
    "projection", FM_OPTION_CHOICE, "perspective",
    "perspective|weak-perspective|orthographic",
    "camera model: pinhole; weak perspective (each camera scales by focal "
    "over the depth of the scene's centre, (depth-min + depth-max) / 2 from "
    "camera 1, in its own frame); or orthographic (both cameras scale by "
    "focal over that depth of camera 1). The affine models make the affine "
    "F of Sect. 5.3", NULL},
};

const fmi_option_def *fmi_options_table(fm_option_table table, size_t *count)
{
  switch (table) {
  case FM_TABLE_ESTIMATOR:
    *count = FMI_EST_COUNT;
    return estimator_options;
  case FM_TABLE_SYNTH:
    *count = FMI_SYN_COUNT;
    return synth_options;
  }
  *count = 0;
  return NULL;
}
