/* Plane-and-parallax hypotheses for method ransac (after DEGENSAC, Chum,
 * Werner and Matas 2005). When most matches lie on one scene plane,
 * 7-point samples drawn from it give wrong F that still explain the plane,
 * and the sampling rarely draws the few off-plane matches that fix F.
 * Here the dominant homography H is found by its own sampling, and F is
 * completed from it: every F compatible with H is [e2]x H, and e2 is where
 * the lines through H x1 and x2 of two off-plane matches meet. */
#include <math.h>
#include <string.h>

#include "internal.h"

/* A plane matters when it holds at least half of the matches (DEGENSAC's
 * concern: 7-point samples with 5 or more points on it). 4-point samples
 * find such a plane with probability 0.99 after log(0.01) /
 * log(1 - 0.5^4) = 72 draws. Then the parallax pairs, scored with early
 * exits. Streams apart from those of the 7-point sampling. */
#define FMI_PLANE_SAMPLES 72
/* The 4-point samples are scored on every k-th match, about this many in
 * all: a share near one half is then known to within 1.6 % (binomial
 * standard error), and the best homography is counted on every match. */
#define FMI_PLANE_SUBSET 1000
#define FMI_PARALLAX_SAMPLES 500
#define FMI_PLANE_STREAM UINT64_C(0x504c000000000000)
#define FMI_PARALLAX_STREAM UINT64_C(0x5041000000000000)
#define FMI_CHECK_STREAM UINT64_C(0x4348000000000000)
#define FMI_CHANCE_STREAM UINT64_C(0x4341000000000000)

/* The DLT rows of one match u1 -> u2. */
static void dlt_rows(const double u1[2], const double u2[2], double a[2][9])
{
  double r0[9] = {-u1[0], -u1[1], -1, 0, 0, 0, u2[0] * u1[0], u2[0] * u1[1],
                  u2[0]};
  double r1[9] = {0, 0, 0, -u1[0], -u1[1], -1, u2[1] * u1[0], u2[1] * u1[1],
                  u2[1]};
  memcpy(a[0], r0, sizeof r0);
  memcpy(a[1], r1, sizeof r1);
}

/* Rows of the DLT system of one match u1 -> u2 added to M += a a^T. */
static void add_dlt_rows(const double u1[2], const double u2[2], double M[81])
{
  double a[2][9];
  int r, i, j;
  dlt_rows(u1, u2, a);
  for (r = 0; r < 2; r++)
    for (j = 0; j < 9; j++)
      for (i = 0; i < 9; i++)
        M[i + 9 * j] += a[r][i] * a[r][j];
}

/* H (normalised coordinates, u2 = H u1) fitting the matches idx[0..k-1]
 * in the least-squares sense of the DLT (through normal equations: the
 * coordinates are normalised, and the system has 9 unknowns); 0 when they
 * do not determine it. */
/* H through 4 matches exactly: the null vector of their 8 x 9 system. */
static int homography_4(const fmi_matches *m, const size_t idx[4],
                        double H[9])
{
  double A[8][9];
  int pivot[8], r, col;
  for (r = 0; r < 4; r++) {
    double u1[2], u2[2];
    fmi_match_u(m, idx[r], u1, u2);
    dlt_rows(u1, u2, &A[2 * r]);
  }
  if (fmi_row_reduce9(A, 8, pivot) < 8)
    return 0;
  for (col = 0, r = 0; col < 9 && r < 8 && pivot[r] == col; col++, r++)
    ;
  fmi_null_vector9(A, 8, pivot, col, H);
  return 1;
}

int fmi_fit_homography(const fmi_matches *m, const size_t *idx, size_t k,
                       double H[9])
{
  double M[81] = {0}, s[9], Vt[81];
  size_t i;
  int j;
  if (k == 4)
    return homography_4(m, idx, H);
  for (i = 0; i < k; i++) {
    double u1[2], u2[2];
    fmi_match_u(m, idx[i], u1, u2);
    add_dlt_rows(u1, u2, M);
  }
  if (fmi_svd9(M, s, Vt) != FM_OK || !(s[7] > 1e-12 * s[0]))
    return 0;
  for (j = 0; j < 9; j++)
    H[j] = Vt[8 + 9 * j];
  return 1;
}

