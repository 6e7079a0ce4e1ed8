/* fdiff: the distance between two fundamental matrices (Sect. 4.1 of
 * Zhang's review), read from files of three lines. */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli_common.h"

static const char *const prog = "fdiff";

static void usage(FILE *out)
{
  fprintf(out,
          "usage: fdiff --width W --height H [OPTIONS] F1 F2\n"
          "Prints the distance between the fundamental matrices in the files\n"
          "F1 and F2 (three lines of three numbers each, x2^T F x1 = 0; '-'\n"
          "reads one of them from standard input), as Zhang's review defines\n"
          "it (Sect. 4.1): the mean distance, in pixels, of points drawn in\n"
          "both images and corresponding exactly under one F to their\n"
          "epipolar lines under the other, both ways. Prints the mean, the\n"
          "standard deviation and the largest of the distances on one line.\n"
          "\n"
          "Options:\n"
          "  --width W, --height H\n"
          "              size of image 1, pixels (required)\n"
          "  --width2 W, --height2 H\n"
          "              size of image 2 (default: that of image 1)\n"
          "  --samples N points drawn each way, in [1, %lld] (default %d,\n"
          "              the review's)\n"
          "  --seed S    seed of the random points, in [0, 9007199254740991]\n"
          "              (default 0)\n"
          "  --json      print the result as JSON\n"
          "  --help      print this help and exit\n"
          "  --version   print the version and exit\n"
          "\nExit status: 0 success, 1 the distance is not defined (F = 0, or\n"
          "the epipolar lines of one F miss the other image), 2 bad command\n"
          "line, 3 unreadable or malformed input, 4 the output could not be\n"
          "written. See fdiff(1).\n",
          FM_FDIFF_MAX_SAMPLES, FM_FDIFF_SAMPLES);
}

typedef struct run_options {
  const char *paths[2];
  double size1[2], size2[2];
  long long samples, seed;
  int json;
} run_options;

/* A positive finite number of pixels, in decimal notation (strtod would
 * also take leading blanks, hexadecimal, "inf" and "nan"). */
static int parse_size(const char *name, const char *text, double *v)
{
  char *end;
  errno = 0;
  *v = strtod(text, &end);
  if (end == text || *end != '\0' || errno == ERANGE || !isfinite(*v) ||
      !(*v > 0) || strspn(text, "0123456789.eE+-") != strlen(text) ||
      !strchr("0123456789.", text[0])) {
    cli_error(prog, "option --%s needs a positive number of pixels, not '%s'",
              name, text);
    return 0;
  }
  return 1;
}

/* An integer in [lo, hi], digits only. */
static int parse_integer(const char *name, const char *text, long long lo,
                         long long hi, long long *v)
{
  char *end;
  errno = 0;
  *v = strtoll(text, &end, 10);
  if (end == text || *end != '\0' || errno == ERANGE || *v < lo || *v > hi ||
      strspn(text, "0123456789") != strlen(text)) {
    cli_error(prog, "option --%s needs an integer in [%lld, %lld], not '%s'",
              name, lo, hi, text);
    return 0;
  }
  return 1;
}

/* Handles argv[*i] if it is a value option; returns 1 when it was, 0 when
 * it is another argument, -1 after an error. */
static int value_option(int argc, char **argv, int *i, run_options *opts)
{
  static const char *const sizes[4] = {"width", "height", "width2",
                                       "height2"};
  double *targets[4];
  const char *value = NULL;
  int k, got;
  targets[0] = &opts->size1[0];
  targets[1] = &opts->size1[1];
  targets[2] = &opts->size2[0];
  targets[3] = &opts->size2[1];
  for (k = 0; k < 4; k++)
    if ((got = cli_value_option(prog, sizes[k], "a number of pixels", argc,
                                argv, i, &value)) != 0)
      return got < 0 ? -1 : parse_size(sizes[k], value, targets[k]) ? 1 : -1;
  if ((got = cli_value_option(prog, "samples", "a number", argc, argv, i,
                              &value)) != 0)
    return got < 0 ? -1 : parse_integer("samples", value, 1,
                                        FM_FDIFF_MAX_SAMPLES, &opts->samples)
                              ? 1 : -1;
  if ((got = cli_value_option(prog, "seed", "a number", argc, argv, i,
                              &value)) != 0)
    return got < 0 ? -1 : parse_integer("seed", value, 0,
                                        9007199254740991LL, &opts->seed)
                              ? 1 : -1;
  return 0;
}

/* The positional arguments: two files, at most one of them "-". */
static int add_path(const char *arg, run_options *opts)
{
  if (opts->paths[1]) {
    cli_error(prog, "more than two files ('%s')", arg);
    return 0;
  }
  opts->paths[opts->paths[0] ? 1 : 0] = arg;
  return 1;
}

