% FM_OPTIONS  The options table of libfm.
%
% SYNOPSIS
%   fm_options ()
%   opts = fm_options (table)
%
% DESCRIPTION
%   Lists the options of `table`: 'estimator' (default; the options of
%   fm_estimate and of the fmatrix command) or 'synth' (fm_synth, fmsynth).
%   Without an output the table is printed; otherwise opts is a struct
%   array with the fields name, type ('double', 'int', 'bool' or 'choice'),
%   default and values (as text), doc, and methods: the values of option
%   method that read the option, as 'nonlinear|lmeds|ransac' ('' when every
%   method does; fm_estimate refuses it for the others). These names are the ones the C
%   API, the command-line flags and the Octave functions accept.
%
% OPTIONS
%   None.
%
% ERRORS
%   fmatrix:invalidInput (an unknown table).
%
% EXAMPLE
%   opts = fm_options ();
%   {opts.name}
%
% SEE ALSO
%   fm_estimate, fm_synth

function varargout = fm_options (varargin)
  error ('fmatrix:notBuilt', ...
         'fm_options: the MEX file is not built (see octave/README.md)');
end

%!test
%! o = fm_options ();
%! assert ({o.name}(1:2), {'method', 'normalization'});
%! assert (o(1).default, 'ransac');
%! assert (o(1).type, 'choice');
%! s = fm_options ('synth');
%! assert (any (strcmp ({s.name}, 'baseline-x')));

%!error id=fmatrix:invalidInput fm_options ('nope')
