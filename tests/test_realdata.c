/* Real image pairs (kusvod2): the normalised 8-point fitted to each pair's
 * hand-verified correspondences explains them to about a pixel, and the
 * default method finds the F of box, a pair dominated by a plane, and of
 * plant, 30 matches, from their tentative matches at every threshold. Skips (exit code 77) when the data
 * folder is absent. Usage: test_realdata DIR */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "test.h"
#include "fmatrix.h"

#define SKIP_CODE 77
#define MAX_POINTS 64
#define MAX_MATCHES 512

/* Reads up to MAX_POINTS "x1 y1 x2 y2" lines; returns the count, -1 when
 * the file cannot be opened. */
static int read_points_max(const char *path, double *x1, double *x2,
                           int most)
{
  FILE *f = fopen(path, "r");
  char line[512];
  int n = 0;
  if (!f)
    return -1;
  while (fgets(line, sizeof line, f) && n < most) {
    double v[4];
    if (line[0] == '#' ||
        sscanf(line, "%lf %lf %lf %lf", &v[0], &v[1], &v[2], &v[3]) != 4)
      continue;
    x1[2 * n] = v[0];
    x1[2 * n + 1] = v[1];
    x2[2 * n] = v[2];
    x2[2 * n + 1] = v[3];
    n++;
  }
  fclose(f);
  return n;
}

static int read_points(const char *path, double *x1, double *x2)
{
  return read_points_max(path, x1, x2, MAX_POINTS);
}

static int same_point(const double *x, int i, int j)
{
  return x[2 * i] == x[2 * j] && x[2 * i + 1] == x[2 * j + 1];
}

/* 1 when no two matches flagged in mask share a point in either image. */
static int one_match_per_point(int n, const double *x1, const double *x2,
                               const unsigned char *mask)
{
  int i, j;
  for (i = 0; i < n; i++)
    for (j = i + 1; mask[i] && j < n; j++)
      if (mask[j] && (same_point(x1, i, j) || same_point(x2, i, j)))
        return 0;
  return 1;
}

/* The runs of the default method on the n matches x1, x2 at the nt
 * thresholds and seeds 0 .. seeds - 1 whose F misses the ng verified
 * points g1, g2 by more than limit px (mean symmetric distance). A run
 * that refuses the matches (with a message: the data are marginal) counts
 * among them. Every run's inliers must hold one match per point (these
 * matches are tentative: several per point). */
static int count_misses(const char *pair, int n, const double *x1,
                        const double *x2, int ng, const double *g1,
                        const double *g2, const double *thresholds, int nt,
                        int seeds, double limit)
{
  static unsigned char mask[MAX_MATCHES / 2];
  double F[9], d[MAX_POINTS];
  int k, seed, i, above = 0;
  for (k = 0; k < nt; k++)
    for (seed = 0; seed < seeds; seed++) {
      fm_estimator *e = fm_estimator_new();
      fm_result *r = NULL;
      double mean = 0;
      fm_estimator_set_double(e, "threshold", thresholds[k]);
      fm_estimator_set_int(e, "seed", seed);
      if (fm_estimate(e, (size_t)n, x1, x2, &r) != FM_OK) {
        printf("%s, threshold %g px, seed %d: refused: %s\n", pair,
               thresholds[k], seed, fm_estimator_message(e));
        CHECK(*fm_estimator_message(e) != '\0');
        above++;
        fm_estimator_free(e);
        continue;
      }
      fm_result_get_F(r, F);
      CHECK_STATUS(fm_result_get_inliers(r, mask), FM_OK);
      CHECK(one_match_per_point(n, x1, x2, mask));
      CHECK_STATUS(fm_distances(F, FM_DISTANCE_SYMMETRIC, (size_t)ng, g1, g2,
                                d), FM_OK);
      for (i = 0; i < ng; i++)
        mean += d[i] / ng;
      printf("%s, threshold %g px, seed %d: mean symmetric distance of the "
             "verified points %.2f px\n", pair, thresholds[k], seed, mean);
      above += !(mean <= limit);
      fm_result_free(r);
      fm_estimator_free(e);
    }
  return above;
}