/* Squared image-2 transfer error |x2 - H x1|^2 of match i, pixels^2. */
static double transfer_error2(const fmi_matches *m, const double H[9],
                              size_t i)
{
  double p1[2], p2[2], w, dx, dy;
  fmi_match_u(m, i, p1, p2);
  w = H[6] * p1[0] + H[7] * p1[1] + H[8];
  if (w == 0)
    return HUGE_VAL;
  dx = (H[0] * p1[0] + H[1] * p1[1] + H[2]) / w - p2[0];
  dy = (H[3] * p1[0] + H[4] * p1[1] + H[5]) / w - p2[1];
  return (dx * dx + dy * dy) / (m->s2 * m->s2);
}

/* The marginal score of H over every stride-th of the matches
 * pool[0..count-1] (all when pool is NULL), or HUGE_VAL as soon as it
 * exceeds bound or more than most_outside of them lie beyond threshold;
 * *outside counts those. */
static double homography_score(const fmi_matches *m, const double H[9],
                               const size_t *pool, size_t count,
                               size_t stride, double threshold, double bound,
                               size_t most_outside, size_t *outside)
{
  double sum = 0;
  size_t k;
  *outside = 0;
  for (k = 0; k < count; k += stride) {
    double e2 = transfer_error2(m, H, pool ? pool[k] : k);
    *outside += !(e2 < threshold * threshold);
    sum += fmi_marginal_loss(e2, threshold);
    if (sum > bound || *outside > most_outside)
      return HUGE_VAL;
  }
  return sum;
}

/* A step coprime to count near count over the golden ratio: position
 * k step mod count visits each of count positions once, in an order
 * unrelated to how the input is sorted, so that a prefix of the visit is
 * a fair sample of the matches. */
static size_t scramble_step(size_t count)
{
  size_t step = (size_t)(0.6180339887498949 * (double)count) | 1, a, b, t;
  for (;; step++) {
    for (a = count, b = step; b != 0; t = a % b, a = b, b = t)
      ;
    if (a == 1)
      return step;
  }
}

/* The early rejection of a homography that cannot hold a share `share`
 * of the visited matches: on a fair prefix of j of them the count within
 * threshold is binomial, and one FMI_PLANE_SLACK standard errors below
 * j share at j = 32, 64, ... (up to 256) rejects it; a plane holding the
 * share fails so with probability below 1e-4 at each check. Most 4-point
 * samples of a scene without a dominant plane are rejected within the
 * first 32 matches instead of scoring hundreds. */
#define FMI_PLANE_SLACK 4.0
static int may_hold(const fmi_matches *m, const double H[9], size_t visited,
                    size_t stride, double threshold, double share)
{
  size_t step = scramble_step(visited), j, inside = 0, position = 0;
  size_t last = visited < 256 ? visited : 256;
  if (!(share > 0 && share < 1))
    return 1;
  for (j = 1; j <= last; j++) {
    inside += transfer_error2(m, H, position * stride) <
              threshold * threshold;
    position = (position + step) % visited;
    if ((j & (j - 1)) == 0 && j >= 32 &&
        (double)inside < share * (double)j -
                             FMI_PLANE_SLACK *
                                 sqrt((double)j * share * (1 - share)))
      return 0;
  }
  return 1;
}

/* Every how many matches of count the plane samples are scored. */
static size_t subset_stride(size_t count)
{
  return count > FMI_PLANE_SUBSET ? count / FMI_PLANE_SUBSET : 1;
}

static void draw_indices(fmi_rng *rng, size_t n, const size_t *from,
                         size_t *idx, int k)
{
  int a = 0, b;
  while (a < k) {
    size_t pick = (size_t)(fmi_rng_uniform(rng) * (double)n);
    size_t i = from ? from[pick < n ? pick : n - 1] : (pick < n ? pick : n - 1);
    for (b = 0; b < a && idx[b] != i; b++)
      ;
    if (b == a)
      idx[a++] = i;
  }
}

