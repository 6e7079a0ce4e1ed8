% FM_FROM_PROJECTIONS  Fundamental matrix of two projection matrices.
%
% SYNOPSIS
%   F = fm_from_projections (P1, P2)
%
% DESCRIPTION
%   F of two cameras with 3-by-4 projection matrices P1 and P2, by the
%   general formula of eqs. (6)-(7) of the review: F = [P2 c1]_x P2 P1^+,
%   c1 the centre of camera 1 (P1 c1 = 0) and P1^+ the pseudo-inverse.
%   Valid for perspective and affine cameras. Convention x2' * F * x1 = 0;
%   F has unit Frobenius norm and its largest entry positive.
%
% OPTIONS
%   None.
%
% ERRORS
%   fmatrix:degenerate (a camera of rank below 3, or coincident centres),
%   fmatrix:invalidInput.
%
% EXAMPLE
%   K = [800 0 320; 0 800 240; 0 0 1];
%   P1 = K * [eye(3), zeros(3, 1)];
%   P2 = K * [eye(3), [-1; 0; 0]];
%   F = fm_from_projections (P1, P2)
%
% SEE ALSO
%   fm_from_motion, fm_synth

function varargout = fm_from_projections (varargin)
  error ('fmatrix:notBuilt', ...
         'fm_from_projections: the MEX file is not built (see octave/README.md)');
end

%!test
%! K = [800 0 320; 0 800 240; 0 0 1];
%! R = [cos(0.1) 0 sin(0.1); 0 1 0; -sin(0.1) 0 cos(0.1)];
%! t = [0.5; 0.1; 0.2];
%! F = fm_from_projections (K * [eye(3), zeros(3,1)], K * [R, t]);
%! assert (F, fm_from_motion (K, K, R, t), 1e-13);

%!test
%! % Affine cameras: F = [0 0 a; 0 0 b; c d e].
%! F = fm_from_projections ([1 0 0 0; 0 1 0 0; 0 0 0 1], [0.9 0.1 0.4 3; -0.1 0.95 0.2 -2; 0 0 0 1]);
%! assert (F(1:2,1:2), zeros (2), 1e-15);

%!error id=fmatrix:degenerate fm_from_projections ([eye(3), zeros(3,1)], [eye(3), zeros(3,1)])
%!error id=fmatrix:invalidInput fm_from_projections (eye (3), eye (3))
