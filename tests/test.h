/* A minimal test harness: each test program runs its checks, prints every
 * failure with file and line, and exits non-zero if any failed. */
#ifndef FM_TEST_H
#define FM_TEST_H

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static int test_failures = 0;
static int test_checks = 0;

#define CHECK(cond)                                                          \
  do {                                                                       \
    test_checks++;                                                           \
    if (!(cond)) {                                                           \
      test_failures++;                                                       \
      fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__,       \
              #cond);                                                        \
    }                                                                        \
  } while (0)

/* |a - b| <= tol, with both values printed on failure. */
#define CHECK_NEAR(a, b, tol)                                                \
  do {                                                                       \
    double a_ = (a), b_ = (b), t_ = (tol);                                   \
    test_checks++;                                                           \
    if (!(fabs(a_ - b_) <= t_)) {                                            \
      test_failures++;                                                       \
      fprintf(stderr, "%s:%d: %s = %.17g, %s = %.17g, differ by %.3g > %g\n", \
              __FILE__, __LINE__, #a, a_, #b, b_, fabs(a_ - b_), t_);        \
    }                                                                        \
  } while (0)

#define CHECK_STATUS(call, expected)                                         \
  do {                                                                       \
    int s_ = (int)(call), e_ = (int)(expected);                              \
    test_checks++;                                                           \
    if (s_ != e_) {                                                          \
      test_failures++;                                                       \
      fprintf(stderr, "%s:%d: %s returned %d, expected %d\n", __FILE__,      \
              __LINE__, #call, s_, e_);                                      \
    }                                                                        \
  } while (0)

static int test_finish(const char *name)
{
  printf("%s: %d checks, %d failed\n", name, test_checks, test_failures);
  return test_failures ? EXIT_FAILURE : EXIT_SUCCESS;
}

#endif /* FM_TEST_H */
