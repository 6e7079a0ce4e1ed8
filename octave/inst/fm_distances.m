% FM_DISTANCES  Distances of matches to the epipolar geometry of F.
%
% SYNOPSIS
%   d = fm_distances (F, x1, x2)
%   d = fm_distances (F, x1, x2, kind)
%
% DESCRIPTION
%   For n matches (rows of the n-by-2 x1, x2) under F (x2' * F * x1 = 0),
%   the n-by-1 distances of kind:
%     'symmetric'  (default; 'epipolar', the name of the criterion of
%                  eq. (15), is the same) sqrt((d1^2 + d2^2) / 2), d1 the
%                  distance of x1 to its epipolar line F' * x2 and d2 that
%                  of x2 to F * x1, pixels (the RMS of the two);
%     'sampson'    the first-order geometric distance, eq. (21), pixels;
%     'max-epipolar'  max(d1, d2), pixels: the distance OpenCV's
%                  FM_RANSAC compares with its threshold ('max_epipolar'
%                  is the same, as in fm_estimate's info.residuals);
%     'algebraic'  x2' * F * x1 with F scaled to unit Frobenius norm.
%   The names are those of fmatrix --json, fmscore(1) and libfm's
%   fm_distance_name.
%
% OPTIONS
%   None.
%
% ERRORS
%   fmatrix:degenerate (F = 0), fmatrix:sizeMismatch, fmatrix:invalidInput.
%
% EXAMPLE
%   [x1, x2, F] = fm_synth ('Sigma', 1);
%   mean (fm_distances (F, x1, x2, 'sampson'))   % about 0.8 (sigma = 1)
%
% SEE ALSO
%   fm_estimate, fm_epipolar_lines

function varargout = fm_distances (varargin)
  error ('fmatrix:notBuilt', ...
         'fm_distances: the MEX file is not built (see octave/README.md)');
end

%!test
%! % x2 moved 2.5 px off its epipolar line: d2 = 2.5 exactly.
%! [x1, x2, F] = fm_synth ('N', 1, 'Seed', 5);
%! L = fm_epipolar_lines (F, x1, 1);
%! y2 = x2 + 2.5 * L(1:2);
%! s = fm_distances (F, x1, y2);
%! p = fm_distances (F, x1, y2, 'sampson');
%! d1 = sqrt (2 * s^2 - 2.5^2);
%! assert (1 / p^2, 1 / d1^2 + 1 / 2.5^2, 1e-9);
%! assert (fm_distances (F, x1, x2), 0, 1e-9);
%! a = fm_distances (10 * F, x1, y2, 'algebraic');
%! assert (abs (a) > 0);
%! assert (fm_distances (F, x1, y2, 'algebraic'), a, 1e-15);
%! assert (fm_distances (F, x1, y2, 'epipolar'), s);
%! assert (fm_distances (F, x1, y2, 'max-epipolar'), max (d1, 2.5), 1e-9);
%! assert (fm_distances (F, x1, y2, 'max_epipolar'), max (d1, 2.5), 1e-9);

%!error id=fmatrix:invalidInput fm_distances (eye (3), [1 2], [1 2], 'euclid')
%!error id=fmatrix:sizeMismatch fm_distances (eye (3), [1 2], [1 2; 3 4])
%!error id=fmatrix:degenerate fm_distances (zeros (3), [1 2], [1 2])
