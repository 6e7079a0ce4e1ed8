/* fmatrix: estimate the fundamental matrix of matches read from a file or
 * standard input, and print it (x2^T F x1 = 0). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "batch.h"
#include "reconstruct.h"
#include "cli_common.h"
#include "json_report.h"

static const char *const prog = "fmatrix";

static void usage(FILE *out)
{
  fprintf(out,
          "usage: fmatrix [OPTIONS] [FILE|-]\n"
          "Estimates the fundamental matrix F of point matches, one\n"
          "'x1 y1 x2 y2' line each (pixels; '#' starts a comment), read from\n"
          "FILE or standard input, and prints F as three lines. Convention:\n"
          "x2^T F x1 = 0; F has unit Frobenius norm, its largest entry > 0.\n"
          "\n"
          "Estimation options (libfm's options table):\n");
  cli_print_table_help(out, FM_TABLE_ESTIMATOR);
  fprintf(out,
          "\nOutput options:\n"
          "  --json      print everything as JSON: F, all solutions, epipoles,\n"
          "              residual statistics and per-match residuals,\n"
          "              condition number, inliers, weights, sigma and the\n"
          "              sampling counts, GRIC of F and of a homography,\n"
          "              options, timing\n"
          "  --verbose   also print a summary (method, epipoles, residuals,\n"
          "              inliers) to standard error\n"
          "  --mask FILE write one line per match, in input order: 1 for an\n"
          "              inlier of F, 0 for an outlier (every match is an\n"
          "              inlier of the non-robust methods)\n"
          "  --covariances FILE\n"
          "              per-match point covariances, pixels^2, one line\n"
          "              'vx1 cxy1 vy1 vx2 cxy2 vy2' per match (method\n"
          "              nonlinear: Mahalanobis distances)\n"
          "  --batch LIST|-\n"
          "              estimate many pairs: LIST holds one pair a line, a\n"
          "              matches file and optionally its own estimation\n"
          "              options; prints one JSON line per pair in the order\n"
          "              of the list (with \"file\" and \"exit_status\", and\n"
          "              \"error\" for a pair that failed), pairs spread over\n"
          "              --threads cores; works under GNU parallel --pipe\n"
          "  --reconstruct\n"
          "              print a projective reconstruction instead of F: the\n"
          "              canonical cameras of F and every match triangulated\n"
          "              (in the JSON: \"reconstruction\")\n"
          "  --triangulation NAME\n"
          "              how --reconstruct triangulates: linear, iterative,\n"
          "              nonlinear or optimal (default optimal)\n"
          "  --help      print this help and exit\n"
          "  --version   print the version and exit\n"
          "\nExit status: 0 success, 1 estimation failed (too few matches,\n"
          "degenerate data), 2 bad command line (or options that do not go\n"
          "together), 3 unreadable or malformed input, 4 the output could\n"
          "not be written. See fmatrix(1).\n");
}

typedef struct run_options {
  const char *path, *covariances, *mask, *batch;
  int json, verbose, reconstruct;
  const char *triangulation;
  unsigned char *given; /* per estimator option: set on the command line */
} run_options;

static fm_status set_estimator(void *e, const char *name, const char *value)
{
  return fm_estimator_set_string(e, name, value);
}

static const char *estimator_message(const void *e)
{
  return fm_estimator_message(e);
}

/* --triangulation names a method and goes with --reconstruct; returns -1
 * to go on, or the exit code. */
static int check_triangulation(run_options *opts)
{
  fm_triangulation method;
  if (!opts->triangulation) {
    opts->triangulation = "optimal";
    return -1;
  }
  if (fm_triangulation_from_name(opts->triangulation, &method) != FM_OK) {
    cli_error(prog, "--triangulation takes linear, iterative, nonlinear or "
              "optimal, not '%s'", opts->triangulation);
    return CLI_EXIT_USAGE;
  }
  if (!opts->reconstruct) {
    cli_error(prog, "--triangulation goes with --reconstruct");
    return CLI_EXIT_USAGE;
  }
  return -1;
}

