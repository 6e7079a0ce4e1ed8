/* A result as JSON, written from the fields of fm_result_report() as they
 * come: objects as {...}, vectors and flags as [...], matrices as lists of
 * rows, NULL items and non-finite numbers as null. */
#include "json_report.h"
#include "cli_common.h"

/* Deeper than the report nests (3 levels). */
#define JSON_MAX_DEPTH 16

typedef struct json_writer {
  FILE *out;
  int one_line;
  cli_json_extra extra; /* the last top-level members, or NULL */
  void *extra_context;
  int depth;                  /* objects open */
  int count[JSON_MAX_DEPTH];  /* members written in each */
} json_writer;

/* The separator before a member and its name. */
static void member(json_writer *w, const char *name)
{
  int *count = &w->count[w->depth - 1];
  if (*count > 0)
    fputc(',', w->out);
  if (w->depth == 1 && !w->one_line)
    fputs("\n  ", w->out);
  else if (*count > 0)
    fputc(' ', w->out);
  (*count)++;
  if (name) {
    cli_json_string(w->out, name);
    fputs(": ", w->out);
  }
}

static void flags(FILE *out, size_t n, const double *v)
{
  size_t i;
  fputc('[', out);
  for (i = 0; i < n; i++)
    fprintf(out, "%s%d", i ? ", " : "", v[i] != 0);
  fputc(']', out);
}

static void visit(void *context, const fm_report_item *item)
{
  json_writer *w = context;
  size_t k;
  if (item->kind == FM_REPORT_END) {
    if (w->depth == 1 && w->extra) {
      member(w, NULL);
      w->extra(w->out, w->extra_context);
    }
    if (w->depth == 1 && !w->one_line)
      fputc('\n', w->out);
    fputc('}', w->out);
    w->depth--;
    return;
  }
  if (w->depth > 0)
    member(w, item->name);
  switch (item->kind) {
  case FM_REPORT_BEGIN:
    fputc('{', w->out);
    if (w->depth < JSON_MAX_DEPTH - 1)
      w->count[++w->depth - 1] = 0;
    break;
  case FM_REPORT_NULL:
    fputs("null", w->out);
    break;
  case FM_REPORT_STRING:
    cli_json_string(w->out, item->text);
    break;
  case FM_REPORT_BOOL:
    fputs(item->integer ? "true" : "false", w->out);
    break;
  case FM_REPORT_INTEGER:
    fprintf(w->out, "%lld", item->integer);
    break;
  case FM_REPORT_NUMBER:
    cli_json_number(w->out, item->values[0]);
    break;
  case FM_REPORT_VECTOR:
    cli_json_array(w->out, item->count, item->values);
    break;
  case FM_REPORT_FLAGS:
    flags(w->out, item->count, item->values);
    break;
  case FM_REPORT_MATRIX:
    cli_json_matrix3(w->out, item->values);
    break;
  case FM_REPORT_SQUARE:
  case FM_REPORT_F_COVARIANCE:
    fputc('[', w->out);
    for (k = 0; k < (item->kind == FM_REPORT_SQUARE ? item->count : 9); k++) {
      size_t side = item->kind == FM_REPORT_SQUARE ? item->count : 9;
      fputs(k ? ", " : "", w->out);
      cli_json_array(w->out, side, item->values + side * k);
    }
    fputc(']', w->out);
    break;
  case FM_REPORT_MATRICES:
    fputc('[', w->out);
    for (k = 0; k < item->count; k++) {
      fputs(k ? ", " : "", w->out);
      cli_json_matrix3(w->out, item->values + 9 * k);
    }
    fputc(']', w->out);
    break;
  case FM_REPORT_END:
    break;
  }
}

int cli_json_report_extra(FILE *out, const fm_result *r, int one_line,
                          cli_json_extra extra, void *context)
{
  json_writer w;
  w.out = out;
  w.one_line = one_line;
  w.extra = extra;
  w.extra_context = context;
  w.depth = 0;
  return fm_result_report(r, visit, &w) == FM_OK;
}

int cli_json_report(FILE *out, const fm_result *r, int one_line)
{
  return cli_json_report_extra(out, r, one_line, NULL, NULL);
}
