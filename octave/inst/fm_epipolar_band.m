% FM_EPIPOLAR_BAND  Confidence band of the epipolar line of a point.
%
% SYNOPSIS
%   C = fm_epipolar_band (F, covF, x, image)
%   [C, covl] = fm_epipolar_band (F, covF, x, image, p)
%
% DESCRIPTION
%   The epipolar line of the point x (1-by-2, pixels) of image `image` is
%   l = F * [x 1]' in image 2 for image 1, and F' * [x 1]' in image 1 for
%   image 2 (convention x2' * F * x1 = 0). With covF, the 9-by-9
%   covariance of F(:) (info.uncertainty.F.covariance of fm_estimate), the
%   unit line l / |l| has the covariance covl (3-by-3, of rank 2), and the
%   lines within its confidence region of probability p (chi-square with 2
%   degrees of freedom, k^2 = -2 log(1 - p)) sweep the band
%
%       C = l l' - k^2 covl,   y inside when [y 1] * C * [y 1]' <= 0,
%
%   a hyperbola about the line in the other image (Csurka, Zeller, Zhang,
%   Faugeras 1997; Sect. 3.8.2 of Zhang's review). The same conic as
%   libfm's fm_result_epipolar_band.
%
% OPTIONS
%   p  the probability, in (0, 1) (default 0.95).
%
% ERRORS
%   fmatrix:invalidInput (sizes, image not 1 or 2, p outside (0, 1), a
%   non-finite x).
%
% EXAMPLE
%   [F, ~, info] = fm_estimate (x1, x2, 'Uncertainty', 'analytic');
%   C = fm_epipolar_band (F, info.uncertainty.F.covariance, x1(1,:), 1);
%   inside = [x2(1,:) 1] * C * [x2(1,:) 1]' <= 0
%
% SEE ALSO
%   fm_estimate, fm_epipolar_lines, fm_plot_epipolar

function [C, covl] = fm_epipolar_band (F, covF, x, image, p)
  if (nargin < 4 || nargin > 5)
    print_usage ();
  end
  if (nargin < 5)
    p = 0.95;
  end
  if (! isequal (size (F), [3 3]) || ! isequal (size (covF), [9 9])
      || numel (x) != 2 || ! any (image == [1 2]) || ! isscalar (p)
      || ! (p > 0 && p < 1) || ! all (isfinite (x(:))))
    error ('fmatrix:invalidInput', ...
           'fm_epipolar_band: F 3-by-3, covF 9-by-9, x 1-by-2 finite, image 1 or 2, p in (0, 1)');
  end
  xh = [x(:); 1];
  % l = A * F(:): for image 1, l = F xh = kron (xh', I) F(:); for image 2,
  % l = F' xh = kron (I, xh') F(:).
  if (image == 1)
    A = kron (xh', eye (3));
  else
    A = kron (eye (3), xh');
  end
  l = A * F(:);
  L = A * covF * A';
  nl = norm (l);
  l = l / nl;
  P = eye (3) - l * l';
  covl = P * L * P / nl^2;
  C = l * l' + 2 * log1p (-p) * covl;
end

%!test
%! % A point of the estimated line is inside, a far one outside.
%! [x1, x2] = fm_synth ('N', 60, 'Sigma', 0.5, 'Seed', 4);
%! [F, ~, info] = fm_estimate (x1, x2, 'Method', 'nonlinear', 'Uncertainty', 'analytic');
%! C = fm_epipolar_band (F, info.uncertainty.F.covariance, x1(1,:), 1);
%! l = F * [x1(1,:) 1]';
%! l = l / norm (l(1:2));
%! y = [x2(1,:), 1] - ([x2(1,:), 1] * l) * [l(1), l(2), 0];   % on the line
%! assert (y * C * y' <= 0);
%! y2 = y + 50 * [l(1), l(2), 0];
%! assert (y2 * C * y2' > 0);
%! % The unit line's covariance is tangent to the unit sphere at it.
%! [~, covl] = fm_epipolar_band (F, info.uncertainty.F.covariance, x2(1,:), 2, 0.5);
%! l1 = F' * [x2(1,:) 1]';
%! assert (size (covl), [3 3]);
%! assert (norm (covl * l1) < 1e-9 * norm (covl) * norm (l1));

%!error id=fmatrix:invalidInput fm_epipolar_band (eye (3), eye (9), [1 2], 3)
%!error id=fmatrix:invalidInput fm_epipolar_band (eye (3), eye (9), [NaN 2], 1)
%!error id=fmatrix:invalidInput fm_epipolar_band (eye (3), eye (9), [1 2], 1, 1)
