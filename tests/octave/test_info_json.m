% info of fm_estimate holds the fields of `fmatrix --json`, the same names
% in the same order, with the same values (JSON's null is [] or a
% non-finite number, its numbers read back to 1 ulp), for every kind of
% method; only the timing's value differs.
function test_info_json (bin, src, ~)
  file = fullfile (src, 'examples', 'scene.matches');
  M = load (file);
  robust = fullfile (tempdir (), sprintf ('fm_info_%d.txt', getpid ()));
  [~, ~] = system (sprintf ('%s --n 80 --sigma 0.5 --outliers 0.3 --seed 5 > %s', ...
                            fullfile (bin, 'fmsynth'), robust));
  R = load (robust);
  unwind_protect
    runs = {M, file, {'Method', '7point'}, '--method 7point'
            M, file, {'Method', 'nonlinear'}, '--method nonlinear'
            R, robust, {}, ''
            R, robust, {'Method', 'm-estimator'}, '--method m-estimator'};
    for k = 1:rows (runs)
      [X, path, args, flags] = runs{k, :};
      [~, ~, info] = fm_estimate (X(:,1:2), X(:,3:4), args{:});
      [status, text] = system (sprintf ('%s --json %s %s', fullfile (bin, 'fmatrix'), flags, path));
      assert (status == 0, 'fmatrix --json %s failed', flags);
      json = jsondecode (text);
      info.timing.estimate_seconds = json.timing.estimate_seconds;
      same (info, json, ['info (' flags ')']);
    end
  unwind_protect_cleanup
    delete (robust);
  end_unwind_protect
  printf ('test_info_json: info and fmatrix --json hold the same fields\n');
end

% a (info) and b (jsondecode of the JSON) agree, with where for messages.
function same (a, b, where)
  if (isstruct (b))
    assert (isstruct (a), '%s: a struct in the JSON', where);
    fa = fieldnames (a); fb = fieldnames (b);
    assert (isequal (fa, fb), '%s: fields %s in info, %s in the JSON', where, ...
            strjoin (fa', ','), strjoin (fb', ','));
    for k = 1:numel (fa)
      same (a.(fa{k}), b.(fb{k}), [where '.' fa{k}]);
    end
  elseif (ischar (b))
    assert (ischar (a) && strcmp (a, b), '%s: "%s" in info, "%s" in the JSON', where, a, b);
  elseif (isempty (b))
    % null: [] for no value, or a number that is not finite
    assert (isempty (a) || all (! isfinite (a(:))), '%s: null in the JSON', where);
  else
    if (ndims (b) == 3)           % k x 3 x 3 from the JSON's list of matrices
      b = permute (b, [2 3 1]);
    elseif (isvector (b) && columns (b) > 1)
      b = b(:);
    end
    assert (isequal (size (a), size (b)), '%s: size %s in info, %s in the JSON', ...
            where, mat2str (size (a)), mat2str (size (b)));
    a = double (a); b = double (b);
    assert (all (abs (a(:) - b(:)) <= 2 * eps (abs (b(:)))), '%s: values differ', where);
  end
end
