/* fmscore: how well a given fundamental matrix fits given matches — every
 * kind of distance per match, and their statistics. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli_common.h"

static const char *const prog = "fmscore";

static void usage(FILE *out)
{
  fprintf(out,
          "usage: fmscore [OPTIONS] F [FILE|-]\n"
          "Scores the fundamental matrix in the file F (three lines of three\n"
          "numbers, x2^T F x1 = 0) on the matches 'x1 y1 x2 y2' read from\n"
          "FILE or standard input: prints, per match, the distances\n"
          "  algebraic     x2^T F x1 with ||F|| = 1\n"
          "  symmetric     sqrt((d1^2 + d2^2) / 2), pixels ('epipolar')\n"
          "  sampson       the first-order geometric distance, pixels\n"
          "  max-epipolar  max(d1, d2), pixels (OpenCV's FM_RANSAC test)\n"
          "(d1, d2: the distances of x1 and x2 to their epipolar lines),\n"
          "then their mean, RMS, median and maximum as '#' comment lines.\n"
          "\n"
          "Options:\n"
          "  --summary   print the statistics only, one line per distance\n"
          "  --json      print everything as JSON\n"
          "  --help      print this help and exit\n"
          "  --version   print the version and exit\n"
          "\nExit status: 0 success, 1 F is zero, 2 bad command line, 3\n"
          "unreadable or malformed input (or no matches), 4 the output could\n"
          "not be written. See fmscore(1).\n");
}

typedef struct run_options {
  const char *F_path, *path;
  int json, summary;
} run_options;

static int parse_args(int argc, char **argv, run_options *opts)
{
  int i, got;
  for (i = 1; i < argc; i++) {
    const char *arg = argv[i];
    if ((got = cli_standard_flag(prog, arg, usage)) >= 0)
      return got;
    if ((got = cli_flag_option(prog, "json", arg)) != 0) {
      if (got < 0)
        return CLI_EXIT_USAGE;
      opts->json = 1;
    } else if ((got = cli_flag_option(prog, "summary", arg)) != 0) {
      if (got < 0)
        return CLI_EXIT_USAGE;
      opts->summary = 1;
    } else if (arg[0] == '-' && strcmp(arg, "-") != 0) {
      cli_error(prog, "unknown option '%s' (see fmscore --help)", arg);
      return CLI_EXIT_USAGE;
    } else if (!opts->F_path) {
      opts->F_path = arg;
    } else if (!opts->path) {
      opts->path = arg;
    } else {
      cli_error(prog, "more than one matches file ('%s')", arg);
      return CLI_EXIT_USAGE;
    }
  }
  if (!opts->F_path) {
    cli_error(prog, "the file of F is needed (see fmscore --help)");
    return CLI_EXIT_USAGE;
  }
  if (opts->json && opts->summary) {
    cli_error(prog, "--json and --summary do not go together");
    return CLI_EXIT_USAGE;
  }
  if (strcmp(opts->F_path, "-") == 0 &&
      (!opts->path || strcmp(opts->path, "-") == 0)) {
    cli_error(prog, "F and the matches cannot both come from standard input");
    return CLI_EXIT_USAGE;
  }
  return -1;
}

typedef struct stats {
  double mean, rms, median, max;
} stats;

static int compare_doubles(const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* Statistics of |d[0..n-1]| (n >= 1); sorted: n doubles of room. */
static stats statistics(size_t n, const double *d, double *sorted)
{
  stats s = {0, 0, 0, 0};
  size_t i;
  for (i = 0; i < n; i++)
    sorted[i] = fabs(d[i]);
  qsort(sorted, n, sizeof *sorted, compare_doubles);
  s.max = sorted[n - 1];
  /* In units of the largest, so that neither sum overflows. */
  for (i = 0; i < n && s.max > 0; i++) {
    s.mean += sorted[i] / s.max;
    s.rms += (sorted[i] / s.max) * (sorted[i] / s.max);
  }
  s.mean = s.mean / (double)n * s.max;
  s.rms = sqrt(s.rms / (double)n) * s.max;
  s.median = n % 2 ? sorted[n / 2]
                   : sorted[n / 2 - 1] + 0.5 * (sorted[n / 2] -
                                                sorted[n / 2 - 1]);
  return s;
}

static void print_text(FILE *out, const run_options *opts, size_t n,
                       double *const d[FM_DISTANCE_COUNT],
                       const stats st[FM_DISTANCE_COUNT])
{
  const char *mark = opts->summary ? "" : "# ";
  size_t i;
  int k;
  if (!opts->summary) {
    fputs("# per match (x2^T F x1 = 0; pixels but algebraic):", out);
    for (k = 0; k < FM_DISTANCE_COUNT; k++)
      fprintf(out, " %s", fm_distance_name((fm_distance)k));
    fputc('\n', out);
    for (i = 0; i < n; i++)
      for (k = 0; k < FM_DISTANCE_COUNT; k++)
        fprintf(out, "%.9g%c", d[k][i], k < FM_DISTANCE_COUNT - 1 ? ' '
                                                                : '\n');
  }
  fprintf(out, "%sdistance mean rms median max (%zu matches; algebraic: of "
          "|x2^T F x1|)\n", mark, n);
  for (k = 0; k < FM_DISTANCE_COUNT; k++)
    fprintf(out, "%s%s %.6g %.6g %.6g %.6g\n", mark,
            fm_distance_name((fm_distance)k), st[k].mean, st[k].rms,
            st[k].median, st[k].max);
}

