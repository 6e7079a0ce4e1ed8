/* libFuzzer target: the geometry functions (epipoles, epipolar lines,
 * distances, closest singular matrix, F from cameras and motion,
 * normalisation), the status strings and the result getters' NULL case,
 * with arbitrary doubles. Invariants: a matrix returned as F is finite, of
 * unit norm with its largest entry positive; epipoles are unit vectors. */
#include <math.h>

#include "fmatrix.h"
#include "fuzz_input.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define MAX_POINTS 64

static void take_doubles(fuzz_input *in, double *v, size_t n)
{
  size_t i;
  for (i = 0; i < n; i++)
    v[i] = fuzz_double(in);
}

static void check_F(fm_status st, const double F[9])
{
  double norm = 0, largest = 0;
  int i;
  if (st != FM_OK)
    return;
  for (i = 0; i < 9; i++) {
    FUZZ_ASSERT(isfinite(F[i]));
    norm += F[i] * F[i];
    if (fabs(F[i]) > fabs(largest))
      largest = F[i];
  }
  FUZZ_ASSERT(fabs(sqrt(norm) - 1) < 1e-9 && largest > 0);
}

static void check_unit(const double e[3])
{
  FUZZ_ASSERT(fabs(sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) - 1) < 1e-9);
}

static void points_functions(fuzz_input *in, const double F[9])
{
  double x1[2 * MAX_POINTS], x2[2 * MAX_POINTS], lines[3 * MAX_POINTS];
  double d[MAX_POINTS];
  size_t n = fuzz_byte(in) % (MAX_POINTS + 1);
  take_doubles(in, x1, 2 * n);
  take_doubles(in, x2, 2 * n);
  fm_epipolar_lines(F, fuzz_byte(in) & 1 ? FM_IMAGE_1 : FM_IMAGE_2, n, x1,
                    lines);
  fm_epipolar_lines(F, (fm_image)fuzz_byte(in), n, x1, lines);
  fm_distances(F, (fm_distance)(fuzz_byte(in) % 4), n, x1, x2, d);
  if (n > 0)
    fm_point_line_distance(lines, x2);
  fm_point_line_distance(NULL, x2);
}

static void camera_functions(fuzz_input *in)
{
  double P1[12], P2[12], K1[9], K2[9], R[9], t[3], F[9];
  take_doubles(in, P1, 12);
  take_doubles(in, P2, 12);
  check_F(fm_from_projections(P1, P2, F), F);
  take_doubles(in, K1, 9);
  take_doubles(in, K2, 9);
  take_doubles(in, R, 9);
  take_doubles(in, t, 3);
  check_F(fm_from_motion(K1, K2, R, t, F), F);
}

static void null_result(void)
{
  double F[9], v[1];
  unsigned char mask[1];
  fm_result_get_F(NULL, F);
  FUZZ_ASSERT(fm_result_solution_count(NULL) == 0);
  FUZZ_ASSERT(fm_result_get_solution(NULL, 0, F) == FM_EINVAL);
  FUZZ_ASSERT(fm_result_get_residuals(NULL, FM_DISTANCE_SAMPSON, v) ==
              FM_EINVAL);
  FUZZ_ASSERT(fm_result_get_inliers(NULL, mask) == FM_EINVAL);
  FUZZ_ASSERT(fm_result_match_count(NULL) == 0);
  FUZZ_ASSERT(fm_result_method(NULL)[0] == '\0');
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
  fuzz_input in = fuzz_input_of(data, size);
  double F[9], out[9], e1[3], e2[3];
  int code = (int)fuzz_int(&in);
  FUZZ_ASSERT(fm_status_string((fm_status)code) != NULL);
  take_doubles(&in, F, 9);
  if (fm_epipoles(F, e1, e2) == FM_OK) {
    check_unit(e1);
    check_unit(e2);
  }
  fm_epipoles(F, NULL, NULL);
  check_F(fm_normalize_F(F, out), out);
  if (fm_closest_singular(F, out) == FM_OK)
    check_F(fm_normalize_F(out, out), out);
  points_functions(&in, F);
  camera_functions(&in);
  null_result();
  return 0;
}
