/* Helpers shared by the command-line tools. */
#include <errno.h>
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "cli_common.h"

/* Where cli_error writes instead of stderr, when set. */
static char *capture_buf;
static size_t capture_size;

void cli_error_capture(char *buf, size_t size)
{
  capture_buf = size > 0 ? buf : NULL;
  capture_size = size;
  if (capture_buf)
    capture_buf[0] = '\0';
}

void cli_error(const char *prog, const char *fmt, ...)
{
  va_list args;
  if (capture_buf) {
    va_start(args, fmt);
    vsnprintf(capture_buf, capture_size, fmt, args);
    va_end(args);
    return;
  }
  fprintf(stderr, "%s: error: ", prog);
  va_start(args, fmt);
  vfprintf(stderr, fmt, args);
  va_end(args);
  fputc('\n', stderr);
}

/* ---- reading matches ------------------------------------------------------ */

int cli_read_line(FILE *f, char **buf, size_t *cap, size_t *len)
{
  int c;
  *len = 0;
  while ((c = getc(f)) != EOF) {
    if (*len + 1 >= *cap) {
      size_t bigger = *cap ? 2 * *cap : 256;
      char *b;
      if (bigger > CLI_MAX_LINE + 1)
        bigger = CLI_MAX_LINE + 1;
      if (*len + 1 >= bigger)
        return CLI_LINE_TOO_LONG;
      if (!(b = realloc(*buf, bigger)))
        return CLI_LINE_NO_MEMORY;
      *buf = b;
      *cap = bigger;
    }
    (*buf)[(*len)++] = (char)c;
    (*buf)[*len] = '\0';
    if (c == '\n')
      return CLI_LINE_READ;
  }
  if (ferror(f))
    return CLI_LINE_READ_ERROR;
  return *len > 0 ? CLI_LINE_READ : CLI_LINE_END;
}

/* Checks that a line is text: no NUL or other control byte (tab, carriage
 * return and newline are white space), and only ASCII outside comments,
 * where the numbers are; a comment may hold any other byte (UTF-8, Latin-1:
 * it is not read). Returns 0 with the reason in why otherwise. */
static int is_text_line(const char *line, size_t len, char *why, size_t size)
{
  size_t i;
  int in_comment = 0;
  for (i = 0; i < len; i++) {
    unsigned char c = (unsigned char)line[i];
    if (c == '#')
      in_comment = 1;
    if (c == '\0') {
      snprintf(why, size, "NUL byte at column %zu: not a text file", i + 1);
      return 0;
    }
    if ((c < 0x20 && !strchr("\t\r\n", c)) || c == 0x7f) {
      snprintf(why, size, "control character 0x%02X at column %zu", c, i + 1);
      return 0;
    }
    if (c >= 0x80 && !in_comment) {
      snprintf(why, size, "non-ASCII byte 0x%02X at column %zu (outside a "
               "comment only numbers may appear)", c, i + 1);
      return 0;
    }
  }
  return 1;
}

/* Appends a row of `columns` values to a growing array. */
static int append_row(double **values, size_t *n, size_t *cap, int columns,
                      const double *row)
{
  if (*n == *cap) {
    size_t bigger = *cap ? 2 * *cap : 64;
    double *a = realloc(*values, bigger * (size_t)columns * sizeof *a);
    if (!a)
      return 0;
    *values = a;
    *cap = bigger;
  }
  memcpy(*values + *n * (size_t)columns, row, (size_t)columns * sizeof *row);
  (*n)++;
  return 1;
}

/* What a line holds, for the messages, and the check of a row. */
typedef struct line_format {
  int columns;
  const char *what;
  cli_row_check check;
} line_format;

/* Reads one number at *p into *v. The numbers' text is written in the "C"
 * locale's syntax, which is the tools' locale: they never call setlocale
 * (C99 7.11.1.1). A number beyond the range of normal doubles is refused,
 * not rounded to 0, a subnormal or infinity. Returns 0 with why set. */
