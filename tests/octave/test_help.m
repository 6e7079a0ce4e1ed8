% Every function's help has the one format (synopsis, description, options,
% errors, example, see also), those that take an F state the convention,
% and the option lists of fm_estimate and fm_synth name every option of the
% library's tables with its values and default.
function test_help (~, src, ~)
  index = fileread (fullfile (src, 'octave', 'INDEX'));
  names = regexp (index, '^ (fm_\w+)$', 'tokens', 'lineanchors');
  names = cellfun (@(c) c{1}, names, 'uniformoutput', false);
  assert (numel (names) >= 11);
  sections = {'SYNOPSIS', 'DESCRIPTION', 'OPTIONS', 'ERRORS', 'EXAMPLE', 'SEE ALSO'};
  with_F = {'fm_estimate', 'fm_synth', 'fm_epipoles', 'fm_epipolar_lines', ...
            'fm_distances', 'fm_from_projections', 'fm_from_motion', 'fm_plot_epipolar'};
  for k = 1:numel (names)
    text = get_help_text (names{k});
    first = strtrim (strsplit (text, "\n"){1});
    assert (strncmp (first, upper (names{k}), numel (names{k})), ...
            '%s: the first line must name the function', names{k});
    for s = sections
      assert (! isempty (strfind (text, s{1})), '%s: no %s section', names{k}, s{1});
    end
    if (any (strcmp (names{k}, with_F)))
      assert (! isempty (strfind (text, "x2' * F * x1 = 0")), ...
              '%s: the convention is not stated', names{k});
    end
  end
  % The review's convention, with its F the transpose of libfm's.
  text = get_help_text ('fm_estimate');
  assert (! isempty (strfind (text, "m^T F m' = 0")) ...
          && isempty (strfind (text, "m' F m' = 0")), ...
          'fm_estimate: the review''s convention is not m^T F m'' = 0');
  check_table (get_help_text ('fm_estimate'), fm_options ('estimator'));
  check_table (get_help_text ('fm_synth'), fm_options ('synth'));
  printf ('test_help: %d help texts in the one format\n', numel (names));
end

function check_table (text, opts)
  for o = opts(:)'
    line = sprintf ('%s %s (default %s)', o.name, o.values, o.default);
    squeezed = regexprep (text, ' +', ' ');
    assert (! isempty (strfind (squeezed, line)), 'help lacks the line "%s"', line);
  end
end
