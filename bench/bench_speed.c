/* Time per call of the estimators (the whole fm_estimate: checks,
 * normalisation, solve, refinement) on synthetic scenes with 0.5 px noise.
 *
 *   bench_speed [SECONDS]    time spent per measurement, default 0.3
 *
 * Each line: method (and criterion/optimizer for nonlinear), n,
 * microseconds per call (the median of 5 measurements, each repeating the
 * call for SECONDS / 5), and the iterations of the last call. */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "fmatrix.h"

static double now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int compare_doubles(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

/* Median over 5 runs of the time per call, in seconds; negative on error.
 * *iterations gets those of the last call. */
static double time_per_call(fm_estimator *e, size_t n, const double *x1,
                            const double *x2, double budget, int *iterations)
{
  double runs[5];
  int k;
  for (k = 0; k < 5; k++) {
    double start = now(), elapsed;
    long calls = 0;
    do {
      fm_result *r = NULL;
      if (fm_estimate(e, n, x1, x2, &r) != FM_OK)
        return -1;
      *iterations = fm_result_iterations(r);
      fm_result_free(r);
      calls++;
      elapsed = now() - start;
    } while (elapsed < budget / 5);
    runs[k] = elapsed / (double)calls;
  }
  qsort(runs, 5, sizeof *runs, compare_doubles);
  return runs[2];
}

int main(int argc, char **argv)
{
  static const struct {
    const char *method, *criterion, *optimizer;
    size_t n;
  } cases[] = {
      {"7point", "", "", 7},          {"8point", "", "", 8},
      {"8point", "", "", 100},        {"8point", "", "", 10000},
      {"8point-fixed", "", "", 100},  {"8point-fixed", "", "", 10000},
      {"rank2", "", "", 100},         {"rank2", "", "", 10000},
      {"nonlinear", "epipolar", "minpack", 100},
      {"nonlinear", "epipolar", "minpack", 10000},
      {"nonlinear", "sampson", "minpack", 100},
      {"nonlinear", "sampson", "minpack", 10000},
      {"nonlinear", "reprojection", "minpack", 100},
      {"nonlinear", "reprojection", "minpack", 10000},
      {"nonlinear", "iterative-linear", "minpack", 100},
      {"nonlinear", "iterative-linear", "minpack", 10000},
      {"nonlinear", "sampson", "nlopt", 100},
      {"nonlinear", "sampson", "nlopt", 10000},
      {"nonlinear", "reprojection", "nlopt", 100},
      {"nonlinear", "reprojection", "nlopt", 10000}};
  double budget = argc > 1 ? atof(argv[1]) : 0.3;
  size_t c, max_n = 10000;
  double *x1 = malloc(2 * max_n * sizeof *x1), *x2 = malloc(2 * max_n * sizeof *x2);
  fm_synth *scene = fm_synth_new();
  if (!x1 || !x2 || !scene || budget <= 0)
    return 1;
  fm_synth_set_int(scene, "n", (long long)max_n);
  fm_synth_set_double(scene, "sigma", 0.5);
  fm_synth_set_int(scene, "seed", 1);
  if (fm_synth_generate(scene, x1, x2, NULL, NULL, NULL) != FM_OK)
    return 1;
  printf("# libfm %s, fm_estimate, default options\n", fm_version_string());
  printf("%-40s %6s %12s %6s\n", "method", "n", "us/call", "iter");
  for (c = 0; c < sizeof cases / sizeof *cases; c++) {
    fm_estimator *e = fm_estimator_new();
    char label[64];
    double t;
    int iterations = 0;
    fm_estimator_set_string(e, "method", cases[c].method);
    if (cases[c].criterion[0]) {
      fm_estimator_set_string(e, "criterion", cases[c].criterion);
      fm_estimator_set_string(e, "optimizer", cases[c].optimizer);
    }
    snprintf(label, sizeof label, "%s%s%s%s%s", cases[c].method,
             cases[c].criterion[0] ? " " : "", cases[c].criterion,
             cases[c].criterion[0] ? "/" : "", cases[c].optimizer);
    t = time_per_call(e, cases[c].n, x1, x2, budget, &iterations);
    if (t < 0) {
      fprintf(stderr, "bench_speed: %s failed: %s\n", cases[c].method,
              fm_estimator_message(e));
      return 1;
    }
    printf("%-40s %6zu %12.1f %6d\n", label, cases[c].n, 1e6 * t, iterations);
    fm_estimator_free(e);
  }
  fm_synth_free(scene);
  free(x1);
  free(x2);
  return 0;
}
