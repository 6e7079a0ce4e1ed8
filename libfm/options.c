/* Options by name: parsing, checking, storing and listing values of the
 * tables in options_table.c. */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

/* ---- listing ------------------------------------------------------------ */

static const fmi_option_def *option_at(fm_option_table table, size_t index)
{
  size_t count;
  const fmi_option_def *defs = fmi_options_table(table, &count);
  return (defs && index < count) ? &defs[index] : NULL;
}

size_t fm_options_count(fm_option_table table)
{
  size_t count;
  fmi_options_table(table, &count);
  return count;
}

int fm_options_find(fm_option_table table, const char *name)
{
  size_t count, i;
  const fmi_option_def *defs = fmi_options_table(table, &count);
  if (!name)
    return -1;
  for (i = 0; i < count; i++)
    if (strcmp(defs[i].name, name) == 0)
      return (int)i;
  return -1;
}

const char *fm_options_name(fm_option_table table, size_t index)
{
  const fmi_option_def *def = option_at(table, index);
  return def ? def->name : NULL;
}

fm_option_type fm_options_type(fm_option_table table, size_t index)
{
  const fmi_option_def *def = option_at(table, index);
  return def ? def->type : (fm_option_type)-1;
}

const char *fm_options_doc(fm_option_table table, size_t index)
{
  const fmi_option_def *def = option_at(table, index);
  return def ? def->doc : NULL;
}

const char *fm_options_default(fm_option_table table, size_t index)
{
  const fmi_option_def *def = option_at(table, index);
  return def ? def->default_text : NULL;
}

const char *fm_options_values(fm_option_table table, size_t index)
{
  const fmi_option_def *def = option_at(table, index);
  return def ? def->values_text : NULL;
}

const char *fm_options_methods(fm_option_table table, size_t index)
{
  const fmi_option_def *def = option_at(table, index);
  if (!def)
    return NULL;
  return def->methods ? def->methods : "";
}

/* 1 when `name` is one of the '|'-separated names of list. */
static int in_list(const char *list, const char *name)
{
  size_t len = strlen(name);
  while (*list) {
    size_t n = strcspn(list, "|");
    if (n == len && strncmp(list, name, n) == 0)
      return 1;
    list += n;
    if (*list == '|')
      list++;
  }
  return 0;
}

int fmi_options_read(const fmi_option_value *values, const char *name)
{
  char method[64];
  int k = fm_options_find(FM_TABLE_ESTIMATOR, name), read;
  int statistical = values[FMI_EST_UNCERTAINTY].integer ==
                    FMI_UNCERTAINTY_STATISTICAL;
  if (k < 0)
    return -1;
  fmi_option_choice_name(option_at(FM_TABLE_ESTIMATOR, FMI_EST_METHOD),
                         values[FMI_EST_METHOD].integer, method,
                         sizeof method);
  read = fm_options_read_by(name, method);
  /* The statistical runs take their number, seed and threads with every
   * method. */
  if (k == FMI_EST_UNCERTAINTY_RUNS)
    return statistical;
  if (statistical && (k == FMI_EST_SEED || k == FMI_EST_THREADS))
    return 1;
  return read;
}

int fm_options_read_by(const char *name, const char *method)
{
  const fmi_option_def *def;
  int k = fm_options_find(FM_TABLE_ESTIMATOR, name);
  if (k < 0 || !method)
    return -1;
  def = option_at(FM_TABLE_ESTIMATOR, (size_t)k);
  if (!in_list(option_at(FM_TABLE_ESTIMATOR, FMI_EST_METHOD)->values_text,
               method))
    return -1;
  return !def->methods || in_list(def->methods, method);
}

/* ---- parsing -------------------------------------------------------------- */

/* Index of `text` among the '|'-separated names of a choice, or -1. */
static long long choice_index(const fmi_option_def *def, const char *text)
{
  const char *p = def->values_text;
  size_t len = strlen(text);
  long long k = 0;
  while (*p) {
    const char *bar = strchr(p, '|');
    size_t n = bar ? (size_t)(bar - p) : strlen(p);
    if (n == len && strncmp(p, text, n) == 0)
      return k;
    if (!bar)
      break;
    p = bar + 1;
    k++;
  }
  return -1;
}

const char *fmi_option_choice_name(const fmi_option_def *def, long long k,
                                   char *buf, size_t size)
{
  const char *p = def->values_text;
  long long i;
  size_t n;
  for (i = 0; i < k && p; i++) {
    p = strchr(p, '|');
    if (p)
      p++;
  }
  if (!p || size == 0)
    return "";
  n = strcspn(p, "|");
  if (n >= size)
    n = size - 1;
  memcpy(buf, p, n);
  buf[n] = '\0';
  return buf;
}