static int parse_number(char **p, double *v, char *why, size_t size)
{
  char *start = *p + strspn(*p, " \t\r\n"), *end;
  errno = 0;
  *v = strtod(start, &end);
  if (end == start)
    return 0;
  *p = end;
  if (*end != '\0' && !strchr(" \t\r\n", *end)) {
    snprintf(why, size, "malformed number");
    return 0;
  }
  if (errno == ERANGE || (*v != 0 && fabs(*v) < DBL_MIN)) {
    int len = (int)(end - start) < 40 ? (int)(end - start) : 40;
    snprintf(why, size, "number '%.*s' is out of range: its magnitude is "
             "%s", len, start, fabs(*v) < 1 ? "below 2.2e-308, the smallest "
             "normal double" : "above 1.8e308, the largest double");
    return 0;
  }
  if (!isfinite(*v)) {
    snprintf(why, size, "coordinate is NaN or infinite");
    return 0;
  }
  return 1;
}

/* Parses the numbers of a line and an optional "# comment". Returns 1 for a
 * row, 0 for a blank or comment line, -1 with why set for a malformed
 * one. */
static int parse_line(char *line, const line_format *format, double *v,
                      char *why, size_t size)
{
  char *p = line;
  int k;
  char *hash = strchr(line, '#');
  if (hash)
    *hash = '\0';
  p += strspn(p, " \t\r\n");
  if (*p == '\0')
    return 0;
  for (k = 0; k < format->columns; k++) {
    char *before = p;
    why[0] = '\0';
    if (!parse_number(&p, &v[k], why, size)) {
      if (p == before)
        snprintf(why, size, "expected %d numbers '%s'%s", format->columns,
                 format->what, k == 0 ? "" : ", found fewer");
      return -1;
    }
  }
  p += strspn(p, " \t\r\n");
  if (*p != '\0') {
    snprintf(why, size, "more than %d values on the line", format->columns);
    return -1;
  }
  if (format->check && !format->check(v, why, size))
    return -1;
  return 1;
}

/* Reads every row of an open file; on failure prints the error and
 * returns 0. */
static int read_rows(const char *prog, FILE *f, const char *name,
                     const line_format *format, size_t *n, double **values)
{
  char *line = NULL, why[160];
  size_t cap = 0, rows_cap = 0, lineno = 0, len;
  int ok = 1, got;
  while (ok && (got = cli_read_line(f, &line, &cap, &len)) != CLI_LINE_END) {
    double v[8];
    lineno++;
    ok = 0;
    if (got == CLI_LINE_READ_ERROR)
      cli_error(prog, "%s: cannot read: %s", name, strerror(errno));
    else if (got == CLI_LINE_NO_MEMORY)
      cli_error(prog, "%s:%zu: out of memory", name, lineno);
    else if (!is_text_line(line, len, why, sizeof why))
      cli_error(prog, "%s:%zu: %s", name, lineno, why);
    else if (got == CLI_LINE_TOO_LONG)
      cli_error(prog, "%s:%zu: line longer than %d bytes", name, lineno,
                CLI_MAX_LINE);
    else if ((got = parse_line(line, format, v, why, sizeof why)) < 0)
      cli_error(prog, "%s:%zu: %s", name, lineno, why);
    else if (got > 0 && !append_row(values, n, &rows_cap, format->columns, v))
      cli_error(prog, "%s:%zu: out of memory", name, lineno);
    else
      ok = 1;
  }
  free(line);
  return ok;
}

int cli_read_numbers(const char *prog, const char *path, int columns,
                     const char *what, cli_row_check check, size_t *n,
                     double **values)
{
  int from_stdin = !path || strcmp(path, "-") == 0;
  const char *name = from_stdin ? "<stdin>" : path;
  FILE *f = from_stdin ? stdin : fopen(path, "r");
  line_format format;
  int ok;
  format.columns = columns;
  format.what = what;
  format.check = check;
  *n = 0;
  *values = NULL;
  if (!f) {
    cli_error(prog, "%s: cannot open: %s", name, strerror(errno));
    return 0;
  }
  ok = read_rows(prog, f, name, &format, n, values);
  if (!from_stdin)
    fclose(f);
  if (!ok) {
    free(*values);
    *values = NULL;
    *n = 0;
  }
  return ok;
}

/* The rows 'x1 y1 x2 y2' split into the two images' arrays: x2 copied
 * out, x1 moved to the front of the rows (a forward move, each value to
 * an index no larger than its own), which then shrink to it, so that the
 * rows are never held twice. */
