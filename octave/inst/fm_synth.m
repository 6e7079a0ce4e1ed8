% FM_SYNTH  Synthetic matches of two views with a known fundamental matrix.
%
% SYNOPSIS
%   [x1, x2, F] = fm_synth ()
%   [x1, x2, F, inlier, P1, P2] = fm_synth (name, value, ...)
%
% DESCRIPTION
%   Simulates two pinhole cameras viewing random 3D points. x1 and x2 are
%   n-by-2 pixel coordinates of the matches, F the true fundamental matrix
%   (x2' * F * x1 = 0 for homogeneous coordinates, unit Frobenius norm,
%   largest entry positive), inlier an n-by-1 logical (false for the
%   outliers), P1 and P2 the 3-by-4 projection matrices.
%
%   Both cameras have focal length 'Focal' (pixels) and the principal point
%   at the image centre. Camera 1 is at the origin looking down +Z; camera
%   2's centre is at ('Baseline-X', 'Baseline-Y', 'Baseline-Z') and it is
%   turned by 'Pan' (about Y), 'Tilt' (about X) and 'Roll' (about Z),
%   degrees. Points lie on rays of uniformly random pixels of image 1 at
%   depths in ['Depth-Min', 'Depth-Max'], visible in both images. Gaussian
%   noise 'Sigma' is added to every coordinate and a fraction 'Outliers' of
%   the image-2 points is replaced by random pixels. The same options give
%   the same bits as the fmsynth command.
%
% OPTIONS
%   Names of libfm's scene table (fm_options ('synth')), matched ignoring
%   case, '-' and '_'.
%   n               [1, 100000000] (default 100)   number of matches
%   sigma           [0, 1e6] (default 0)           noise, pixels
%   outliers        [0, 1] (default 0)             fraction of false matches
%   seed            [0, 9007199254740991] (default 0)
%   width           [1, 1000000] (default 640)     image width, pixels
%   height          [1, 1000000] (default 480)     image height, pixels
%   focal           [1e-6, 1e9] (default 800)      focal length, pixels
%   baseline-x      [-1e9, 1e9] (default 1)        camera 2's centre
%   baseline-y      [-1e9, 1e9] (default 0.1)
%   baseline-z      [-1e9, 1e9] (default 0.2)
%   pan             [-180, 180] (default -8)       degrees
%   tilt            [-180, 180] (default 2)
%   roll            [-180, 180] (default 3)
%   depth-min       [1e-9, 1e9] (default 4)        depth range of the points
%   depth-max       [1e-9, 1e9] (default 8)
%   projection perspective|weak-perspective|orthographic (default perspective)
%                   camera model: pinhole, or the affine cameras of
%                   Sect. 5.3 (projecting parallel to the optical axes,
%                   scaled by focal over the depth of the scene's centre;
%                   orthographic uses camera 1's depth for both), whose F
%                   has the form [0 0 a; 0 0 b; c d e].
%
% ERRORS
%   fmatrix:degenerate (the views do not overlap, the centres coincide),
%   fmatrix:invalidOption, fmatrix:invalidInput.
%
% EXAMPLE
%   [x1, x2, F, inlier] = fm_synth ('N', 200, 'Sigma', 1, 'Outliers', 0.2);
%   d = fm_distances (F, x1, x2, 'sampson');
%   printf ('outliers: %d, median inlier distance %.2f px\n', ...
%           sum (~inlier), median (d(inlier)));
%
% SEE ALSO
%   fm_estimate, fm_distances, fm_from_projections, fm_options

function varargout = fm_synth (varargin)
  error ('fmatrix:notBuilt', ...
         'fm_synth: the MEX file is not built (see octave/README.md)');
end

%!test
%! [x1, x2, F, inlier, P1, P2] = fm_synth ('N', 30, 'Outliers', 0.2, 'Seed', 4);
%! assert (size (x1), [30 2]);
%! assert (sum (~inlier), 6);
%! assert (islogical (inlier));
%! assert (fm_from_projections (P1, P2), F, 1e-14);
%! d = fm_distances (F, x1(inlier,:), x2(inlier,:), 'sampson');
%! assert (max (d) < 1e-9);

%!test
%! [a1, a2] = fm_synth ('Seed', 9, 'Sigma', 1);
%! [b1, b2] = fm_synth ('seed', 9, 'SIGMA', 1);
%! assert (isequal (a1, b1) && isequal (a2, b2));
%! c1 = fm_synth ('Seed', 10, 'Sigma', 1);
%! assert (! isequal (a1, c1));

%!test
%! [x1, x2, F] = fm_synth ('BaselineX', 0, 'BaselineY', 0, 'BaselineZ', 1, 'Pan', 0, 'Tilt', 0, 'Roll', 0);
%! [e1, e2] = fm_epipoles (F);
%! assert (e1(1:2) / e1(3), [320; 240], 1e-9);   % forward motion: the centre

%!error id=fmatrix:degenerate fm_synth ('Pan', 180)
%!error id=fmatrix:degenerate fm_synth ('Baseline-X', 0, 'Baseline-Y', 0, 'Baseline-Z', 0)
%!error id=fmatrix:invalidOption fm_synth ('N', 0)
%!error id=fmatrix:invalidOption fm_synth ('N', 2.5)
%!error id=fmatrix:invalidOption fm_synth ('Bogus', 1)
%!error id=fmatrix:invalidInput fm_synth ('Depth-Min', 9)
