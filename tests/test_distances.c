/* The kinds of distance of a match to the epipolar geometry, their names
 * (one vocabulary for every front end) and their relations. */
#include <string.h>

#include "test.h"
#include "scenes.h"
#include "internal.h"

/* Names round-trip; "epipolar" (the criterion of eq. (15)) is the
 * symmetric distance; '_' stands for '-'; nothing else is accepted. */
static void names(void)
{
  fm_distance d;
  int k;
  for (k = 0; k < FM_DISTANCE_COUNT; k++) {
    CHECK_STATUS(fm_distance_from_name(fm_distance_name((fm_distance)k), &d),
                 FM_OK);
    CHECK((int)d == k);
  }
  CHECK(strcmp(fm_distance_name(FM_DISTANCE_MAX_EPIPOLAR), "max-epipolar")
        == 0);
  CHECK_STATUS(fm_distance_from_name("epipolar", &d), FM_OK);
  CHECK(d == FM_DISTANCE_SYMMETRIC);
  CHECK_STATUS(fm_distance_from_name("max_epipolar", &d), FM_OK);
  CHECK(d == FM_DISTANCE_MAX_EPIPOLAR);
  CHECK_STATUS(fm_distance_from_name("Sampson", &d), FM_EINVAL);
  CHECK_STATUS(fm_distance_from_name("max-epipolar-", &d), FM_EINVAL);
  CHECK_STATUS(fm_distance_from_name("", &d), FM_EINVAL);
  CHECK_STATUS(fm_distance_from_name(NULL, &d), FM_EINVAL);
  CHECK_STATUS(fm_distance_from_name("sampson", NULL), FM_EINVAL);
  CHECK(strcmp(fm_distance_name((fm_distance)FM_DISTANCE_COUNT), "") == 0);
  CHECK(strcmp(fm_distance_name((fm_distance)-1), "") == 0);
}

/* max(d1, d2) from the two point-line distances; its relations to the
 * symmetric (their RMS) and Sampson (d1 d2 / sqrt(d1^2 + d2^2)) ones. */
static void relations(void)
{
  scene s;
  double maxd[50], sym[50], sam[50], lines1[150], lines2[150];
  size_t i;
  CHECK(make_scene(&s, SCENE_GENERAL, 50, 2, 0, 3));
  CHECK_STATUS(fm_distances(s.F, FM_DISTANCE_MAX_EPIPOLAR, 50, s.x1, s.x2,
                            maxd), FM_OK);
  CHECK_STATUS(fm_distances(s.F, FM_DISTANCE_SYMMETRIC, 50, s.x1, s.x2, sym),
               FM_OK);
  CHECK_STATUS(fm_distances(s.F, FM_DISTANCE_SAMPSON, 50, s.x1, s.x2, sam),
               FM_OK);
  fm_epipolar_lines(s.F, FM_IMAGE_2, 50, s.x2, lines1);
  fm_epipolar_lines(s.F, FM_IMAGE_1, 50, s.x1, lines2);
  for (i = 0; i < 50; i++) {
    double d1 = fabs(fm_point_line_distance(&lines1[3 * i], &s.x1[2 * i]));
    double d2 = fabs(fm_point_line_distance(&lines2[3 * i], &s.x2[2 * i]));
    double big = d1 > d2 ? d1 : d2;
    CHECK_NEAR(maxd[i], big, 1e-9 * (1 + big));
    CHECK(sym[i] <= maxd[i] * (1 + 1e-12));
    CHECK(maxd[i] <= sqrt(2.0) * sym[i] * (1 + 1e-12));
    CHECK(sam[i] <= maxd[i] * (1 + 1e-12));
  }
}

/* A match at the epipole of image 1: its line in image 2 is undefined,
 * the one in image 1 is not; max-epipolar takes the defined one. */
