/* Whether two paths name one file: an output that is also an input would
 * be overwritten before (or while) it is read. */
#define _POSIX_C_SOURCE 200809L
#include <string.h>
#include <sys/stat.h>

#include "cli_common.h"

int cli_same_file(const char *a, const char *b)
{
  struct stat sa, sb;
  if (!a || !b)
    return 0;
  if (strcmp(a, b) == 0)
    return 1;
  return stat(a, &sa) == 0 && stat(b, &sb) == 0 && sa.st_dev == sb.st_dev &&
         sa.st_ino == sb.st_ino;
}
