/* fmsynth: write synthetic matches with a known fundamental matrix. */
#include <stdlib.h>

#include "cli_common.h"

static const char *const prog = "fmsynth";

static void usage(FILE *out)
{
  fprintf(out,
          "usage: fmsynth [OPTIONS]\n"
          "Writes n synthetic matches 'x1 y1 x2 y2' (pixels) of two pinhole\n"
          "cameras viewing random 3D points to standard output, preceded by\n"
          "'#' comment lines holding the options and the true F\n"
          "(x2^T F x1 = 0, unit Frobenius norm, largest entry > 0).\n"
          "\n"
          "Scene options (libfm's options table):\n");
  cli_print_table_help(out, FM_TABLE_SYNTH);
  fprintf(out,
          "\nOutput options:\n"
          "  --F FILE     also write the true F to FILE as three lines\n"
          "  --mask FILE  also write 1 (true match) or 0 (outlier) per match\n"
          "  --help       print this help and exit\n"
          "  --version    print the version and exit\n"
          "\nExit status: 0 success, 1 the scene cannot be generated (the\n"
          "views do not overlap), 2 bad command line (or options that do not\n"
          "go together), 4 an output could not be written. See fmsynth(1).\n");
}

typedef struct run_options {
  const char *F_path, *mask_path;
} run_options;

static fm_status set_synth(void *s, const char *name, const char *value)
{
  return fm_synth_set_string(s, name, value);
}

static const char *synth_message(const void *s) { return fm_synth_message(s); }

static int parse_args(int argc, char **argv, fm_synth *s, run_options *opts)
{
  int i = 1;
  while (i < argc) {
    const char *arg = argv[i];
    int got = cli_parse_table_option(prog, FM_TABLE_SYNTH, s, set_synth,
                                     synth_message, argc, argv, &i);
    if (got < 0)
      return CLI_EXIT_USAGE;
    if (got > 0)
      continue;
    if ((got = cli_standard_flag(prog, arg, usage)) >= 0)
      return got;
    if ((got = cli_value_option(prog, "F", "a file name", argc, argv, &i,
                                &opts->F_path)) == 0)
      got = cli_value_option(prog, "mask", "a file name", argc, argv, &i,
                             &opts->mask_path);
    if (got < 0)
      return CLI_EXIT_USAGE;
    if (got == 0) {
      cli_error(prog, "unknown argument '%s' (see fmsynth --help)", arg);
      return CLI_EXIT_USAGE;
    }
  }
  if (cli_same_file(opts->F_path, opts->mask_path)) {
    cli_error(prog, "--F and --mask name one file: give each its own");
    return CLI_EXIT_USAGE;
  }
  return -1;
}

/* The options as a comment line, so that the file says how it was made. */
static void print_header(FILE *out, const fm_synth *s, const double F[9])
{
  size_t i, count = fm_options_count(FM_TABLE_SYNTH);
  fprintf(out, "# fmsynth (libfm) %s:", fm_version_string());
  for (i = 0; i < count; i++) {
    const char *name = fm_options_name(FM_TABLE_SYNTH, i);
    char value[64];
    fm_synth_get_string(s, name, value, sizeof value);
    fprintf(out, " --%s %s", name, value);
  }
  fprintf(out, "\n# true F (x2^T F x1 = 0):\n");
  for (i = 0; i < 3; i++)
    fprintf(out, "#   % .16e % .16e % .16e\n", F[3 * i], F[3 * i + 1],
            F[3 * i + 2]);
  fprintf(out, "# x1 y1 x2 y2\n");
}

static int write_F(const char *path, const double F[9])
{
  FILE *f = cli_open_output(prog, path);
  if (!f)
    return 0;
  cli_print_matrix3(f, F);
  return cli_close_output(prog, f, path);
}

static int write_mask(const char *path, size_t n, const unsigned char *inlier)
{
  FILE *f = cli_open_output(prog, path);
  size_t i;
  if (!f)
    return 0;
  for (i = 0; i < n; i++)
    fprintf(f, "%d\n", inlier[i]);
  return cli_close_output(prog, f, path);
}

static int generate(fm_synth *s, const run_options *opts)
{
  size_t n = fm_synth_match_count(s), i;
  double *x1 = malloc(2 * n * sizeof *x1), *x2 = malloc(2 * n * sizeof *x2);
  unsigned char *inlier = malloc(n);
  double F[9];
  int code = CLI_EXIT_OK;
  fm_status status;
  if (!x1 || !x2 || !inlier) {
    cli_error(prog, "out of memory for %zu matches", n);
    code = CLI_EXIT_FAILURE;
  } else if ((status = fm_synth_generate(s, x1, x2, inlier, NULL, F)) !=
             FM_OK) {
    cli_error(prog, "%s (%s)", fm_synth_message(s), fm_status_string(status));
    /* Options that do not go together are a bad command line. */
    code = status == FM_EINVAL ? CLI_EXIT_USAGE : CLI_EXIT_FAILURE;
  } else if ((opts->F_path && !write_F(opts->F_path, F)) ||
             (opts->mask_path && !write_mask(opts->mask_path, n, inlier))) {
    code = CLI_EXIT_OUTPUT;
  } else {
    print_header(stdout, s, F);
    for (i = 0; i < n; i++)
      printf("%.17g %.17g %.17g %.17g\n", x1[2 * i], x1[2 * i + 1], x2[2 * i],
             x2[2 * i + 1]);
  }
  free(x1);
  free(x2);
  free(inlier);
  return code;
}

int main(int argc, char **argv)
{
  fm_synth *s = fm_synth_new();
  run_options opts = {NULL, NULL};
  int code;
  if (!s) {
    cli_error(prog, "out of memory");
    return CLI_EXIT_FAILURE;
  }
  code = parse_args(argc, argv, s, &opts);
  if (code < 0)
    code = generate(s, &opts);
  fm_synth_free(s);
  /* A full disk or a closed standard output is no success. */
  if (!cli_close_output(prog, stdout, "<stdout>") && code == CLI_EXIT_OK)
    code = CLI_EXIT_OUTPUT;
  return code;
}