/* ---- numbers as text, in the C locale ------------------------------------- */

/* strtod and printf follow LC_NUMERIC: in a program that called setlocale
 * (as GUI toolkits do) the decimal point may be a comma, so "0.5" would stop
 * at the point and "0,5" would parse. Option values are always written with
 * a '.', whatever the locale, so both directions translate the point. */

/* The locale's decimal point, as printf writes it between the digits of
 * 0.5. (localeconv would say the same, but it may fill a static struct:
 * not safe while other threads set options.) */
static void locale_point(char point[8])
{
  char buf[16];
  size_t len;
  snprintf(buf, sizeof buf, "%.1f", 0.5);
  len = strlen(buf) - 2;
  if (len == 0 || len >= 8) {
    strcpy(point, ".");
    return;
  }
  memcpy(point, buf + 1, len);
  point[len] = '\0';
}

/* A character that can be part of a number in the C locale (decimal or
 * hexadecimal digits, sign, point, exponent, "inf", "nan(...)"), tested
 * without <ctype.h>, whose classes also follow the locale. */
static int is_number_char(char c)
{
  return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') ||
         (c >= 'A' && c <= 'Z') || (c != '\0' && strchr("+-._()", c));
}

/* strtod as in the C locale: the span that can be a number is copied with
 * each '.' replaced by the locale's point. The copy never holds the locale's
 * own point (a comma is no number character), so "0,5" stops at the comma
 * as it does in the C locale. */
static double c_strtod(const char *text, char **end)
{
  char point[8], small[128], *copy, *copy_end;
  size_t point_len, lead, span, i, k, used;
  double value;
  int saved;
  locale_point(point);
  point_len = strlen(point);
  if (strcmp(point, ".") == 0)
    return strtod(text, end);
  lead = strspn(text, " \t\n\v\f\r");
  for (span = lead; is_number_char(text[span]); span++)
    ;
  copy = span * point_len < sizeof small ? small
                                         : malloc(span * point_len + 1);
  if (!copy) {
    *end = (char *)text;
    return 0;
  }
  for (i = 0, k = 0; i < span; i++) {
    if (text[i] == '.') {
      memcpy(copy + k, point, point_len);
      k += point_len;
    } else {
      copy[k++] = text[i];
    }
  }
  copy[k] = '\0';
  value = strtod(copy, &copy_end);
  saved = errno;
  /* Map the end of the number in the copy back to the text. */
  used = (size_t)(copy_end - copy);
  for (i = 0, k = 0; k < used; i++)
    k += text[i] == '.' ? point_len : 1;
  *end = (char *)text + i;
  if (copy != small)
    free(copy);
  errno = saved;
  return value;
}

/* snprintf of one double as in the C locale: the locale's point, if the
 * output holds one, is replaced by '.'. */
static void c_format(char *buf, size_t size, const char *format, double value)
{
  char point[8], *at;
  size_t point_len;
  locale_point(point);
  point_len = strlen(point);
  snprintf(buf, size, format, value);
  if (strcmp(point, ".") != 0 && (at = strstr(buf, point)) != NULL) {
    *at = '.';
    memmove(at + 1, at + point_len, strlen(at + point_len) + 1);
  }
}

/* The bounds written as "[lo, hi]" in the table. */
static void range_of(const fmi_option_def *def, double *lo, double *hi)
{
  const char *text = def->values_text;
  char *end;
  if (text[0] == '[') {
    *lo = c_strtod(text + 1, &end);
    if (end != text + 1 && strncmp(end, ", ", 2) == 0) {
      text = end + 2;
      *hi = c_strtod(text, &end);
      if (end != text && strcmp(end, "]") == 0)
        return;
    }
  }
  *lo = -HUGE_VAL;
  *hi = HUGE_VAL;
}

static int parse_double(const char *text, double *value)
{
  char *end;
  errno = 0;
  *value = c_strtod(text, &end);
  /* A subnormal result sets ERANGE, but it is the double nearest the text,
   * as set_double takes it (and get_string writes it): only an underflow to
   * zero and an overflow are refused. */
  return end != text && *end == '\0' && isfinite(*value) &&
         (errno == 0 || *value != 0);
}

/* A decimal integer, [+-]digits and nothing else: a fraction or an exponent
 * is refused even where it rounds to an integer (9007199254740991.4 is the
 * double 9007199254740991). Returns 0 for other text or beyond long long. */