/* Parses the command line into e and opts; returns -1 to go on, or the exit
 * code to stop with. */
static int parse_args(int argc, char **argv, fm_estimator *e,
                      run_options *opts)
{
  int i = 1;
  while (i < argc) {
    const char *arg = argv[i];
    int k = cli_table_option_index(FM_TABLE_ESTIMATOR, arg);
    int got = cli_parse_table_option(prog, FM_TABLE_ESTIMATOR, e,
                                     set_estimator, estimator_message, argc,
                                     argv, &i);
    if (got < 0)
      return CLI_EXIT_USAGE;
    if (got > 0) {
      opts->given[k] = 1;
      continue;
    }
    if ((got = cli_standard_flag(prog, arg, usage)) >= 0)
      return got;
    got = cli_value_option(prog, "covariances", "a file name", argc, argv, &i,
                           &opts->covariances);
    if (got == 0)
      got = cli_value_option(prog, "mask", "a file name", argc, argv, &i,
                             &opts->mask);
    if (got == 0)
      got = cli_value_option(prog, "batch", "a list file or -", argc, argv,
                             &i, &opts->batch);
    if (got == 0)
      got = cli_value_option(prog, "triangulation", "a method name", argc,
                             argv, &i, &opts->triangulation);
    if (got != 0) {
      if (got < 0)
        return CLI_EXIT_USAGE;
      continue;
    }
    if ((got = cli_flag_option(prog, "json", arg)) != 0) {
      if (got < 0)
        return CLI_EXIT_USAGE;
      opts->json = 1;
    } else if ((got = cli_flag_option(prog, "verbose", arg)) != 0) {
      if (got < 0)
        return CLI_EXIT_USAGE;
      opts->verbose = 1;
    } else if ((got = cli_flag_option(prog, "reconstruct", arg)) != 0) {
      if (got < 0)
        return CLI_EXIT_USAGE;
      opts->reconstruct = 1;
    } else if (strcmp(arg, "--") == 0 && i + 1 < argc && !opts->path) {
      opts->path = argv[++i];
    } else if ((arg[0] != '-' || strcmp(arg, "-") == 0) && !opts->path) {
      opts->path = arg;
    } else if (arg[0] == '-' && strcmp(arg, "-") != 0) {
      cli_error(prog, "unknown option '%s' (see fmatrix --help)", arg);
      return CLI_EXIT_USAGE;
    } else {
      cli_error(prog, "more than one input file ('%s')", arg);
      return CLI_EXIT_USAGE;
    }
    i++;
  }
  if (opts->batch && (opts->path || opts->mask || opts->covariances ||
                      opts->verbose || opts->reconstruct)) {
    cli_error(prog, "--batch takes its files from the list: no FILE, "
              "--mask, --covariances, --verbose or --reconstruct");
    return CLI_EXIT_USAGE;
  }
  if (opts->covariances && strcmp(opts->covariances, "-") == 0 &&
      (!opts->path || strcmp(opts->path, "-") == 0)) {
    cli_error(prog, "the matches and --covariances cannot both come from "
              "standard input");
    return CLI_EXIT_USAGE;
  }
  if (opts->mask && strcmp(opts->mask, "-") == 0) {
    cli_error(prog, "--mask needs a file name, not '-': standard output "
              "carries F");
    return CLI_EXIT_USAGE;
  }
  if (opts->mask && (cli_same_file(opts->mask, opts->path) ||
                     cli_same_file(opts->mask, opts->covariances))) {
    cli_error(prog, "--mask %s is also an input: it would be overwritten",
              opts->mask);
    return CLI_EXIT_USAGE;
  }
  if ((i = check_triangulation(opts)) >= 0)
    return i;
  /* The batch spreads its pairs over option threads, whatever the method. */
  if (opts->batch)
    opts->given[fm_options_find(FM_TABLE_ESTIMATOR, "threads")] = 0;
  return cli_check_options_read(prog, e, opts->given) ? -1 : CLI_EXIT_USAGE;
}


