/* The probability that a uniform 7-match subsample is usable and holds
 * only inliers (subsets.c): against an enumeration of every subsample of
 * small sets whose points repeat, and the groups of shared points. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"
#include "test.h"

enum { N_MAX = 14 };

static double x1[2 * N_MAX], x2[2 * N_MAX];
static unsigned char inlier[N_MAX];

static fmi_matches matches(size_t n)
{
  fmi_matches m;
  memset(&m, 0, sizeof m);
  m.n = n;
  m.x1 = x1;
  m.x2 = x2;
  return m;
}

static int same(const double *x, size_t a, size_t b)
{
  return x[2 * a] == x[2 * b] && x[2 * a + 1] == x[2 * b + 1];
}

/* The share of all 7-subsets of the n matches that hold only inliers and
 * no point twice in either image (the images' conflicts taken together,
 * exactly), by enumeration. */
static double enumerated(size_t n)
{
  size_t idx[7], total = 0, good = 0;
  int k;
  for (k = 0; k < 7; k++)
    idx[k] = (size_t)k;
  for (;;) {
    int ok = 1, a, b;
    for (a = 0; a < 7 && ok; a++) {
      ok = inlier[idx[a]];
      for (b = a + 1; b < 7 && ok; b++)
        ok = !same(x1, idx[a], idx[b]) && !same(x2, idx[a], idx[b]);
    }
    total++;
    good += (size_t)ok;
    for (k = 6; k >= 0 && idx[k] == n - 7 + (size_t)k; k--)
      ;
    if (k < 0)
      break;
    idx[k]++;
    for (a = k + 1; a < 7; a++)
      idx[a] = idx[a - 1] + 1;
  }
  return (double)good / (double)total;
}

static size_t count_inliers(size_t n)
{
  size_t i, c = 0;
  for (i = 0; i < n; i++)
    c += inlier[i];
  return c;
}

/* fmi_good_sample_probability of the first n matches against the
 * enumeration. */
static void check_share(size_t n)
{
  fmi_matches m = matches(n);
  fmi_point_groups g;
  double p, exact;
  CHECK_STATUS(fmi_point_groups_init(&g, &m), FM_OK);
  p = fmi_good_sample_probability(&g, inlier, n, count_inliers(n), 7);
  exact = enumerated(n);
  CHECK_NEAR(p, exact, 1e-12 * fmax(exact, 1e-300));
  fmi_point_groups_free(&g);
}

/* Points of image `image` drawn from `distinct` values (so that they
 * repeat), the other image's all distinct. */
static void one_image_repeats(fmi_rng *rng, size_t n, int image,
                              size_t distinct)
{
  size_t i;
  for (i = 0; i < n; i++) {
    double *x = image == 1 ? x1 : x2, *y = image == 1 ? x2 : x1;
    size_t v = (size_t)(fmi_rng_uniform(rng) * (double)distinct);
    x[2 * i] = (double)v;
    x[2 * i + 1] = 0.5 * (double)v;
    y[2 * i] = (double)i;
    y[2 * i + 1] = 100 + (double)i;
    inlier[i] = fmi_rng_uniform(rng) < 0.8;
  }
}

/* Repeats in one image: the product of the two images' shares is then
 * exact. */
static void test_against_enumeration(void)
{
  size_t n;
  int image, trial;
  fmi_rng rng;
  fmi_rng_init(&rng, 5, 0);
  for (n = 7; n <= N_MAX; n++)
    for (image = 1; image <= 2; image++)
      for (trial = 0; trial < 4; trial++) {
        one_image_repeats(&rng, n, image, 3 + (size_t)trial * 3);
        check_share(n);
      }
}

/* Repeats of whole matches only (both images at once): exact too. */
static void test_whole_repeats(void)
{
  size_t n;
  int trial;
  fmi_rng rng;
  fmi_rng_init(&rng, 6, 0);
  for (n = 7; n <= N_MAX; n++)
    for (trial = 0; trial < 4; trial++) {
      size_t i;
      for (i = 0; i < n; i++) {
        size_t v = (size_t)(fmi_rng_uniform(&rng) * (double)(4 + trial * 3));
        x1[2 * i] = (double)v;
        x1[2 * i + 1] = 1;
        x2[2 * i] = 2;
        x2[2 * i + 1] = (double)v;
        inlier[i] = fmi_rng_uniform(&rng) < 0.8;
      }
      check_share(n);
    }
}

