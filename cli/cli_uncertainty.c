/* The uncertainty of a result (option uncertainty, Sect. 3.8) in the
 * fmatrix outputs: the JSON member and the verbose lines, and a progress
 * line for the statistical runs. */
#define _POSIX_C_SOURCE 200112L
#include <math.h>
#include <string.h>
#include <unistd.h>

#include "cli_common.h"

static const char *status_name(fm_epipole_status status)
{
  switch (status) {
  case FM_EPIPOLE_FINITE:
    return "finite";
  case FM_EPIPOLE_NEAR_INFINITY:
    return "near-infinity";
  case FM_EPIPOLE_AT_INFINITY:
    return "at-infinity";
  default:
    return "none";
  }
}

/* One epipole: status, covariances and 95 % ellipse (null unless finite). */
static void json_epipole(FILE *out, const fm_result *r, int image)
{
  double c[4], h[9], centre[2], axes[2], angle;
  fm_status finite = fm_result_get_epipole_covariance(r, image, c);
  fprintf(out, "      \"image%d\": {\"status\": \"%s\", \"covariance\": ",
          image, status_name(fm_result_epipole_status(r, image)));
  if (finite == FM_OK) {
    const double row0[2] = {c[0], c[1]}, row1[2] = {c[2], c[3]};
    fputc('[', out);
    cli_json_array(out, 2, row0);
    fputs(", ", out);
    cli_json_array(out, 2, row1);
    fputc(']', out);
  } else {
    fputs("null", out);
  }
  fputs(", \"homogeneous_covariance\": ", out);
  fm_result_get_epipole_covariance_homogeneous(r, image, h);
  cli_json_matrix3(out, h);
  fputs(", \"ellipse\": ", out);
  if (fm_result_epipole_ellipse(r, image, 0.95, centre, axes, &angle) ==
      FM_OK) {
    fputs("{\"probability\": 0.95, \"center\": ", out);
    cli_json_array(out, 2, centre);
    fputs(", \"axes\": ", out);
    cli_json_array(out, 2, axes);
    fputs(", \"angle\": ", out);
    cli_json_number(out, angle);
    fputc('}', out);
  } else {
    fputs("null", out);
  }
  fprintf(out, "}%s\n", image == 1 ? "," : "");
}

void cli_json_uncertainty(FILE *out, const fm_result *r)
{
  double cov[81], mean[9];
  int k;
  fputs("  \"uncertainty\": ", out);
  if (fm_result_get_F_covariance(r, cov, mean) != FM_OK) {
    fputs("null,\n", out);
    return;
  }
  fprintf(out, "{\n    \"method\": \"%s\",\n    \"sigma\": ",
          fm_result_uncertainty(r));
  cli_json_number(out, fm_result_uncertainty_sigma(r));
  fprintf(out, ",\n    \"runs\": %lld,\n    \"failures\": %lld,\n",
          fm_result_uncertainty_runs(r), fm_result_uncertainty_failures(r));
  fputs("    \"F\": {\"covariance\": [", out);
  for (k = 0; k < 9; k++) {
    fputs(k ? ",\n      " : "\n      ", out);
    cli_json_array(out, 9, &cov[9 * k]);
  }
  fputs("],\n      \"mean\": ", out);
  if (fm_result_uncertainty_runs(r) > 0)
    cli_json_matrix3(out, mean);
  else
    fputs("null", out);
  fputs("},\n    \"epipoles\": {\n", out);
  json_epipole(out, r, 1);
  json_epipole(out, r, 2);
  fputs("    }\n  },\n", out);
}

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
              status_name(fm_result_epipole_status(r, image)));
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
