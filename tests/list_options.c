/* Prints libfm's options tables, one "TABLE NAME DEFAULT VALUES" line per
 * option, for the documentation consistency test. */
#include <stdio.h>

#include "fmatrix.h"

int main(void)
{
  static const struct {
    fm_option_table table;
    const char *name;
  } tables[] = {{FM_TABLE_ESTIMATOR, "estimator"}, {FM_TABLE_SYNTH, "synth"}};
  size_t t, i;
  for (t = 0; t < sizeof tables / sizeof *tables; t++)
    for (i = 0; i < fm_options_count(tables[t].table); i++)
      printf("%s %s %s %s\n", tables[t].name,
             fm_options_name(tables[t].table, i),
             fm_options_default(tables[t].table, i),
             fm_options_values(tables[t].table, i));
  return 0;
}
