/* libfm — fm_options.h: listing the options tables.
 *
 * Every tunable of libfm lives in one table, with its name, type, default,
 * allowed values and a one-line description. The C setters
 * (fm_estimator_set_*, fm_synth_set_*), the command-line flags (--NAME) and
 * the Octave name/value pairs all use the same names. These functions let a
 * program list a table, for instance to generate help text.
 */
#ifndef FM_OPTIONS_H
#define FM_OPTIONS_H

#include <stddef.h>
#include "fm_base.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The tables. */
typedef enum fm_option_table {
  FM_TABLE_ESTIMATOR = 0, /* options of fm_estimator (fm_estimator.h) */
  FM_TABLE_SYNTH = 1      /* options of fm_synth (fm_synth.h) */
} fm_option_table;

/* The type of an option's value. */
typedef enum fm_option_type {
  FM_OPTION_DOUBLE = 0, /* a real number in a closed range */
  FM_OPTION_INT = 1,    /* an integer in a closed range */
  FM_OPTION_BOOL = 2,   /* true or false (as integers: 1 or 0) */
  FM_OPTION_CHOICE = 3  /* one of a list of names */
} fm_option_type;

/* Number of options in a table (0 for an unknown table). */
FM_API size_t fm_options_count(fm_option_table table);

/* Index of the option called name in table, or -1 when there is none.
 * Names are matched exactly (lower case, words joined by '-'). */
FM_API int fm_options_find(fm_option_table table, const char *name);

/* Properties of option number index (0 <= index < fm_options_count). Strings
 * are static and never NULL for a valid index; an invalid index gives NULL
 * (or -1 for the type). */
FM_API const char *fm_options_name(fm_option_table table, size_t index);
FM_API fm_option_type fm_options_type(fm_option_table table, size_t index);
FM_API const char *fm_options_doc(fm_option_table table, size_t index);
/* The default value as text, e.g. "isotropic", "0.5", "true". */
FM_API const char *fm_options_default(fm_option_table table, size_t index);
/* The allowed values as text: "none|isotropic|affine" for a choice,
 * "[0, 1]" for a range, "true|false" for a boolean. */
FM_API const char *fm_options_values(fm_option_table table, size_t index);

/* The values of option "method" that read option number index, as
 * "nonlinear|lmeds|ransac"; "" when every method reads it (and for the
 * options of FM_TABLE_SYNTH). NULL for an invalid index. */
FM_API const char *fm_options_methods(fm_option_table table, size_t index);

/* Whether the estimation method called method (a value of option
 * "method") reads the estimator option called name: 1 when it does, 0 when
 * it ignores it, -1 for an unknown option or method. The front ends refuse
 * an option given explicitly for a method that does not read it. */
FM_API int fm_options_read_by(const char *name, const char *method);

#ifdef __cplusplus
}
#endif

#endif /* FM_OPTIONS_H */