/* Parses the command line; returns -1 to go on, or the exit code. */
static int parse_args(int argc, char **argv, run_options *opts)
{
  int i = 1, got;
  while (i < argc) {
    const char *arg = argv[i];
    if ((got = value_option(argc, argv, &i, opts)) != 0) {
      if (got < 0)
        return CLI_EXIT_USAGE;
      continue;
    }
    if ((got = cli_standard_flag(prog, arg, usage)) >= 0)
      return got;
    if ((got = cli_flag_option(prog, "json", arg)) != 0) {
      if (got < 0)
        return CLI_EXIT_USAGE;
      opts->json = 1;
    } else if (strcmp(arg, "--") == 0) {
      while (++i < argc)
        if (!add_path(argv[i], opts))
          return CLI_EXIT_USAGE;
      break;
    } else if (arg[0] == '-' && strcmp(arg, "-") != 0) {
      cli_error(prog, "unknown option '%s' (see fdiff --help)", arg);
      return CLI_EXIT_USAGE;
    } else if (!add_path(arg, opts)) {
      return CLI_EXIT_USAGE;
    }
    i++;
  }
  if (!opts->paths[1]) {
    cli_error(prog, "two files of F are needed (see fdiff --help)");
    return CLI_EXIT_USAGE;
  }
  if (strcmp(opts->paths[0], "-") == 0 && strcmp(opts->paths[1], "-") == 0) {
    cli_error(prog, "only one of the two F can be read from standard input");
    return CLI_EXIT_USAGE;
  }
  if (!(opts->size1[0] > 0) || !(opts->size1[1] > 0)) {
    cli_error(prog, "the size of image 1 is needed: --width W --height H");
    return CLI_EXIT_USAGE;
  }
  if (!(opts->size2[0] > 0))
    opts->size2[0] = opts->size1[0];
  if (!(opts->size2[1] > 0))
    opts->size2[1] = opts->size1[1];
  return -1;
}

static void print_json(FILE *out, const run_options *opts, double mean,
                       double spread, double max)
{
  fprintf(out, "{\n  \"version\": \"%s\",\n", fm_version_string());
  fputs("  \"convention\": \"x2^T F x1 = 0\",\n  \"fdiff\": ", out);
  cli_json_number(out, mean);
  fputs(",\n  \"spread\": ", out);
  cli_json_number(out, spread);
  fputs(",\n  \"max\": ", out);
  cli_json_number(out, max);
  fprintf(out, ",\n  \"samples\": %lld,\n  \"distances\": %lld,\n"
          "  \"seed\": %lld,\n  \"size1\": ", opts->samples,
          4 * opts->samples, opts->seed);
  cli_json_array(out, 2, opts->size1);
  fputs(",\n  \"size2\": ", out);
  cli_json_array(out, 2, opts->size2);
  fputs("\n}\n", out);
}

static int run(const run_options *opts)
{
  double F[2][9], mean, spread, max;
  fm_status status;
  int k;
  for (k = 0; k < 2; k++) {
    double unit[9];
    if (!cli_read_F(prog, opts->paths[k], F[k]))
      return CLI_EXIT_INPUT;
    if (fm_normalize_F(F[k], unit) != FM_OK) {
      cli_error(prog, "%s: F is zero: it has no epipolar geometry",
                strcmp(opts->paths[k], "-") == 0 ? "<stdin>"
                                                 : opts->paths[k]);
      return CLI_EXIT_FAILURE;
    }
  }
  status = fm_fdiff(F[0], F[1], opts->size1, opts->size2, opts->samples,
                    opts->seed, &mean, &spread, &max);
  if (status == FM_EINVAL) {
    /* The arguments were checked: only the sizes can be at fault. */
    cli_error(prog, "the image sizes are too large: the distances overflow");
    return CLI_EXIT_USAGE;
  }
  if (status != FM_OK) {
    cli_error(prog, "%s", status == FM_EDEGENERATE
                              ? "the distance is not defined: the epipolar "
                                "lines of one F (almost) never cross the "
                                "other image"
                              : fm_status_string(status));
    return CLI_EXIT_FAILURE;
  }
  if (opts->json)
    print_json(stdout, opts, mean, spread, max);
  else
    printf("%.6g %.6g %.6g\n", mean, spread, max);
  return CLI_EXIT_OK;
}

int main(int argc, char **argv)
{
  run_options opts;
  int code;
  memset(&opts, 0, sizeof opts);
  opts.samples = FM_FDIFF_SAMPLES;
  code = parse_args(argc, argv, &opts);
  if (code < 0)
    code = run(&opts);
  if (!cli_close_output(prog, stdout, "<stdout>") && code == CLI_EXIT_OK)
    code = CLI_EXIT_OUTPUT;
  return code;
}