/* The dominant homography of m by `samples` draws of 4 matches, scored
 * on a subset of about FMI_PLANE_SUBSET, then refitted to its inliers;
 * *held gets its inlier count. Returns 0 when none holding at least
 * `least` matches was found (a sample stops being scored as soon as it
 * cannot reach that many). */
int fmi_dominant_homography(const fmi_matches *m, double threshold,
                            size_t samples, uint64_t seed, size_t least,
                            size_t *pool, double H[9], size_t *held)
{
  double best = HUGE_VAL, G[9];
  size_t stride = subset_stride(m->n), visited = (m->n + stride - 1) / stride;
  size_t k, outside, count, i, most_outside;
  double need = (double)least / (double)stride;
  int found = 0;
  /* Three binomial standard errors of slack for a subset's count. */
  if (stride > 1)
    need -= 3 * sqrt(need);
  most_outside = need > 0 && (double)visited > need
                     ? visited - (size_t)need : visited;
  for (k = 0; k < samples; k++) {
    size_t idx[4];
    double score;
    fmi_rng rng;
    fmi_rng_init(&rng, seed, FMI_PLANE_STREAM + k);
    draw_indices(&rng, m->n, NULL, idx, 4);
    if (!fmi_fit_homography(m, idx, 4, G) ||
        !may_hold(m, G, visited, stride, threshold, need / (double)visited))
      continue;
    score = homography_score(m, G, NULL, m->n, stride, threshold, best,
                             most_outside, &outside);
    if (score < best) {
      best = score;
      memcpy(H, G, sizeof G);
      found = 1;
    }
  }
  if (!found)
    return 0;
  for (i = 0, count = 0; i < m->n; i++)
    if (transfer_error2(m, H, i) < threshold * threshold)
      pool[count++] = i;
  if (count >= 4 && fmi_fit_homography(m, pool, count, G) &&
      homography_score(m, G, NULL, m->n, 1, threshold, HUGE_VAL, m->n,
                       &outside) < homography_score(m, H, NULL, m->n, 1,
                                                    threshold, HUGE_VAL,
                                                    m->n, &i)) {
    memcpy(H, G, sizeof G);
    count = m->n - outside;
  }
  *held = count;
  return 1;
}

