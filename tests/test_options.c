/* The options tables and the set/get-by-name API; status codes and
 * version. */
#include <string.h>

#include "test.h"
#include "fmatrix.h"

/* Every default is a valid value and reads back as written. */
static void defaults_round_trip(fm_option_table table)
{
  size_t i, count = fm_options_count(table);
  fm_estimator *e = fm_estimator_new();
  fm_synth *s = fm_synth_new();
  CHECK(count > 0);
  for (i = 0; i < count; i++) {
    const char *name = fm_options_name(table, i);
    char buf[64];
    CHECK(name && fm_options_doc(table, i) && fm_options_values(table, i));
    CHECK(fm_options_find(table, name) == (int)i);
    if (table == FM_TABLE_ESTIMATOR) {
      CHECK_STATUS(fm_estimator_get_string(e, name, buf, sizeof buf), FM_OK);
      CHECK_STATUS(fm_estimator_set_string(e, name, buf), FM_OK);
    } else {
      CHECK_STATUS(fm_synth_get_string(s, name, buf, sizeof buf), FM_OK);
      CHECK_STATUS(fm_synth_set_string(s, name, buf), FM_OK);
    }
    if (strcmp(buf, fm_options_default(table, i)) != 0)
      fprintf(stderr, "%s: default '%s' reads back as '%s'\n", name,
              fm_options_default(table, i), buf);
    CHECK(strcmp(buf, fm_options_default(table, i)) == 0);
  }
  CHECK(fm_options_name(table, count) == NULL);
  CHECK(fm_options_doc(table, count) == NULL);
  CHECK((int)fm_options_type(table, count) == -1);
  fm_estimator_free(e);
  fm_synth_free(s);
}

