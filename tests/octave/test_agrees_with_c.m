% The Octave functions give the C library's results to the last bit: the
% same F as the fmatrix command for every method and normalisation, the
% same JSON diagnostics, the same synthetic scene as fmsynth.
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
  [~, S, info] = fm_estimate (x1, x2, 'Method', '7point');
  j = run_tool (bin, ['fmatrix --json --method 7point ' file], 'text');
  kappa = json_numbers (j, '"condition_number": ([^,\n]+)');
  assert (isequal (info.condition_number, kappa) ...
          || (isinf (info.condition_number) && isempty (kappa)));
  assert (isequal (info.epipoles.image1, json_numbers (j, '"image1": {"homogeneous": \[([^\]]+)\]')));
  assert (isequal (info.epipoles.image2, json_numbers (j, '"image2": {"homogeneous": \[([^\]]+)\]')));
  for d = {'algebraic', 'symmetric', 'sampson'}
    a = info.residuals.(d{1});
    b = json_numbers (j, ['"' d{1} '": {"mean": ([^,]+), "rms": ([^,]+), "max": ([^,]+), "per_match": \[([^\]]*)\]']);
    assert (isequal ([a.mean; a.rms; a.max; a.per_match], b), d{1});
  end
  % Matrices in the solutions list are separated by "]], [[".
  sols = regexp (j, '"solutions": (\[.*?\]\]\]),', 'tokens', 'once'){1};
  assert (size (S, 3), numel (strfind (sols, ']], [[')) + 1);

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
