/* How likely a uniform subsample is one that can give the scene's F: all
 * inliers, and no point twice. Feature matchers propose several candidate
 * matches for one point (tentative correspondences: about half of the
 * matches of every kusvod2 pair share a point with another), at most one
 * of which is right, and a subsample holding two matches of one point is
 * degenerate (search.c). The stopping rule of eq. (30), which counts every
 * subsample drawn, must then count only those that can succeed. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

/* The keys that group matches: FMI_KEY_IMAGE1 and FMI_KEY_IMAGE2 their
 * point in that image, FMI_KEY_MATCH both (the match repeated whole). */
enum { FMI_KEY_IMAGE1, FMI_KEY_IMAGE2, FMI_KEY_MATCH };

/* The coordinates of match i's key into v; returns their number. */
static int key_of(const fmi_matches *m, int key, size_t i, double v[4])
{
  if (key != FMI_KEY_IMAGE2) {
    v[0] = m->x1[2 * i];
    v[1] = m->x1[2 * i + 1];
  }
  if (key == FMI_KEY_IMAGE1)
    return 2;
  v[key == FMI_KEY_MATCH ? 2 : 0] = m->x2[2 * i];
  v[key == FMI_KEY_MATCH ? 3 : 1] = m->x2[2 * i + 1];
  return key == FMI_KEY_MATCH ? 4 : 2;
}

static int same_key(const fmi_matches *m, int key, size_t i, size_t j)
{
  double a[4], b[4];
  int k, count = key_of(m, key, i, a);
  key_of(m, key, j, b);
  for (k = 0; k < count; k++)
    if (a[k] != b[k])
      return 0;
  return 1;
}

/* A hash of match i's key (-0 taken as 0, since they compare equal): the
 * coordinates' bits through SplitMix64's finaliser. */
static uint64_t key_hash(const fmi_matches *m, int key, size_t i)
{
  uint64_t h = 0, bits;
  double p[4];
  int k, count = key_of(m, key, i, p);
  for (k = 0; k < count; k++) {
    double v = p[k] == 0 ? 0.0 : p[k];
    memcpy(&bits, &v, sizeof bits);
    h ^= bits + UINT64_C(0x9e3779b97f4a7c15) + (h << 6) + (h >> 2);
    h ^= h >> 30;
    h *= UINT64_C(0xbf58476d1ce4e5b9);
    h ^= h >> 27;
    h *= UINT64_C(0x94d049bb133111eb);
    h ^= h >> 31;
  }
  return h;
}

/* The groups of matches with the same key: their number into *count and,
 * when group is not NULL, their ids into *group (NULL when no key
 * repeats). One pass over an open-addressing table of at least 2 n slots
 * (match index + 1; 0 empty); n below 2^32 - 1 (beyond, the keys count as
 * distinct). */
static fm_status group_keys(const fmi_matches *m, int key, size_t **group,
                            size_t *count)
{
  size_t slots = 1, i, distinct = 0, *id = NULL;
  uint32_t *table;
  if (group)
    *group = NULL;
  *count = m->n;
  if (m->n >= UINT32_MAX)
    return FM_OK;
  while (slots < 2 * m->n)
    slots *= 2;
  table = calloc(slots, sizeof *table);
  if (!table)
    return FM_ENOMEM;
  for (i = 0; i < m->n; i++) {
    size_t at = (size_t)(key_hash(m, key, i) & (slots - 1));
    for (; table[at] != 0; at = (at + 1) & (slots - 1))
      if (same_key(m, key, i, table[at] - 1))
        break;
    if (table[at] == 0) { /* a new key */
      table[at] = (uint32_t)(i + 1);
      if (id)
        id[i] = distinct;
      distinct++;
      continue;
    }
    if (group && !id) { /* the first repeat: the keys so far were new */
      size_t j;
      id = malloc(m->n * sizeof *id);
      if (!id) {
        free(table);
        return FM_ENOMEM;
      }
      for (j = 0; j < i; j++)
        id[j] = j;
    }
    if (id)
      id[i] = id[table[at] - 1];
  }
  free(table);
  if (group)
    *group = id;
  *count = distinct;
  return FM_OK;
}

size_t fmi_distinct_matches(size_t n, const double *x1, const double *x2)
{
  fmi_matches m;
  size_t count;
  memset(&m, 0, sizeof m);
  m.n = n;
  m.x1 = x1;
  m.x2 = x2;
  return group_keys(&m, FMI_KEY_MATCH, NULL, &count) == FM_OK ? count : 0;
}

