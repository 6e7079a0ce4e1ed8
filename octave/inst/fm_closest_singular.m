% FM_CLOSEST_SINGULAR  Closest singular matrix in Frobenius norm.
%
% SYNOPSIS
%   B = fm_closest_singular (A)
%
% DESCRIPTION
%   With the SVD A = U * diag([s1 s2 s3]) * V', B = U * diag([s1 s2 0]) * V'
%   minimises norm(A - B, 'fro') subject to det(B) = 0 (Appendix B of the
%   review; used to impose rank 2 on a linear estimate, Sect. 3.2.3).
%
% OPTIONS
%   None.
%
% ERRORS
%   fmatrix:invalidInput (not a finite 3-by-3 real matrix).
%
% EXAMPLE
%   B = fm_closest_singular (magic (3));
%   disp (det (B))   % zero up to rounding
%
% SEE ALSO
%   fm_estimate

function varargout = fm_closest_singular (varargin)
  error ('fmatrix:notBuilt', ...
         'fm_closest_singular: the MEX file is not built (see octave/README.md)');
end

%!test
%! A = [2 -1 0.5; 0.3 1.7 -2; 1 0.2 0.9];
%! B = fm_closest_singular (A);
%! s = svd (A);
%! assert (svd (B), [s(1); s(2); 0], 1e-13);
%! assert (norm (A - B, 'fro'), s(3), 1e-13);
%! assert (fm_closest_singular (B), B, 1e-14);

%!error id=fmatrix:invalidInput fm_closest_singular ([1 NaN 0; 0 1 0; 0 0 1])
%!error id=fmatrix:invalidInput fm_closest_singular (eye (4))
