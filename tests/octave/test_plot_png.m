% fm_plot_epipolar renders two real image pairs headless to PNG: the files
% exist, show each image at least at its own pixel size with the default
% print resolution (the README's recipe), and show the green inlier and red
% outlier lines of the default robust estimate over the images. Skips (exit 77) without the kusvod2 images.
function test_plot_png (~, ~, data)
  images = fullfile (data, 'images');
  if (! exist (fullfile (images, 'corrA.png'), 'file'))
    printf ('test_plot_png: %s not found, skipped\n', images);
    exit (77);
  end
  for name = {'corr', 'kampa'}
    I1 = imread (fullfile (images, [name{1} 'A.png']));
    I2 = imread (fullfile (images, [name{1} 'B.png']));
    gt = load (fullfile (data, [name{1} '.gt']));
    M = load (fullfile (data, [name{1} '.matches']));
    [F, inlier] = fm_estimate (M(:,1:2), M(:,3:4));
    assert (mean (fm_distances (F, gt(:,1:2), gt(:,3:4), 'symmetric')) < 3);
    M = M(1:min (40, rows (M)),:);
    inlier = inlier(1:rows (M));
    f = figure ('visible', 'off');
    h = fm_plot_epipolar (I1, I2, M(:,1:2), M(:,3:4), F, inlier);
    assert (numel (h), 2);
    out = sprintf ('epipolar_%s.png', name{1});
    print (f, '-dpng', out);
    close (f);
    P = imread (out);
    assert (columns (P) >= 2 * max (columns (I1), columns (I2)) ...
            && rows (P) >= max (rows (I1), rows (I2)), ...
            '%s: the PNG (%dx%d) is smaller than the images', name{1}, ...
            columns (P), rows (P));
    r = double (P(:,:,1)); g = double (P(:,:,2)); b = double (P(:,:,3));
    green = sum (g(:) > 150 & r(:) < 100 & b(:) < 120);
    red = sum (r(:) > 180 & g(:) < 80 & b(:) < 80);
    assert (green > 200, '%s: no inlier lines drawn', name{1});
    if (any (! inlier))
      assert (red > 50, '%s: no outlier lines drawn', name{1});
    end
    assert (std (double (P(:))) > 20, '%s: the image looks blank', name{1});
    printf ('test_plot_png: %s: %d inliers, %d outliers -> %s (%dx%d)\n', ...
            name{1}, sum (inlier), sum (! inlier), out, columns (P), rows (P));
  end
end