static void at_an_epipole(void)
{
  /* F = [t]x with t = (3, 2, 1): e1 = e2 = (3, 2). */
  const double F[9] = {0, -1, 2, 1, 0, -3, -2, 3, 0};
  const double x1[2] = {3, 2}, x2[2] = {10, 7};
  double d = -1;
  CHECK_STATUS(fm_distances(F, FM_DISTANCE_MAX_EPIPOLAR, 1, x1, x2, &d),
               FM_OK);
  CHECK(d >= 0 && isfinite(d));
}

/* A NaN or infinite coordinate has no distance (the Sampson distance
 * would be 0: a perfect match); far points keep finite distances, which
 * grow with them. */
static void non_finite_and_far_points(void)
{
  const double F[9] = {0, -1, 2, 1, 0, -3, -2, 3, 0};
  const double x1[4] = {3, 2, NAN, 1}, x2[4] = {10, 7, 4, 4};
  const double inf1[2] = {INFINITY, 1};
  const double far1[2] = {3e100, -1e100}, far2[2] = {-2e100, 5e100};
  double d[2] = {-1, -1}, near, scaled;
  int k;
  for (k = 0; k < FM_DISTANCE_COUNT; k++) {
    CHECK_STATUS(fm_distances(F, (fm_distance)k, 2, x1, x2, d),
                 FM_ENONFINITE);
    CHECK_STATUS(fm_distances(F, (fm_distance)k, 1, inf1, x2, d),
                 FM_ENONFINITE);
    CHECK_STATUS(fm_distances(F, (fm_distance)k, 1, x2, inf1, d),
                 FM_ENONFINITE);
  }
  CHECK(d[0] == -1 && d[1] == -1);
  for (k = 1; k < FM_DISTANCE_COUNT; k++) {
    const double n1[2] = {3, -1}, n2[2] = {-2, 5};
    CHECK_STATUS(fm_distances(F, (fm_distance)k, 1, n1, n2, &near), FM_OK);
    CHECK_STATUS(fm_distances(F, (fm_distance)k, 1, far1, far2, &scaled),
                 FM_OK);
    /* Far from the origin the quadratic terms of F dominate: the
     * distances are about 1e100 times those of (3, -1) <-> (-2, 5). */
    CHECK(isfinite(scaled) && scaled > 1e99 * near * 0.5);
  }
}

/* The results carry the new distance too; an unknown kind is refused
 * whatever the number of matches. */
static void results_and_bad_kinds(void)
{
  scene s;
  fm_result *r = NULL;
  double per[60], direct[60], mean, rms, max;
  size_t i;
  CHECK(make_scene(&s, SCENE_GENERAL, 60, 1, 0, 4));
  CHECK_STATUS(estimate_with("8point", "isotropic", 60, s.x1, s.x2, &r),
               FM_OK);
  CHECK_STATUS(fm_result_get_residuals(r, FM_DISTANCE_MAX_EPIPOLAR, per),
               FM_OK);
  {
    double F[9];
    fm_result_get_F(r, F);
    fm_distances(F, FM_DISTANCE_MAX_EPIPOLAR, 60, s.x1, s.x2, direct);
  }
  for (i = 0; i < 60; i++)
    CHECK_NEAR(per[i], direct[i], 1e-9);
  CHECK_STATUS(fm_result_residual_stats(r, FM_DISTANCE_MAX_EPIPOLAR, &mean,
                                        &rms, &max), FM_OK);
  CHECK(mean > 0.1 && mean <= rms && rms <= max);
  CHECK_STATUS(fm_result_get_residuals(r, (fm_distance)FM_DISTANCE_COUNT,
                                       per), FM_EINVAL);
  CHECK_STATUS(fm_distances(s.F, (fm_distance)FM_DISTANCE_COUNT, 0, NULL,
                            NULL, NULL), FM_EINVAL);
  CHECK_STATUS(fm_distances(s.F, (fm_distance)-1, 60, s.x1, s.x2, per),
               FM_EINVAL);
  fm_result_free(r);
}

int main(void)
{
  names();
  relations();
  at_an_epipole();
  non_finite_and_far_points();
  results_and_bad_kinds();
  return test_finish("test_distances");
}