/* The matches (x1, x2: MAX_MATCHES doubles each, up to MAX_MATCHES / 2
 * matches) and verified points (g1, g2: 2 * MAX_POINTS doubles each) of
 * pair into *n and *ng; 0 when the files cannot be read. */
static int read_pair(const char *dir, const char *pair, double *x1,
                     double *x2, int *n, double *g1, double *g2, int *ng)
{
  char path[1024];
  snprintf(path, sizeof path, "%s/%s.matches", dir, pair);
  *n = read_points_max(path, x1, x2, MAX_MATCHES / 2);
  snprintf(path, sizeof path, "%s/%s.gt", dir, pair);
  *ng = read_points(path, g1, g2);
  return *n >= 8 && *ng >= 9;
}

static const double every_threshold[] = {0.5, 1, 2, 3};

/* count_misses of pair as its file lists the matches, at thresholds 0.5,
 * 1, 2 and 3 px; -1 when the files cannot be read. */
static int runs_above(const char *dir, const char *pair, int seeds,
                      double limit)
{
  static double x1[MAX_MATCHES], x2[MAX_MATCHES];
  double g1[2 * MAX_POINTS], g2[2 * MAX_POINTS];
  int n, ng;
  if (!read_pair(dir, pair, x1, x2, &n, g1, g2, &ng))
    return -1;
  return count_misses(pair, n, x1, x2, ng, g1, g2, every_threshold, 4, seeds,
                      limit);
}

/* The matches in another order: a Fisher-Yates shuffle driven by
 * xorshift64 from a fixed seed (the library must not depend on the order,
 * and a check on one order may hold by chance). */
static void shuffle_matches(int n, double *x1, double *x2, uint64_t seed)
{
  uint64_t s = seed * UINT64_C(0x9E3779B97F4A7C15) + 1;
  int i;
  for (i = n - 1; i > 0; i--) {
    int j, c;
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    j = (int)(s % (uint64_t)(i + 1));
    for (c = 0; c < 2; c++) {
      double t = x1[2 * i + c];
      x1[2 * i + c] = x1[2 * j + c];
      x1[2 * j + c] = t;
      t = x2[2 * i + c];
      x2[2 * i + c] = x2[2 * j + c];
      x2[2 * j + c] = t;
    }
  }
}

/* count_misses of pair over `orders` shuffles of its matches at the nt
 * thresholds, seeds 0 .. 9; -1 when the files cannot be read. */
static int runs_above_over_orders(const char *dir, const char *pair,
                                  int orders, const double *thresholds,
                                  int nt, double limit)
{
  static double x1[MAX_MATCHES], x2[MAX_MATCHES];
  double g1[2 * MAX_POINTS], g2[2 * MAX_POINTS];
  int n, ng, order, above = 0;
  if (!read_pair(dir, pair, x1, x2, &n, g1, g2, &ng))
    return -1;
  for (order = 1; order <= orders; order++) {
    shuffle_matches(n, x1, x2, (uint64_t)order);
    above += count_misses(pair, n, x1, x2, ng, g1, g2, thresholds, nt, 10,
                          limit);
  }
  return above;
}

/* box: most matches lie on the box's faces, the rest on the background
 * with noise several times theirs. At thresholds below that noise a
 * plain search keeps the faces and a few background matches, an F about
 * 65 px off the verified points; the default method must not. */
static void box_at_every_threshold(const char *dir)
{
  CHECK(runs_above(dir, "box", 3, 5.0) == 0);
}

/* plant: 30 matches, half of them sharing a point with another (tentative
 * matches), and 7-point samples of its inliers far from their F: the
 * search must count only the samples that can succeed and give the
 * runner-up of a batch its chance, and the a-contrario test must not take
 * the other candidates for the inliers' points for chance matches. Of 40
 * runs, fewer than a quarter may miss (the stopping rule that took every
 * sample as usable lost 18). At 0.5 and 1 px the first search's fit is
 * often a plane with a few matches off it, about 5 px off the verified
 * points, and a later search at a band twice as wide finds the pair's F
 * (1.4 px) when the widening heeds the noise of the fits of the search
 * between, kept or not (one of chance inliers, say): over 20 orders of the
 * matches, at most a quarter of the 400 runs at those thresholds may miss
 * by more than 3 px (heeding the kept fit's noise alone missed 37 %). */
