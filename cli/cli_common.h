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
  CLI_EXIT_INPUT = 3,   /* unreadable or malformed input */
  CLI_EXIT_OUTPUT = 4   /* an output could not be written */
};

/* The longest input line, in bytes (newline included), documented in the
 * man pages. */
#define CLI_MAX_LINE 65536

/* Prints "PROG: error: " and the formatted message to stderr. */
void cli_error(const char *prog, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* Makes cli_error write its message (without "PROG: error: ") into buf
 * instead of standard error, until called with size 0. For one thread
 * only: the one that reads the files. */
void cli_error_capture(char *buf, size_t size);

/* Matches read from a file: n of them, x1 and x2 as n x 2 arrays. */
typedef struct cli_matches {
  size_t n;
  double *x1, *x2;
} cli_matches;

/* Checks a row of numbers that a file's syntax allows but its meaning may
 * not; returns 0 with the reason in why (without the file and line). */
typedef int (*cli_row_check)(const double *row, char *why, size_t size);

/* Reads lines of `columns` numbers from path (see cli_read_matches for the
 * syntax) into a new array of n x columns values. `what` names a line's
 * contents in errors ("x1 y1 x2 y2"); check, when not NULL, is applied to
 * every row. */
int cli_read_numbers(const char *prog, const char *path, int columns,
                     const char *what, cli_row_check check, size_t *n,
                     double **values);
/* Reads F, three lines of three numbers, from path ("-" for stdin). */
int cli_read_F(const char *prog, const char *path, double F[9]);

/* Reads "x1 y1 x2 y2" lines from path ("-" or NULL for stdin; '#' starts a
 * comment, blank lines are skipped). A line is text of at most CLI_MAX_LINE
 * bytes: NUL and other control bytes (but tab and carriage return) are
 * refused everywhere, bytes above 0x7F outside comments. On failure prints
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

/* The index in table of the option that arg ("--NAME" or "--NAME=VALUE")
 * names, or -1. */
int cli_table_option_index(fm_option_table table, const char *arg);

/* An option given for a method that ignores it would change nothing: most
 * likely the method is not the one meant. Returns 1 when every estimator
 * option marked in given (one flag per option of the table) is read by e's
 * method; else prints an error naming the methods that read it and returns
 * 0. */
int cli_check_options_read(const char *prog, const fm_estimator *e,
                           const unsigned char *given);

/* If argv[*i] is "--NAME VALUE" or "--NAME=VALUE", stores VALUE in *value,
 * advances *i past it and returns 1. Returns 0 when argv[*i] is another
 * argument, and -1 (after printing an error) for a missing or empty value,
 * or when *value was not NULL: a file option given twice would silently
 * drop one of its files. */
int cli_value_option(const char *prog, const char *name, const char *what,
                     int argc, char **argv, int *i, const char **value);

/* What cli_read_line found. */
enum { CLI_LINE_END, CLI_LINE_READ, CLI_LINE_TOO_LONG, CLI_LINE_NO_MEMORY,
       CLI_LINE_READ_ERROR };

/* Reads one line, newline included, of at most CLI_MAX_LINE bytes into *buf
 * (grown as needed, always terminated) and its length into *len: NUL bytes
 * are kept, so that the caller can reject them (fgets would hide them). A
 * longer line is cut at the bound (CLI_LINE_TOO_LONG), so that an endless
 * stream without newlines (/dev/zero) ends. */
int cli_read_line(FILE *f, char **buf, size_t *cap, size_t *len);

/* 1 when the paths a and b (either may be NULL) name the same file: equal
 * strings, or one existing file reached both ways (cli_paths.c). */
int cli_same_file(const char *a, const char *b);

/* Returns 1 when arg is the flag "--NAME", 0 when it is another argument,
 * and -1 (after printing an error) for "--NAME=VALUE": a flag takes no
 * value. */
int cli_flag_option(const char *prog, const char *name, const char *arg);

/* The flags every tool has: for "--help" or "-h" prints usage to stdout,
 * for "--version" the version, and returns CLI_EXIT_OK; returns -1 for any
 * other argument. */
int cli_standard_flag(const char *prog, const char *arg,
                      void (*usage)(FILE *out));

/* Writes the options of table as help text. */
void cli_print_table_help(FILE *out, fm_option_table table);

/* A number in JSON: finite values with the fewest significant digits (15
 * to 17) that read back exactly, others null. */
void cli_json_number(FILE *out, double v);
/* A JSON array of n numbers. */
void cli_json_array(FILE *out, size_t n, const double *v);
/* A 3x3 row-major matrix as three JSON rows. */
void cli_json_matrix3(FILE *out, const double M[9]);
/* A 3x3 matrix as three lines of text, each value exact to the last bit. */
void cli_print_matrix3(FILE *out, const double M[9]);

/* A JSON string: the text in quotes, with quotes, backslashes and control
 * characters escaped, and each byte that is not part of well-formed UTF-8
 * (a file name in another encoding, say) as U+FFFD. */
void cli_json_string(FILE *out, const char *text);

/* Opens the file path for writing; on failure prints "PROG: error: PATH:
 * cannot write: reason" and returns NULL. */
FILE *cli_open_output(const char *prog, const char *path);

/* Closes an output stream (stdout too, once nothing more is written to
 * it) and tells whether everything written to it reached its file: on a
 * failed write, flush or close prints "PROG: error: NAME: cannot write:
 * reason" and returns 0. */
int cli_close_output(const char *prog, FILE *f, const char *name);

/* fmatrix: the --verbose lines of the epipoles' 95 % ellipses (none
 * without uncertainty). */
void cli_print_uncertainty(FILE *out, const fm_result *r);
/* With uncertainty statistical and err a terminal, a progress line of the
 * runs on err. */
void cli_uncertainty_progress(fm_estimator *e, FILE *err);

#endif /* FM_CLI_COMMON_H */
