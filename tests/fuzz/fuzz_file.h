/* The parsers read files: each input is written to one temporary file per
 * process, rewritten for every run. */
#ifndef FM_FUZZ_FILE_H
#define FM_FUZZ_FILE_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "fuzz_input.h"

/* The path of this process's file, made at the first call. */
static inline const char *fuzz_file_write(const uint8_t *data, size_t size)
{
  static char path[64];
  FILE *f;
  if (!path[0])
    snprintf(path, sizeof path, "/tmp/fm-fuzz-%ld.txt", (long)getpid());
  f = fopen(path, "wb");
  FUZZ_ASSERT(f != NULL);
  FUZZ_ASSERT(fwrite(data, 1, size, f) == size);
  FUZZ_ASSERT(fclose(f) == 0);
  return path;
}

#endif /* FM_FUZZ_FILE_H */
