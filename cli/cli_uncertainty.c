/* The uncertainty of a result (option uncertainty, Sect. 3.8) in the
 * fmatrix outputs: the verbose lines (the JSON member is the report's),
 * and a progress line for the statistical runs. */
#define _POSIX_C_SOURCE 200112L
#include <math.h>
#include <string.h>
#include <unistd.h>

#include "cli_common.h"

void cli_print_uncertainty(FILE *out, const fm_result *r)
{
  int image;
  if (fm_result_epipole_status(r, 1) == FM_EPIPOLE_NONE)
    return;
  fprintf(out, "fmatrix: uncertainty %s, sigma %.6g px", fm_result_uncertainty(r),
          fm_result_uncertainty_sigma(r));
  if (fm_result_uncertainty_runs(r) > 0)
    fprintf(out, ", %lld runs, %lld failed", fm_result_uncertainty_runs(r),
            fm_result_uncertainty_failures(r));
  fputc('\n', out);
  for (image = 1; image <= 2; image++) {
    double centre[2], axes[2], angle;
    if (fm_result_epipole_ellipse(r, image, 0.95, centre, axes, &angle) ==
        FM_OK)
      fprintf(out, "fmatrix: e%d 95 %% ellipse: centre (%.6g, %.6g), "
              "semi-axes %.6g, %.6g px, angle %.4g deg\n", image, centre[0],
              centre[1], axes[0], axes[1], angle * 180 / 3.14159265358979);
    else
      fprintf(out, "fmatrix: e%d %s: no bounded ellipse (see the "
              "homogeneous covariance in --json)\n", image,
              fm_epipole_status_name(fm_result_epipole_status(r, image)));
  }
}

/* "\rfmatrix: uncertainty statistical: K of N runs", the line ended with
 * the last run. */
static void show_progress(void *user, long long done, long long total)
{
  FILE *out = user;
  fprintf(out, "\r%s: uncertainty statistical: %lld of %lld runs", "fmatrix",
          done, total);
  if (done == total)
    fputc('\n', out);
  fflush(out);
}

void cli_uncertainty_progress(fm_estimator *e, FILE *err)
{
  char kind[32];
  if (fm_estimator_get_string(e, "uncertainty", kind, sizeof kind) == FM_OK &&
      strcmp(kind, "statistical") == 0 && isatty(fileno(err)))
    fm_estimator_set_progress(e, show_progress, err);
}
