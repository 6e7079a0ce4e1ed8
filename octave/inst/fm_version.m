% FM_VERSION  Version of the libfm library.
%
% SYNOPSIS
%   v = fm_version ()
%   [v, number] = fm_version ()
%
% DESCRIPTION
%   v is the version of the libfm library the MEX files run with, as text
%   ('1.0.0'); number is MAJOR * 10000 + MINOR * 100 + PATCH.
%
% OPTIONS
%   None.
%
% ERRORS
%   fmatrix:usage.
%
% EXAMPLE
%   printf ('libfm %s\n', fm_version ());
%
% SEE ALSO
%   fm_options

function varargout = fm_version (varargin)
  error ('fmatrix:notBuilt', ...
         'fm_version: the MEX file is not built (see octave/README.md)');
end

%!test
%! [v, n] = fm_version ();
%! p = sscanf (v, '%d.%d.%d');
%! assert (n, p(1) * 10000 + p(2) * 100 + p(3));

%!error id=fmatrix:usage fm_version (1)
