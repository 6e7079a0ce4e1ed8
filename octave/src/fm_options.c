/* opts = fm_options (table): the options table as a struct array, or
 * printed when no output is requested. table: 'estimator' (default) or
 * 'synth'. */
#include <string.h>

#include "fm_mex.h"

static const char *const fn = "fm_options";

static const char *type_name(fm_option_type t)
{
  switch (t) {
  case FM_OPTION_DOUBLE: return "double";
  case FM_OPTION_INT: return "int";
  case FM_OPTION_BOOL: return "bool";
  case FM_OPTION_CHOICE: return "choice";
  }
  return "?";
}

void mexFunction(int nlhs, mxArray *plhs[], int nrhs, const mxArray *prhs[])
{
  static const char *fields[] = {"name", "type", "default", "values", "doc",
                                 "methods"};
  char which[32] = "estimator";
  fm_option_table table;
  size_t i, count;
  fmx_check_nargs(fn, nrhs, 0, 1, nlhs, 1, "opts = fm_options (table)");
  if (nrhs > 0)
    fmx_string(prhs[0], "table", which, sizeof which);
  if (strcmp(which, "estimator") == 0)
    table = FM_TABLE_ESTIMATOR;
  else if (strcmp(which, "synth") == 0)
    table = FM_TABLE_SYNTH;
  else
    fmx_fail("invalidInput", "table must be 'estimator' or 'synth', not "
             "'%s'", which);
  count = fm_options_count(table);
  if (nlhs == 0) {
    for (i = 0; i < count; i++)
      mexPrintf("%-16s %-7s default %-10s %s\n    %s\n",
                fm_options_name(table, i), type_name(fm_options_type(table, i)),
                fm_options_default(table, i), fm_options_values(table, i),
                fm_options_doc(table, i));
    return;
  }
  plhs[0] = mxCreateStructMatrix(count, 1, 6, fields);
  for (i = 0; i < count; i++) {
    mxSetField(plhs[0], i, "name", mxCreateString(fm_options_name(table, i)));
    mxSetField(plhs[0], i, "type",
               mxCreateString(type_name(fm_options_type(table, i))));
    mxSetField(plhs[0], i, "default",
               mxCreateString(fm_options_default(table, i)));
    mxSetField(plhs[0], i, "values",
               mxCreateString(fm_options_values(table, i)));
    mxSetField(plhs[0], i, "doc", mxCreateString(fm_options_doc(table, i)));
    /* The methods that read the option, '' when all do. */
    mxSetField(plhs[0], i, "methods",
               mxCreateString(fm_options_methods(table, i)));
  }
}
