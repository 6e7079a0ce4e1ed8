% FM_ESTIMATE  Fundamental matrix of point matches between two images.
%
% SYNOPSIS
%   F = fm_estimate (x1, x2)
%   [F, inliers, info] = fm_estimate (x1, x2, name, value, ...)
%   [F, inliers, info] = fm_estimate (x1, x2, C1, C2, name, value, ...)
%
% DESCRIPTION
%   Estimates the fundamental matrix F from n matches: row i of the n-by-2
%   matrices x1 and x2 holds the pixel coordinates [u v] of a point in
%   image 1 and of its match in image 2. Convention:
%
%       [x2(i,:) 1] * F * [x1(i,:) 1]' = 0,   that is x2' * F * x1 = 0
%
%   (OpenCV, MATLAB, Hartley-Zisserman; Zhang's review writes m^T F m' = 0,
%   m in image 1 and m' in image 2, so its F is the transpose of this one). F has
%   unit Frobenius norm and its entry of largest magnitude is positive.
%   Coordinates are normalised inside every method and F is mapped back.
%   The default method, ransac, is robust: it finds the false matches and
%   fits F to the others. C1 and C2 (n-by-3: var_x, cov_xy, var_y in
%   pixels^2 for each match) give per-point covariances; method nonlinear
%   then minimises Mahalanobis distances (Sect. 3.6), the other methods
%   reject them. Data that do not determine F raise an error; no F is
%   returned.
%
%   inliers is an n-by-1 logical, as the second output of MATLAB's
%   estimateFundamentalMatrix: true for the matches the final F counts as
%   inliers (all of them for the non-robust methods; for ransac at most one
%   match per point: of the matches sharing a point in either image, or a
%   match listed twice, the one nearest its epipolar lines). info holds exactly
%   the fields `fmatrix --json` prints, with the same names (JSON's null is
%   [] here, its non-finite numbers NaN; arrays are columns): version,
%   convention ('x2^T F x1 = 0'), method, normalization, seed, n, F,
%   solutions (3-by-3-by-k: every solution the method found; the 7-point
%   method gives 1 to 3, solutions(:,:,1) is F), epipoles (.image1,
%   .image2, each with .homogeneous, a unit 3-vector, and .pixel, its pixel
%   position or [] at infinity), condition_number (kappa =
%   lambda_1/lambda_8 of U_n' U_n, Sect. 3.2.5), refinement (criterion,
%   optimizer, termination, termination_code, iterations, evaluations,
%   map_switches, initial_cost, cost; [] for the linear methods), residuals
%   (.algebraic, .symmetric, .sampson, .max_epipolar (max(d1, d2),
%   OpenCV's inlier test), each with .mean, .rms, .max and .per_match,
%   pixels but for the algebraic one; see fm_distances), inliers, inlier_count,
%   weights (n-by-1: 0 or 1 for lmeds and ransac, w(r/sigma) for
%   m-estimator, 1 for the others), sigma (the inliers' noise level,
%   pixels; NaN for non-robust methods), samples and degenerate_samples
%   (subsamples drawn, and those rejected as degenerate), stop_reason (why
%   the sampling stopped, '' without sampling), warning ('' or why F may be
%   wrong although it was computed), gric (the degeneracy diagnosis of
%   every method, Sect. 5.2: Torr's GRIC of F and of a homography over the
%   inliers, .F and .homography, NaN when they cannot be compared, the
%   noise level .sigma, pixels, both use, and .preferred, 'homography'
%   when the matches are better explained by one, a plane or a rotation
%   about the camera centre, then warning says so, and 'F' otherwise),
%   options (every option as the
%   estimate read it, '-' written '_': enforce_rank2), uncertainty ([]
%   unless option Uncertainty is analytic or statistical; below) and
%   timing (.estimate_seconds).
%   info.uncertainty: method, sigma (the noise level assumed, pixels), runs
%   and failures (statistical), F.covariance (9-by-9, of F(:), Octave's
%   column order, for the unit-norm F; rank 7; fmatrix --json writes it in
%   F's row order) and F.mean (statistical: the mean of the runs; [] else),
%   parameters.covariance (analytic: 7-by-7, of the 36-map parameters of
%   Sect. 3.4.2 in normalised coordinates) and parameters.map ([i0 j0
%   fixed], 0-based), and epipoles.image1 and .image2, each with status
%   ('finite', 'near-infinity' when its 95 % confidence region reaches the
%   line at infinity, 'at-infinity'), covariance (2-by-2, pixels^2; []
%   unless finite), homogeneous_covariance (3-by-3, of the unit epipole)
%   and ellipse (95 %: probability, center, axes, angle in radians; []
%   unless finite). fm_plot_epipolar draws the ellipses and
%   fm_epipolar_band the band of a point.
%
% OPTIONS
%   Names are those of libfm's options table (fm_options), matched ignoring
%   case, '-' and '_': 'Method', 'enforce-rank2' and 'EnforceRank2' are all
%   accepted. Values are strings or real scalars, and logicals for the
%   true|false options only. An option the chosen method does not read is
%   refused (fmatrix:invalidOption, naming the methods that read it);
%   fm_options lists them in its field methods. How the distances relate
%   to OpenCV's and MATLAB's thresholds: `man fmatrix`, section DISTANCES.
%   method 7point|8point|8point-fixed|rank2|nonlinear|lmeds|m-estimator|ransac|affine|ransac-affine (default ransac)
%                   7point: exact solution from 7 matches, Sect. 3.1;
%                   8point: eigen analysis by SVD, Sect. 3.2.2, then rank 2;
%                   8point-fixed: one coefficient fixed to 1, Sect. 3.2.1;
%                   rank2: analytic method with the rank-2 constraint, 3.3;
%                   nonlinear: 'Initial' refined by minimising 'Criterion';
%                   lmeds: least median of squares, Sect. 3.7.2, with
%                   bucketing; breakdown point 50 %: beyond half outliers
%                   its F is unreliable;
%                   m-estimator: reweighted least squares with 'Weight',
%                   Sect. 3.7.1, from the 8-point start;
%                   ransac: robust sampling scored by a truncated quadratic
%                   averaged over every threshold up to 'Threshold', with
%                   SPRT, local optimisation and a plane-and-parallax test,
%                   the inliers and their noise from a mixture fit (the
%                   search repeated at the band that noise needs), then
%                   'Refine' over the inliers;
%                   affine: for affine cameras, Sect. 5.3, the affine F
%                   [0 0 a; 0 0 b; c d e] by orthogonal regression of the
%                   matches (x1, y1, x2, y2), the maximum-likelihood
%                   estimate under isotropic noise; 4 matches at least;
%                   ransac-affine: its robust variant, 4-match subsamples
%                   scored as ransac's, inliers within 'Threshold', then
%                   the regression over them; inliers no more numerous
%                   than chance gathers are refused (fmatrix:degenerate).
%   normalization   none|isotropic|affine|isotropic-rms (default isotropic)
%                   coordinate normalisation before solving, Sect. 3.2.5:
%                   isotropic to mean distance sqrt(2) from the centroid
%                   (the review, OpenCV), isotropic-rms to RMS distance
%                   sqrt(2) (COLMAP, MATLAB: reproduces their estimates).
%                   Not read by lmeds, ransac, affine and ransac-affine.
%   enforce-rank2   true|false (default true)
%                   closest rank-2 matrix after the linear 8-point solution.
%   rank-tolerance  [0, 0.1] (default 1e-10)
%                   relative singular value of U_n below which the data
%                   count as degenerate (Sect. 5.2); never below the
%                   rounding level of the data, so 0 still refuses data
%                   that do not determine F.
%   criterion       epipolar|sampson|reprojection|iterative-linear (default sampson)
%                   what nonlinear minimises: distances to the epipolar
%                   lines (eq. 15), Sampson (eq. 21), reprojection error
%                   with the structure optimised out (eqs. 22-23, maximum
%                   likelihood), or the reweighted 8-point of 3.4.1, whose
%                   fixed point is near eq. 15's minimiser, not on it (its
%                   optimizer reads reweighted-8point).
%   optimizer       minpack|nlopt (default minpack)
%                   Levenberg-Marquardt over the 36-map parameterisation
%                   (Sect. 3.4.2), or SLSQP over the unit 9-vector, det F = 0.
%   initial         8point|8point-fixed|rank2 (default 8point)
%                   the linear start of nonlinear.
%   tolerance       [1e-15, 0.1] (default 1e-10)
%                   relative change of cost and parameters that stops it.
%   max-evaluations [1, 100000000] (default 1000)
%                   most evaluations of the criterion.
%   map-switch-ratio [0, 1] (default 0.5)
%                   re-choose the map when its quality falls below this
%                   share of the best map's; 0 never switches.
%   seed            [0, 9007199254740991] (default 0)
%                   seed of the random streams of lmeds, ransac and
%                   uncertainty statistical; the rest is deterministic.
%   threads         [0, 1024] (default 1)
%                   threads lmeds and ransac sample with, 0 for every core;
%                   the result is bit-identical for every value.
%   threshold       [1e-9, 1e9] (default 3)
%                   ransac: the largest residual, pixels on 'Distance', an
%                   inlier may have. The score averages over every
%                   threshold below it, so it is an upper bound; the final
%                   inliers come from the noise level the data show. 3 is
%                   OpenCV's default ransacReprojThreshold.
%   confidence      [0.5, 0.999999] (default 0.99)
%                   probability that a subsample is free of outliers
%                   (eq. 30): subsamples of lmeds, when ransac stops.
%   max-iterations  [1, 1000000000] (default 1000000)
%                   most subsamples lmeds and ransac draw.
%   outlier-fraction [0, 0.99] (default 0.4)
%                   lmeds: the outlier fraction eq. (30) allows for.
%   buckets         [0, 1000] (default 8)
%                   lmeds: subsamples from distinct cells of a buckets x
%                   buckets grid on image 1; 0 samples uniformly.
%   inlier-sigmas   [0.5, 100] (default 2.5)
%                   lmeds, m-estimator: inliers lie within this many
%                   robust standard deviations (eq. 29).
%   weight          huber|cauchy|fair|l1-l2|geman-mcclure|welsch|tukey|tri-weight (default tukey)
%                   m-estimator: the weight function of eq. (28).
%   distance        sampson|symmetric (default sampson)
%                   m-estimator, ransac: the residual, pixels: Sampson
%                   (eq. 21) or sqrt((d1^2 + d2^2) / 2).
%   refine          none|epipolar|sampson|reprojection (default sampson)
%                   lmeds, ransac: the criterion minimised over the inliers
%                   at the end (reprojection: maximum likelihood).
%   sorted          true|false (default false)
%                   ransac: the matches come best first; sample those first.
%   uncertainty     none|analytic|statistical (default none)
%                   covariance of F and the epipoles (Sect. 3.8) in
%                   info.uncertainty: analytic (first order through the
%                   minimised criterion; nonlinear with any criterion
%                   except iterative-linear, lmeds and ransac over their
%                   inliers)
%                   or statistical (re-estimation
%                   on perturbed matches; lmeds and ransac re-run their
%                   refinement on their inliers).
%   uncertainty-runs [10, 10000000] (default 1000)
%                   statistical: the number of perturbed re-estimations.
%
% ERRORS
%   The warning fmatrix:notConverged when method nonlinear stops at
%   'MaxEvaluations' before converging, and fmatrix:robustWarning when the
%   result carries a warning (LMedS with more than half of the matches
%   outliers); F is returned in both cases. Errors: fmatrix:tooFewMatches,
%   fmatrix:nonFinite, fmatrix:degenerate (identical, collinear or coplanar
%   points, too few distinct matches, too few inliers), fmatrix:invalidOption,
%   fmatrix:invalidInput, fmatrix:sizeMismatch, fmatrix:usage.
%
% EXAMPLE
%   % A real pair with false matches (kusvod2, beside the checkout):
%   M = load ('../shared/data/kusvod2/booksh.matches');
%   [F, inliers, info] = fm_estimate (M(:,1:2), M(:,3:4));
%   printf ('%d of %d matches are inliers, sigma %.2f px\n', ...
%           info.inlier_count, info.n, info.sigma);
%   % LMedS, the review's robust method, and the 7-point solutions:
%   [F, inliers] = fm_estimate (M(:,1:2), M(:,3:4), 'Method', 'lmeds');
%   [~, ~, info] = fm_estimate (M(1:7,1:2), M(1:7,3:4), 'Method', '7point');
%   size (info.solutions, 3)
%
% SEE ALSO
%   fm_synth, fm_distances, fm_epipoles, fm_epipolar_lines, fm_options,
%   fm_plot_epipolar

function varargout = fm_estimate (varargin)
  error ('fmatrix:notBuilt', ...
         'fm_estimate: the MEX file is not built (see octave/README.md)');
end

%!shared x1, x2, Ft
%! [x1, x2, Ft] = fm_synth ('N', 40, 'Seed', 3);

%!test
%! for m = {'7point', '8point', '8point-fixed', 'rank2'}
%!   [F, ~, info] = fm_estimate (x1, x2, 'Method', m{1});
%!   S = info.solutions;
%!   assert (min (arrayfun (@(k) norm (S(:,:,k) - Ft, 'fro'), 1:size (S, 3))) < 1e-9);
%!   assert (F, S(:,:,1));
%! end

%!test
%! % The convention: x2' * F * x1 = 0 on noise-free matches.
%! F = fm_estimate (x1, x2, 'Method', '8point');
%! r = sum ([x2, ones(40,1)] .* ([x1, ones(40,1)] * F.'), 2);
%! assert (max (abs (r)) < 1e-9);
%! assert (norm (F, 'fro'), 1, 1e-15);

%!test
%! [~, ~, info] = fm_estimate (x1, x2, 'method', '7point', 'NORMALIZATION', 'affine');
%! assert (info.method, '7point');
%! assert (info.normalization, 'affine');
%! assert (info.n, 40);
%! assert (size (info.residuals.sampson.per_match), [40 1]);
%! assert (info.residuals.symmetric.max < 1e-8);
%! assert (norm (Ft * info.epipoles.image1.homogeneous) < 1e-12);
%! assert (norm (Ft' * info.epipoles.image2.homogeneous) < 1e-12);

%!test
%! % Option spellings: table names and MATLAB-style names.
%! A = fm_estimate (x1, x2, 'method', '8point', 'enforce-rank2', false, 'rank-tolerance', 1e-9);
%! B = fm_estimate (x1, x2, 'Method', '8point', 'EnforceRank2', false, 'RankTolerance', 1e-9);
%! assert (A, B);

%!test
%! % Exactly 7 matches: up to three solutions, all singular.
%! [F, inliers, info] = fm_estimate (x1(1:7,:), x2(1:7,:), 'Method', '7point');
%! S = info.solutions;
%! assert (inliers, true (7, 1));
%! assert (F, S(:,:,1));
%! assert (any (size (S, 3) == [1 2 3]));
%! for k = 1:size (S, 3)
%!   assert (abs (det (S(:,:,k))) < 1e-12);
%! end

%!test
%! % The nonlinear criteria: the true F from noise-free matches, and the
%! % refinement reported.
%! for c = {'epipolar', 'sampson', 'reprojection', 'iterative-linear'}
%!   [F, ~, info] = fm_estimate (x1, x2, 'Method', 'nonlinear', 'Criterion', c{1});
%!   assert (norm (F - Ft, 'fro') < 1e-8);
%!   assert (info.refinement.criterion, c{1});
%!   assert (info.refinement.cost <= info.refinement.initial_cost);
%! end

%!test
%! [y1, y2] = fm_synth ('N', 60, 'Sigma', 1, 'Seed', 8);
%! [~, ~, a] = fm_estimate (y1, y2, 'Method', 'nonlinear', 'Criterion', 'reprojection');
%! [~, ~, b] = fm_estimate (y1, y2, 'Method', 'nonlinear', 'Criterion', 'reprojection', 'Optimizer', 'nlopt');
%! assert (b.refinement.cost, a.refinement.cost, 1e-6 * a.refinement.cost);
%! assert (a.refinement.termination, 'converged');

%!test
%! % Isotropic covariances 4 I leave the minimiser unchanged.
%! [y1, y2] = fm_synth ('N', 50, 'Sigma', 1, 'Seed', 9);
%! A = fm_estimate (y1, y2, 'Method', 'nonlinear', 'Criterion', 'reprojection');
%! C = repmat ([4 0 4], 50, 1);
%! B = fm_estimate (y1, y2, C, C, 'Method', 'nonlinear', 'Criterion', 'reprojection');
%! assert (norm (A - B, 'fro') < 1e-9);

%!test
%! % The robust methods find the false matches: the inlier mask, n-by-1
%! % logical, agrees with the scene's, and info reports the sampling.
%! [y1, y2, Fs, truth] = fm_synth ('N', 200, 'Sigma', 0.5, 'Outliers', 0.3, 'Seed', 9);
%! for m = {'ransac', 'lmeds', 'm-estimator'}
%!   [F, inliers, info] = fm_estimate (y1, y2, 'Method', m{1});
%!   assert (class (inliers), 'logical');
%!   assert (size (inliers), [200 1]);
%!   assert (sum (inliers != truth(:)) <= 2);
%!   assert (info.inlier_count, sum (inliers));
%!   assert (size (info.weights), [200 1]);
%!   assert (info.sigma > 0.1 && info.sigma < 3);
%!   assert (info.warning, '');
%! end
%! [~, inliers, info] = fm_estimate (y1, y2, 'Method', 'lmeds');
%! assert (info.weights, double (inliers));
%! assert (info.samples > 0);
%! assert (info.stop_reason, 'every subsample of eq. (30) drawn');
%! [~, inliers, info] = fm_estimate (y1, y2);
%! assert (info.method, 'ransac');
%! assert (info.samples >= info.degenerate_samples);
%! assert (! isempty (info.stop_reason));

%!test
%! % The non-robust methods count every match as an inlier of weight 1.
%! [~, inliers, info] = fm_estimate (x1, x2, 'Method', '8point');
%! assert (inliers, true (40, 1));
%! assert (info.weights, ones (40, 1));
%! assert (isnan (info.sigma));
%! assert ([info.samples, info.degenerate_samples], [0 0]);
%! assert (info.stop_reason, '');

%!warning id=fmatrix:notConverged
%! [y1, y2] = fm_synth ('N', 30, 'Sigma', 1);
%! fm_estimate (y1, y2, 'Method', 'nonlinear', 'MaxEvaluations', 1);

%!error id=fmatrix:invalidInput fm_estimate (x1, x2, repmat ([1 0 1], 40, 1), repmat ([1 0 1], 40, 1))
%!error id=fmatrix:sizeMismatch fm_estimate (x1, x2, ones (3), ones (3), 'Method', 'nonlinear')
%!error <method 'ransac' needs at least 8 matches> fm_estimate (x1(1:7,:), x2(1:7,:))
%!error id=fmatrix:tooFewMatches fm_estimate (x1(1:6,:), x2(1:6,:), 'Method', '7point')
%!error id=fmatrix:sizeMismatch fm_estimate (x1, x2(1:10,:))
%!error id=fmatrix:invalidInput fm_estimate (x1', x2')
%!test
%! % Points of class single, as MATLAB's feature locations are.
%! assert (fm_estimate (single (x1), single (x2)), ...
%!         fm_estimate (double (single (x1)), double (single (x2))));
%!error <give x1' for 2-by-n data> fm_estimate (x1', x2')
%!error id=fmatrix:invalidInput fm_estimate (x1 > 0, x2)
%!error <not read by method ransac> fm_estimate (x1, x2, 'Criterion', 'epipolar')
%!error id=fmatrix:invalidInput fm_estimate (x1 + 1i, x2)
%!error id=fmatrix:invalidInput fm_estimate ('abc', x2)
%!error id=fmatrix:invalidOption fm_estimate (x1, x2, 'Methodx', '8point')
%!error id=fmatrix:invalidOption fm_estimate (x1, x2, 'Method', '9point')
%!error id=fmatrix:invalidOption fm_estimate (x1, x2, 'Method')
%!error id=fmatrix:invalidOption fm_estimate (x1, x2, 'RankTolerance', [1 2])
%!error id=fmatrix:invalidOption fm_estimate (x1, x2, 'Method', '8point', 3, 4)
%!error id=fmatrix:invalidInput fm_estimate (x1, x2, 3, 4)
%!error id=fmatrix:usage fm_estimate (x1)
%!error id=fmatrix:usage [a, b, c, d] = fm_estimate (x1, x2)
%!error id=fmatrix:nonFinite fm_estimate ([x1(1:39,:); NaN 1], x2)
%!error id=fmatrix:nonFinite fm_estimate (x1, [x2(1:39,:); Inf 1])
%!error id=fmatrix:degenerate fm_estimate (repmat ([5 5], 40, 1), x2)
%!error <collinear> fm_estimate ([(1:40)', 2*(1:40)'], x2)
%!error <distinct> fm_estimate ([x1(1:7,:); x1(1:7,:)], [x2(1:7,:); x2(1:7,:)], 'Method', '8point')
%!error <only 7 of the 14 matches are distinct> fm_estimate ([x1(1:7,:); x1(1:7,:)], [x2(1:7,:); x2(1:7,:)])
%!error id=fmatrix:degenerate fm_estimate (x1, x1 * [1.1 0; 0 0.9] + 3)

%!test
%! % The uncertainty: F's covariance in F(:) order, tangent to the unit
%! % sphere at F (F(:) in its null space, which the transposed order fails).
%! [a1, a2] = fm_synth ('N', 80, 'Sigma', 0.5, 'Seed', 2, 'BaselineX', 0.15, ...
%!                      'BaselineZ', 1);
%! [F, ~, info] = fm_estimate (a1, a2, 'Method', 'nonlinear', ...
%!                             'Uncertainty', 'analytic');
%! u = info.uncertainty;
%! assert (u.method, 'analytic');
%! assert (size (u.F.covariance), [9 9]);
%! Ft = F';
%! assert (norm (u.F.covariance * F(:)) < 1e-9 * norm (u.F.covariance));
%! assert (norm (u.F.covariance * Ft(:)) > 1e-3 * norm (u.F.covariance));
%! assert (norm (u.F.covariance, 'fro'), norm (u.F.covariance', 'fro'), 0);
%! assert (u.epipoles.image1.status, 'finite');
%! assert (size (u.epipoles.image2.covariance), [2 2]);
%! assert (u.epipoles.image1.ellipse.axes(1) >= u.epipoles.image1.ellipse.axes(2));
%! assert (u.sigma > 0.3 && u.sigma < 0.7);
%! [~, ~, info] = fm_estimate (a1, a2, 'Method', 'nonlinear', ...
%!                             'Uncertainty', 'statistical', 'UncertaintyRuns', 200);
%! assert (info.uncertainty.runs, 200);
%! ratio = trace (info.uncertainty.F.covariance) / trace (u.F.covariance);
%! assert (ratio > 0.7 && ratio < 1.4);
%! [~, ~, info] = fm_estimate (a1, a2);
%! assert (isempty (info.uncertainty));

%!error <needs a method that minimises a criterion> fm_estimate (x1, x2, 'Method', '8point', 'Uncertainty', 'analytic')

%! % The degeneracy diagnosis: a general scene is F's, a noisy plane a
%! % homography's, with the warning.
%! [y1, y2] = fm_synth ('N', 100, 'Sigma', 0.5, 'Seed', 2);
%! [~, ~, info] = fm_estimate (y1, y2, 'Method', '8point');
%! assert (info.gric.preferred, 'F');
%! assert (info.gric.F < info.gric.homography);
%! assert (info.gric.sigma > 0.2 && info.gric.sigma < 1);
%! [p1, p2] = fm_synth ('N', 100, 'Sigma', 0.5, 'DepthMin', 5, 'DepthMax', 5.000001);
%! [~, ~, info] = fm_estimate (p1, p2, 'Method', '8point');
%! assert (info.gric.preferred, 'homography');
%! assert (info.gric.homography < info.gric.F);
%! assert (! isempty (strfind (info.warning, 'homography')));
