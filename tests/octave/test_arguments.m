% Bad arguments are refused with an error that says what was given: the
% size and class of an array, the length of a long string, the type of an
% option's value, each with its identifier fmatrix:<id>.
function test_arguments (~, ~, ~)
  [x1, x2] = fm_synth ('N', 20, 'Seed', 1);
  long = repmat ('a', 1, 1000);
  cases = {
    % Long option names and values are not "not a string".
    @() fm_estimate (x1, x2, long, 'x'), 'fmatrix:invalidOption', ...
      "unknown option 'aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa...' (1000 characters) (options: method,"
    @() fm_estimate (x1, x2, 'Method', long), 'fmatrix:invalidOption', ...
      "option 'Method' takes a string, one of 7point|8point|8point-fixed|rank2|nonlinear|lmeds|m-estimator|ransac|affine|ransac-affine, not 'aaaa"
    @() fm_synth ('Sigma', repmat ('1', 1, 1000)), 'fmatrix:invalidOption', ...
      "option 'Sigma' takes a real scalar in [0, 1e6], not '1111"
    @() fm_options (repmat ('e', 1, 100)), 'fmatrix:invalidInput', ...
      'table is 100 characters long'
    % Sizes: n-by-2 means two columns, even with no rows.
    @() fm_estimate (zeros (0, 5), zeros (0, 5)), 'fmatrix:invalidInput', ...
      'x1 must be an n-by-2 real matrix of pixel coordinates (double, single or integer), not a 0x5 double'
    @() fm_estimate (x1, zeros (0, 5)), 'fmatrix:invalidInput', 'x2 must be an n-by-2 real matrix of pixel coordinates (double, single or integer), not a 0x5 double'
    @() fm_estimate (zeros (0, 2), zeros (0, 2)), 'fmatrix:tooFewMatches', 'got 0'
    @() fm_estimate (x1(:, [1 2 1]), x2), 'fmatrix:invalidInput', 'not a 20x3 double'
    @() fm_estimate (x1 > 0, x2), 'fmatrix:invalidInput', 'not a 20x2 logical'
    @() fm_estimate ({x1}, x2), 'fmatrix:invalidInput', 'not a 1x1 cell'
    % Points as columns are refused, never transposed.
    @() fm_estimate (x1', x2'), 'fmatrix:invalidInput', ...
      "x1 must be an n-by-2 real matrix of pixel coordinates, one row per match, not a 2x20 double: give x1' for 2-by-n data"
    @() fm_estimate (x1, single (x2')), 'fmatrix:invalidInput', 'not a 2x20 single'
    % An option the method does not read.
    @() fm_estimate (x1, x2, 'Criterion', 'reprojection'), 'fmatrix:invalidOption', ...
      "option 'Criterion' is not read by method ransac, only by nonlinear"
    @() fm_estimate (x1, x2, 'Method', '8point', 'Seed', 3), 'fmatrix:invalidOption', ...
      "option 'Seed' is not read by method 8point, only by lmeds|ransac"
    @() fm_estimate (x1 + 1i, x2), 'fmatrix:invalidInput', 'not a complex 20x2 double'
    @() fm_estimate (x1, x2, zeros (20, 3, 2), zeros (20, 3)), 'fmatrix:invalidInput', ...
      'C1 must be an n-by-3 real matrix (double, single or integer), not a 20x3x2 double'
    @() fm_epipoles (zeros (3, 3, 2)), 'fmatrix:invalidInput', ...
      'F must be a 3-by-3 real matrix, not a 3x3x2 double'
    @() fm_distances (eye (3), x1, x2, struct ()), 'fmatrix:invalidInput', ...
      'kind must be a string, not a 1x1 struct'
    % Types of option values: a logical is a boolean, not a count.
    @() fm_estimate (x1, x2, 'MaxEvaluations', true), 'fmatrix:invalidOption', ...
      "option 'MaxEvaluations' takes an integer in [1, 100000000], not a 1x1 logical (true)"
    @() fm_synth ('N', false), 'fmatrix:invalidOption', ...
      "option 'N' takes an integer in [1, 100000000], not a 1x1 logical (false)"
    @() fm_estimate (x1, x2, 'RankTolerance', true), 'fmatrix:invalidOption', ...
      "option 'RankTolerance' takes a real scalar in [0, 0.1], not a 1x1 logical (true)"
    @() fm_estimate (x1, x2, 'Seed', [1 2]), 'fmatrix:invalidOption', ...
      "option 'Seed' takes an integer in [0, 9007199254740991], not a 1x2 double"
    @() fm_estimate (x1, x2, 'Method', 3), 'fmatrix:invalidOption', ...
      "option 'Method' takes a string, one of 7point|8point|8point-fixed|rank2|nonlinear|lmeds|m-estimator|ransac|affine|ransac-affine, not a 1x1 double (3)"
    @() fm_estimate (x1, x2, 'Method', {'rank2'}), 'fmatrix:invalidOption', 'not a 1x1 cell'
    @() fm_estimate (x1, x2, 'EnforceRank2', [true false]), 'fmatrix:invalidOption', ...
      "option 'EnforceRank2' takes a logical scalar, 0, 1, 'true' or 'false', not a 1x2 logical"
    @() fm_estimate (x1, x2, 'Method', ['ab'; 'cd']), 'fmatrix:invalidOption', 'not a 2x2 char'
    % Names that are not strings.
    @() fm_synth (3, 4), 'fmatrix:invalidOption', ...
      'option names must be strings: name/value pair 1 has a 1x1 double as its name'
    @() fm_estimate (x1, x2, 'Method', 'rank2', ['ab'; 'cd'], 1), 'fmatrix:invalidOption', ...
      'name/value pair 2 has a 2x2 char as its name'
  };
  for k = 1:rows (cases)
    expect_error (cases{k, :});
  end
  % What is valid stays valid: a logical or 0/1 for a boolean, any real
  % numeric class for a number.
  A = fm_estimate (x1, x2, 'Method', '8point', 'EnforceRank2', false);
  B = fm_estimate (x1, x2, 'Method', '8point', 'EnforceRank2', 0);
  assert (A, B);
  A = fm_estimate (x1, x2, 'Seed', int8 (3));
  B = fm_estimate (x1, x2, 'Seed', 3);
  assert (A, B);
  % Points of class single and integer classes are read as doubles: the
  % same F as from the doubles they hold.
  r1 = round (x1); r2 = round (x2);
  F = fm_estimate (r1, r2, 'Method', '8point');
  for cls = {'single', 'int16', 'int32', 'uint16', 'int64'}
    G = fm_estimate (cast (r1, cls{1}), cast (r2, cls{1}), 'Method', '8point');
    assert (isequal (F, G), 'points of class %s give another F', cls{1});
  end
  s1 = single (x1); s2 = single (x2);
  assert (isequal (fm_estimate (s1, s2), fm_estimate (double (s1), double (s2))));
  printf ('test_arguments: %d bad calls refused with what was given\n', rows (cases));
end

function expect_error (f, id, text)
  try
    f ();
  catch err
    assert (err.identifier, id);
    assert (! isempty (strfind (err.message, text)), ...
            'message "%s" lacks "%s"', err.message, text);
    return;
  end
  error ('no error from %s, expected %s: %s', func2str (f), id, text);
end
