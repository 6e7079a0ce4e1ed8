/* fm_result_report: every field once, objects balanced, names without
 * '-', per-match values for every match, and NULL refused. */
#include <string.h>

#include "test.h"
#include "fmatrix.h"

typedef struct tally {
  int depth, max_depth, balanced, items, dashes, per_match_ok;
  int top_fields;
  size_t n;
  char top[32][32];
} tally;

static void count_item(void *context, const fm_report_item *item)
{
  tally *t = context;
  t->items++;
  if (item->kind == FM_REPORT_END) {
    t->depth--;
    if (t->depth < 0)
      t->balanced = 0;
    return;
  }
  if (item->name && strchr(item->name, '-'))
    t->dashes++;
  if (t->depth == 1 && item->name && t->top_fields < 32)
    snprintf(t->top[t->top_fields++], sizeof t->top[0], "%s", item->name);
  if (item->name && strcmp(item->name, "per_match") == 0 &&
      item->count != t->n)
    t->per_match_ok = 0;
  if (item->kind == FM_REPORT_BEGIN) {
    if (t->depth == 0 && item->name)
      t->balanced = 0;
    t->depth++;
    if (t->depth > t->max_depth)
      t->max_depth = t->depth;
  }
}

static int has_field(const tally *t, const char *name)
{
  int k;
  for (k = 0; k < t->top_fields; k++)
    if (strcmp(t->top[k], name) == 0)
      return 1;
  return 0;
}

int main(void)
{
  static const char *const expected[] = {
      "version", "convention", "method", "normalization", "seed", "n", "F",
      "solutions", "epipoles", "condition_number", "refinement", "residuals",
      "inliers", "inlier_count", "weights", "sigma", "samples",
      "degenerate_samples", "stop_reason", "warning", "gric", "uncertainty",
      "options",
      "timing"};
  fm_synth *s = fm_synth_new();
  fm_estimator *e = fm_estimator_new();
  double x1[100], x2[100];
  fm_result *r = NULL;
  tally t;
  size_t k;
  memset(&t, 0, sizeof t);
  t.balanced = t.per_match_ok = 1;
  fm_synth_set_int(s, "n", 50);
  fm_synth_set_double(s, "sigma", 0.5);
  fm_synth_set_double(s, "outliers", 0.2);
  CHECK_STATUS(fm_synth_generate(s, x1, x2, NULL, NULL, NULL), FM_OK);
  CHECK_STATUS(fm_estimate(e, 50, x1, x2, &r), FM_OK);
  t.n = fm_result_match_count(r);
  CHECK_STATUS(fm_result_report(r, count_item, &t), FM_OK);
  CHECK(t.balanced && t.depth == 0);
  CHECK(t.max_depth == 3);
  CHECK(t.dashes == 0);
  CHECK(t.per_match_ok);
  CHECK(t.top_fields == (int)(sizeof expected / sizeof *expected));
  for (k = 0; k < sizeof expected / sizeof *expected; k++)
    CHECK(has_field(&t, expected[k]));
  CHECK_STATUS(fm_result_report(NULL, count_item, &t), FM_EINVAL);
  CHECK_STATUS(fm_result_report(r, NULL, &t), FM_EINVAL);
  fm_result_free(r);
  fm_synth_free(s);
  fm_estimator_free(e);
  return test_finish("test_report");
}