static void reconstruction_member(FILE *out, void *rec)
{
  cli_reconstruction_json(out, rec);
}

/* --json: the fields of the result's report, one top-level field a line,
 * and the reconstruction when there is one. */
static int print_json(FILE *out, const fm_result *r,
                      const cli_reconstruction *rec)
{
  if (!cli_json_report_extra(out, r, 0, rec ? reconstruction_member : NULL,
                             (void *)rec)) {
    cli_error(prog, "out of memory");
    return 0;
  }
  fputc('\n', out);
  return 1;
}

/* Mean, RMS and maximum of a distance over the inliers of r only (those
 * of the robust methods' outliers would hide how well F fits). */
static void print_inlier_residuals(FILE *out, const fm_result *r,
                                   fm_distance distance)
{
  size_t i, k = 0, n = fm_result_match_count(r);
  double *d = malloc((n ? n : 1) * sizeof *d), sum = 0, sum2 = 0, max = 0;
  unsigned char *mask = malloc(n ? n : 1);
  if (d && mask && fm_result_get_residuals(r, distance, d) == FM_OK &&
      fm_result_get_inliers(r, mask) == FM_OK) {
    for (i = 0; i < n; i++)
      if (mask[i]) {
        sum += d[i];
        sum2 += d[i] * d[i];
        max = d[i] > max ? d[i] : max;
        k++;
      }
    if (k > 0)
      fprintf(out, "fmatrix: %s distance of the inliers (px): mean %.6g, "
              "rms %.6g, max %.6g\n", fm_distance_name(distance),
              sum / (double)k, sqrt(sum2 / (double)k), max);
  }
  free(d);
  free(mask);
}

static void print_summary(FILE *out, const fm_result *r)
{
  double e1[3], e2[3];
  int k;
  fm_result_get_epipoles(r, e1, e2);
  fprintf(out, "fmatrix: method %s, normalization %s, %zu matches, %d "
          "solution%s, condition number %.3g\n", fm_result_method(r),
          fm_result_normalization(r), fm_result_match_count(r),
          fm_result_solution_count(r),
          fm_result_solution_count(r) > 1 ? "s" : "",
          fm_result_condition_number(r));
  fprintf(out, "fmatrix: epipoles (homogeneous) e1 = (%.6g, %.6g, %.6g), "
          "e2 = (%.6g, %.6g, %.6g)\n", e1[0], e1[1], e1[2], e2[0], e2[1],
          e2[2]);
  if (fm_result_criterion(r)[0])
    fprintf(out, "fmatrix: criterion %s by %s: %s after %d iterations (%d "
            "evaluations, %d map switches), cost %.6g -> %.6g px^2\n",
            fm_result_criterion(r), fm_result_optimizer(r),
            fm_status_string(fm_result_termination(r)),
            fm_result_iterations(r), fm_result_evaluations(r),
            fm_result_map_switches(r), fm_result_initial_cost(r),
            fm_result_cost(r));
  for (k = 1; k < FM_DISTANCE_COUNT; k++) {
    double mean, rms, max;
    fm_result_residual_stats(r, (fm_distance)k, &mean, &rms, &max);
    fprintf(out, "fmatrix: %s distance (px): mean %.6g, rms %.6g, max %.6g\n",
            fm_distance_name((fm_distance)k), mean, rms, max);
  }
  if (!isnan(fm_result_sigma(r))) { /* a robust method */
    fprintf(out, "fmatrix: inliers %zu of %zu, sigma %.6g px, %lld subsamples "
            "drawn, %lld degenerate%s%s\n", fm_result_inlier_count(r),
            fm_result_match_count(r), fm_result_sigma(r), fm_result_samples(r),
            fm_result_degenerate_samples(r),
            fm_result_stop_reason(r)[0] ? ", stopped: " : "",
            fm_result_stop_reason(r));
    for (k = 1; k < 3; k++)
      print_inlier_residuals(out, r, (fm_distance)k);
  }
  cli_print_uncertainty(out, r);
  {
    double gric_F, gric_H, sigma;
    fm_result_get_gric(r, &gric_F, &gric_H, &sigma);
    if (isnan(gric_F) || isnan(gric_H))
      fprintf(out, "fmatrix: GRIC: F and a homography not compared (fewer "
              "than 8 matches to weigh, noise beyond any feature matcher's, "
              "or no homography through the matches)\n");
    else
      fprintf(out, "fmatrix: GRIC F %.6g, homography %.6g (sigma %.3g px): "
              "the matches are better explained by %s\n", gric_F, gric_H,
              sigma, fm_result_prefers_homography(r) ? "a homography" : "F");
  }
}

