/* Status strings, messages and the run-time version. */
#include <stdarg.h>
#include <stdio.h>

#include "internal.h"

#define FMI_STR2(x) #x
#define FMI_STR(x) FMI_STR2(x)

const char *fm_status_string(fm_status status)
{
  switch (status) {
  case FM_CONVERGED: return "converged";
  case FM_STOP_GRADIENT: return "stopped at a stationary point";
  case FM_STOP_MAXEVAL: return "stopped: evaluation limit reached";
  case FM_STOP_PRECISION: return "stopped: no progress possible in floating point";
  case FM_OK: return "success";
  case FM_EINVAL: return "invalid argument";
  case FM_ENOMEM: return "out of memory";
  case FM_ETOOFEW: return "too few matches";
  case FM_ENONFINITE: return "non-finite coordinate";
  case FM_EDEGENERATE: return "degenerate configuration";
  case FM_ENUMERIC: return "numerical failure";
  }
  return "unknown status";
}

const char *fm_version_string(void)
{
  return FMI_STR(FM_VERSION_MAJOR) "." FMI_STR(FM_VERSION_MINOR) "." FMI_STR(
      FM_VERSION_PATCH);
}

int fm_version_number(void) { return FM_VERSION_NUMBER; }

void fmi_message_set(char msg[FMI_MESSAGE_SIZE], const char *fmt, ...)
{
  va_list args;
  va_start(args, fmt);
  vsnprintf(msg, FMI_MESSAGE_SIZE, fmt, args);
  va_end(args);
}
