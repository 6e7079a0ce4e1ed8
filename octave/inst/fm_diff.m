% FM_DIFF  Distance in pixels between two fundamental matrices (Fdiff).
%
% SYNOPSIS
%   d = fm_diff (F1, F2, size1)
%   [d, spread, dmax] = fm_diff (F1, F2, size1, size2, name, value, ...)
%
% DESCRIPTION
%   The distance between the epipolar geometries of F1 and F2 (3-by-3,
%   x2' * F * x1 = 0; scale and sign do not matter) as Sect. 4.1 of Zhang's
%   review defines it, for image 1 of size size1 = [width height] and image
%   2 of size size2 (default size1), pixels; an image spans [0, width] x
%   [0, height]. A sample draws x1 uniformly in image 1 (again until its
%   epipolar line F1 * x1 crosses image 2) and x2 uniformly on the part of
%   that line inside image 2, then measures the distance of x2 to F2 * x1
%   and of x1 to F2' * x2; the same again with F1 and F2 exchanged. d is
%   the mean of the 4 N distances, spread their standard deviation and
%   dmax the largest. Each sample comes from a random stream of the seed
%   and its index alone: fm_diff (F1, F2) equals fm_diff (F2, F1) exactly,
%   and the same seed gives the same value as fdiff(1) and fm_fdiff.
%
% OPTIONS
%   'Samples'  samples N drawn each way, in [1, 1000000000] (default 50000,
%              the review's)
%   'Seed'     seed of the random points, in [0, 9007199254740991]
%              (default 0)
%
% ERRORS
%   fmatrix:degenerate (an F is zero, or the epipolar lines of one F
%   almost never cross the other image), fmatrix:invalidInput (a NaN or
%   infinite entry, a size that is not positive, a bad option value),
%   fmatrix:invalidOption, fmatrix:usage.
%
% EXAMPLE
%   [x1, x2, F] = fm_synth ('Sigma', 1);
%   G = fm_estimate (x1, x2, 'Method', '8point');
%   [d, spread] = fm_diff (F, G, [640 480])   % pixels
%
% SEE ALSO
%   fm_estimate, fm_distances, fm_synth

function varargout = fm_diff (varargin)
  error ('fmatrix:notBuilt', ...
         'fm_diff: the MEX file is not built (see octave/README.md)');
end

%!test
%! % Epipolar lines y2 = y1 against y2 = y1 + 2.5: every distance is 2.5.
%! F1 = [0 0 0; 0 0 1; 0 -1 0];
%! F2 = [0 0 0; 0 0 1; 0 -1 -2.5];
%! [d, spread, dmax] = fm_diff (F1, F2, [640 480], 'Samples', 1000);
%! assert (d, 2.5, 1e-9);
%! assert (spread < 1e-6);
%! assert (dmax, 2.5, 1e-9);

%!test
%! [x1, x2, F] = fm_synth ('Sigma', 1, 'Seed', 4);
%! G = fm_estimate (x1, x2, 'Method', '8point');
%! d = fm_diff (F, G, [640 480], [640 480], 'seed', 7, 'SAMPLES', 5000);
%! assert (d, fm_diff (G, F, [640 480], 'Seed', 7, 'Samples', 5000));
%! assert (d > 0.05 && d < 10);
%! assert (fm_diff (F, -2 * F, [640 480], 'Samples', 500) < 1e-9);

%!error id=fmatrix:degenerate fm_diff (eye (3), zeros (3), [640 480])
%!error id=fmatrix:invalidInput fm_diff (eye (3), eye (3), [640 0])
%!error id=fmatrix:invalidInput fm_diff (eye (3), [1 0 0; 0 NaN 0; 0 0 1], [640 480])
%!error id=fmatrix:invalidInput fm_diff (eye (3), eye (3), [640 480], 'Samples', 0)
%!error id=fmatrix:invalidInput fm_diff (eye (3), eye (3), [640 480], 'Seed', 1.5)
%!error id=fmatrix:invalidOption fm_diff (eye (3), eye (3), [640 480], 'Bogus', 1)
%!error id=fmatrix:invalidOption fm_diff (eye (3), eye (3), [640 480], 'Seed')
%!error id=fmatrix:usage fm_diff (eye (3), eye (3))
