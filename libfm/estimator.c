/* The estimator object: creation, copying, options by name and the
 * message of the last failure. */
#include <stdlib.h>
#include <string.h>

#include "internal.h"

/* A variable with one instance per thread: C11's keyword, or the one GCC,
 * Clang and ICC (__thread) or MSVC (__declspec(thread)) offer in C99.
 * Without any, fm_estimate keeps its message in the estimator, which then
 * must not be shared between threads (fm_estimator.h says so). */
#if defined(__STDC_VERSION__) && __STDC_VERSION__ >= 201112L
#define FMI_THREAD_LOCAL _Thread_local
#elif defined(__GNUC__)
#define FMI_THREAD_LOCAL __thread
#elif defined(_MSC_VER)
#define FMI_THREAD_LOCAL __declspec(thread)
#endif

#ifdef FMI_THREAD_LOCAL
/* The message of the calling thread's last fm_estimate call, and the
 * estimator it was made on (NULL after a setter on that estimator). */
static FMI_THREAD_LOCAL struct {
  const fm_estimator *estimator;
  char text[FMI_MESSAGE_SIZE];
} last_estimate;
#endif

/* Forgets, in the calling thread, the fm_estimate message of self. */
static void forget_estimate(const fm_estimator *self)
{
#ifdef FMI_THREAD_LOCAL
  if (last_estimate.estimator == self)
    last_estimate.estimator = NULL;
#else
  (void)self;
#endif
}

void fmi_estimate_message_keep(fm_estimator *self, const char *text)
{
#ifdef FMI_THREAD_LOCAL
  last_estimate.estimator = self;
  fmi_message_set(last_estimate.text, "%s", text);
#else
  fmi_message_set(self->message, "%s", text);
#endif
}

fm_estimator *fm_estimator_new(void)
{
  fm_estimator *self = calloc(1, sizeof *self);
  if (self) {
    fmi_options_reset(FM_TABLE_ESTIMATOR, self->options);
    forget_estimate(self); /* made on a freed one at the same address */
  }
  return self;
}

fm_estimator *fm_estimator_copy(const fm_estimator *self)
{
  fm_estimator *copy;
  if (!self)
    return NULL;
  copy = malloc(sizeof *copy);
  if (copy) {
    memcpy(copy, self, sizeof *copy);
    forget_estimate(copy);
  }
  return copy;
}

void fm_estimator_free(fm_estimator *self)
{
  forget_estimate(self);
  free(self);
}

const char *fm_estimator_message(const fm_estimator *self)
{
  if (!self)
    return "no estimator (NULL)";
#ifdef FMI_THREAD_LOCAL
  if (last_estimate.estimator == self)
    return last_estimate.text;
#endif
  return self->message;
}

fm_status fm_estimator_set_progress(fm_estimator *self,
                                    fm_progress_fn progress, void *user)
{
  if (!self)
    return FM_EINVAL;
  self->progress = progress;
  self->progress_user = user;
  return FM_OK;
}

/* Before a setter: its message replaces every earlier one. */
static void clear_message(fm_estimator *self)
{
  self->message[0] = '\0';
  forget_estimate(self);
}

FMI_DEFINE_OPTION_ACCESSORS(fm_estimator, fm_estimator, FM_TABLE_ESTIMATOR,
                            clear_message)

int fm_estimator_reads(const fm_estimator *self, const char *name)
{
  return self && name ? fmi_options_read(self->options, name) : -1;
}