fm_status fmi_point_groups_init(fmi_point_groups *g, const fmi_matches *m)
{
  fm_status status;
  int key;
  memset(g, 0, sizeof *g);
  for (key = FMI_KEY_IMAGE1, status = FM_OK;
       key <= FMI_KEY_MATCH && status == FM_OK; key++)
    status = group_keys(m, key, &g->group[key], &g->count[key]);
  if (status == FM_OK && (g->group[0] || g->group[1])) {
    size_t most = 0;
    for (key = FMI_KEY_IMAGE1; key <= FMI_KEY_MATCH; key++)
      if (g->group[key] && g->count[key] > most)
        most = g->count[key];
    g->members = malloc(most * sizeof *g->members);
    if (!g->members)
      status = FM_ENOMEM;
  }
  if (status != FM_OK)
    fmi_point_groups_free(g);
  return status;
}

void fmi_point_groups_free(fmi_point_groups *g)
{
  free(g->group[0]);
  free(g->group[1]);
  free(g->group[2]);
  free(g->members);
  memset(g, 0, sizeof *g);
}

/* C(count, size) for count >= size, as a double. */
static double choose(size_t count, int size)
{
  double c = 1;
  int j;
  for (j = 0; j < size; j++)
    c *= (double)(count - (size_t)j) / (double)(j + 1);
  return c;
}

/* The share of the size-subsets of the inliers (inlier[i] != 0) that hold
 * at most one match of each group of key `key`: the elementary symmetric
 * polynomial e_size of the groups' inlier counts (a subsample picks size
 * groups and one inlier of each) over C(inliers, size). */
static double distinct_share(fmi_point_groups *g, int key,
                             const unsigned char *inlier, size_t n,
                             size_t inliers, int size)
{
  const size_t *group = g->group[key];
  double e[FMI_SAMPLE_SIZE + 1];
  size_t i, k;
  int j;
  if (!group)
    return 1;
  memset(g->members, 0, g->count[key] * sizeof *g->members);
  for (i = 0; i < n; i++)
    if (inlier[i])
      g->members[group[i]]++;
  e[0] = 1;
  for (j = 1; j <= size; j++)
    e[j] = 0;
  for (k = 0; k < g->count[key]; k++)
    if (g->members[k] > 0)
      for (j = size; j >= 1; j--)
        e[j] += (double)g->members[k] * e[j - 1];
  return e[size] / choose(inliers, size);
}

double fmi_good_sample_probability(fmi_point_groups *g,
                                   const unsigned char *inlier, size_t n,
                                   size_t inliers, int size)
{
  double p;
  if (inliers < (size_t)size || n < (size_t)size || size > FMI_SAMPLE_SIZE)
    return 0;
  /* Drawn without replacement: C(inliers, size) / C(n, size). */
  p = choose(inliers, size) / choose(n, size);
  /* The repeats of each image exclude subsamples as if independently,
   * those of whole matches counted once (they repeat in both images):
   * q1 q2 / q12, exact when one image's points are all distinct (as for
   * one-to-many matches) or when every repeat is of whole matches, and at
   * most min(q1, q2) (q12 >= both). When the two images' repeats link the
   * same matches in other ways (a cycle of shared points, say) it may
   * overstate the share, and the search stop early. */
  if (inlier && g) {
    double q12 = distinct_share(g, FMI_KEY_MATCH, inlier, n, inliers, size);
    p = q12 > 0 ? p * distinct_share(g, FMI_KEY_IMAGE1, inlier, n, inliers,
                                     size) *
                      distinct_share(g, FMI_KEY_IMAGE2, inlier, n, inliers,
                                     size) / q12
                : 0;
  }
  return p;
}

/* A flagged match and its residual, ordered by residual then index. */
typedef struct ranked_match {
  double residual;
  size_t index;
} ranked_match;

static int by_residual(const void *a, const void *b)
{
  const ranked_match *x = a, *y = b;
  /* A NaN residual ranks last, so that the order stays total. */
  int x_nan = x->residual != x->residual, y_nan = y->residual != y->residual;
  if (x_nan != y_nan)
    return x_nan - y_nan;
  if (!x_nan && x->residual != y->residual)
    return x->residual < y->residual ? -1 : 1;
  return x->index < y->index ? -1 : (x->index > y->index);
}

