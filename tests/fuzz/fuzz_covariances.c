/* libFuzzer target: the covariance-file parser of fmatrix (read_covariances,
 * private to the tool, hence the tool's source is compiled in here with its
 * main renamed) on arbitrary bytes, for a number of matches taken from the
 * input's first byte. Either the file is refused, or it had exactly that
 * many rows and every covariance is positive definite. */
int fmatrix_main(int argc, char **argv);
#define main fmatrix_main
#include "../../cli/fmatrix.c"
#undef main

#include "fuzz_file.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  double *cov1 = NULL, *cov2 = NULL;
  size_t n, i;
  const char *path;
  if (size == 0)
    return 0;
  n = data[0] % 16;
  path = fuzz_file_write(data + 1, size - 1);
  if (read_covariances(path, n, &cov1, &cov2)) {
    for (i = 0; i < n; i++) {
      FUZZ_ASSERT(positive_definite(cov1 + 3 * i));
      FUZZ_ASSERT(positive_definite(cov2 + 3 * i));
    }
  }
  free(cov1);
  free(cov2);
  return 0;
}
