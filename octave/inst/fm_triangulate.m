% FM_TRIANGULATE  Scene points of matches seen by two cameras.
%
% SYNOPSIS
%   X = fm_triangulate (P1, P2, x1, x2)
%   [X, err, flags] = fm_triangulate (P1, P2, x1, x2, method)
%
% DESCRIPTION
%   Triangulates the matches x1(i,:) <-> x2(i,:) (n-by-2, pixels) seen by
%   the 3-by-4 cameras P1 and P2 (Appendix A.3 of the review); with the
%   cameras of fm_cameras, a projective reconstruction. X is n-by-4,
%   homogeneous, each row of unit norm with X(i,4) >= 0. err (n-by-2) holds
%   the reprojection errors in pixels, image 1 then image 2 (Inf for a
%   point that projects to infinity). flags (n-by-1) sums 1 (a point at
%   infinity: |X(i,4)| <= 1e-12), 2 (behind exactly one of the cameras:
%   (P1 X)(3) (P2 X)(3) < 0, a sign no change of frame alters) and 4 (the
%   two rays coincide: a match at the epipoles); 0 is a point in front of
%   both cameras at a finite distance. Convention x2' * F * x1 = 0.
%
% OPTIONS
%   method  'linear'     the four linear equations by SVD, A.3.1;
%           'iterative'  the same reweighted by 1 / (p3' X) until the
%                        residuals are image distances, A.3.2;
%           'nonlinear'  the reprojection error minimised by
%                        Levenberg-Marquardt from the linear solution, A.3.3;
%           'optimal'    Hartley-Sturm: the match corrected to the nearest
%                        pair on the epipolar constraint (a polynomial of
%                        degree 6), then triangulated exactly; the global
%                        minimum of the reprojection error (the default).
%
% ERRORS
%   fmatrix:degenerate (a camera of rank below 3, coincident centres),
%   fmatrix:nonFinite, fmatrix:invalidInput, fmatrix:sizeMismatch.
%
% EXAMPLE
%   [x1, x2, F] = fm_synth ('n', 50, 'sigma', 0.5);
%   [P1, P2] = fm_cameras (F, [], 1, x1, x2);
%   [X, err] = fm_triangulate (P1, P2, x1, x2, 'optimal');
%   mean (err(:))
%
% SEE ALSO
%   fm_cameras, fm_from_projections, fm_synth

function varargout = fm_triangulate (varargin)
  error ('fmatrix:notBuilt', ...
         'fm_triangulate: the MEX file is not built (see octave/README.md)');
end

%!test
%! % Noise-free matches: every method gives the true points.
%! K = [800 0 320; 0 800 240; 0 0 1];
%! P1 = K * [eye(3), zeros(3, 1)];
%! P2 = K * [eye(3), [-1; 0; 0]];
%! Y = [0.1 0.2 5 1; -0.5 0.3 6 1; 0.7 -0.4 4 1];
%! h1 = (P1 * Y')'; h2 = (P2 * Y')';
%! x1 = h1(:,1:2) ./ h1(:,3); x2 = h2(:,1:2) ./ h2(:,3);
%! for m = {'linear', 'iterative', 'nonlinear', 'optimal'}
%!   [X, err, flags] = fm_triangulate (P1, P2, x1, x2, m{1});
%!   assert (X(:,1:3) ./ X(:,4), Y(:,1:3), 1e-9);
%!   assert (max (err(:)) < 1e-8);
%!   assert (flags, zeros (3, 1));
%! end

%!test
%! % Noisy matches: optimal <= nonlinear <= iterative <= linear on average.
%! [x1, x2, F] = fm_synth ('n', 100, 'sigma', 1, 'seed', 3);
%! [P1, P2] = fm_cameras (F, [], 1, x1, x2);
%! m = {'optimal', 'nonlinear', 'iterative', 'linear'};
%! e = zeros (1, 4);
%! for k = 1:4
%!   [X, err] = fm_triangulate (P1, P2, x1, x2, m{k});
%!   e(k) = mean (sqrt (sum (err .^ 2, 2) / 2));
%! end
%! assert (e(1) <= e(2) * (1 + 1e-9) && e(2) <= e(3) && e(3) <= e(4));

%!test
%! % A point at infinity and one behind camera 2 only (turned by 60 deg).
%! P1 = [eye(3), zeros(3, 1)];
%! c = cos (pi / 3); s = sin (pi / 3);
%! P2 = [c 0 s -1; 0 1 0 0; -s 0 c 0];
%! Y = [0.1 0.2 1 0; 3 0 1 1];
%! h1 = (P1 * Y')'; h2 = (P2 * Y')';
%! [X, err, flags] = fm_triangulate (P1, P2, h1(:,1:2) ./ h1(:,3), h2(:,1:2) ./ h2(:,3));
%! assert (flags, [1; 2]);
%! assert (max (err(:)) < 1e-9);

%!error id=fmatrix:degenerate fm_triangulate ([eye(3), zeros(3,1)], [eye(3), zeros(3,1)], [1 2], [3 4])
%!error id=fmatrix:nonFinite fm_triangulate ([eye(3), zeros(3,1)], [eye(3), [1; 0; 0]], [1 NaN], [3 4])
%!error id=fmatrix:invalidInput fm_triangulate ([eye(3), zeros(3,1)], [eye(3), [1; 0; 0]], [1 2], [3 4], 'fast')
%!error id=fmatrix:sizeMismatch fm_triangulate ([eye(3), zeros(3,1)], [eye(3), [1; 0; 0]], [1 2; 3 4], [3 4])