/* Writes the inlier mask of r to path, one 0/1 line per match. */
static int write_mask(const char *path, const fm_result *r)
{
  size_t i, n = fm_result_match_count(r);
  unsigned char *mask = malloc(n ? n : 1);
  FILE *f;
  if (!mask) {
    cli_error(prog, "out of memory");
    return 0;
  }
  fm_result_get_inliers(r, mask);
  if (!(f = cli_open_output(prog, path))) {
    free(mask);
    return 0;
  }
  for (i = 0; i < n; i++)
    fprintf(f, "%d\n", mask[i] != 0);
  free(mask);
  return cli_close_output(prog, f, path);
}

/* A 2x2 covariance (var_x, cov_xy, var_y) is positive definite when both
 * variances are positive and the correlation |cov_xy| / sqrt(var_x var_y)
 * is below 1. Evaluated as |cov_xy| / sqrt(var_x) / sqrt(var_y), no
 * product over- or underflows: variances of 1e-300 or 1e200 are valid. */
static int positive_definite(const double c[3])
{
  return c[0] > 0 && c[2] > 0 && fabs(c[1]) / sqrt(c[0]) / sqrt(c[2]) < 1;
}

/* Both covariances of a line of the covariance file are positive
 * definite. */
static int check_covariance_row(const double *row, char *why, size_t size)
{
  int k;
  for (k = 0; k < 2; k++) {
    const double *c = row + 3 * k;
    if (!positive_definite(c)) {
      snprintf(why, size, "'vx%d cxy%d vy%d' = %g %g %g is not a positive "
               "definite covariance (needs vx%d > 0, vy%d > 0 and cxy%d^2 < "
               "vx%d vy%d)", k + 1, k + 1, k + 1, c[0], c[1], c[2], k + 1,
               k + 1, k + 1, k + 1, k + 1);
      return 0;
    }
  }
  return 1;
}

/* The covariance file: as many rows of 6 as there are matches, split into
 * the two images' n x 3 arrays. */
static int read_covariances(const char *path, size_t n, double **cov1,
                            double **cov2)
{
  double *rows;
  size_t rows_n, i;
  if (!cli_read_numbers(prog, path, 6, "vx1 cxy1 vy1 vx2 cxy2 vy2",
                        check_covariance_row, &rows_n, &rows))
    return 0;
  if (rows_n != n) {
    cli_error(prog, "%s: %zu covariance rows for %zu matches", path, rows_n, n);
    free(rows);
    return 0;
  }
  *cov1 = malloc((n ? 3 * n : 1) * sizeof **cov1);
  *cov2 = malloc((n ? 3 * n : 1) * sizeof **cov2);
  if (!*cov1 || !*cov2) {
    free(rows);
    cli_error(prog, "out of memory");
    return 0;
  }
  for (i = 0; i < 3 * n; i++) {
    (*cov1)[i] = rows[6 * (i / 3) + i % 3];
    (*cov2)[i] = rows[6 * (i / 3) + 3 + i % 3];
  }
  free(rows);
  return 1;
}

static fm_triangulation reconstruction_method(const run_options *opts)
{
  fm_triangulation method = FM_TRIANGULATE_OPTIMAL;
  fm_triangulation_from_name(opts->triangulation, &method);
  return method;
}

/* Reads the matches (and covariances), estimates F and prints it; returns
 * the exit code. */
