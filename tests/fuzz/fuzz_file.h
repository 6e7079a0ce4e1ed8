/* The parsers read files: each input is written to one temporary file per
 * process, rewritten for every run. */
#ifndef FM_FUZZ_FILE_H
#define FM_FUZZ_FILE_H

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

#include "fuzz_input.h"

static char fuzz_file_path[64];

static void fuzz_file_remove(void)
{
  remove(fuzz_file_path);
}

/* The path of this process's file, made at the first call: in memory
 * (/dev/shm) where the system has it, as the disk is ten times slower. */
static inline const char *fuzz_file_write(const uint8_t *data, size_t size)
{
  char *path = fuzz_file_path;
  FILE *f;
  if (!path[0]) {
    snprintf(path, sizeof fuzz_file_path, "%s/fm-fuzz-%ld.txt",
             access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp",
             (long)getpid());
    atexit(fuzz_file_remove);
  }
  f = fopen(path, "wb");
  FUZZ_ASSERT(f != NULL);
  FUZZ_ASSERT(fwrite(data, 1, size, f) == size);
  FUZZ_ASSERT(fclose(f) == 0);
  return path;
}

#endif /* FM_FUZZ_FILE_H */
