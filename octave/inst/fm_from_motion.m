% FM_FROM_MOTION  Fundamental matrix of calibrated cameras and their motion.
%
% SYNOPSIS
%   F = fm_from_motion (K1, K2, R, t)
%
% DESCRIPTION
%   F of two pinhole cameras with intrinsics K1, K2 (3-by-3) whose
%   coordinates are related by X2 = R * X1 + t: F = inv(K2)' * [t]_x * R *
%   inv(K1), eq. (1) of the review in the convention x2' * F * x1 = 0. F has
%   unit Frobenius norm and its largest entry positive.
%
% OPTIONS
%   None.
%
% ERRORS
%   fmatrix:degenerate (t = 0: a pure rotation has no epipolar geometry; a
%   singular K), fmatrix:invalidInput.
%
% EXAMPLE
%   K = [800 0 320; 0 800 240; 0 0 1];
%   F = fm_from_motion (K, K, eye (3), [1; 0; 0])
%
% SEE ALSO
%   fm_from_projections, fm_synth

function varargout = fm_from_motion (varargin)
  error ('fmatrix:notBuilt', ...
         'fm_from_motion: the MEX file is not built (see octave/README.md)');
end

%!test
%! K = [800 0 320; 0 800 240; 0 0 1];
%! F = fm_from_motion (K, K, eye (3), [1; 0; 0]);
%! x1 = [100 200 1]; x2 = [100 + 800 / 5, 200, 1];   % a point at depth 5
%! assert (abs (x2 * F * x1'), 0, 1e-15);
%! assert (norm (F, 'fro'), 1, 1e-15);

%!error id=fmatrix:degenerate fm_from_motion (eye (3), eye (3), eye (3), [0 0 0])
%!error id=fmatrix:invalidInput fm_from_motion (eye (3), eye (3), eye (3), [1 0])
