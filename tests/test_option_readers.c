/* Which methods read which options (the table's declarations, and the
 * result's getter), and the RMS variant of the isotropic normalisation. */
#include <string.h>

#include "test.h"
#include "internal.h"

/* The k-th of the '|'-separated names of list into buf; 0 past the end. */
static int nth_name(const char *list, int k, char *buf, size_t size)
{
  size_t n;
  for (; k > 0; k--) {
    list = strchr(list, '|');
    if (!list)
      return 0;
    list++;
  }
  n = strcspn(list, "|");
  if (n == 0 || n >= size)
    return 0;
  memcpy(buf, list, n);
  buf[n] = '\0';
  return 1;
}

/* Every declaration names methods that exist (a misspelt one would refuse
 * the option for the method meant), every option is read by some method,
 * and the listing agrees with fm_options_read_by for every method of the
 * table, those added later too. */
static void declarations_name_methods(void)
{
  const char *methods = fm_options_values(
      FM_TABLE_ESTIMATOR, (size_t)fm_options_find(FM_TABLE_ESTIMATOR,
                                                  "method"));
  size_t i, count = fm_options_count(FM_TABLE_ESTIMATOR);
  char name[64];
  int k;
  for (i = 0; i < count; i++) {
    const char *option = fm_options_name(FM_TABLE_ESTIMATOR, i);
    const char *list = fm_options_methods(FM_TABLE_ESTIMATOR, i);
    int readers = 0;
    CHECK(list != NULL);
    for (k = 0; nth_name(list, k, name, sizeof name); k++) {
      if (fm_options_read_by(option, name) != 1)
        fprintf(stderr, "option %s declares '%s', no method\n", option, name);
      CHECK(fm_options_read_by(option, name) == 1);
    }
    for (k = 0; nth_name(methods, k, name, sizeof name); k++) {
      int read = fm_options_read_by(option, name);
      CHECK(read == 0 || read == 1);
      readers += read;
      if (list[0] == '\0')
        CHECK(read == 1);
    }
    CHECK(readers > 0);
  }
  CHECK(fm_options_methods(FM_TABLE_ESTIMATOR, count) == NULL);
  CHECK(strcmp(fm_options_methods(FM_TABLE_SYNTH, 0), "") == 0);
}

static void read_by_answers(void)
{
  CHECK(fm_options_read_by("criterion", "nonlinear") == 1);
  CHECK(fm_options_read_by("criterion", "ransac") == 0);
  CHECK(fm_options_read_by("criterion", "8point") == 0);
  CHECK(fm_options_read_by("threshold", "ransac") == 1);
  CHECK(fm_options_read_by("threshold", "lmeds") == 0);
  CHECK(fm_options_read_by("seed", "8point") == 0);
  CHECK(fm_options_read_by("normalization", "ransac") == 0);
  CHECK(fm_options_read_by("normalization", "8point") == 1);
  CHECK(fm_options_read_by("method", "rank2") == 1);
  CHECK(fm_options_read_by("rank-tolerance", "lmeds") == 1);
  /* A prefix of a listed method is not that method. */
  CHECK(fm_options_read_by("enforce-rank2", "8point") == 1);
  CHECK(fm_options_read_by("enforce-rank2", "8poin") == -1);
  CHECK(fm_options_read_by("no-such-option", "8point") == -1);
  CHECK(fm_options_read_by("criterion", "no-such-method") == -1);
  CHECK(fm_options_read_by(NULL, "8point") == -1);
  CHECK(fm_options_read_by("criterion", NULL) == -1);
}

/* The estimator accepts an option its method ignores; the result tells. */
static void result_reports_what_was_read(void)
{
  static const double x1[] = {10, 20, 300, 40, 50, 260, 400, 380, 120, 200,
                              330, 150, 80, 420, 250, 90, 500, 300};
  static const double x2[] = {14, 25, 296, 47, 58, 254, 395, 389, 126, 204,
                              330, 158, 90, 423, 252, 99, 497, 311};
  fm_estimator *e = fm_estimator_new();
  fm_result *r = NULL;
  CHECK_STATUS(fm_estimator_set_string(e, "method", "8point"), FM_OK);
  CHECK_STATUS(fm_estimator_set_string(e, "criterion", "reprojection"),
               FM_OK);
  CHECK_STATUS(fm_estimate(e, 9, x1, x2, &r), FM_OK);
  CHECK(fm_result_option_read(r, "criterion") == 0);
  CHECK(fm_result_option_read(r, "normalization") == 1);
  CHECK(fm_result_option_read(r, "enforce-rank2") == 1);
  CHECK(fm_result_option_read(r, "seed") == 0);
  CHECK(fm_result_option_read(r, "nonsense") == -1);
  CHECK(fm_result_option_read(NULL, "criterion") == -1);
  fm_result_free(r);
  fm_estimator_free(e);
}

/* By hand: (1, 0), (-1, 0), (0, 3), (0, -3) have centroid 0 and distances
 * 1, 1, 3, 3: mean 2, RMS sqrt(5). Scaled to mean sqrt(2): s = sqrt(2) / 2;
 * to RMS sqrt(2): s = sqrt(2 / 5). Shifted by (7, -2), T's last column is
 * -s (7, -2). */
static void rms_normalization_by_hand(void)
{
  static const double x[] = {8, -2, 6, -2, 7, 1, 7, -5};
  fmi_point_stats st;
  double T[9];
  fmi_point_stats_compute(4, x, &st);
  CHECK_STATUS(fmi_normalization(FMI_NORM_ISOTROPIC_RMS, &st, T), FM_OK);
  CHECK_NEAR(T[0], sqrt(0.4), 1e-15);
  CHECK_NEAR(T[4], sqrt(0.4), 1e-15);
  CHECK_NEAR(T[1], 0, 0);
  CHECK_NEAR(T[3], 0, 0);
  CHECK_NEAR(T[2], -7 * sqrt(0.4), 1e-14);
  CHECK_NEAR(T[5], 2 * sqrt(0.4), 1e-14);
  CHECK_NEAR(T[8], 1, 0);
  CHECK_STATUS(fmi_normalization(FMI_NORM_ISOTROPIC, &st, T), FM_OK);
  CHECK_NEAR(T[0], sqrt(2.0) / 2, 1e-15);
}

