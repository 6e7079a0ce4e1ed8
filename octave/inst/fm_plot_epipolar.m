% FM_PLOT_EPIPOLAR  Draw two images with matches and their epipolar lines.
%
% SYNOPSIS
%   h = fm_plot_epipolar (I1, I2, x1, x2, F)
%   h = fm_plot_epipolar (I1, I2, x1, x2, F, inlier)
%   h = fm_plot_epipolar (I1, I2, x1, x2, F, inlier, name, value, ...)
%
% DESCRIPTION
%   Draws image 1 and image 2 side by side in the current figure: on image
%   1 the points x1 and their epipolar lines F' * x2, on image 2 the points
%   x2 and the lines F * x1 (convention x2' * F * x1 = 0), each line clipped
%   to its image. I1 and I2 are grey or RGB images (any class imshow takes);
%   x1, x2 are n-by-2 pixel coordinates with (1, 1) the centre of the top
%   left pixel. With the n-by-1 logical `inlier` (the second output of
%   fm_estimate), inliers are drawn in green and outliers in red; without
%   it every match is drawn as an inlier. h holds the two axes.
%
%   The figure is sized so that each panel shows its image at least at
%   its own pixel size (scaled down to 1600 pixels wide at most), one image
%   per panel: printed at print's default 150 dpi, the PNG of two 640 x 480
%   images is about 1306 x 533 pixels, so that a line can be checked
%   against its point. Headless printing (figure 'visible' 'off') keeps
%   that size.
%
% OPTIONS
%   Uncertainty  info.uncertainty of fm_estimate (default []): draws the
%                confidence ellipse of each finite epipole (in blue) in
%                its image.
%   Band         indices of matches (default []): with Uncertainty, draws
%                the confidence band of the epipolar line of each (dashed,
%                fm_epipolar_band): that of x1(k) in image 2 and of x2(k)
%                in image 1.
%   Probability  of the ellipses and bands, in (0, 1) (default 0.95).
%   Names are matched ignoring case; inlier may be [] (all inliers).
%
% ERRORS
%   fmatrix:invalidInput (sizes that do not agree, an unknown option, Band
%   without Uncertainty, indices out of range).
%
% EXAMPLE
%   graphics_toolkit ('gnuplot');
%   f = figure ('visible', 'off');
%   [F, inliers] = fm_estimate (x1, x2);
%   fm_plot_epipolar (I1, I2, x1, x2, F, inliers);
%   print (f, '-dpng', 'epipolar.png');
%   % The epipoles' 95 % ellipses and the bands of the first two matches:
%   [F, inliers, info] = fm_estimate (x1, x2, 'Uncertainty', 'analytic');
%   fm_plot_epipolar (I1, I2, x1, x2, F, inliers, ...
%                     'Uncertainty', info.uncertainty, 'Band', [1 2]);
%
% SEE ALSO
%   fm_epipolar_lines, fm_epipolar_band, fm_estimate

function h = fm_plot_epipolar (I1, I2, x1, x2, F, inlier, varargin)
  if (nargin < 5)
    print_usage ();
  end
  n = rows (x1);
  if (nargin < 6 || isempty (inlier))
    inlier = true (n, 1);
  end
  if (columns (x1) != 2 || ! isequal (size (x1), size (x2))
      || numel (inlier) != n)
    error ('fmatrix:invalidInput', ...
           'fm_plot_epipolar: x1 and x2 must be n-by-2 and inlier n-by-1');
  end
  [u, band, p] = plot_options (n, varargin);
  inlier = logical (inlier(:));
  size_figure (gcf (), I1, I2);
  h(1) = subplot (1, 2, 1);
  draw_view (I1, x1, fm_epipolar_lines (F, x2, 2), inlier);
  draw_uncertainty (I1, F, u, 'image1', x2(band,:), 2, p);
  title ('image 1: x1 and lines F^T x2');
  h(2) = subplot (1, 2, 2);
  draw_view (I2, x2, fm_epipolar_lines (F, x1, 1), inlier);
  draw_uncertainty (I2, F, u, 'image2', x1(band,:), 1, p);
  title ('image 2: x2 and lines F x1');
  % The panels side by side over the whole figure, room left for titles.
  set (h(1), 'position', [0.005 0.01 0.49 0.91]);
  set (h(2), 'position', [0.505 0.01 0.49 0.91]);
end

% Panels of the larger image's size up to a cap, 150 pixels per inch on
% paper (print's default resolution) and on screen.
function size_figure (f, I1, I2)
  dpi = 150;
  cap = 1600;
  w = max (columns (I1), columns (I2));
  ht = max (rows (I1), rows (I2));
  scale = min (1, cap / w);
  % each panel 0.49 of the width and 0.91 of the height of the figure
  W = ceil (2 * scale * w / 0.98);
  H = ceil (scale * ht / 0.91);
  set (f, 'paperunits', 'inches', 'papersize', [W H] / dpi, ...
       'paperposition', [0 0 W H] / dpi, 'units', 'pixels');
  p = get (f, 'position');
  set (f, 'position', [p(1) p(2) W H]);
end

function [u, band, p] = plot_options (n, args)
  u = []; band = []; p = 0.95;
  if (mod (numel (args), 2) != 0)
    error ('fmatrix:invalidInput', ...
           'fm_plot_epipolar: options come in name/value pairs');
  end
  for k = 1:2:numel (args)
    switch (lower (args{k}))
      case 'uncertainty'
        u = args{k+1};
      case 'band'
        band = args{k+1}(:);
      case 'probability'
        p = args{k+1};
      otherwise
        error ('fmatrix:invalidInput', ...
               "fm_plot_epipolar: unknown option '%s'", args{k});
    end
  end
  if (! isempty (band)
      && (isempty (u) || any (band < 1 | band > n | band != fix (band))))
    error ('fmatrix:invalidInput', ...
           'fm_plot_epipolar: Band takes indices of matches and needs Uncertainty');
  end
  if (! isscalar (p) || ! (p > 0 && p < 1))
    error ('fmatrix:invalidInput', ...
           'fm_plot_epipolar: Probability must lie in (0, 1)');
  end
end

% The epipole's ellipse and the bands in one image, from the points x of
% the other image (`from`: 1 or 2).
function draw_uncertainty (I, F, u, name, x, from, p)
  if (isempty (u))
    return;
  end
  hold on;
  e = u.epipoles.(name);
  if (strcmp (e.status, 'finite'))
    % The p-ellipse: the centre plus k C^(1/2) times the unit circle.
    [V, D] = eig ((e.covariance + e.covariance') / 2);
    t = linspace (0, 2 * pi, 100);
    k = sqrt (-2 * log1p (-p));
    pts = e.ellipse.center(:) + k * V * sqrt (max (D, 0)) * [cos(t); sin(t)];
    plot (pts(1,:), pts(2,:), '-', 'color', [0.1 0.3 0.9], 'linewidth', 1.5);
  end
  for j = 1:rows (x)
    draw_band (F, u.F.covariance, x(j,:), from, p, columns (I), rows (I));
  end
  hold off;
end

% The two branches of the band's hyperbola along the visible line.
function draw_band (F, covF, x, from, p, w, h)
  [~, covl] = fm_epipolar_band (F, covF, x, from, p);
  if (from == 1)
    l = F * [x 1]';
  else
    l = F' * [x 1]';
  end
  l = l / norm (l);
  s = norm (l(1:2));
  seg = clip_line (l, w, h);
  if (isempty (seg))
    return;
  end
  L = covl / s^2;               % of the line scaled to a unit normal
  nrm = [l(1:2) / s; 0];
  k2 = -2 * log1p (-p);
  t = linspace (0, 1, 60);
  y0 = [seg(1,:)' + (seg(2,:) - seg(1,:))' * t; ones(1, 60)];
  % On y = y0 + d nrm the signed distance to the line is d, and the band's
  % edge solves d^2 = k^2 y' L y: (1 - k^2 g) d^2 - 2 k^2 b d - k^2 a = 0.
  a = sum (y0 .* (L * y0), 1);
  b = nrm' * L * y0;
  g = nrm' * L * nrm;
  if (1 - k2 * g <= 0)
    return;                     % the band covers the whole image
  end
  root = sqrt (k2^2 * b.^2 + (1 - k2 * g) * k2 * a);
  for sgn = [-1 1]
    d = (k2 * b + sgn * root) / (1 - k2 * g);
    pts = y0(1:2,:) + nrm(1:2) * d;
    plot (pts(1,:), pts(2,:), '--', 'color', [0.9 0.6 0.1], 'linewidth', 1);
  end
end

function draw_view (I, x, lines, inlier)
  imshow (I);
  hold on;
  [height, width] = deal (rows (I), columns (I));
  colours = {[0.9 0.1 0.1], [0.1 0.8 0.2]};   % outlier, inlier
  for k = 1:rows (x)
    c = colours{inlier(k) + 1};
    seg = clip_line (lines(k,:), width, height);
    if (! isempty (seg))
      plot (seg(:,1), seg(:,2), '-', 'color', c, 'linewidth', 1);
    end
    plot (x(k,1), x(k,2), 'o', 'color', c, 'markersize', 4);
  end
  hold off;
end

% The part of the line a*u + b*v + c = 0 inside the image [0.5, w + 0.5] x
% [0.5, h + 0.5], as two rows [u v], or [] when it misses the image.
function seg = clip_line (l, w, h)
  pts = zeros (0, 2);
  lo = 0.5; hiu = w + 0.5; hiv = h + 0.5;
  if (abs (l(2)) > eps)   % crossings of the left and right borders
    for u = [lo, hiu]
      v = -(l(1) * u + l(3)) / l(2);
      if (v >= lo && v <= hiv)
        pts(end+1,:) = [u v];
      end
    end
  end
  if (abs (l(1)) > eps)   % crossings of the top and bottom borders
    for v = [lo, hiv]
      u = -(l(2) * v + l(3)) / l(1);
      if (u >= lo && u <= hiu)
        pts(end+1,:) = [u v];
      end
    end
  end
  if (rows (pts) < 2)
    seg = [];
  else
    [~, i] = max (pts * [l(2); -l(1)]);   % the two extremes along the line
    [~, j] = min (pts * [l(2); -l(1)]);
    seg = pts([j i],:);
  end
end

%!test
%! % Each drawn segment lies on its epipolar line and ends on the borders.
%! [x1, x2, F] = fm_synth ('N', 6, 'Seed', 1);
%! f = figure ('visible', 'off');
%! unwind_protect
%!   h = fm_plot_epipolar (zeros (480, 640), zeros (480, 640), x1, x2, F);
%!   L = fm_epipolar_lines (F, x1, 1);
%!   kids = findobj (h(2), 'type', 'line');
%!   segs = kids(strcmp (get (kids, 'linestyle'), '-'));
%!   assert (numel (segs), 6);
%!   for k = 1:6
%!     u = get (segs(k), 'xdata'); v = get (segs(k), 'ydata');
%!     assert (all (u >= 0.5 - 1e-9 & u <= 640.5 + 1e-9 & v >= 0.5 - 1e-9 & v <= 480.5 + 1e-9));
%!     % both ends on one and the same epipolar line
%!     assert (min (max (abs (L * [u(:)'; v(:)'; 1 1]), [], 2)) < 1e-9);
%!   end
%! unwind_protect_cleanup
%!   close (f);
%! end_unwind_protect

%!test
%! % With a mask, outliers are drawn in red and inliers in green.
%! [x1, x2, F] = fm_synth ('N', 6, 'Seed', 1);
%! f = figure ('visible', 'off');
%! unwind_protect
%!   h = fm_plot_epipolar (zeros (480, 640), zeros (480, 640), x1, x2, F, ...
%!                         logical ([1 0 1 1 0 1]'));
%!   kids = findobj (h(1), 'type', 'line', 'marker', 'o');
%!   c = cell2mat (get (kids, 'color'));
%!   assert (sum (c(:,1) > 0.5 & c(:,2) < 0.5), 2);   % red
%!   assert (sum (c(:,2) > 0.5 & c(:,1) < 0.5), 4);   % green
%! unwind_protect_cleanup
%!   close (f);
%! end_unwind_protect

%!test
%! % The figure gives each image at least its pixel size, up to 1600 wide.
%! [x1, x2, F] = fm_synth ('N', 6, 'Seed', 1);
%! f = figure ('visible', 'off');
%! unwind_protect
%!   fm_plot_epipolar (zeros (480, 640), zeros (480, 640), x1, x2, F);
%!   pp = get (f, 'paperposition') * 150;   % pixels at print's 150 dpi
%!   assert (pp(3) >= 2 * 640 && pp(3) < 2 * 640 * 1.05);
%!   assert (pp(4) >= 480 && pp(4) < 480 * 1.15);
%!   fm_plot_epipolar (zeros (3000, 4000), zeros (3000, 4000), x1, x2, F);
%!   pp = get (f, 'paperposition') * 150;
%!   assert (pp(3) >= 2 * 1600 && pp(3) < 2 * 1600 * 1.05);
%! unwind_protect_cleanup
%!   close (f);
%! end_unwind_protect

%!error id=fmatrix:invalidInput fm_plot_epipolar (zeros (5), zeros (5), [1 2], [1 2; 3 4], eye (3))

%!test
%! % With the uncertainty: one ellipse per finite epipole (forward motion
%! % puts both in the images), and two band edges per chosen point, on
%! % either side of the epipolar line.
%! [x1, x2] = fm_synth ('N', 60, 'Sigma', 0.5, 'Seed', 2, 'BaselineX', 0.15, 'BaselineZ', 1);
%! [F, inl, info] = fm_estimate (x1, x2, 'Method', 'nonlinear', 'Uncertainty', 'analytic');
%! f = figure ('visible', 'off');
%! unwind_protect
%!   h = fm_plot_epipolar (zeros (480, 640), zeros (480, 640), x1, x2, F, inl, ...
%!                         'Uncertainty', info.uncertainty, 'Band', 3);
%!   for k = 1:2
%!     kids = findobj (h(k), 'type', 'line');
%!     blue = kids(cellfun (@(c) isequal (c, [0.1 0.3 0.9]), get (kids, 'color')));
%!     assert (numel (blue), 1);
%!     edges = findobj (h(k), 'type', 'line', 'linestyle', '--');
%!     assert (numel (edges), 2);
%!   end
%!   L = fm_epipolar_lines (F, x1(3,:), 1);
%!   edges = findobj (h(2), 'type', 'line', 'linestyle', '--');
%!   s1 = L * [get(edges(1), 'xdata'); get(edges(1), 'ydata'); ones(1, 60)];
%!   s2 = L * [get(edges(2), 'xdata'); get(edges(2), 'ydata'); ones(1, 60)];
%!   assert (all (sign (s1) == -sign (s2)));
%! unwind_protect_cleanup
%!   close (f);
%! end_unwind_protect

%!error <needs Uncertainty> fm_plot_epipolar (zeros (5), zeros (5), [1 2], [1 2], eye (3), [], 'Band', 1)
%!error <unknown option> fm_plot_epipolar (zeros (5), zeros (5), [1 2], [1 2], eye (3), [], 'Colour', 1)