static void plant_at_every_threshold(const char *dir)
{
  static const double small[] = {0.5, 1};
  int above = runs_above(dir, "plant", 10, 5.0);
  int above3 = runs_above_over_orders(dir, "plant", 20, small, 2, 3.0);
  printf("plant: %d of 40 runs above 5 px; over 20 orders at 0.5 and 1 px, "
         "%d of 400 above 3 px\n", above, above3);
  CHECK(above >= 0 && above < 10);
  CHECK(above3 >= 0 && 4 * above3 <= 400);
}

/* booksh: at a threshold well above the matches' noise, the score of the
 * first search lets near false matches in and prefers an F about 20 px off
 * the verified points; the default method must still find the pair's F. */
static void booksh_wide_threshold(const char *dir)
{
  static double x1[2 * MAX_MATCHES], x2[2 * MAX_MATCHES];
  double g1[2 * MAX_POINTS], g2[2 * MAX_POINTS], d[MAX_POINTS], F[9];
  double mean = 0;
  char path[1024];
  fm_estimator *e;
  fm_result *r = NULL;
  int n, ng, i;
  snprintf(path, sizeof path, "%s/booksh.matches", dir);
  n = read_points_max(path, x1, x2, MAX_MATCHES);
  snprintf(path, sizeof path, "%s/booksh.gt", dir);
  ng = read_points(path, g1, g2);
  CHECK(n > 30 && ng >= 9);
  if (!(n > 30 && ng >= 9))
    return;
  e = fm_estimator_new();
  fm_estimator_set_double(e, "threshold", 10);
  CHECK_STATUS(fm_estimate(e, (size_t)n, x1, x2, &r), FM_OK);
  if (r) {
    fm_result_get_F(r, F);
    CHECK_STATUS(fm_distances(F, FM_DISTANCE_SYMMETRIC, (size_t)ng, g1, g2,
                              d), FM_OK);
    for (i = 0; i < ng; i++)
      mean += d[i] / ng;
    printf("booksh, threshold 10 px: mean symmetric distance of the "
           "verified points %.2f px\n", mean);
    CHECK(mean < 5.0);
  }
  fm_result_free(r);
  fm_estimator_free(e);
}

int main(int argc, char **argv)
{
  char path[1024], name[128];
  FILE *index;
  double total = 0;
  int pairs = 0;
  if (argc < 2) {
    fprintf(stderr, "usage: test_realdata DIR\n");
    return 2;
  }
  snprintf(path, sizeof path, "%s/index.tsv", argv[1]);
  if (!(index = fopen(path, "r"))) {
    printf("test_realdata: %s not found, skipped\n", path);
    return SKIP_CODE;
  }
  while (fscanf(index, "%127s%*[^\n]", name) == 1) {
    double x1[2 * MAX_POINTS], x2[2 * MAX_POINTS], mean = 0;
    fm_estimator *e;
    fm_result *r = NULL;
    int n;
    if (strcmp(name, "name") == 0)
      continue; /* header */
    snprintf(path, sizeof path, "%s/%s.gt", argv[1], name);
    n = read_points(path, x1, x2);
    CHECK(n >= 9);
    e = fm_estimator_new();
    CHECK_STATUS(fm_estimator_set_string(e, "method", "8point"), FM_OK);
    CHECK_STATUS(fm_estimate(e, (size_t)n, x1, x2, &r), FM_OK);
    if (r) {
      fm_result_residual_stats(r, FM_DISTANCE_SYMMETRIC, &mean, NULL, NULL);
      printf("%-10s %2d points: mean symmetric epipolar distance %.3f px\n",
             name, n, mean);
      CHECK(mean < 3.0);
      total += mean;
      pairs++;
    }
    fm_result_free(r);
    fm_estimator_free(e);
  }
  fclose(index);
  CHECK(pairs == 16);
  box_at_every_threshold(argv[1]);
  plant_at_every_threshold(argv[1]);
  booksh_wide_threshold(argv[1]);
  if (pairs) {
    printf("average over %d pairs: %.3f px\n", pairs, total / pairs);
    CHECK(total / pairs < 1.2);
  }
  return test_finish("test_realdata");
}