static int parse_integer(const char *text, long long *value)
{
  const char *p = text + (text[0] == '+' || text[0] == '-');
  int negative = text[0] == '-';
  long long v = 0;
  if (*p == '\0')
    return 0;
  for (; *p; p++) {
    int digit = *p - '0';
    if (digit < 0 || digit > 9 || v > (LLONG_MAX - digit) / 10)
      return 0;
    v = 10 * v + digit;
  }
  *value = negative ? -v : v;
  return 1;
}

static int parse_bool(const char *text, long long *value)
{
  static const char *const yes[] = {"true", "1", "yes", "on"};
  static const char *const no[] = {"false", "0", "no", "off"};
  size_t i;
  for (i = 0; i < sizeof yes / sizeof *yes; i++) {
    if (strcmp(text, yes[i]) == 0) { *value = 1; return 1; }
    if (strcmp(text, no[i]) == 0) { *value = 0; return 1; }
  }
  return 0;
}

/* ---- checking and storing ---------------------------------------------------- */

static const fmi_option_def *lookup(fm_option_table table, const char *name,
                                    size_t *index, char msg[FMI_MESSAGE_SIZE])
{
  int k = fm_options_find(table, name);
  if (k < 0) {
    fmi_message_set(msg, "unknown option '%s'", name ? name : "(null)");
    return NULL;
  }
  *index = (size_t)k;
  return option_at(table, (size_t)k);
}

/* Stores a numeric value into an option of type double, int or bool after
 * checking its range (and integrality for integers). */
static fm_status store_number(const fmi_option_def *def, fmi_option_value *v,
                              double value, char msg[FMI_MESSAGE_SIZE])
{
  double lo, hi;
  char text[32];
  if (!isfinite(value)) {
    fmi_message_set(msg, "option '%s' must be finite", def->name);
    return FM_EINVAL;
  }
  switch (def->type) {
  case FM_OPTION_DOUBLE:
    range_of(def, &lo, &hi);
    if (value < lo || value > hi) {
      /* Enough digits that a value just beyond a bound does not print
       * as the bound itself. */
      c_format(text, sizeof text, "%.15g", value);
      fmi_message_set(msg, "option '%s' = %s is outside %s", def->name, text,
                      def->values_text);
      return FM_EINVAL;
    }
    v->real = value;
    return FM_OK;
  case FM_OPTION_INT:
    range_of(def, &lo, &hi);
    if (value != floor(value) || value < lo || value > hi) {
      c_format(text, sizeof text, "%.17g", value);
      fmi_message_set(msg, "option '%s' needs an integer in %s, not %s",
                      def->name, def->values_text, text);
      return FM_EINVAL;
    }
    v->integer = (long long)value;
    return FM_OK;
  case FM_OPTION_BOOL:
    if (value != 0 && value != 1) {
      c_format(text, sizeof text, "%g", value);
      fmi_message_set(msg, "option '%s' is a boolean: 0 or 1, not %s",
                      def->name, text);
      return FM_EINVAL;
    }
    v->integer = (long long)value;
    return FM_OK;
  case FM_OPTION_CHOICE:
    break;
  }
  fmi_message_set(msg, "option '%s' takes one of %s, not a number", def->name,
                  def->values_text);
  return FM_EINVAL;
}

/* Stores an integer into an option of type int after checking its range,
 * without the round trip through double (seeds up to 2^53 - 1 and beyond
 * stay exact). */
static fm_status store_integer(const fmi_option_def *def, fmi_option_value *v,
                               long long value, char msg[FMI_MESSAGE_SIZE])
{
  double lo, hi;
  range_of(def, &lo, &hi);
  if ((double)value < lo || (double)value > hi) {
    fmi_message_set(msg, "option '%s' needs an integer in %s, not %lld",
                    def->name, def->values_text, value);
    return FM_EINVAL;
  }
  v->integer = value;
  return FM_OK;
}

void fmi_options_reset(fm_option_table table, fmi_option_value *values)
{
  size_t count, i;
  const fmi_option_def *defs = fmi_options_table(table, &count);
  char msg[FMI_MESSAGE_SIZE];
  for (i = 0; i < count; i++) {
    values[i].real = 0;
    values[i].integer = 0;
    /* The defaults are checked by the tests, so this cannot fail. */
    (void)fmi_options_set_text(table, values, defs[i].name,
                               defs[i].default_text, msg);
  }
}