/* Distinct points: C(I, 7) / C(n, 7), and no groups are kept. */
static void test_distinct_points(void)
{
  fmi_matches m = matches(12);
  fmi_point_groups g;
  size_t i;
  for (i = 0; i < 12; i++) {
    x1[2 * i] = (double)i;
    x1[2 * i + 1] = 0;
    x2[2 * i] = 0;
    x2[2 * i + 1] = (double)i;
    inlier[i] = i < 9;
  }
  CHECK_STATUS(fmi_point_groups_init(&g, &m), FM_OK);
  CHECK(g.group[0] == NULL && g.group[1] == NULL && g.group[2] == NULL);
  /* C(9, 7) / C(12, 7) = 36 / 792 */
  CHECK_NEAR(fmi_good_sample_probability(&g, inlier, 12, 9, 7), 36.0 / 792,
             1e-15);
  CHECK_NEAR(fmi_good_sample_probability(NULL, NULL, 12, 9, 7), 36.0 / 792,
             1e-15);
  CHECK(fmi_good_sample_probability(&g, inlier, 12, 6, 7) == 0);
  CHECK(fmi_good_sample_probability(NULL, NULL, 12, 12, 7) == 1);
  fmi_point_groups_free(&g);
}

/* -0 and 0 are one point (they compare equal), and so is a point given
 * twice; the group ids follow. */
static void test_groups(void)
{
  fmi_matches m = matches(4);
  fmi_point_groups g;
  double a[8] = {0.0, 1.0, -0.0, 1.0, 2.0, 3.0, 2.0, 3.0};
  double b[8] = {0, 0, 1, 0, 2, 0, 3, 0};
  memcpy(x1, a, sizeof a);
  memcpy(x2, b, sizeof b);
  CHECK_STATUS(fmi_point_groups_init(&g, &m), FM_OK);
  CHECK(g.group[0] != NULL && g.group[1] == NULL);
  if (g.group[0]) {
    CHECK(g.count[0] == 2);
    CHECK(g.group[0][0] == g.group[0][1]);
    CHECK(g.group[0][2] == g.group[0][3]);
    CHECK(g.group[0][0] != g.group[0][2]);
  }
  fmi_point_groups_free(&g);
}

/* The samples needed grow as the usable share falls: 10 inliers of 14
 * whose image-2 points pair up. */
static void test_samples_grow(void)
{
  fmi_matches m = matches(14);
  fmi_point_groups g;
  double plain, paired;
  size_t i;
  for (i = 0; i < 14; i++) {
    x1[2 * i] = (double)i;
    x1[2 * i + 1] = 1;
    x2[2 * i] = (double)(i / 2);
    x2[2 * i + 1] = 2;
    inlier[i] = i < 10;
  }
  CHECK_STATUS(fmi_point_groups_init(&g, &m), FM_OK);
  plain = fmi_good_sample_probability(NULL, NULL, 14, 10, 7);
  paired = fmi_good_sample_probability(&g, inlier, 14, 10, 7);
  /* 5 pairs of inliers: no 7-subset of them avoids a repeat. */
  CHECK(paired == 0 && plain > 0);
  CHECK(fmi_samples_needed_for(paired, 0.99, 1000) == 1000);
  CHECK(fmi_samples_needed_for(plain, 0.99, 1000) ==
        (long long)ceil(log(0.01) / log1p(-plain)));
  fmi_point_groups_free(&g);
}

/* Distinct whole matches: a match repeated exactly counts once, -0 as 0,
 * and a match sharing only one of its points is distinct. */
static void test_distinct_matches(void)
{
  double a[10] = {1, 2, 1, 2, 0.0, 5, -0.0, 5, 1, 2};
  double b[10] = {3, 4, 3, 4, 6, 7, 6, 7, 3, 9};
  CHECK(fmi_distinct_matches(5, a, b) == 3);
  CHECK(fmi_distinct_matches(1, a, b) == 1);
  CHECK(fmi_distinct_matches(2, a, b) == 1);
}

/* One match per point, nearest first: a point whose nearest candidate
 * lost its other point to a nearer match still keeps its next one; of a
 * match listed twice the first stays; a NaN residual ranks last. Then
 * the matches that share a point with an inlier. */