/* The 8-point F with normalization isotropic-rms is the F of the points
 * mapped by that T by hand, solved without normalisation and mapped back
 * (F = T2^T Fn T1), and differs from the mean-distance scaling's. */
static void rms_normalization_in_the_estimate(void)
{
  static const double x1[] = {10, 20, 300, 40, 50, 260, 400, 380, 120, 200,
                              330, 150, 80, 420, 250, 90};
  static const double x2[] = {14, 25, 296, 47, 58, 254, 395, 389, 126, 204,
                              330, 158, 90, 423, 252, 99};
  double u1[16], u2[16], T1[9], T2[9], F[9], Fn[9], Fmean[9], G[9], T2t[9];
  double diff = 0;
  fmi_point_stats st1, st2;
  fm_estimator *e = fm_estimator_new();
  fm_result *r = NULL;
  int i;
  fmi_point_stats_compute(8, x1, &st1);
  fmi_point_stats_compute(8, x2, &st2);
  fmi_normalization(FMI_NORM_ISOTROPIC_RMS, &st1, T1);
  fmi_normalization(FMI_NORM_ISOTROPIC_RMS, &st2, T2);
  for (i = 0; i < 8; i++) {
    u1[2 * i] = T1[0] * x1[2 * i] + T1[2];
    u1[2 * i + 1] = T1[4] * x1[2 * i + 1] + T1[5];
    u2[2 * i] = T2[0] * x2[2 * i] + T2[2];
    u2[2 * i + 1] = T2[4] * x2[2 * i + 1] + T2[5];
  }
  fm_estimator_set_string(e, "method", "8point");
  fm_estimator_set_string(e, "normalization", "none");
  CHECK_STATUS(fm_estimate(e, 8, u1, u2, &r), FM_OK);
  fm_result_get_F(r, Fn);
  fm_result_free(r);
  fmi_transpose3(T2, T2t);
  fmi_mul3(T2t, Fn, G);
  fmi_mul3(G, T1, G);
  fm_normalize_F(G, G);
  fm_estimator_set_string(e, "normalization", "isotropic-rms");
  CHECK_STATUS(fm_estimate(e, 8, x1, x2, &r), FM_OK);
  fm_result_get_F(r, F);
  CHECK(strcmp(fm_result_normalization(r), "isotropic-rms") == 0);
  fm_result_free(r);
  fm_estimator_set_string(e, "normalization", "isotropic");
  CHECK_STATUS(fm_estimate(e, 8, x1, x2, &r), FM_OK);
  fm_result_get_F(r, Fmean);
  fm_result_free(r);
  for (i = 0; i < 9; i++) {
    CHECK_NEAR(F[i], G[i], 1e-12);
    diff = fmax(diff, fabs(F[i] - Fmean[i]));
  }
  CHECK(diff > 1e-9);
  fm_estimator_free(e);
}

/* Eight matches with the 8-point F that MATLAB computes from them (six
 * digits, as quoted in COLMAP's tests): with the RMS scaling of COLMAP and
 * MATLAB libfm gives that F to the digits quoted; the mean-distance
 * scaling of the review and OpenCV gives another F, 1e-3 away. */
static void matlab_reference_with_rms_scaling(void)
{
  static const double x1[] = {1.839035, 1.924743, 0.543582, 0.375221,
                              0.473240, 0.142522, 0.964910, 0.598376,
                              0.102388, 0.140092, 15.994343, 9.622164,
                              0.285901, 0.430055, 0.091150, 0.254594};
  static const double x2[] = {1.002114, 1.129644, 1.521742, 1.846002,
                              1.084332, 0.275134, 0.293328, 0.588992,
                              0.839509, 0.087290, 1.779735, 1.116857,
                              0.878616, 0.602447, 0.642616, 1.028681};
  double matlab[9] = {-0.217859, 0.419282, -0.0343075, -0.0717941, 0.0451643,
                      0.0216073, 0.248062, -0.429478, 0.0221019};
  double F[9], rms = 0, mean = 0;
  fm_estimator *e = fm_estimator_new();
  fm_result *r = NULL;
  int i;
  fm_normalize_F(matlab, matlab);
  fm_estimator_set_string(e, "method", "8point");
  fm_estimator_set_string(e, "normalization", "isotropic-rms");
  CHECK_STATUS(fm_estimate(e, 8, x1, x2, &r), FM_OK);
  fm_result_get_F(r, F);
  fm_result_free(r);
  for (i = 0; i < 9; i++)
    rms = fmax(rms, fabs(F[i] - matlab[i]));
  fm_estimator_set_string(e, "normalization", "isotropic");
  CHECK_STATUS(fm_estimate(e, 8, x1, x2, &r), FM_OK);
  fm_result_get_F(r, F);
  fm_result_free(r);
  for (i = 0; i < 9; i++)
    mean = fmax(mean, fabs(F[i] - matlab[i]));
  CHECK(rms < 2e-6);
  CHECK(mean > 5e-4);
  fm_estimator_free(e);
}

int main(void)
{
  declarations_name_methods();
  read_by_answers();
  result_reports_what_was_read();
  rms_normalization_by_hand();
  rms_normalization_in_the_estimate();
  matlab_reference_with_rms_scaling();
  return test_finish("test_option_readers");
}