fm_status fmi_options_set_text(fm_option_table table, fmi_option_value *values,
                               const char *name, const char *text,
                               char msg[FMI_MESSAGE_SIZE])
{
  size_t index;
  const fmi_option_def *def = lookup(table, name, &index, msg);
  double number;
  long long k;
  if (!def)
    return FM_EINVAL;
  if (!text) {
    fmi_message_set(msg, "option '%s': no value", def->name);
    return FM_EINVAL;
  }
  switch (def->type) {
  case FM_OPTION_CHOICE:
    k = choice_index(def, text);
    if (k < 0) {
      fmi_message_set(msg, "option '%s' takes one of %s, not '%s'", def->name,
                      def->values_text, text);
      return FM_EINVAL;
    }
    values[index].integer = k;
    return FM_OK;
  case FM_OPTION_BOOL:
    if (!parse_bool(text, &k)) {
      fmi_message_set(msg, "option '%s' takes true or false, not '%s'",
                      def->name, text);
      return FM_EINVAL;
    }
    values[index].integer = k;
    return FM_OK;
  case FM_OPTION_INT:
    if (!parse_integer(text, &k)) {
      fmi_message_set(msg, "option '%s' needs an integer in %s, not '%s'",
                      def->name, def->values_text, text);
      return FM_EINVAL;
    }
    return store_integer(def, &values[index], k, msg);
  case FM_OPTION_DOUBLE:
    if (!parse_double(text, &number)) {
      fmi_message_set(msg, "option '%s' takes a number in %s, not '%s'",
                      def->name, def->values_text, text);
      return FM_EINVAL;
    }
    return store_number(def, &values[index], number, msg);
  }
  return FM_EINVAL;
}

fm_status fmi_options_set_double(fm_option_table table,
                                 fmi_option_value *values, const char *name,
                                 double value, char msg[FMI_MESSAGE_SIZE])
{
  size_t index;
  const fmi_option_def *def = lookup(table, name, &index, msg);
  return def ? store_number(def, &values[index], value, msg) : FM_EINVAL;
}

fm_status fmi_options_set_int(fm_option_table table, fmi_option_value *values,
                              const char *name, long long value,
                              char msg[FMI_MESSAGE_SIZE])
{
  size_t index;
  const fmi_option_def *def = lookup(table, name, &index, msg);
  if (!def)
    return FM_EINVAL;
  if (def->type == FM_OPTION_INT)
    return store_integer(def, &values[index], value, msg);
  return store_number(def, &values[index], (double)value, msg);
}

fm_status fmi_options_get_double(fm_option_table table,
                                 const fmi_option_value *values,
                                 const char *name, double *value,
                                 char msg[FMI_MESSAGE_SIZE])
{
  size_t index;
  const fmi_option_def *def = lookup(table, name, &index, msg);
  if (!def || !value)
    return FM_EINVAL;
  if (def->type == FM_OPTION_CHOICE) {
    fmi_message_set(msg, "option '%s' is a choice: use get_string", name);
    return FM_EINVAL;
  }
  *value = def->type == FM_OPTION_DOUBLE ? values[index].real
                                         : (double)values[index].integer;
  return FM_OK;
}

fm_status fmi_options_get_int(fm_option_table table,
                              const fmi_option_value *values, const char *name,
                              long long *value, char msg[FMI_MESSAGE_SIZE])
{
  size_t index;
  const fmi_option_def *def = lookup(table, name, &index, msg);
  if (!def || !value)
    return FM_EINVAL;
  if (def->type != FM_OPTION_INT && def->type != FM_OPTION_BOOL) {
    fmi_message_set(msg, "option '%s' is not an integer", name);
    return FM_EINVAL;
  }
  *value = values[index].integer;
  return FM_OK;
}

fm_status fmi_options_get_text(fm_option_table table,
                               const fmi_option_value *values,
                               const char *name, char *buf, size_t size,
                               char msg[FMI_MESSAGE_SIZE])
{
  size_t index;
  const fmi_option_def *def = lookup(table, name, &index, msg);
  char *end;
  if (!def || !buf || size == 0)
    return FM_EINVAL;
  switch (def->type) {
  case FM_OPTION_CHOICE:
    fmi_option_choice_name(def, values[index].integer, buf, size);
    break;
  case FM_OPTION_BOOL:
    snprintf(buf, size, "%s", values[index].integer ? "true" : "false");
    break;
  case FM_OPTION_INT:
    snprintf(buf, size, "%lld", values[index].integer);
    break;
  case FM_OPTION_DOUBLE:
    /* The shortest of %.15g and %.17g that reads back exactly. */
    c_format(buf, size, "%.15g", values[index].real);
    if (c_strtod(buf, &end) != values[index].real)
      c_format(buf, size, "%.17g", values[index].real);
    break;
  }
  return FM_OK;
}
