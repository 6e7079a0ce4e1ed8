/* Helpers shared by the command-line tools. */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "cli_common.h"

void cli_error(const char *prog, const char *fmt, ...)
{
  va_list args;
  fprintf(stderr, "%s: error: ", prog);
  va_start(args, fmt);
  vfprintf(stderr, fmt, args);
  va_end(args);
  fputc('\n', stderr);
}

/* ---- reading matches ------------------------------------------------------ */

/* Reads one line of any length into *buf (grown as needed). Returns 0 at end
 * of file, -1 when out of memory. */
static int read_line(FILE *f, char **buf, size_t *cap)
{
  size_t len = 0;
  if (!*buf) {
    *cap = 256;
    if (!(*buf = malloc(*cap)))
      return -1;
  }
  for (;;) {
    if (!fgets(*buf + len, (int)(*cap - len), f))
      return len > 0;
    len += strlen(*buf + len);
    if (len > 0 && (*buf)[len - 1] == '\n')
      return 1;
    if (len + 1 >= *cap) {
      char *bigger = realloc(*buf, 2 * *cap);
      if (!bigger)
        return -1;
      *buf = bigger;
      *cap *= 2;
    }
  }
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

/* Parses `columns` numbers and an optional "# comment". Returns 1 for a
 * row, 0 for a blank or comment line, -1 with *why set for a malformed
 * one. */
static int parse_line(char *line, int columns, double *v, const char **why)
{
  char *p = line, *end;
  int k;
  char *hash = strchr(line, '#');
  if (hash)
    *hash = '\0';
  p += strspn(p, " \t\r\n");
  if (*p == '\0')
    return 0;
  for (k = 0; k < columns; k++) {
    errno = 0;
    v[k] = strtod(p, &end);
    if (end == p) {
      *why = k == 0 ? "expected" : "found fewer";
      return -1;
    }
    if (!isfinite(v[k])) {
      *why = "coordinate is NaN or infinite";
      return -1;
    }
    if (*end != '\0' && !strchr(" \t\r\n", *end)) {
      *why = "malformed number";
      return -1;
    }
    p = end;
  }
  p += strspn(p, " \t\r\n");
  if (*p != '\0') {
    *why = "more";
    return -1;
  }
  return 1;
}

/* The message for a malformed line. */
static void line_error(const char *prog, const char *name, size_t lineno,
                       int columns, const char *what, const char *why)
{
  if (strcmp(why, "expected") == 0)
    cli_error(prog, "%s:%zu: expected %d numbers '%s'", name, lineno, columns,
              what);
  else if (strcmp(why, "found fewer") == 0)
    cli_error(prog, "%s:%zu: expected %d numbers '%s', found fewer", name,
              lineno, columns, what);
  else if (strcmp(why, "more") == 0)
    cli_error(prog, "%s:%zu: more than %d values on the line", name, lineno,
              columns);
  else
    cli_error(prog, "%s:%zu: %s", name, lineno, why);
}

int cli_read_numbers(const char *prog, const char *path, int columns,
                     const char *what, size_t *n, double **values)
{
  int from_stdin = !path || strcmp(path, "-") == 0;
  const char *name = from_stdin ? "<stdin>" : path;
  FILE *f = from_stdin ? stdin : fopen(path, "r");
  char *line = NULL;
  size_t cap = 0, rows_cap = 0, lineno = 0;
  int ok = 1, got;
  *n = 0;
  *values = NULL;
  if (!f) {
    cli_error(prog, "%s: cannot open: %s", name, strerror(errno));
    return 0;
  }
  while (ok && (got = read_line(f, &line, &cap)) != 0) {
    double v[8];
    const char *why = NULL;
    int kind;
    lineno++;
    if (got < 0) {
      cli_error(prog, "%s:%zu: out of memory", name, lineno);
      ok = 0;
      break;
    }
    kind = parse_line(line, columns, v, &why);
    if (kind < 0) {
      line_error(prog, name, lineno, columns, what, why);
      ok = 0;
    } else if (kind > 0 && !append_row(values, n, &rows_cap, columns, v)) {
      cli_error(prog, "%s:%zu: out of memory", name, lineno);
      ok = 0;
    }
  }
  if (ok && ferror(f)) {
    cli_error(prog, "%s: read error", name);
    ok = 0;
  }
  free(line);
  if (!from_stdin)
    fclose(f);
  if (!ok) {
    free(*values);
    *values = NULL;
    *n = 0;
  }
  return ok;
}

int cli_read_matches(const char *prog, const char *path, cli_matches *out)
{
  double *rows;
  size_t i;
  out->n = 0;
  out->x1 = out->x2 = NULL;
  if (!cli_read_numbers(prog, path, 4, "x1 y1 x2 y2", &out->n, &rows))
    return 0;
  out->x1 = malloc((out->n ? 2 * out->n : 1) * sizeof *out->x1);
  out->x2 = malloc((out->n ? 2 * out->n : 1) * sizeof *out->x2);
  if (!out->x1 || !out->x2) {
    free(rows);
    cli_matches_free(out);
    cli_error(prog, "out of memory");
    return 0;
  }
  for (i = 0; i < out->n; i++) {
    out->x1[2 * i] = rows[4 * i];
    out->x1[2 * i + 1] = rows[4 * i + 1];
    out->x2[2 * i] = rows[4 * i + 2];
    out->x2[2 * i + 1] = rows[4 * i + 3];
  }
  free(rows);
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

int cli_parse_table_option(const char *prog, fm_option_table table,
                           void *object, cli_setter set,
                           cli_messenger message, int argc, char **argv,
                           int *i)
{
  const char *arg = argv[*i], *eq, *value;
  char name[64];
  size_t len;
  if (strncmp(arg, "--", 2) != 0)
    return 0;
  arg += 2;
  eq = strchr(arg, '=');
  len = eq ? (size_t)(eq - arg) : strlen(arg);
  if (len >= sizeof name)
    return 0;
  memcpy(name, arg, len);
  name[len] = '\0';
  if (fm_options_find(table, name) < 0)
    return 0;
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

int cli_standard_flag(const char *prog, const char *arg,
                      void (*usage)(FILE *out))
{
  if (strcmp(arg, "--help") == 0 || strcmp(arg, "-h") == 0) {
    usage(stdout);
    return CLI_EXIT_OK;
  }
  if (strcmp(arg, "--version") == 0) {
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

void cli_print_table_help(FILE *out, fm_option_table table)
{
  size_t i, count = fm_options_count(table);
  for (i = 0; i < count; i++) {
    char line[512];
    fprintf(out, "  --%s %s\n", fm_options_name(table, i),
            fm_options_type(table, i) == FM_OPTION_CHOICE ? "NAME" : "VALUE");
    snprintf(line, sizeof line, "%s (default %s; %s)",
             fm_options_doc(table, i), fm_options_default(table, i),
             fm_options_values(table, i));
    print_wrapped(out, line, 6, 78);
  }
}

/* ---- writing numbers ----------------------------------------------------- */

void cli_json_number(FILE *out, double v)
{
  if (isfinite(v))
    fprintf(out, "%.17g", v);
  else
    fputs("null", out);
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

void cli_print_matrix3(FILE *out, const double M[9])
{
  int i;
  for (i = 0; i < 3; i++)
    fprintf(out, "% .16e % .16e % .16e\n", M[3 * i], M[3 * i + 1],
            M[3 * i + 2]);
}
