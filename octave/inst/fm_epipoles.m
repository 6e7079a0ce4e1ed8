% FM_EPIPOLES  Epipoles of a fundamental matrix.
%
% SYNOPSIS
%   [e1, e2] = fm_epipoles (F)
%
% DESCRIPTION
%   e1 is the epipole in image 1 (F * e1 = 0), e2 the epipole in image 2
%   (F' * e2 = 0), for the convention x2' * F * x1 = 0. Both are homogeneous
%   unit 3-vectors with a non-negative third coordinate (the first non-zero
%   one positive when it is zero: the epipole at infinity). The pixel
%   position is e(1:2) / e(3). A rank-3 F gives its nearest null vectors.
%
% OPTIONS
%   None.
%
% ERRORS
%   fmatrix:degenerate (F has rank below 2), fmatrix:invalidInput.
%
% EXAMPLE
%   [x1, x2, F] = fm_synth ();
%   [e1, e2] = fm_epipoles (F);
%   disp (e2(1:2) / e2(3))
%
% SEE ALSO
%   fm_estimate, fm_epipolar_lines

function varargout = fm_epipoles (varargin)
  error ('fmatrix:notBuilt', ...
         'fm_epipoles: the MEX file is not built (see octave/README.md)');
end

%!test
%! F = [0 -1 2; 1 0 -3; -2 3 0];   % [t]_x: both epipoles are t
%! [e1, e2] = fm_epipoles (F);
%! t = [3; 2; 1] / norm ([3 2 1]);
%! assert (e1, t, 1e-15);
%! assert (e2, t, 1e-15);

%!test
%! F = [0 0 1; 0 0 2; 3 4 5];      % affine F: epipoles at infinity
%! [e1, e2] = fm_epipoles (F);
%! assert (e1(3), 0, 1e-15);
%! assert (e1(1) > 0);
%! assert (norm (F * e1) < 1e-15);

%!error id=fmatrix:degenerate fm_epipoles (ones (3))
%!error id=fmatrix:invalidInput fm_epipoles (ones (2))
%!error id=fmatrix:invalidInput fm_epipoles ([1 0 0; 0 1 0; 0 0 NaN])
%!error id=fmatrix:usage fm_epipoles ()