static void cross(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

/* F = [e2]x H with e2 on the line through H x1 and x2 of both matches. */
static void complete_from_parallax(const fmi_matches *m, const double H[9],
                                   size_t a, size_t b, double F[9])
{
  double l[2][3], e2[3], S[9];
  size_t pair[2] = {a, b};
  int k;
  for (k = 0; k < 2; k++) {
    double p1[3], p2[3], q[3];
    fmi_match_u(m, pair[k], p1, p2);
    p1[2] = p2[2] = 1;
    fmi_mul3v(H, p1, q);
    cross(q, p2, l[k]);
  }
  cross(l[0], l[1], e2);
  fmi_skew(e2, S);
  fmi_mul3(S, H, F);
}

int fmi_plane_parallax(const fmi_matches *m, const fmi_score_config *score,
                       uint64_t seed, size_t least, double *scratch,
                       size_t *pool, fmi_hypothesis *out)
{
  double H[9], transfer = score->threshold * sqrt(2.0), best;
  size_t off = 0, i, k, held;
  fmi_score_config full = *score;
  int found = 0;
  full.sprt_A = 0;
  if (least > m->n ||
      !fmi_dominant_homography(m, transfer, FMI_PLANE_SAMPLES, seed, least,
                               pool, H, &held) ||
      held < least)
    return 0;
  for (i = 0; i < m->n; i++)
    if (!(transfer_error2(m, H, i) < transfer * transfer))
      pool[off++] = i;
  if (off < 2)
    return 0;
  /* e2 is a robust fit of its own to the matches off the plane, free of
   * the threshold: the pair whose F has the least median Sampson residual
   * over them (LMedS, Sect. 3.7.2). Off the plane the noise may be well
   * above the plane's, and a threshold set for the plane would miss it. */
  best = HUGE_VAL;
  for (k = 0; k < FMI_PARALLAX_SAMPLES; k++) {
    size_t idx[2], j;
    double F[9], median;
    fmi_rng rng;
    fmi_rng_init(&rng, seed, FMI_PARALLAX_STREAM + k);
    draw_indices(&rng, off, pool, idx, 2);
    complete_from_parallax(m, H, idx[0], idx[1], F);
    if (fm_normalize_F(F, F) != FM_OK || fmi_rank_below_two(F))
      continue;
    for (j = 0; j < off; j++)
      scratch[j] = fmi_match_residual(FMI_RES_SAMPSON, m, F, pool[j]);
    median = fmi_select(scratch, off, off / 2);
    if (median < best) {
      best = median;
      memcpy(out->F, F, sizeof F);
      found = 1;
    }
  }
  if (found) {
    fmi_score_tally tally = {0, 0, 0};
    out->score = fmi_score(&full, m, out->F, HUGE_VAL, scratch,
                           &out->support, &tally);
  }
  return found;
}

/* The dominant homography of the matches listed in pool[0..count-1], by
 * sampling 4 of them (streams apart from the completion's), then the
 * number of them whose transfer error exceeds band: the matches with
 * parallax. */
size_t fmi_parallax_count(const fmi_matches *m, const size_t *pool,
                          size_t count, double band, uint64_t seed,
                          double H[9])
{
  double best = HUGE_VAL;
  size_t k, outside = count, stride = subset_stride(count);
  int found = 0;
  for (k = 0; k < FMI_PLANE_SAMPLES && count >= 4; k++) {
    size_t idx[4], over;
    double G[9], score;
    fmi_rng rng;
    fmi_rng_init(&rng, seed, FMI_CHECK_STREAM + k);
    draw_indices(&rng, count, pool, idx, 4);
    if (!fmi_fit_homography(m, idx, 4, G))
      continue;
    score = homography_score(m, G, pool, count, stride, band, best, count,
                             &over);
    if (score < best) {
      best = score;
      memcpy(H, G, 9 * sizeof *H);
      outside = over;
      found = 1;
    }
  }
  if (found && stride > 1) /* the subset chose H; every match counts */
    homography_score(m, H, pool, count, 1, band, HUGE_VAL, count, &outside);
  return outside;
}

/* Image-2 distance (pixels) of match i to the epipolar line e2 x H u1. */
static double line_distance(const fmi_matches *m, const double H[9],
                            const double e2[3], size_t i)
{
  double p1[3], p2[2], q[3], l[3], norm;
  fmi_match_u(m, i, p1, p2);
  p1[2] = 1;
  fmi_mul3v(H, p1, q);
  cross(e2, q, l);
  norm = sqrt(l[0] * l[0] + l[1] * l[1]);
  if (!(norm > 0))
    return HUGE_VAL;
  return fabs(l[0] * p2[0] + l[1] * p2[1] + l[2]) /
         (norm * m->s2);
}

/* How many of the matches pool[0..count-1] (false matches) one member
 * [e2]x H of the plane's family can gather within band by chance: the
 * largest count over epipoles through pairs of them. */
size_t fmi_parallax_chance(const fmi_matches *m, const double H[9],
                           const size_t *pool, size_t count, double band,
                           uint64_t seed)
{
  size_t k, i, most = 0;
  for (k = 0; k < FMI_PARALLAX_SAMPLES && count >= 2; k++) {
    size_t idx[2], near = 0;
    double l[2][3], e2[3];
    int j;
    fmi_rng rng;
    fmi_rng_init(&rng, seed, FMI_CHANCE_STREAM + k);
    draw_indices(&rng, count, pool, idx, 2);
    for (j = 0; j < 2; j++) {
      double p1[3], p2[3], q[3];
      fmi_match_u(m, idx[j], p1, p2);
      p1[2] = p2[2] = 1;
      fmi_mul3v(H, p1, q);
      cross(q, p2, l[j]);
    }
    cross(l[0], l[1], e2);
    for (i = 0; i < count; i++)
      near += line_distance(m, H, e2, pool[i]) <= band;
    if (near > most)
      most = near;
  }
  return most;
}