/* A distance's name as a JSON key: words joined by '_', as in
 * fmatrix --json and Octave's structs. */
static void json_key(FILE *out, fm_distance k)
{
  const char *p;
  fputc('"', out);
  for (p = fm_distance_name(k); *p; p++)
    fputc(*p == '-' ? '_' : *p, out);
  fputc('"', out);
}

static void print_json(FILE *out, const double F[9], size_t n,
                       double *const d[FM_DISTANCE_COUNT],
                       const stats st[FM_DISTANCE_COUNT])
{
  int k;
  fprintf(out, "{\n  \"version\": \"%s\",\n", fm_version_string());
  fprintf(out, "  \"convention\": \"x2^T F x1 = 0\",\n  \"n\": %zu,\n"
          "  \"F\": ", n);
  cli_json_matrix3(out, F);
  fputs(",\n  \"distances\": {\n", out);
  for (k = 0; k < FM_DISTANCE_COUNT; k++) {
    fputs("    ", out);
    json_key(out, (fm_distance)k);
    fputs(": {\"mean\": ", out);
    cli_json_number(out, st[k].mean);
    fputs(", \"rms\": ", out);
    cli_json_number(out, st[k].rms);
    fputs(", \"median\": ", out);
    cli_json_number(out, st[k].median);
    fputs(", \"max\": ", out);
    cli_json_number(out, st[k].max);
    fputs(", \"per_match\": ", out);
    cli_json_array(out, n, d[k]);
    fprintf(out, "}%s\n", k < FM_DISTANCE_COUNT - 1 ? "," : "");
  }
  fputs("  }\n}\n", out);
}

/* Every distance of the matches m under F, and their statistics; returns
 * the exit code. */
static int score(const run_options *opts, const double F[9],
                 const cli_matches *m)
{
  double *d[FM_DISTANCE_COUNT], *sorted, Fn[9];
  stats st[FM_DISTANCE_COUNT];
  int k, code = CLI_EXIT_OK, ok = 1;
  fm_status status = fm_normalize_F(F, Fn);
  if (status != FM_OK) {
    cli_error(prog, "%s: F is zero: it has no epipolar geometry",
              opts->F_path);
    return CLI_EXIT_FAILURE;
  }
  sorted = malloc(m->n * sizeof *sorted);
  for (k = 0; k < FM_DISTANCE_COUNT; k++)
    ok &= (d[k] = malloc(m->n * sizeof *d[k])) != NULL;
  if (!ok || !sorted) {
    cli_error(prog, "out of memory");
    code = CLI_EXIT_FAILURE;
  } else {
    for (k = 0; k < FM_DISTANCE_COUNT && code == CLI_EXIT_OK; k++) {
      size_t i = 0;
      if (fm_distances(Fn, (fm_distance)k, m->n, m->x1, m->x2, d[k]) ==
          FM_OK)
        for (i = 0; i < m->n && isfinite(d[k][i]); i++)
          ;
      if (i < m->n) {
        /* The statistics would skip or misplace a NaN. */
        cli_error(prog, "%s: match %zu: its %s distance overflows: the "
                  "coordinates are too large", opts->path &&
                  strcmp(opts->path, "-") != 0 ? opts->path : "<stdin>",
                  i + 1, fm_distance_name((fm_distance)k));
        code = CLI_EXIT_INPUT;
      } else {
        st[k] = statistics(m->n, d[k], sorted);
      }
    }
    if (code != CLI_EXIT_OK)
      ;
    else if (opts->json)
      print_json(stdout, Fn, m->n, d, st);
    else
      print_text(stdout, opts, m->n, d, st);
  }
  for (k = 0; k < FM_DISTANCE_COUNT; k++)
    free(d[k]);
  free(sorted);
  return code;
}

static int run(const run_options *opts)
{
  double F[9];
  cli_matches m;
  int code;
  if (!cli_read_F(prog, opts->F_path, F) || !cli_read_matches(prog, opts->path, &m))
    return CLI_EXIT_INPUT;
  if (m.n == 0) {
    cli_error(prog, "%s: no matches to score",
              opts->path && strcmp(opts->path, "-") != 0 ? opts->path
                                                          : "<stdin>");
    code = CLI_EXIT_INPUT;
  } else {
    code = score(opts, F, &m);
  }
  cli_matches_free(&m);
  return code;
}

int main(int argc, char **argv)
{
  run_options opts = {NULL, NULL, 0, 0};
  int code = parse_args(argc, argv, &opts);
  if (code < 0)
    code = run(&opts);
  if (!cli_close_output(prog, stdout, "<stdout>") && code == CLI_EXIT_OK)
    code = CLI_EXIT_OUTPUT;
  return code;
}
