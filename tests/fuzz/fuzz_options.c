/* libFuzzer target: the options-by-name interface of fm_estimator and
 * fm_synth (setters, getters, the table listing) with arbitrary names,
 * values and buffer sizes, in the C locale or one with a decimal comma.
 * Invariants: a refused value leaves the option as it was and says why; an
 * accepted one reads back as text that sets the same value again; text
 * getters always terminate within the buffer. */
#include <locale.h>

#include "fmatrix.h"
#include "fuzz_input.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* One object of either kind behind the same calls. */
typedef struct options_object {
  fm_option_table table;
  void *self;
} options_object;

static fm_status set_string(options_object *o, const char *name,
                            const char *value)
{
  return o->table == FM_TABLE_SYNTH
             ? fm_synth_set_string(o->self, name, value)
             : fm_estimator_set_string(o->self, name, value);
}

static fm_status set_double(options_object *o, const char *name, double v)
{
  return o->table == FM_TABLE_SYNTH ? fm_synth_set_double(o->self, name, v)
                                    : fm_estimator_set_double(o->self, name, v);
}

static fm_status set_int(options_object *o, const char *name, long long v)
{
  return o->table == FM_TABLE_SYNTH ? fm_synth_set_int(o->self, name, v)
                                    : fm_estimator_set_int(o->self, name, v);
}

static fm_status get_string(const options_object *o, const char *name,
                            char *buf, size_t size)
{
  return o->table == FM_TABLE_SYNTH
             ? fm_synth_get_string(o->self, name, buf, size)
             : fm_estimator_get_string(o->self, name, buf, size);
}

static const char *message(const options_object *o)
{
  return o->table == FM_TABLE_SYNTH ? fm_synth_message(o->self)
                                    : fm_estimator_message(o->self);
}

/* Sets name to a value of the kind the input chooses; checks that a refusal
 * changed nothing and an acceptance reads back consistently. */
static void set_and_check(options_object *o, const char *name, fuzz_input *in)
{
  char before[128], after[128], again[128], text[96];
  fm_status known = get_string(o, name, before, sizeof before), st;
  unsigned kind = fuzz_byte(in) % 3;
  if (kind == 0) {
    fuzz_string(in, text, sizeof text);
    st = set_string(o, name, text);
  } else if (kind == 1) {
    st = set_double(o, name, fuzz_double(in));
  } else {
    st = set_int(o, name, fuzz_int(in));
  }
  FUZZ_ASSERT(st == FM_OK || st == FM_EINVAL);
  FUZZ_ASSERT(st != FM_OK || known == FM_OK);
  if (st != FM_OK) {
    FUZZ_ASSERT(message(o)[0] != '\0');
    if (known == FM_OK) {
      FUZZ_ASSERT(get_string(o, name, after, sizeof after) == FM_OK);
      FUZZ_ASSERT(strcmp(before, after) == 0);
    }
    return;
  }
  FUZZ_ASSERT(get_string(o, name, after, sizeof after) == FM_OK);
  FUZZ_ASSERT(set_string(o, name, after) == FM_OK);
  FUZZ_ASSERT(get_string(o, name, again, sizeof again) == FM_OK);
  FUZZ_ASSERT(strcmp(after, again) == 0);
}

/* The typed getters and a text getter into a buffer of any size. */
static void get_and_check(const options_object *o, const char *name,
                          fuzz_input *in)
{
  char buf[80];
  size_t size = fuzz_byte(in) % sizeof buf;
  double d;
  long long k;
  memset(buf, 'x', sizeof buf);
  if (get_string(o, name, buf, size) == FM_OK && size > 0)
    FUZZ_ASSERT(memchr(buf, '\0', size) != NULL);
  if (o->table == FM_TABLE_SYNTH) {
    fm_synth_get_double(o->self, name, &d);
    fm_synth_get_int(o->self, name, &k);
  } else {
    fm_estimator_get_double(o->self, name, &d);
    fm_estimator_get_int(o->self, name, &k);
  }
}

/* The listing functions for an index in or out of range. */
static void list_and_check(fm_option_table table, size_t index)
{
  const char *name = fm_options_name(table, index);
  int valid = index < fm_options_count(table);
  FUZZ_ASSERT((name != NULL) == valid);
  FUZZ_ASSERT((fm_options_doc(table, index) != NULL) == valid);
  FUZZ_ASSERT((fm_options_default(table, index) != NULL) == valid);
  FUZZ_ASSERT((fm_options_values(table, index) != NULL) == valid);
  if (valid)
    FUZZ_ASSERT(fm_options_find(table, name) == (int)index);
  else
    FUZZ_ASSERT((int)fm_options_type(table, index) == -1);
}

/* A comma-decimal locale when the machine has one (the first run asks). */
static void choose_locale(unsigned comma)
{
  static int have_comma = -1;
  if (comma && have_comma != 0) {
    have_comma = setlocale(LC_NUMERIC, "de_DE.UTF-8") != NULL;
    if (have_comma)
      return;
  }
  setlocale(LC_NUMERIC, "C");
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  fuzz_input in = fuzz_input_of(data, size);
  options_object o;
  unsigned calls, c;
  choose_locale(fuzz_byte(&in) & 1);
  o.table = fuzz_byte(&in) & 1 ? FM_TABLE_SYNTH : FM_TABLE_ESTIMATOR;
  o.self = o.table == FM_TABLE_SYNTH ? (void *)fm_synth_new()
                                     : (void *)fm_estimator_new();
  FUZZ_ASSERT(o.self != NULL);
  calls = 1 + fuzz_byte(&in) % 8;
  for (c = 0; c < calls; c++) {
    unsigned pick = fuzz_byte(&in);
    size_t count = fm_options_count(o.table);
    char name[64];
    /* mostly a real name, sometimes any text */
    if (pick < 200)
      snprintf(name, sizeof name, "%s", fm_options_name(o.table, pick % count));
    else
      fuzz_string(&in, name, sizeof name);
    FUZZ_ASSERT(fm_options_find(o.table, name) < (int)count);
    if (fuzz_byte(&in) & 1)
      set_and_check(&o, name, &in);
    else
      get_and_check(&o, name, &in);
    list_and_check(o.table, fuzz_byte(&in) % (count + 3));
  }
  if (o.table == FM_TABLE_SYNTH) {
    fm_synth_free(o.self);
  } else {
    fm_estimator *copy = fm_estimator_copy(o.self);
    FUZZ_ASSERT(copy != NULL);
    fm_estimator_free(copy);
    fm_estimator_free(o.self);
  }
  setlocale(LC_NUMERIC, "C");
  return 0;
}
