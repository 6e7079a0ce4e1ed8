/* The estimator object: creation, copying and options by name. */
#include <stdlib.h>
#include <string.h>

#include "internal.h"

fm_estimator *fm_estimator_new(void)
{
  fm_estimator *self = calloc(1, sizeof *self);
  if (self)
    fmi_options_reset(FM_TABLE_ESTIMATOR, self->options);
  return self;
}

fm_estimator *fm_estimator_copy(const fm_estimator *self)
{
  fm_estimator *copy;
  if (!self)
    return NULL;
  copy = malloc(sizeof *copy);
  if (copy)
    memcpy(copy, self, sizeof *copy);
  return copy;
}

void fm_estimator_free(fm_estimator *self) { free(self); }

const char *fm_estimator_message(const fm_estimator *self)
{
  return self ? self->message : "no estimator (NULL)";
}

FMI_DEFINE_OPTION_ACCESSORS(fm_estimator, fm_estimator, FM_TABLE_ESTIMATOR)