fm_status fmi_one_match_per_point(fmi_point_groups *g, const double *r,
                                  unsigned char *mask, size_t n,
                                  size_t *count)
{
  ranked_match *ranked;
  unsigned char *taken[2];
  size_t i, k = 0, kept = 0;
  int key;
  if (!g || !(g->group[FMI_KEY_IMAGE1] || g->group[FMI_KEY_IMAGE2]))
    return FM_OK;
  for (i = 0; i < n; i++)
    k += mask[i] != 0;
  ranked = malloc((k ? k : 1) * sizeof *ranked);
  taken[0] = calloc(g->count[FMI_KEY_IMAGE1] + 1, 1);
  taken[1] = calloc(g->count[FMI_KEY_IMAGE2] + 1, 1);
  if (!ranked || !taken[0] || !taken[1]) {
    free(ranked);
    free(taken[0]);
    free(taken[1]);
    return FM_ENOMEM;
  }
  for (i = 0, k = 0; i < n; i++)
    if (mask[i]) {
      ranked[k].residual = r[i];
      ranked[k++].index = i;
    }
  qsort(ranked, k, sizeof *ranked, by_residual);
  /* Greedily, nearest first: a match keeps its flag when neither of its
   * points went to a nearer one. */
  for (i = 0; i < k; i++) {
    size_t j = ranked[i].index, id[2];
    for (key = FMI_KEY_IMAGE1; key <= FMI_KEY_IMAGE2; key++)
      id[key] = g->group[key] ? g->group[key][j] : j;
    if ((g->group[FMI_KEY_IMAGE1] && taken[0][id[0]]) ||
        (g->group[FMI_KEY_IMAGE2] && taken[1][id[1]])) {
      mask[j] = 0;
      continue;
    }
    for (key = FMI_KEY_IMAGE1; key <= FMI_KEY_IMAGE2; key++)
      if (g->group[key])
        taken[key][id[key]] = 1;
    kept++;
  }
  *count = kept;
  free(ranked);
  free(taken[0]);
  free(taken[1]);
  return FM_OK;
}

fm_status fmi_point_sharers(fmi_point_groups *g, const unsigned char *mask,
                            size_t n, unsigned char *sharer)
{
  unsigned char *used[2] = {NULL, NULL};
  size_t i;
  int key;
  memset(sharer, 0, n);
  if (!g)
    return FM_OK;
  for (key = FMI_KEY_IMAGE1; key <= FMI_KEY_IMAGE2; key++)
    if (g->group[key] && !(used[key] = calloc(g->count[key] + 1, 1))) {
      free(used[0]);
      return FM_ENOMEM;
    }
  for (key = FMI_KEY_IMAGE1; key <= FMI_KEY_IMAGE2; key++)
    for (i = 0; used[key] && i < n; i++)
      if (mask[i])
        used[key][g->group[key][i]] = 1;
  for (key = FMI_KEY_IMAGE1; key <= FMI_KEY_IMAGE2; key++)
    for (i = 0; used[key] && i < n; i++)
      if (!mask[i] && used[key][g->group[key][i]])
        sharer[i] = 1;
  free(used[0]);
  free(used[1]);
  return FM_OK;
}

/* The root of node i in the union-find forest parent (path halving). */
static size_t find_root(size_t *parent, size_t i)
{
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

fm_status fmi_independent_inliers(fmi_point_groups *g,
                                  const unsigned char *mask,
                                  const unsigned char *link, size_t n,
                                  size_t *count)
{
  size_t nodes, i, *parent;
  unsigned char *seen;
  int key;
  if (!g || !(g->group[FMI_KEY_IMAGE1] || g->group[FMI_KEY_IMAGE2])) {
    for (i = 0, *count = 0; i < n; i++)
      *count += mask[i] != 0;
    return FM_OK;
  }
  /* Nodes: the matches, then the points of image 1, then of image 2. */
  nodes = n + g->count[FMI_KEY_IMAGE1] + g->count[FMI_KEY_IMAGE2];
  parent = malloc(nodes * sizeof *parent);
  seen = calloc(nodes, 1);
  if (!parent || !seen) {
    free(parent);
    free(seen);
    return FM_ENOMEM;
  }
  for (i = 0; i < nodes; i++)
    parent[i] = i;
  for (i = 0; i < n; i++)
    for (key = FMI_KEY_IMAGE1; key <= FMI_KEY_IMAGE2; key++)
      if (g->group[key] && (!link || link[i] || mask[i])) {
        size_t point = n + (key == FMI_KEY_IMAGE2 ? g->count[FMI_KEY_IMAGE1]
                                                  : 0) + g->group[key][i];
        size_t a = find_root(parent, i), b = find_root(parent, point);
        if (a != b)
          parent[a] = b;
      }
  for (i = 0, *count = 0; i < n; i++)
    if (mask[i]) {
      size_t root = find_root(parent, i);
      *count += !seen[root];
      seen[root] = 1;
    }
  free(parent);
  free(seen);
  return FM_OK;
}
