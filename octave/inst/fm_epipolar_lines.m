% FM_EPIPOLAR_LINES  Epipolar lines of points under a fundamental matrix.
%
% SYNOPSIS
%   lines = fm_epipolar_lines (F, x, image)
%
% DESCRIPTION
%   x is n-by-2 pixel coordinates of points lying in image `image` (1 or
%   2). For points of image 1 the lines are F * x1, in image 2; for points
%   of image 2 they are F' * x2, in image 1 (convention x2' * F * x1 = 0).
%   Row i of the n-by-3 result is [a b c] with a*u + b*v + c = 0 and
%   a^2 + b^2 = 1, so a*u + b*v + c is the signed distance in pixels of a
%   point [u v] to the line. An undefined line (a point at the epipole) is
%   [0 0 0].
%
% OPTIONS
%   None.
%
% ERRORS
%   fmatrix:invalidInput.
%
% EXAMPLE
%   [x1, x2, F] = fm_synth ('N', 5);
%   L = fm_epipolar_lines (F, x1, 1);
%   disp (sum (L .* [x2, ones(5, 1)], 2))   % zero: x2 lies on its line
%
% SEE ALSO
%   fm_distances, fm_epipoles, fm_plot_epipolar

function varargout = fm_epipolar_lines (varargin)
  error ('fmatrix:notBuilt', ...
         'fm_epipolar_lines: the MEX file is not built (see octave/README.md)');
end

%!test
%! [x1, x2, F] = fm_synth ('N', 20, 'Seed', 2);
%! L2 = fm_epipolar_lines (F, x1, 1);
%! L1 = fm_epipolar_lines (F, x2, 2);
%! assert (hypot (L2(:,1), L2(:,2)), ones (20, 1), 1e-15);
%! assert (max (abs (sum (L2 .* [x2, ones(20,1)], 2))) < 1e-9);
%! assert (max (abs (sum (L1 .* [x1, ones(20,1)], 2))) < 1e-9);
%! assert (size (fm_epipolar_lines (F, zeros (0, 2), 1)), [0 3]);

%!error id=fmatrix:invalidInput fm_epipolar_lines (eye (3), [1 2], 3)
%!error id=fmatrix:invalidInput fm_epipolar_lines (eye (3), [1 2 3], 1)
%!error id=fmatrix:usage fm_epipolar_lines (eye (3), [1 2])
