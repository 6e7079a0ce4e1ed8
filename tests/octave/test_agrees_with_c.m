% The Octave functions give the C library's results to the last bit: the
% same F as the fmatrix command for every method and normalisation, the
% same JSON diagnostics, the same inliers, weights and sigma from the
% robust methods, the same synthetic scene as fmsynth.
function test_agrees_with_c (bin, src, ~)
  file = fullfile (src, 'examples', 'scene.matches');
  M = load (file);
  x1 = M(:,1:2); x2 = M(:,3:4);
  for method = {'7point', '8point', '8point-fixed', 'rank2'}
    for norm = {'none', 'isotropic', 'affine'}
      F = fm_estimate (x1, x2, 'Method', method{1}, 'Normalization', norm{1});
      Fc = reshape (run_tool (bin, sprintf ('fmatrix --method %s --normalization %s %s', ...
                                             method{1}, norm{1}, file)), 3, 3)';
      assert (isequal (F, Fc), 'F differs from fmatrix for %s/%s', method{1}, norm{1});
    end
  end

  % The diagnostics of fmatrix --json, read from its text with sscanf
  % (exact; jsondecode may be 1 ulp off).
  [~, ~, info] = fm_estimate (x1, x2, 'Method', '7point');
  S = info.solutions;
  j = run_tool (bin, ['fmatrix --json --method 7point ' file], 'text');
  kappa = json_numbers (j, '"condition_number": ([^,\n]+)');
  assert (isequal (info.condition_number, kappa) ...
          || (isinf (info.condition_number) && isempty (kappa)));
  assert (isequal (info.epipoles.image1.homogeneous, json_numbers (j, '"image1": {"homogeneous": \[([^\]]+)\]')));
  assert (isequal (info.epipoles.image2.homogeneous, json_numbers (j, '"image2": {"homogeneous": \[([^\]]+)\]')));
  for d = {'algebraic', 'symmetric', 'sampson'}
    a = info.residuals.(d{1});
    b = json_numbers (j, ['"' d{1} '": {"mean": ([^,]+), "rms": ([^,]+), "max": ([^,]+), "per_match": \[([^\]]*)\]']);
    assert (isequal ([a.mean; a.rms; a.max; a.per_match], b), d{1});
  end
  % Matrices in the solutions list are separated by "]], [[".
  sols = regexp (j, '"solutions": (\[.*?\]\]\]),', 'tokens', 'once'){1};
  assert (size (S, 3), numel (strfind (sols, ']], [[')) + 1);

  % The robust methods on matches with false ones: F, the mask (also as
  % written by --mask), weights, sigma and the sampling counts.
  robust = fullfile (tempdir (), sprintf ('fm_robust_%d.txt', getpid ()));
  mask_file = [robust '.mask'];
  [~, ~] = system (sprintf ('%s --n 150 --sigma 0.5 --outliers 0.35 --seed 12 > %s', ...
                            fullfile (bin, 'fmsynth'), robust));
  R = load (robust);
  unwind_protect
    for method = {'lmeds', 'ransac', 'm-estimator'}
      [F, inliers, info] = fm_estimate (R(:,1:2), R(:,3:4), 'Method', method{1});
      j = run_tool (bin, sprintf ('fmatrix --json --method %s --mask %s %s', ...
                                  method{1}, mask_file, robust), 'text');
      Fc = reshape (json_numbers (j, '"F": \[\[([^\]]+)\], \[([^\]]+)\], \[([^\]]+)\]\]'), 3, 3)';
      assert (isequal (F, Fc), '%s: F differs from fmatrix', method{1});
      assert (isequal (double (inliers), json_numbers (j, '"inliers": \[([^\]]*)\]')), ...
              '%s: inliers differ from the JSON', method{1});
      assert (isequal (double (inliers), load (mask_file)), '%s: inliers differ from --mask', method{1});
      assert (isequal (info.weights, json_numbers (j, '"weights": \[([^\]]*)\]')), ...
              '%s: weights differ', method{1});
      assert (isequal (info.sigma, json_numbers (j, '"sigma": ([^,\n]+)')), '%s: sigma differs', method{1});
      counts = json_numbers (j, '"inlier_count": ([0-9]+),');
      counts(2) = json_numbers (j, '"samples": ([0-9]+),');
      counts(3) = json_numbers (j, '"degenerate_samples": ([0-9]+),');
      assert (isequal ([info.inlier_count; info.samples; info.degenerate_samples], counts(:)), ...
              '%s: counts differ', method{1});
      reason = regexp (j, '"stop_reason": "([^"]*)"', 'tokens', 'once'){1};
      assert (strcmp (info.stop_reason, reason), '%s: stop_reason differs', method{1});
      assert (sum (inliers) > 80 && sum (! inliers) > 40, '%s: outliers not found', method{1});
    end
  unwind_protect_cleanup
    delete (robust);
    if (exist (mask_file, 'file'))
      delete (mask_file);
    end
  end_unwind_protect

  [y1, y2, Fs, inlier] = fm_synth ('N', 30, 'Seed', 5, 'Sigma', 0.7, 'Outliers', 0.2);
  T = run_tool (bin, 'fmsynth --n 30 --seed 5 --sigma 0.7 --outliers 0.2');
  T = reshape (T, 4, [])';
  assert (isequal ([y1 y2], T), 'fm_synth differs from fmsynth');
  printf ('test_agrees_with_c: F, JSON and scenes identical to the C tools\n');
end

% The numbers captured by the tokens of pattern in text, as a column.
function v = json_numbers (text, pattern)
  tok = regexp (text, pattern, 'tokens', 'once');
  v = sscanf (strrep (strjoin (tok, ' '), ',', ' '), '%f');
  if (any (strcmp (tok, 'null')))
    v = [];
  end
end

% Runs a tool of bin; returns its output parsed as numbers (comment lines
% dropped), or as text.
function out = run_tool (bin, command, as)
  [status, text] = system (fullfile (bin, command));
  assert (status == 0, 'command failed: %s', command);
  if (nargin > 2)
    out = text;
  else
    lines = strsplit (text, "\n");
    lines = lines(! strncmp (lines, '#', 1));
    out = sscanf (strjoin (lines, ' '), '%f');
  end
end
