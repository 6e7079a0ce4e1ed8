/* Samplers of the robust methods: which 7 matches (or the minimal number
 * of another solver) subsample number k takes. Every subsample is a pure
 * function of (seed, k), drawn from its own random stream, so a run does
 * not depend on how the subsamples are split over threads. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

/* A uniform index in [0, count): the top bits of a 64-bit draw, scaled
 * (the bias is below 2^-53 for any count a match set can have). */
static size_t uniform_index(fmi_rng *rng, size_t count)
{
  size_t i = (size_t)(fmi_rng_uniform(rng) * (double)count);
  return i < count ? i : count - 1;
}

static int already_drawn(const size_t *idx, int count, size_t i)
{
  int k;
  for (k = 0; k < count; k++)
    if (idx[k] == i)
      return 1;
  return 0;
}

/* Distinct indices of [0, count) into idx[from .. to - 1], different from
 * idx[0 .. from - 1] too. */
static void draw_distinct(fmi_rng *rng, size_t count, size_t *idx, int from,
                          int to)
{
  int k = from;
  while (k < to) {
    size_t i = uniform_index(rng, count);
    if (!already_drawn(idx, k, i))
      idx[k++] = i;
  }
}

/* ---- bucketing, Sect. 3.7.2 and Fig. 3 of the review -------------------- */

static size_t bucket_of(const double p[2], const double lo[2],
                        const double hi[2], int b)
{
  int cell[2], a;
  for (a = 0; a < 2; a++) {
    double t = hi[a] > lo[a] ? (p[a] - lo[a]) / (hi[a] - lo[a]) : 0;
    cell[a] = (int)(t * b);
    if (cell[a] >= b)
      cell[a] = b - 1;
    if (cell[a] < 0)
      cell[a] = 0;
  }
  return (size_t)cell[1] * (size_t)b + (size_t)cell[0];
}

/* Groups the matches by the bucket of their image-1 point; keeps the
 * non-empty buckets with the cumulative share of matches of each (the
 * "interval" of Fig. 3). */
static fm_status build_buckets(fmi_sampler *s, const double *x1, int b)
{
  size_t cells = (size_t)b * (size_t)b, i, k, *count, *cell_of;
  double lo[2] = {HUGE_VAL, HUGE_VAL}, hi[2] = {-HUGE_VAL, -HUGE_VAL};
  for (i = 0; i < s->n; i++) {
    lo[0] = fmin(lo[0], x1[2 * i]); hi[0] = fmax(hi[0], x1[2 * i]);
    lo[1] = fmin(lo[1], x1[2 * i + 1]); hi[1] = fmax(hi[1], x1[2 * i + 1]);
  }
  count = calloc(cells + 1, sizeof *count);
  cell_of = malloc(s->n * sizeof *cell_of);
  s->members = malloc(s->n * sizeof *s->members);
  s->first = malloc((s->n + 1) * sizeof *s->first);
  s->cumulative = malloc((s->n + 1) * sizeof *s->cumulative);
  if (!count || !cell_of || !s->members || !s->first || !s->cumulative) {
    free(count);
    free(cell_of);
    return FM_ENOMEM;
  }
  for (i = 0; i < s->n; i++)
    count[cell_of[i] = bucket_of(&x1[2 * i], lo, hi, b)]++;
  /* count[c] becomes the start of cell c among the members. */
  for (k = 0, i = 0; k < cells; k++) {
    size_t c = count[k];
    count[k] = i;
    i += c;
  }
  count[cells] = i;
  s->buckets = 0;
  for (k = 0; k < cells; k++)
    if (count[k + 1] > count[k]) {
      s->first[s->buckets] = count[k];
      s->cumulative[s->buckets] = (double)count[k + 1] / (double)s->n;
      s->buckets++;
    }
  s->first[s->buckets] = s->n;
  for (i = 0; i < s->n; i++)
    s->members[count[cell_of[i]]++] = i;
  free(count);
  free(cell_of);
  return FM_OK;
}

/* The bucket whose interval of [0, 1) contains u (binary search). */
static size_t bucket_at(const fmi_sampler *s, double u)
{
  size_t lo = 0, hi = s->buckets - 1;
  while (lo < hi) {
    size_t mid = lo + (hi - lo) / 2;
    if (u < s->cumulative[mid])
      hi = mid;
    else
      lo = mid + 1;
  }
  return lo;
}

