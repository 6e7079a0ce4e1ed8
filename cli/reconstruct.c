/* fmatrix --reconstruct (see reconstruct.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli_common.h"
#include "reconstruct.h"

/* The inlier matches of r, for orienting the cameras; NULL when out of
 * memory. */
static double *inlier_matches(const fm_result *r, const double *x1,
                              const double *x2, size_t *count)
{
  size_t i, n = fm_result_match_count(r), k = 0;
  unsigned char *mask = malloc(n ? n : 1);
  double *in = malloc((n ? n : 1) * 4 * sizeof *in);
  if (!mask || !in || fm_result_get_inliers(r, mask) != FM_OK) {
    free(mask);
    free(in);
    return NULL;
  }
  for (i = 0; i < n; i++)
    if (mask[i]) {
      memcpy(&in[2 * k], &x1[2 * i], 2 * sizeof *in);
      memcpy(&in[2 * (n + k)], &x2[2 * i], 2 * sizeof *in);
      k++;
    }
  /* Image-2 points right after the image-1 ones. */
  memmove(&in[2 * k], &in[2 * n], 2 * k * sizeof *in);
  free(mask);
  *count = k;
  return in;
}

int cli_reconstruct(const char *prog, const char *name, const fm_result *r,
                    const double *x1, const double *x2,
                    fm_triangulation method, cli_reconstruction *out)
{
  size_t n = fm_result_match_count(r), count = 0;
  double F[9], *in = inlier_matches(r, x1, x2, &count);
  fm_status status;
  memset(out, 0, sizeof *out);
  out->method = method;
  out->n = n;
  out->X = malloc((n ? n : 1) * 4 * sizeof *out->X);
  out->errors = malloc((n ? n : 1) * 2 * sizeof *out->errors);
  out->flags = malloc(n ? n : 1);
  if (!in || !out->X || !out->errors || !out->flags) {
    free(in);
    cli_error(prog, "out of memory");
    return 0;
  }
  fm_result_get_F(r, F);
  status = fm_cameras_canonical(F, out->P1, out->P2);
  if (status == FM_OK)
    status = fm_cameras_orient(out->P1, out->P2, count, in, in + 2 * count);
  if (status == FM_OK)
    status = fm_triangulate(out->P1, out->P2, method, n, x1, x2, out->X,
                            out->errors, out->flags);
  free(in);
  if (status != FM_OK) {
    cli_error(prog, "%s: the reconstruction failed (%s)", name,
              fm_status_string(status));
    return 0;
  }
  return 1;
}

void cli_reconstruction_free(cli_reconstruction *rec)
{
  free(rec->X);
  free(rec->errors);
  free(rec->flags);
  memset(rec, 0, sizeof *rec);
}

static void json_camera(FILE *out, const char *name, const double P[12])
{
  int i;
  fprintf(out, "    \"%s\": [", name);
  for (i = 0; i < 3; i++) {
    fputs(i ? ", " : "", out);
    cli_json_array(out, 4, &P[4 * i]);
  }
  fputs("],\n", out);
}

static size_t count_flag(const cli_reconstruction *rec, unsigned flag)
{
  size_t i, count = 0;
  for (i = 0; i < rec->n; i++)
    count += (rec->flags[i] & flag) != 0;
  return count;
}

/* The mean over the matches of the RMS of their two reprojection errors
 * (points that project to infinity left out), pixels; NaN for none. */
static double mean_error(const cli_reconstruction *rec)
{
  double sum = 0;
  size_t i, count = 0;
  for (i = 0; i < rec->n; i++) {
    double a = rec->errors[2 * i], b = rec->errors[2 * i + 1];
    if (isfinite(a) && isfinite(b)) {
      sum += sqrt((a * a + b * b) / 2);
      count++;
    }
  }
  return count ? sum / (double)count : NAN;
}

void cli_reconstruction_json(FILE *out, const cli_reconstruction *rec)
{
  size_t i;
  fputs("\"reconstruction\": {\n    \"triangulation\": ", out);
  cli_json_string(out, fm_triangulation_name(rec->method));
  fputs(",\n    \"frame\": \"canonical: P1 = [I | 0], P2 = [[e2]_x F | e2], "
        "sign of P2 putting the inliers in front of both cameras\",\n", out);
  json_camera(out, "P1", rec->P1);
  json_camera(out, "P2", rec->P2);
  fputs("    \"points\": [", out);
  for (i = 0; i < rec->n; i++) {
    fputs(i ? ", " : "", out);
    cli_json_array(out, 4, &rec->X[4 * i]);
  }
  fputs("],\n    \"reprojection_errors\": [", out);
  for (i = 0; i < rec->n; i++) {
    fputs(i ? ", " : "", out);
    cli_json_array(out, 2, &rec->errors[2 * i]);
  }
  fputs("],\n    \"flags\": [", out);
  for (i = 0; i < rec->n; i++)
    fprintf(out, "%s%u", i ? ", " : "", (unsigned)rec->flags[i]);
  fprintf(out, "],\n    \"at_infinity\": %zu,\n    \"behind\": %zu,\n"
          "    \"undetermined\": %zu,\n    \"mean_reprojection_error\": ",
          count_flag(rec, FM_POINT_AT_INFINITY),
          count_flag(rec, FM_POINT_BEHIND),
          count_flag(rec, FM_POINT_UNDETERMINED));
  cli_json_number(out, mean_error(rec));
  fputs("\n  }", out);
}

static void text_camera(FILE *out, const char *name, const double P[12])
{
  int i;
  fprintf(out, "# %s\n", name);
  for (i = 0; i < 3; i++)
    fprintf(out, "# % .16e % .16e % .16e % .16e\n", P[4 * i], P[4 * i + 1],
            P[4 * i + 2], P[4 * i + 3]);
}

void cli_reconstruction_text(FILE *out, const cli_reconstruction *rec)
{
  size_t i;
  fprintf(out, "# projective reconstruction, triangulation %s\n",
          fm_triangulation_name(rec->method));
  text_camera(out, "P1", rec->P1);
  text_camera(out, "P2", rec->P2);
  fputs("# X Y Z W (homogeneous), reprojection errors in images 1 and 2 "
        "(px), flags (1 at infinity, 2 behind a camera, 4 undetermined)\n",
        out);
  for (i = 0; i < rec->n; i++) {
    const double *X = &rec->X[4 * i];
    fprintf(out, "% .16e % .16e % .16e % .16e %.6g %.6g %u\n", X[0], X[1],
            X[2], X[3], rec->errors[2 * i], rec->errors[2 * i + 1],
            (unsigned)rec->flags[i]);
  }
}

void cli_reconstruction_summary(FILE *out, const cli_reconstruction *rec)
{
  fprintf(out, "fmatrix: reconstruction (%s): %zu points, %zu at infinity, "
          "%zu behind a camera, %zu undetermined, mean reprojection error "
          "%.6g px\n", fm_triangulation_name(rec->method), rec->n,
          count_flag(rec, FM_POINT_AT_INFINITY),
          count_flag(rec, FM_POINT_BEHIND),
          count_flag(rec, FM_POINT_UNDETERMINED), mean_error(rec));
}