static int split_rows(double *rows, size_t n, double **x1, double **x2)
{
  size_t i;
  double *shrunk;
  *x2 = malloc((n ? 2 * n : 1) * sizeof **x2);
  if (!*x2)
    return 0;
  for (i = 0; i < n; i++) {
    (*x2)[2 * i] = rows[4 * i + 2];
    (*x2)[2 * i + 1] = rows[4 * i + 3];
    rows[2 * i] = rows[4 * i];
    rows[2 * i + 1] = rows[4 * i + 1];
  }
  shrunk = realloc(rows, (n ? 2 * n : 1) * sizeof *rows);
  *x1 = shrunk ? shrunk : rows;
  return 1;
}

int cli_read_matches(const char *prog, const char *path, cli_matches *out)
{
  double *rows;
  out->n = 0;
  out->x1 = out->x2 = NULL;
  if (!cli_read_numbers(prog, path, 4, "x1 y1 x2 y2", NULL, &out->n, &rows))
    return 0;
  if (!split_rows(rows, out->n, &out->x1, &out->x2)) {
    free(rows);
    out->n = 0;
    cli_error(prog, "out of memory");
    return 0;
  }
  return 1;
}

void cli_matches_free(cli_matches *m)
{
  free(m->x1);
  free(m->x2);
  m->x1 = m->x2 = NULL;
  m->n = 0;
}

/* ---- options from the table -------------------------------------------- */

int cli_table_option_index(fm_option_table table, const char *arg)
{
  const char *eq;
  char name[64];
  size_t len;
  if (strncmp(arg, "--", 2) != 0)
    return -1;
  arg += 2;
  eq = strchr(arg, '=');
  len = eq ? (size_t)(eq - arg) : strlen(arg);
  if (len >= sizeof name)
    return -1;
  memcpy(name, arg, len);
  name[len] = '\0';
  return fm_options_find(table, name);
}

int cli_parse_table_option(const char *prog, fm_option_table table,
                           void *object, cli_setter set,
                           cli_messenger message, int argc, char **argv,
                           int *i)
{
  const char *arg = argv[*i], *eq, *value;
  int k = cli_table_option_index(table, arg);
  const char *name;
  if (k < 0)
    return 0;
  name = fm_options_name(table, (size_t)k);
  eq = strchr(arg, '=');
  if (eq) {
    value = eq + 1;
  } else if (*i + 1 < argc) {
    value = argv[++*i];
  } else {
    cli_error(prog, "option --%s needs a value", name);
    return -1;
  }
  if (set(object, name, value) != FM_OK) {
    cli_error(prog, "%s", message(object));
    return -1;
  }
  (*i)++;
  return 1;
}

int cli_value_option(const char *prog, const char *name, const char *what,
                     int argc, char **argv, int *i, const char **value)
{
  const char *arg = argv[*i];
  size_t len = strlen(name);
  if (strncmp(arg, "--", 2) != 0 || strncmp(arg + 2, name, len) != 0 ||
      (arg[2 + len] != '\0' && arg[2 + len] != '='))
    return 0;
  if (*value) {
    cli_error(prog, "option --%s given twice", name);
    return -1;
  }
  if (arg[2 + len] == '=')
    *value = arg + 3 + len;
  else
    *value = *i + 1 < argc ? argv[++*i] : "";
  if (**value == '\0') {
    cli_error(prog, "option --%s needs %s", name, what);
    return -1;
  }
  (*i)++;
  return 1;
}

int cli_flag_option(const char *prog, const char *name, const char *arg)
{
  size_t len = strlen(name);
  if (strncmp(arg, "--", 2) != 0 || strncmp(arg + 2, name, len) != 0)
    return 0;
  if (arg[2 + len] == '\0')
    return 1;
  if (arg[2 + len] != '=')
    return 0;
  cli_error(prog, "option --%s takes no value ('%s')", name, arg);
  return -1;
}