static void draw_bucketed(const fmi_sampler *s, fmi_rng *rng,
                          size_t idx[FMI_SAMPLE_SIZE])
{
  size_t chosen[FMI_SAMPLE_SIZE];
  int k = 0;
  /* Buckets with probability proportional to their matches, redrawn when
   * one repeats; then one match uniformly inside each. */
  while (k < s->size) {
    size_t bucket = bucket_at(s, fmi_rng_uniform(rng));
    if (!already_drawn(chosen, k, bucket))
      chosen[k++] = bucket;
  }
  for (k = 0; k < s->size; k++) {
    size_t start = s->first[chosen[k]];
    size_t size = s->first[chosen[k] + 1] - start;
    idx[k] = s->members[start + uniform_index(rng, size)];
  }
}

/* ---- PROSAC (Chum and Matas 2005): the best matches first ---------------- */

/* The growth function: subsample k draws from the first prosac_size(k)
 * matches, always including the last of them. T'_n follows the recursion
 * of the PROSAC paper with T_N = the largest number of subsamples. */
static fm_status build_prosac(fmi_sampler *s, long long horizon)
{
  size_t m = (size_t)s->size, size;
  double T = (double)horizon, Tprev;
  long long Tprime = 1;
  s->growth = malloc((s->n + 1) * sizeof *s->growth);
  if (!s->growth)
    return FM_ENOMEM;
  for (size = 0; size < m; size++)
    T *= (double)(m - size) / (double)(s->n - size);
  for (size = 0; size <= s->n; size++)
    s->growth[size] = 0;
  s->growth[m] = 1;
  for (size = m; size < s->n; size++) {
    Tprev = T;
    T = T * (double)(size + 1) / (double)(size + 1 - m);
    Tprime += (long long)ceil(T - Tprev);
    s->growth[size + 1] = Tprime;
  }
  return FM_OK;
}

static void draw_prosac(const fmi_sampler *s, fmi_rng *rng, long long k,
                        size_t idx[FMI_SAMPLE_SIZE])
{
  size_t lo = (size_t)s->size, hi = s->n;
  /* The smallest size whose T' exceeds k. */
  while (lo < hi) {
    size_t mid = lo + (hi - lo) / 2;
    if (s->growth[mid] > k)
      hi = mid;
    else
      lo = mid + 1;
  }
  if (lo >= s->n) {
    draw_distinct(rng, s->n, idx, 0, s->size);
    return;
  }
  idx[0] = lo - 1; /* the newest match, then the others of the better ones */
  draw_distinct(rng, lo - 1, idx, 1, s->size);
}

/* ---- the interface ------------------------------------------------------- */

fm_status fmi_sampler_init(fmi_sampler *s, int kind, size_t n,
                           const double *x1, int buckets, long long horizon)
{
  return fmi_sampler_init_sized(s, kind, n, x1, buckets, horizon,
                                FMI_SAMPLE_SIZE);
}

fm_status fmi_sampler_init_sized(fmi_sampler *s, int kind, size_t n,
                                 const double *x1, int buckets,
                                 long long horizon, int size)
{
  memset(s, 0, sizeof *s);
  s->kind = kind;
  s->n = n;
  s->size = size;
  if (size < 1 || size > FMI_SAMPLE_SIZE)
    return FM_EINVAL;
  if (n < (size_t)size)
    return FM_ETOOFEW;
  if (kind == FMI_SAMPLER_BUCKETED) {
    fm_status status = build_buckets(s, x1, buckets);
    if (status != FM_OK)
      return status;
    /* Fewer non-empty buckets than matches in a subsample: plain sampling
     * (SUPPLEMENT). */
    if (s->buckets < (size_t)s->size)
      s->kind = FMI_SAMPLER_UNIFORM;
  } else if (kind == FMI_SAMPLER_PROSAC) {
    return build_prosac(s, horizon);
  }
  return FM_OK;
}

void fmi_sampler_free(fmi_sampler *s)
{
  free(s->members);
  free(s->first);
  free(s->cumulative);
  free(s->growth);
  memset(s, 0, sizeof *s);
}

void fmi_sampler_draw(const fmi_sampler *s, uint64_t seed, long long k,
                      size_t idx[FMI_SAMPLE_SIZE])
{
  fmi_rng rng;
  fmi_rng_init(&rng, seed, (uint64_t)k);
  switch (s->kind) {
  case FMI_SAMPLER_BUCKETED:
    draw_bucketed(s, &rng, idx);
    break;
  case FMI_SAMPLER_PROSAC:
    draw_prosac(s, &rng, k, idx);
    break;
  default:
    draw_distinct(&rng, s->n, idx, 0, s->size);
  }
}