static int run(fm_estimator *e, const run_options *opts)
{
  double *cov1 = NULL, *cov2 = NULL;
  cli_matches m;
  cli_reconstruction rec;
  fm_result *r = NULL;
  fm_status status;
  int code;
  if (!cli_read_matches(prog, opts->path, &m))
    return CLI_EXIT_INPUT;
  if (opts->covariances &&
      !read_covariances(opts->covariances, m.n, &cov1, &cov2)) {
    free(cov1);
    free(cov2);
    cli_matches_free(&m);
    return CLI_EXIT_INPUT;
  }
  memset(&rec, 0, sizeof rec);
  cli_uncertainty_progress(e, stderr);
  status = fm_estimate_weighted(e, m.n, m.x1, m.x2, cov1, cov2, &r);
  if (status != FM_OK) {
    cli_error(prog, "%s: %s (%s)", opts->path ? opts->path : "<stdin>",
              fm_estimator_message(e), fm_status_string(status));
    /* Options that do not go together are a bad command line. */
    code = status == FM_EINVAL ? CLI_EXIT_USAGE : CLI_EXIT_FAILURE;
  } else if (opts->reconstruct &&
             !cli_reconstruct(prog, opts->path ? opts->path : "<stdin>", r,
                              m.x1, m.x2,
                              reconstruction_method(opts), &rec)) {
    code = CLI_EXIT_FAILURE;
  } else if (opts->mask && !write_mask(opts->mask, r)) {
    /* The mask first: a failed output leaves stdout empty, as failed
     * estimates do, so that a pipeline never takes F without its mask. */
    code = CLI_EXIT_OUTPUT;
  } else {
    double F[9];
    code = CLI_EXIT_OK;
    if (opts->json) {
      if (!print_json(stdout, r, opts->reconstruct ? &rec : NULL))
        code = CLI_EXIT_FAILURE;
    } else if (opts->reconstruct) {
      cli_reconstruction_text(stdout, &rec);
    } else {
      fm_result_get_F(r, F);
      cli_print_matrix3(stdout, F);
    }
    if (opts->verbose)
      print_summary(stderr, r);
    if (opts->verbose && opts->reconstruct)
      cli_reconstruction_summary(stderr, &rec);
    if (fm_result_warning(r)[0])
      fprintf(stderr, "fmatrix: warning: %s: %s\n",
              opts->path ? opts->path : "<stdin>", fm_result_warning(r));
    if (fm_result_termination(r) == FM_STOP_MAXEVAL)
      fprintf(stderr, "fmatrix: warning: %s: the minimisation %s after %d "
              "evaluations; F may not be the minimum (raise "
              "--max-evaluations)\n", opts->path ? opts->path : "<stdin>",
              fm_status_string(FM_STOP_MAXEVAL), fm_result_evaluations(r));
  }
  cli_reconstruction_free(&rec);
  fm_result_free(r);
  free(cov1);
  free(cov2);
  cli_matches_free(&m);
  return code;
}

int main(int argc, char **argv)
{
  fm_estimator *e = fm_estimator_new();
  run_options opts = {NULL, NULL, NULL, NULL, 0, 0, 0, NULL, NULL};
  int code;
  opts.given = calloc(fm_options_count(FM_TABLE_ESTIMATOR), 1);
  if (!e || !opts.given) {
    fm_estimator_free(e);
    free(opts.given);
    cli_error(prog, "out of memory");
    return CLI_EXIT_FAILURE;
  }
  code = parse_args(argc, argv, e, &opts);
  if (code < 0 && opts.batch)
    code = batch_run(prog, opts.batch, e, opts.given);
  else if (code < 0)
    code = run(e, &opts);
  fm_estimator_free(e);
  free(opts.given);
  /* A full disk or a closed standard output is no success; with --batch
   * it is the largest status, whatever the pairs' (their lines are lost). */
  if (!cli_close_output(prog, stdout, "<stdout>") &&
      (code == CLI_EXIT_OK || (opts.batch && code < CLI_EXIT_OUTPUT)))
    code = CLI_EXIT_OUTPUT;
  return code;
}
