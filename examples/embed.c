/* Embedding libfm in a C program: estimate F from matches read from a file
 * (or from a synthetic scene when no file is given), then use it.
 *
 *   embed [MATCHES]       MATCHES: 'x1 y1 x2 y2' lines, '#' comments
 */
#include <stdio.h>
#include <stdlib.h>

#include <fmatrix.h>

#define MAX_MATCHES 100000

/* Reads up to MAX_MATCHES matches; returns the count, or -1 on error. */
static long read_matches(const char *path, double *x1, double *x2)
{
  FILE *f = fopen(path, "r");
  char line[1024];
  long n = 0;
  if (!f)
    return -1;
  while (fgets(line, sizeof line, f) && n < MAX_MATCHES) {
    if (line[0] == '#' ||
        sscanf(line, "%lf %lf %lf %lf", &x1[2 * n], &x1[2 * n + 1],
               &x2[2 * n], &x2[2 * n + 1]) != 4)
      continue;
    n++;
  }
  fclose(f);
  return n;
}

/* Matches of libfm's synthetic scene: 100 points, 0.5 px noise. */
static long synthetic_matches(double *x1, double *x2)
{
  fm_synth *scene = fm_synth_new();
  long n = -1;
  if (scene && fm_synth_set_int(scene, "n", 100) == FM_OK &&
      fm_synth_set_double(scene, "sigma", 0.5) == FM_OK &&
      fm_synth_generate(scene, x1, x2, NULL, NULL, NULL) == FM_OK)
    n = 100;
  fm_synth_free(scene);
  return n;
}

int main(int argc, char **argv)
{
  double *x1 = malloc(2 * MAX_MATCHES * sizeof *x1);
  double *x2 = malloc(2 * MAX_MATCHES * sizeof *x2);
  fm_estimator *e = fm_estimator_new();
  fm_result *r = NULL;
  double F[9], e1[3], e2[3], rms;
  long n;
  int code = 1;
  fm_status s;

  printf("libfm %s\n", fm_version_string());
  if (!x1 || !x2 || !e)
    goto done;
  n = argc > 1 ? read_matches(argv[1], x1, x2) : synthetic_matches(x1, x2);
  if (n < 0) {
    fprintf(stderr, "embed: cannot read the matches\n");
    goto done;
  }
  /* Options by name: the same names as fmatrix's flags. */
  if (fm_estimator_set_string(e, "method", "rank2") != FM_OK) {
    fprintf(stderr, "embed: %s\n", fm_estimator_message(e));
    goto done;
  }
  s = fm_estimate(e, (size_t)n, x1, x2, &r);
  if (s != FM_OK) {
    fprintf(stderr, "embed: %s: %s\n", fm_status_string(s),
            fm_estimator_message(e));
    goto done;
  }
  fm_result_get_F(r, F);
  fm_result_get_epipoles(r, e1, e2);
  fm_result_residual_stats(r, FM_DISTANCE_SAMPSON, NULL, &rms, NULL);
  printf("F (x2^T F x1 = 0), method %s, %ld matches:\n", fm_result_method(r),
         n);
  printf("  % .6e % .6e % .6e\n  % .6e % .6e % .6e\n  % .6e % .6e % .6e\n",
         F[0], F[1], F[2], F[3], F[4], F[5], F[6], F[7], F[8]);
  if (e2[2] != 0)
    printf("epipole in image 2: (%.2f, %.2f)\n", e2[0] / e2[2], e2[1] / e2[2]);
  else
    printf("epipole in image 2 at infinity, direction (%.4f, %.4f)\n", e2[0],
           e2[1]);
  printf("RMS Sampson distance: %.4f px\n", rms);
  code = 0;
done:
  fm_result_free(r);
  fm_estimator_free(e);
  free(x1);
  free(x2);
  return code;
}