static void setters_check_values(void)
{
  fm_estimator *e = fm_estimator_new();
  char buf[64];
  double d;
  long long k;
  CHECK_STATUS(fm_estimator_set_string(e, "method", "rank2"), FM_OK);
  CHECK_STATUS(fm_estimator_set_string(e, "method", "9point"), FM_EINVAL);
  CHECK(strstr(fm_estimator_message(e), "7point|8point") != NULL);
  fm_estimator_get_string(e, "method", buf, sizeof buf);
  CHECK(strcmp(buf, "rank2") == 0); /* a failed set changes nothing */
  CHECK_STATUS(fm_estimator_set_string(e, "Method", "rank2"), FM_EINVAL);
  CHECK(strstr(fm_estimator_message(e), "unknown option 'Method'") != NULL);
  CHECK_STATUS(fm_estimator_set_string(e, "method", "rank2"), FM_OK);
  CHECK(fm_estimator_message(e)[0] == '\0'); /* success clears it */

  CHECK_STATUS(fm_estimator_set_double(e, "rank-tolerance", 1e-8), FM_OK);
  CHECK_STATUS(fm_estimator_get_double(e, "rank-tolerance", &d), FM_OK);
  CHECK(d == 1e-8);
  CHECK_STATUS(fm_estimator_set_double(e, "rank-tolerance", 0.5), FM_EINVAL);
  /* Just beyond a bound: the message shows the value, not the bound. */
  CHECK_STATUS(fm_estimator_set_double(e, "confidence", 0.9999994),
               FM_EINVAL);
  CHECK(strstr(fm_estimator_message(e), "= 0.9999994 is outside") != NULL);
  CHECK_STATUS(fm_estimator_set_double(e, "rank-tolerance", NAN), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_string(e, "rank-tolerance", "1e-9x"),
               FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_string(e, "rank-tolerance", ""), FM_EINVAL);
  CHECK_STATUS(fm_estimator_get_double(e, "rank-tolerance", &d), FM_OK);
  CHECK(d == 1e-8);

  CHECK_STATUS(fm_estimator_set_int(e, "seed", 9007199254740991LL), FM_OK);
  CHECK_STATUS(fm_estimator_get_int(e, "seed", &k), FM_OK);
  CHECK(k == 9007199254740991LL);
  CHECK_STATUS(fm_estimator_set_int(e, "seed", -1), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_double(e, "seed", 2.5), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_double(e, "seed", 7), FM_OK);
  CHECK_STATUS(fm_estimator_set_string(e, "seed", "42"), FM_OK);
  CHECK_STATUS(fm_estimator_get_int(e, "seed", &k), FM_OK);
  CHECK(k == 42);
  /* Integers as text: digits only, even where a fraction or an exponent
   * would round to an integer double. */
  CHECK_STATUS(fm_estimator_set_string(e, "seed", "9007199254740991.4"),
               FM_EINVAL);
  CHECK(strstr(fm_estimator_message(e), "option 'seed' needs an integer in "
               "[0, 9007199254740991], not '9007199254740991.4'") != NULL);
  CHECK_STATUS(fm_estimator_set_string(e, "seed", "2.0"), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_string(e, "seed", "1e3"), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_string(e, "seed", "0x10"), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_string(e, "seed", " 7"), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_string(e, "seed", "+"), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_string(e, "seed", "99999999999999999999"),
               FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_string(e, "seed", "9007199254740992"),
               FM_EINVAL);
  CHECK(strstr(fm_estimator_message(e), "not 9007199254740992") != NULL);
  CHECK_STATUS(fm_estimator_get_int(e, "seed", &k), FM_OK);
  CHECK(k == 42);
  CHECK_STATUS(fm_estimator_set_string(e, "seed", "+9007199254740991"),
               FM_OK);
  CHECK_STATUS(fm_estimator_get_int(e, "seed", &k), FM_OK);
  CHECK(k == 9007199254740991LL);
  CHECK_STATUS(fm_estimator_set_string(e, "seed", "42"), FM_OK);
  /* Doubles out of the range of a double are refused, not rounded. */
  CHECK_STATUS(fm_estimator_set_string(e, "tolerance", "1e-400"), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_string(e, "tolerance", "1e400"), FM_EINVAL);

  CHECK_STATUS(fm_estimator_set_string(e, "enforce-rank2", "no"), FM_OK);
  CHECK_STATUS(fm_estimator_get_int(e, "enforce-rank2", &k), FM_OK);
  CHECK(k == 0);
  CHECK_STATUS(fm_estimator_set_int(e, "enforce-rank2", 2), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_string(e, "enforce-rank2", "maybe"),
               FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_int(e, "enforce-rank2", 1), FM_OK);

  /* Type mismatches. */
  CHECK_STATUS(fm_estimator_set_double(e, "method", 1), FM_EINVAL);
  CHECK_STATUS(fm_estimator_get_double(e, "method", &d), FM_EINVAL);
  CHECK_STATUS(fm_estimator_get_int(e, "rank-tolerance", &k), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_string(e, NULL, "x"), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_string(e, "method", NULL), FM_EINVAL);
  CHECK_STATUS(fm_estimator_set_string(NULL, "method", "rank2"), FM_EINVAL);
  CHECK_STATUS(fm_estimator_get_string(e, "method", buf, 0), FM_EINVAL);
  /* Truncation keeps the terminator. */
  CHECK_STATUS(fm_estimator_get_string(e, "method", buf, 3), FM_OK);
  CHECK(strcmp(buf, "ra") == 0);

  /* A copy carries the options and is independent. */
  {
    fm_estimator *c = fm_estimator_copy(e);
    CHECK_STATUS(fm_estimator_get_int(c, "seed", &k), FM_OK);
    CHECK(k == 42);
    fm_estimator_set_int(c, "seed", 1);
    fm_estimator_get_int(e, "seed", &k);
    CHECK(k == 42);
    fm_estimator_free(c);
    CHECK(fm_estimator_copy(NULL) == NULL);
  }
  fm_estimator_free(e);
}

static void status_and_version(void)
{
  /* Pinned values: part of the ABI. */
  CHECK(FM_OK == 0 && FM_EINVAL == -1 && FM_ENOMEM == -2 &&
        FM_ETOOFEW == -3 && FM_ENONFINITE == -4 && FM_EDEGENERATE == -5 &&
        FM_ENUMERIC == -6);
  CHECK(strcmp(fm_status_string(FM_OK), "success") == 0);
  CHECK(strcmp(fm_status_string(FM_EDEGENERATE), "degenerate configuration")
        == 0);
  CHECK(strcmp(fm_status_string((fm_status)-99), "unknown status") == 0);
  CHECK(fm_version_number() == FM_VERSION_NUMBER);
  {
    char expect[32];
    snprintf(expect, sizeof expect, "%d.%d.%d", FM_VERSION_MAJOR,
             FM_VERSION_MINOR, FM_VERSION_PATCH);
    CHECK(strcmp(fm_version_string(), expect) == 0);
  }
  CHECK(fm_options_count((fm_option_table)9) == 0);
  CHECK(fm_options_find(FM_TABLE_ESTIMATOR, "nope") == -1);
  CHECK(fm_options_find(FM_TABLE_ESTIMATOR, NULL) == -1);
}

int main(void)
{
  defaults_round_trip(FM_TABLE_ESTIMATOR);
  defaults_round_trip(FM_TABLE_SYNTH);
  setters_check_values();
  status_and_version();
  return test_finish("test_options");
}
