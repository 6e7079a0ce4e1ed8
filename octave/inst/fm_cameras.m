% FM_CAMERAS  Camera matrices of a fundamental matrix (projective).
%
% SYNOPSIS
%   [P1, P2] = fm_cameras (F)
%   [P1, P2] = fm_cameras (F, v, lambda)
%   [P1, P2] = fm_cameras (F, v, lambda, x1, x2)
%
% DESCRIPTION
%   A pair of 3-by-4 camera matrices whose fundamental matrix is F
%   (Appendix A.2.1 of the review), convention x2' * F * x1 = 0 (the
%   review's F is the transpose): P1 = [eye(3), zeros(3, 1)] and
%   P2 = [[e2]_x F + e2 v', lambda e2], e2 the unit epipole of image 2
%   (F' * e2 = 0, as fm_epipoles gives it). The canonical pair is v = 0,
%   lambda = 1 (the default; v = [] is zero). Every pair of the family
%   reconstructs the scene up to a 4-by-4 projective transformation.
%   P2 is defined up to sign; given matches x1, x2 (n-by-2, pixels), its
%   sign is the one that puts more of them in front of both cameras (see
%   fm_triangulate's flags).
%
% OPTIONS
%   None.
%
% ERRORS
%   fmatrix:degenerate (F of rank below 2), fmatrix:invalidInput (not
%   finite, lambda = 0, bad sizes), fmatrix:sizeMismatch, fmatrix:usage.
%
% EXAMPLE
%   [x1, x2, F] = fm_synth ('n', 50, 'sigma', 0.5);
%   [P1, P2] = fm_cameras (F, [], 1, x1, x2);
%   X = fm_triangulate (P1, P2, x1, x2);
%
% SEE ALSO
%   fm_triangulate, fm_from_projections, fm_epipoles

function varargout = fm_cameras (varargin)
  error ('fmatrix:notBuilt', ...
         'fm_cameras: the MEX file is not built (see octave/README.md)');
end

%!test
%! [x1, x2, F] = fm_synth ('n', 20);
%! [P1, P2] = fm_cameras (F);
%! assert (P1, [eye(3), zeros(3, 1)]);
%! assert (fm_from_projections (P1, P2), F, 1e-12);
%! [P1, P2] = fm_cameras (F, [0.3 -0.2 0.5], 2);
%! assert (fm_from_projections (P1, P2), F, 1e-12);

%!test
%! % Oriented by the matches: none behind a camera, whatever the sign.
%! [x1, x2, F] = fm_synth ('n', 30, 'sigma', 0.5);
%! [P1, P2] = fm_cameras (F, [], -1, x1, x2);
%! [X, err, flags] = fm_triangulate (P1, P2, x1, x2);
%! assert (all (flags == 0));

%!error id=fmatrix:degenerate fm_cameras ([1 0 0; 0 0 0; 0 0 0])
%!error id=fmatrix:invalidInput fm_cameras ([1 0 0; 0 1 0; 0 0 NaN])
%!error id=fmatrix:invalidInput fm_cameras (eye (3), [], 0)
%!error id=fmatrix:invalidInput fm_cameras (eye (3), [1 2])
%!error id=fmatrix:usage fm_cameras (eye (3), [], 1, [1 2])
%!error id=fmatrix:sizeMismatch fm_cameras ([0 0 0; 0 0 -1; 0 1 0], [], 1, [1 2; 3 4], [1 2])