int cli_standard_flag(const char *prog, const char *arg,
                      void (*usage)(FILE *out))
{
  int help = cli_flag_option(prog, "help", arg);
  int version = cli_flag_option(prog, "version", arg);
  if (help < 0 || version < 0)
    return CLI_EXIT_USAGE;
  if (help > 0 || strcmp(arg, "-h") == 0) {
    usage(stdout);
    return CLI_EXIT_OK;
  }
  if (version > 0) {
    printf("%s (libfm) %s\n", prog, fm_version_string());
    return CLI_EXIT_OK;
  }
  return -1;
}

/* Writes text word-wrapped to lines of at most `width` columns, each
 * indented by `indent` spaces. */
static void print_wrapped(FILE *out, const char *text, int indent, int width)
{
  int column = 0;
  while (*text) {
    size_t word = strcspn(text, " ");
    if (column > indent && column + 1 + (int)word > width) {
      fputc('\n', out);
      column = 0;
    }
    if (column == 0)
      column = fprintf(out, "%*s", indent, "");
    else
      column += fprintf(out, " ");
    column += fprintf(out, "%.*s", (int)word, text);
    text += word;
    text += strspn(text, " ");
  }
  fputc('\n', out);
}

/* The "a|b|c" list of the methods that read an option, as "a, b and c". */
static void methods_text(const char *list, char *buf, size_t size)
{
  size_t used = 0;
  buf[0] = '\0';
  while (*list && used < size) {
    size_t n = strcspn(list, "|");
    const char *rest = list + n;
    const char *sep = *rest == '\0'            ? ""
                      : strchr(rest + 1, '|') ? ", "
                                              : " and ";
    int w = snprintf(buf + used, size - used, "%.*s%s", (int)n, list, sep);
    if (w < 0)
      break;
    used += (size_t)w;
    list += n + (list[n] == '|');
  }
}

int cli_check_options_read(const char *prog, const fm_estimator *e,
                           const unsigned char *given)
{
  size_t i, count = fm_options_count(FM_TABLE_ESTIMATOR);
  char method[64];
  fm_estimator_get_string(e, "method", method, sizeof method);
  for (i = 0; i < count; i++) {
    const char *name = fm_options_name(FM_TABLE_ESTIMATOR, i);
    char readers[256];
    if (!given[i] || fm_estimator_reads(e, name) != 0)
      continue;
    if (!fm_options_methods(FM_TABLE_ESTIMATOR, i)[0]) {
      /* Every method reads it, given the right other settings. */
      cli_error(prog, "option --%s is not read with these settings (see its "
                "help: fmatrix --help)", name);
      return 0;
    }
    methods_text(fm_options_methods(FM_TABLE_ESTIMATOR, i), readers,
                 sizeof readers);
    cli_error(prog, "option --%s is not read by method %s, only by %s "
              "(choose one with --method)", name, method, readers);
    return 0;
  }
  return 1;
}

void cli_print_table_help(FILE *out, fm_option_table table)
{
  size_t i, count = fm_options_count(table);
  for (i = 0; i < count; i++) {
    char line[1024], methods[256] = "";
    if (fm_options_methods(table, i)[0])
      methods_text(fm_options_methods(table, i), methods, sizeof methods);
    fprintf(out, "  --%s %s\n", fm_options_name(table, i),
            fm_options_type(table, i) == FM_OPTION_CHOICE ? "NAME" : "VALUE");
    snprintf(line, sizeof line, "%s (default %s; %s)%s%s%s",
             fm_options_doc(table, i), fm_options_default(table, i),
             fm_options_values(table, i),
             methods[0] ? " Read by methods: " : "", methods,
             methods[0] ? "." : "");
    print_wrapped(out, line, 6, 78);
  }
}

/* ---- writing numbers ----------------------------------------------------- */

/* printf writes a '.' as the decimal point here: the tools never call
 * setlocale, so they run in the "C" locale (C99 7.11.1.1). */

void cli_json_number(FILE *out, double v)
{
  char text[32];
  int digits;
  if (!isfinite(v)) {
    fputs("null", out);
    return;
  }
  /* The fewest digits that read back as v: 0.99, not 0.98999999999999999. */
  for (digits = 15; digits < 17; digits++) {
    snprintf(text, sizeof text, "%.*g", digits, v);
    if (strtod(text, NULL) == v)
      break;
  }
  if (digits == 17)
    snprintf(text, sizeof text, "%.17g", v);
  fputs(text, out);
}