static void test_one_match_per_point(void)
{
  /* A0 and A1 share image 2's point, A1 and B image 1's; C twice; D on
   * its own with a NaN residual; E shares C's image-1 point, unflagged. */
  double a[14] = {0, 0, 1, 0, 1, 0, 7, 7, 7, 7, 9, 9, 7, 7};
  double b[14] = {0, 0, 0, 0, 5, 5, 8, 8, 8, 8, 3, 3, 6, 6};
  double r[7] = {0.5, 0.2, 0.1, 0.3, 0.3, 0, 0.05};
  unsigned char mask[7] = {1, 1, 1, 1, 1, 1, 0}, sharer[7];
  unsigned char kept[7] = {1, 0, 1, 1, 0, 1, 0};
  unsigned char sharers[7] = {0, 1, 0, 0, 1, 0, 1};
  fmi_matches m = matches(7);
  fmi_point_groups g;
  size_t count = 99, i;
  r[5] = NAN;
  memcpy(x1, a, sizeof a);
  memcpy(x2, b, sizeof b);
  CHECK_STATUS(fmi_point_groups_init(&g, &m), FM_OK);
  CHECK_STATUS(fmi_one_match_per_point(&g, r, mask, 7, &count), FM_OK);
  CHECK(count == 4);
  CHECK(memcmp(mask, kept, sizeof kept) == 0);
  CHECK_STATUS(fmi_point_sharers(&g, mask, 7, sharer), FM_OK);
  CHECK(memcmp(sharer, sharers, sizeof sharers) == 0);
  for (i = 0; i < 7; i++)
    if (mask[i] != kept[i] || sharer[i] != sharers[i])
      fprintf(stderr, "match %zu: kept %d (expected %d), sharer %d (%d)\n",
              i, mask[i], kept[i], sharer[i], sharers[i]);
  fmi_point_groups_free(&g);
  /* Without groups (no point repeats) nothing changes. */
  memset(mask, 1, sizeof mask);
  count = 99;
  CHECK_STATUS(fmi_one_match_per_point(NULL, r, mask, 7, &count), FM_OK);
  CHECK(count == 99 && mask[1] == 1 && mask[4] == 1);
  CHECK_STATUS(fmi_point_sharers(NULL, mask, 7, sharer), FM_OK);
  CHECK(sharer[1] == 0 && sharer[6] == 0);
}

/* Independent events: matches linked by shared points are one, however
 * the links run (a 3 x 3 cluster of points each matched to each, a
 * chain), and a match sharing nothing is one. */
static void test_independent_inliers(void)
{
  /* Matches 0-8: image-1 points p0..p2 each with image-2 points q0..q2;
   * 9-10: a chain through image 1, then image 2; 11: alone. */
  fmi_matches m = matches(12);
  fmi_point_groups g;
  unsigned char mask[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};
  size_t i, count = 0;
  for (i = 0; i < 9; i++) {
    x1[2 * i] = (double)(i / 3);
    x1[2 * i + 1] = 0;
    x2[2 * i] = (double)(i % 3);
    x2[2 * i + 1] = 5;
  }
  x1[18] = 20; x1[19] = 0; x2[18] = 30; x2[19] = 5;  /* 9 */
  x1[20] = 21; x1[21] = 0; x2[20] = 30; x2[21] = 5;  /* 10: q of 9 */
  x1[22] = 40; x1[23] = 0; x2[22] = 50; x2[23] = 5;  /* 11 */
  CHECK_STATUS(fmi_point_groups_init(&g, &m), FM_OK);
  CHECK_STATUS(fmi_independent_inliers(&g, mask, NULL, 12, &count), FM_OK);
  CHECK(count == 3);
  /* Linked only through the inliers themselves, the cluster's three
   * (sharing no point) are three events. */
  CHECK_STATUS(fmi_independent_inliers(&g, mask, mask, 12, &count), FM_OK);
  CHECK(count == 5);
  mask[0] = mask[4] = mask[8] = 0;
  CHECK_STATUS(fmi_independent_inliers(&g, mask, NULL, 12, &count), FM_OK);
  CHECK(count == 2);
  fmi_point_groups_free(&g);
  CHECK_STATUS(fmi_independent_inliers(NULL, mask, NULL, 12, &count), FM_OK);
  CHECK(count == 3);
}

int main(void)
{
  test_against_enumeration();
  test_whole_repeats();
  test_distinct_points();
  test_groups();
  test_samples_grow();
  test_distinct_matches();
  test_one_match_per_point();
  test_independent_inliers();
  return test_finish("test_subsets");
}
