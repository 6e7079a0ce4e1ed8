/* libFuzzer target: the match-file parser of the command-line tools
 * (cli_read_matches) on arbitrary bytes. Either the file is refused, or
 * every value read is a finite normal double (or zero), n of them. */
#define _POSIX_C_SOURCE 200809L
#include <float.h>
#include <math.h>
#include <unistd.h>

#include "cli_common.h"
#include "fuzz_file.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void check_coordinates(size_t n, const double *x)
{
  size_t i;
  for (i = 0; i < 2 * n; i++)
    FUZZ_ASSERT(isfinite(x[i]) && (x[i] == 0 || fabs(x[i]) >= DBL_MIN));
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  cli_matches m;
  const char *path = fuzz_file_write(data, size);
  if (cli_read_matches("fuzz", path, &m)) {
    /* a row takes at least 8 bytes: "0 0 0 0\n" */
    FUZZ_ASSERT(m.n <= size / 7 + 1);
    check_coordinates(m.n, m.x1);
    check_coordinates(m.n, m.x2);
  } else {
    FUZZ_ASSERT(m.n == 0 && m.x1 == NULL && m.x2 == NULL);
  }
  cli_matches_free(&m);
  return 0;
}
