/* Noisy scenes: normalising the coordinates makes the 8-point method
 * accurate (Sect. 3.2.5), and every method stays close to the truth. */
#include "test.h"
#include "scenes.h"
#include "internal.h"

/* Mean error over trials of a method and normalisation. */
static double mean_error(const char *method, const char *norm,
                         scene_kind kind, size_t n, double sigma, int trials)
{
  static scene noisy, clean;
  double total = 0;
  int t;
  for (t = 0; t < trials; t++) {
    fm_result *r = NULL;
    double F[9];
    CHECK(make_scene(&noisy, kind, n, sigma, 0, 1000 + t));
    CHECK(make_scene(&clean, kind, n, 0, 0, 1000 + t));
    CHECK_STATUS(estimate_with(method, norm, n, noisy.x1, noisy.x2, &r),
                 FM_OK);
    if (!r)
      continue;
    fm_result_get_F(r, F);
    total += truth_error(F, &clean);
    fm_result_free(r);
  }
  return total / trials;
}

int main(void)
{
  const double sigmas[3] = {0.5, 1, 2};
  int k;
  for (k = 0; k < 3; k++) {
    double raw = mean_error("8point", "none", SCENE_GENERAL, 50, sigmas[k], 40);
    double iso = mean_error("8point", "isotropic", SCENE_GENERAL, 50,
                            sigmas[k], 40);
    double aff = mean_error("8point", "affine", SCENE_GENERAL, 50, sigmas[k],
                            40);
    printf("sigma %.1f: 8point error none %.3f px, isotropic %.3f px, "
           "affine %.3f px\n", sigmas[k], raw, iso, aff);
    /* The review's point: normalisation wins by a wide margin, and the
     * affine variant is "little different" from the isotropic one. */
    CHECK(iso < 0.5 * raw);
    CHECK(aff < 0.5 * raw);
    CHECK(fabs(aff - iso) < 0.2 * iso);
    /* With normalisation the error is of the order of the noise. */
    CHECK(iso < sigmas[k]);
  }
  {
    double e8 = mean_error("8point", "isotropic", SCENE_FORWARD, 100, 1, 30);
    double ef = mean_error("8point-fixed", "isotropic", SCENE_FORWARD, 100, 1,
                           30);
    double er = mean_error("rank2", "isotropic", SCENE_FORWARD, 100, 1, 30);
    double e7 = mean_error("7point", "isotropic", SCENE_FORWARD, 100, 1, 30);
    printf("forward, sigma 1, n 100: 8point %.3f, 8point-fixed %.3f, rank2 "
           "%.3f, 7point %.3f px\n", e8, ef, er, e7);
    /* The review found the rank-2 method comparable to the 8-point. */
    CHECK(er < 1.5 * e8 && e8 < 1.5 * er);
    CHECK(ef < 2 * e8);
    CHECK(e8 < 1);
    /* The 7-point's two-dimensional null space wastes data. */
    CHECK(e7 > e8);
  }
  return test_finish("test_noise");
}
