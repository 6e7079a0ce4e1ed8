/* Helpers shared by the command-line tools: reading matches, turning the
 * library's options table into flags and help text, writing numbers. They
 * use only the public API of libfm. */
#ifndef FM_CLI_COMMON_H
#define FM_CLI_COMMON_H

#include <stddef.h>
#include <stdio.h>

#include "fmatrix.h"

/* Exit codes, shared by every tool and documented in the man pages. */
enum {
  CLI_EXIT_OK = 0,
  CLI_EXIT_FAILURE = 1, /* the computation failed (degenerate data, ...) */
  CLI_EXIT_USAGE = 2,   /* bad command line */
  CLI_EXIT_INPUT = 3    /* unreadable or malformed input */
};

/* Prints "PROG: error: " and the formatted message to stderr. */
void cli_error(const char *prog, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Matches read from a file: n of them, x1 and x2 as n x 2 arrays. */
typedef struct cli_matches {
  size_t n;
  double *x1, *x2;
} cli_matches;

/* Reads lines of `columns` numbers from path (see cli_read_matches for the
 * syntax) into a new array of n x columns values. `what` names a line's
 * contents in errors ("x1 y1 x2 y2"). */
int cli_read_numbers(const char *prog, const char *path, int columns,
                     const char *what, size_t *n, double **values);

/* Reads "x1 y1 x2 y2" lines from path ("-" or NULL for stdin; '#' starts a
 * comment, blank lines are skipped). On failure prints
 * "PROG: error: FILE:LINE: what" and returns 0. */
int cli_read_matches(const char *prog, const char *path, cli_matches *out);
void cli_matches_free(cli_matches *m);

/* Sets an option of a libfm object by name from text (the object's
 * set_string function). */
typedef fm_status (*cli_setter)(void *object, const char *name,
                                const char *value);
typedef const char *(*cli_messenger)(const void *object);

/* If argv[*i] is "--NAME VALUE" or "--NAME=VALUE" for an option of table,
 * sets it and advances *i past it; returns 1. Returns 0 when argv[*i] names
 * no option of the table, and -1 (after printing an error) for a missing or
 * invalid value. */
int cli_parse_table_option(const char *prog, fm_option_table table,
                           void *object, cli_setter set,
                           cli_messenger message, int argc, char **argv,
                           int *i);

/* The flags every tool has: for "--help" or "-h" prints usage to stdout,
 * for "--version" the version, and returns CLI_EXIT_OK; returns -1 for any
 * other argument. */
int cli_standard_flag(const char *prog, const char *arg,
                      void (*usage)(FILE *out));

/* Writes the options of table as help text. */
void cli_print_table_help(FILE *out, fm_option_table table);

/* A number in JSON: finite values with 17 significant digits, others null. */
void cli_json_number(FILE *out, double v);
/* A JSON array of n numbers. */
void cli_json_array(FILE *out, size_t n, const double *v);
/* A 3x3 row-major matrix as three JSON rows. */
void cli_json_matrix3(FILE *out, const double M[9]);
/* A 3x3 matrix as three lines of text, each value exact to the last bit. */
void cli_print_matrix3(FILE *out, const double M[9]);

#endif /* FM_CLI_COMMON_H */