void cli_json_array(FILE *out, size_t n, const double *v)
{
  size_t i;
  fputc('[', out);
  for (i = 0; i < n; i++) {
    if (i)
      fputs(", ", out);
    cli_json_number(out, v[i]);
  }
  fputc(']', out);
}

void cli_json_matrix3(FILE *out, const double M[9])
{
  fputc('[', out);
  cli_json_array(out, 3, M);
  fputs(", ", out);
  cli_json_array(out, 3, M + 3);
  fputs(", ", out);
  cli_json_array(out, 3, M + 6);
  fputc(']', out);
}

/* The length of the well-formed UTF-8 sequence at p (RFC 3629: no
 * overlong forms, surrogates or code points beyond U+10FFFF), 0 if none. */
static int utf8_length(const unsigned char *p)
{
  int len, k;
  unsigned long code;
  if (p[0] < 0x80)
    return 1;
  if (p[0] >= 0xc2 && p[0] <= 0xdf)
    len = 2, code = p[0] & 0x1f;
  else if (p[0] >= 0xe0 && p[0] <= 0xef)
    len = 3, code = p[0] & 0x0f;
  else if (p[0] >= 0xf0 && p[0] <= 0xf4)
    len = 4, code = p[0] & 0x07;
  else
    return 0;
  for (k = 1; k < len; k++) {
    if ((p[k] & 0xc0) != 0x80)
      return 0;
    code = (code << 6) | (p[k] & 0x3f);
  }
  if ((len == 3 && (code < 0x800 || (code >= 0xd800 && code <= 0xdfff))) ||
      (len == 4 && (code < 0x10000 || code > 0x10ffff)))
    return 0;
  return len;
}

void cli_json_string(FILE *out, const char *text)
{
  const unsigned char *p = (const unsigned char *)text;
  fputc('"', out);
  while (*p) {
    int len = utf8_length(p);
    if (*p == '"' || *p == '\\')
      fprintf(out, "\\%c", *p);
    else if (*p < 0x20)
      fprintf(out, "\\u%04x", *p);
    else if (len == 0) /* not UTF-8 (a file name, say): U+FFFD */
      fputs("\\ufffd", out);
    else
      fwrite(p, 1, (size_t)len, out);
    p += len > 0 ? len : 1;
  }
  fputc('"', out);
}

void cli_print_matrix3(FILE *out, const double M[9])
{
  int i;
  for (i = 0; i < 3; i++)
    fprintf(out, "% .16e % .16e % .16e\n", M[3 * i], M[3 * i + 1],
            M[3 * i + 2]);
}

/* ---- opening and closing outputs ----------------------------------------- */

FILE *cli_open_output(const char *prog, const char *path)
{
  FILE *f = fopen(path, "w");
  if (!f)
    cli_error(prog, "%s: cannot write: %s", path, strerror(errno));
  return f;
}

int cli_close_output(const char *prog, FILE *f, const char *name)
{
  /* A write that failed before (a full buffer flushed on the way) left its
   * reason in errno, unless a later call replaced it: isatty's ENOTTY is
   * the one such call the tools make. */
  int earlier = errno, failed_before = ferror(f) != 0;
  errno = 0;
  if (fclose(f) != 0) {
    cli_error(prog, "%s: cannot write: %s", name,
              errno ? strerror(errno) : "close failed");
    return 0;
  }
  if (failed_before) {
    cli_error(prog, "%s: cannot write: %s", name,
              earlier && earlier != ENOTTY ? strerror(earlier)
                                           : "write error");
    return 0;
  }
  return 1;
}

int cli_read_F(const char *prog, const char *path, double F[9])
{
  double *rows;
  size_t n;
  if (!cli_read_numbers(prog, path, 3, "three entries of a row of F", NULL,
                        &n, &rows))
    return 0;
  if (n != 3) {
    cli_error(prog, "%s: %zu rows, but F has 3",
              strcmp(path, "-") == 0 ? "<stdin>" : path, n);
    free(rows);
    return 0;
  }
  memcpy(F, rows, 9 * sizeof *F);
  free(rows);
  return 1;
}
