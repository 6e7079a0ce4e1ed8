/* The sampling loop shared by the robust methods: subsamples from a
 * sampler, 1-3 hypotheses each from the 7-point kernel, scored over every
 * match. Subsamples are processed in batches whose boundaries depend only
 * on the subsample index (the first batch in rounds of FMI_PILOT); inside
 * a batch or round the index range is split over threads, and the best
 * hypothesis and the SPRT are updated between rounds and batches only,
 * the local optimisation and the stopping rule between batches only, so
 * the result is the same bits for any number of threads. */
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "internal.h"

/* Batches grow with the work done so that the adaptive stopping rule is
 * checked often at first and the thread start-up cost stays small. */
#define FMI_BATCH_MIN 64
#define FMI_BATCH_MAX 4096
/* The first batch runs in rounds of this many subsamples, the SPRT
 * re-designed after each; the first round, the pilot, is scored in full. */
#define FMI_PILOT 8
/* A round over fewer matches than this is shorter than starting threads:
 * it runs in the calling thread (the result is the same). */
#define FMI_ROUND_THREADS_MIN 65536

/* Verifying a match costs about 1 unit; solving a subsample about this
 * many (the t_M of the SPRT, measured on the kernel); m_S: hypotheses per
 * subsample on average. */
#define FMI_SPRT_MODEL_COST 200.0
#define FMI_SPRT_MODELS_PER_SAMPLE 2.38
/* The stream of the verification order, apart from the subsamples'. */
#define FMI_ORDER_STREAM UINT64_C(0x4f52000000000000)

long long fmi_samples_needed(double inlier_ratio, double confidence,
                             long long cap)
{
  return fmi_samples_needed_sized(inlier_ratio, confidence, cap,
                                  FMI_SAMPLE_SIZE);
}

long long fmi_samples_needed_sized(double inlier_ratio, double confidence,
                                   long long cap, int size)
{
  return fmi_samples_needed_for(pow(inlier_ratio, size), confidence, cap);
}

long long fmi_samples_needed_for(double good, double confidence,
                                 long long cap)
{
  double m;
  if (good >= 1)
    return 1;
  if (!(good > 0))
    return cap;
  m = ceil(log(1 - confidence) / log1p(-good));
  return m < (double)cap ? (m < 1 ? 1 : (long long)m) : cap;
}

/* When no subsample so far had a solution (noise-free coplanar points,
 * for instance, make every one rank-deficient), sampling gives up after
 * the draws that would have found a non-degenerate subsample with
 * probability `confidence` were one in FMI_RARE_SAMPLE of them so. */
#define FMI_RARE_SAMPLE 100.0

long long fmi_samples_degenerate_limit(double confidence)
{
  return (long long)ceil(log(1 - confidence) / log1p(-1 / FMI_RARE_SAMPLE));
}

int fmi_thread_count(long long threads)
{
  if (threads == 0) {
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    return cores > 0 ? (int)(cores < 1024 ? cores : 1024) : 1;
  }
  return (int)threads;
}

/* One thread's share of a batch. */
typedef struct worker {
  const fmi_matches *m;
  const fmi_search_config *cfg;
  fmi_score_config score; /* the batch's SPRT parameters */
  long long first, last;  /* subsamples first .. last - 1 */
  double bound;           /* the best score before the batch */
  double *scratch;        /* n doubles */
  /* In the pilot: the support of hypothesis s of subsample k at
   * [k * FM_MAX_SOLUTIONS + s]; NULL otherwise. */
  size_t *supports;
  fmi_hypothesis best, runner; /* the two best of its share */
  long long degenerate;
  fmi_score_tally tally;  /* over the hypotheses the SPRT rejected */
} worker;

static int has_repeated_point(const fmi_matches *m,
                              const size_t idx[FMI_SAMPLE_SIZE])
{
  int a, b;
  for (a = 0; a < FMI_SAMPLE_SIZE; a++)
    for (b = a + 1; b < FMI_SAMPLE_SIZE; b++) {
      const double *p = &m->x1[2 * idx[a]], *q = &m->x1[2 * idx[b]];
      const double *r = &m->x2[2 * idx[a]], *s = &m->x2[2 * idx[b]];
      if ((p[0] == q[0] && p[1] == q[1]) || (r[0] == s[0] && r[1] == s[1]))
        return 1;
    }
  return 0;
}

/* A hypothesis of rank below 2 (the pencil of a degenerate sample can hold
 * one) has no epipoles: its cofactor matrix e2 e1^T vanishes. */
int fmi_rank_below_two(const double F[9])
{
  double C[9], c2 = 0, f2 = 0;
  int k;
  fmi_cofactor3(F, C);
  for (k = 0; k < 9; k++) {
    c2 += C[k] * C[k];
    f2 += F[k] * F[k];
  }
  return !(c2 > 1e-20 * f2 * f2);
}

static void cross3(const double a[3], const double b[3], double c[3])
{
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}

/* The oriented epipolar constraint (Chum, Werner and Matas 2004): scene
 * points lie in front of both cameras, so (e2 x x2) . (F x1) has one sign
 * over the true matches. A hypothesis whose own subsample breaks it is not
 * the scene's F and need not be scored. e2 (F^T e2 = 0) is the cross
 * product of the two columns of F that give the longest one. */
static int orientation_consistent(const fmi_matches *m, const double F[9],
                                  const size_t idx[FMI_SAMPLE_SIZE])
{
  double col[3][3], e2[3] = {0, 0, 0}, best = -1, sign = 0;
  int a, k;
  for (a = 0; a < 3; a++)
    for (k = 0; k < 3; k++)
      col[a][k] = F[3 * k + a];
  for (a = 0; a < 3; a++) {
    double c[3], len;
    cross3(col[a], col[(a + 1) % 3], c);
    len = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    if (len > best) {
      best = len;
      memcpy(e2, c, sizeof c);
    }
  }
  for (k = 0; k < FMI_SAMPLE_SIZE; k++) {
    double p1[2], x2[3], l[3], ex[3], v;
    fmi_match_u(m, idx[k], p1, x2);
    x2[2] = 1;
    l[0] = F[0] * p1[0] + F[1] * p1[1] + F[2];
    l[1] = F[3] * p1[0] + F[4] * p1[1] + F[5];
    l[2] = F[6] * p1[0] + F[7] * p1[1] + F[8];
    cross3(e2, x2, ex);
    v = ex[0] * l[0] + ex[1] * l[1] + ex[2] * l[2];
    if (v * sign < 0)
      return 0;
    if (sign == 0)
      sign = v;
  }
  return 1;
}

static int all_rank_below_two(double Fn[FM_MAX_SOLUTIONS][9], int count)
{
  int s;
  for (s = 0; s < count; s++)
    if (!fmi_rank_below_two(Fn[s]))
      return 0;
  return 1;
}

static int better(double score, long long sample, int solution,
                  const fmi_hypothesis *than)
{
  if (score != than->score)
    return score < than->score;
  return sample < than->sample ||
         (sample == than->sample && solution < than->solution);
}

/* h into the two best hypotheses *first and *second (score HUGE_VAL:
 * none yet). A first that was locally optimised already (subsample
 * `improved`, -1 for none) is dropped rather than demoted: the runner-up
 * is a hypothesis that has not had its optimisation. */
static void keep_two_best(const fmi_hypothesis *h, fmi_hypothesis *first,
                          fmi_hypothesis *second, long long improved)
{
  if (!(h->score < HUGE_VAL))
    return;
  if (better(h->score, h->sample, h->solution, first)) {
    if (first->score < HUGE_VAL && first->sample != improved)
      *second = *first;
    *first = *h;
  } else if (better(h->score, h->sample, h->solution, second))
    *second = *h;
}

static void *run_worker(void *arg)
{
  worker *w = arg;
  const fmi_matches *m = w->m;
  long long k;
  for (k = w->first; k < w->last; k++) {
    size_t idx[FMI_SAMPLE_SIZE], support;
    double Fn[FM_MAX_SOLUTIONS][9];
    int count, s;
    fmi_sampler_draw(w->cfg->sampler, w->cfg->seed, k, idx);
    if (w->cfg->solve)
      count = w->cfg->solve(m, idx, Fn);
    else
      count = has_repeated_point(m, idx)
                  ? 0 : fmi_seven_point_matches(m, idx, Fn);
    if (count == 0 || all_rank_below_two(Fn, count))
      w->degenerate++;
    for (s = 0; s < count; s++) {
      /* The bound is the best score before the batch, the same in every
       * thread: the work (and the SPRT's tallies) then do not depend on
       * how the batch is split. */
      double bound = w->bound, score, *F = Fn[s];
      fmi_score_tally tally = {0, 0, 0};
      /* The orientation test is the 7-point kernel's: it assumes the
       * perspective cameras of its samples. */
      if (fmi_rank_below_two(Fn[s]) ||
          (!w->cfg->solve && !orientation_consistent(m, Fn[s], idx)))
        continue;
      score = fmi_score(&w->score, m, F, bound, w->scratch, &support, &tally);
      if (w->supports && score < HUGE_VAL)
        w->supports[k * FM_MAX_SOLUTIONS + s] = support;
      if (tally.rejected && w->score.sprt_A > 1) {
        w->tally.verified += tally.verified;
        w->tally.consistent += tally.consistent;
        w->tally.rejected++;
      }
      if (score < HUGE_VAL) {
        fmi_hypothesis h;
        memcpy(h.F, F, sizeof h.F);
        h.score = score;
        h.support = support;
        h.sample = k;
        h.solution = s;
        keep_two_best(&h, &w->best, &w->runner, -1);
      }
    }
  }
  return NULL;
}

/* The SPRT's decision threshold A for the current delta and epsilon:
 * the fixed point of A = t_M m_S / C + 1 + log A (Chum-Matas 2008, eq. 8
 * of their paper), C the expected log-likelihood ratio per match. */
double fmi_sprt_threshold(double delta, double epsilon)
{
  double C = (1 - delta) * log((1 - delta) / (1 - epsilon)) +
             delta * log(delta / epsilon);
  double K = FMI_SPRT_MODEL_COST * FMI_SPRT_MODELS_PER_SAMPLE / C, A = K + 1;
  int it;
  for (it = 0; it < 20; it++)
    A = K + 1 + log(A);
  return A;
}

/* delta (how often a bad model's match is consistent) from the matches
 * the rejected models saw, and epsilon (the best model's inlier ratio). */
static void update_sprt(fmi_score_config *score, const fmi_score_tally *t,
                        const fmi_hypothesis *best, size_t n)
{
  double delta = score->sprt_delta, epsilon = score->sprt_epsilon;
  if (t->verified > 0 && t->rejected >= 10)
    delta = fmax(1e-4, (double)t->consistent / (double)t->verified);
  if (best->score < HUGE_VAL)
    epsilon = (double)best->support / (double)n;
  if (epsilon <= 1.5 * delta || epsilon >= 0.999) {
    score->sprt_A = 0; /* the test cannot tell them apart: off */
    return;
  }
  score->sprt_delta = delta;
  score->sprt_epsilon = epsilon;
  score->sprt_A = fmi_sprt_threshold(delta, epsilon);
}

/* The SPRT for the rest of the first batch, from the pilot's hypotheses
 * (supports, SIZE_MAX where none was scored): delta the median share of
 * matches consistent with them (nearly all are bad models whenever the
 * test can pay), epsilon the best's. A prior guess of delta cannot serve:
 * how many matches a bad model gathers depends on the band and on how the
 * matches spread, and a guess below it leaves the test rejecting nothing
 * (Chum-Matas 2008 estimate both as the search goes). The prior guess
 * stays when the pilot scored fewer than 3 hypotheses. */
static void design_sprt(fmi_score_config *score,
                        const size_t supports[FMI_PILOT * FM_MAX_SOLUTIONS],
                        const fmi_hypothesis *best, size_t n)
{
  double seen[FMI_PILOT * FM_MAX_SOLUTIONS];
  size_t i, count = 0, slots = FMI_PILOT * FM_MAX_SOLUTIONS;
  fmi_score_tally none = {0, 0, 0};
  for (i = 0; i < slots; i++)
    if (supports[i] != SIZE_MAX)
      seen[count++] = (double)supports[i];
  if (count < 3)
    return;
  score->sprt_delta =
      fmax(1e-4, fmi_select(seen, count, count / 2) / (double)n);
  update_sprt(score, &none, best, n);
}

static fm_status run_batch(worker *workers, int threads, long long first,
                           long long last)
{
  pthread_t id[1024];
  long long size = last - first;
  int t, started = 0;
  for (t = 0; t < threads; t++) {
    workers[t].first = first + size * t / threads;
    workers[t].last = first + size * (t + 1) / threads;
  }
  for (t = 1; t < threads; t++, started++)
    if (pthread_create(&id[t], NULL, run_worker, &workers[t]) != 0)
      break;
  run_worker(&workers[0]);
  /* A thread that could not start: its share runs here. */
  for (t = started + 1; t < threads; t++)
    run_worker(&workers[t]);
  for (t = 1; t <= started; t++)
    pthread_join(id[t], NULL);
  return FM_OK;
}

static void merge_batch(worker *workers, int threads, fmi_search_report *out,
                        fmi_score_tally *tally, long long improved)
{
  int t;
  for (t = 0; t < threads; t++) {
    keep_two_best(&workers[t].best, &out->best, &out->runner, improved);
    keep_two_best(&workers[t].runner, &out->best, &out->runner, improved);
    out->degenerate += workers[t].degenerate;
    tally->verified += workers[t].tally.verified;
    tally->consistent += workers[t].tally.consistent;
    tally->rejected += workers[t].tally.rejected;
  }
}

static void reset_workers(worker *workers, int threads,
                          const fmi_search_report *out,
                          const fmi_score_config *score)
{
  int t;
  for (t = 0; t < threads; t++) {
    workers[t].score = *score;
    workers[t].bound = out->best.score;
    workers[t].best.score = HUGE_VAL;
    workers[t].best.sample = -1;
    workers[t].runner = workers[t].best;
    workers[t].degenerate = 0;
    memset(&workers[t].tally, 0, sizeof workers[t].tally);
  }
}

static worker *new_workers(const fmi_matches *m, const fmi_search_config *cfg,
                           int threads)
{
  worker *workers = calloc((size_t)threads, sizeof *workers);
  int t;
  if (!workers)
    return NULL;
  for (t = 0; t < threads; t++) {
    workers[t].m = m;
    workers[t].cfg = cfg;
    workers[t].scratch = malloc(m->n * sizeof(double));
    if (!workers[t].scratch) {
      while (t-- > 0)
        free(workers[t].scratch);
      free(workers);
      return NULL;
    }
  }
  return workers;
}

static void free_workers(worker *workers, int threads)
{
  int t;
  for (t = 0; t < threads; t++)
    free(workers[t].scratch);
  free(workers);
}

/* All but the last round of a first batch of size subsamples, merged
 * into out: the pilot (subsamples 0 .. FMI_PILOT - 1 scored in full, the
 * SPRT in score designed from them), then rounds of FMI_PILOT, each
 * re-designing the test from the best hypothesis so far (Chum-Matas 2008
 * do so at every new best; in one batch the test could not improve, and
 * with a pessimistic epsilon it rejects few). Returns the first subsample
 * of the last round, which the caller runs. */
static long long run_first_rounds(worker *workers, int threads,
                                  const fmi_matches *m, long long size,
                                  fmi_score_config *score,
                                  fmi_search_report *out,
                                  fmi_score_tally *tally)
{
  size_t supports[FMI_PILOT * FM_MAX_SOLUTIONS], i;
  fmi_score_config full = *score;
  int t, used = m->n >= FMI_ROUND_THREADS_MIN ? threads : 1;
  for (i = 0; i < FMI_PILOT * FM_MAX_SOLUTIONS; i++)
    supports[i] = SIZE_MAX;
  full.sprt_A = 0;
  reset_workers(workers, used, out, &full);
  for (t = 0; t < used; t++)
    workers[t].supports = supports;
  run_batch(workers, used, 0, FMI_PILOT);
  for (t = 0; t < used; t++)
    workers[t].supports = NULL;
  merge_batch(workers, used, out, tally, -1);
  design_sprt(score, supports, &out->best, m->n);
  for (i = FMI_PILOT; (long long)i + FMI_PILOT < size; i += FMI_PILOT) {
    reset_workers(workers, used, out, score);
    run_batch(workers, used, (long long)i, (long long)i + FMI_PILOT);
    merge_batch(workers, used, out, tally, -1);
    update_sprt(score, tally, &out->best, m->n);
  }
  return (long long)i;
}

/* The local optimisation of the new best hypothesis, and the cheaper
 * reweighting of the runner-up (the second best of the hypotheses drawn
 * since the last optimisation, when there is one): a minimal sample's F
 * carries the noise of its 7 matches, and with few matches the best raw
 * score may lead to a wrong basin while the runner-up's leads to the
 * scene's (plant of kusvod2, 30 matches: 8 of 30 seeds lost at 3 px
 * without it, 5 with it). The better of the two becomes the best. */
static void improve_two(const fmi_search_config *cfg, fmi_search_report *out)
{
  cfg->improve(cfg->context, &out->best);
  if (cfg->improve_runner && out->runner.score < HUGE_VAL) {
    fmi_hypothesis h = out->runner;
    cfg->improve_runner(cfg->context, &h);
    if (better(h.score, h.sample, h.solution, &out->best))
      out->best = h;
  }
}

/* Subsamples needed for `confidence` that one was good, from the best
 * hypothesis's inliers (within the band, as the score counts them): drawn
 * without replacement, and, when matches share points (cfg->groups, the
 * 7-point kernel's samples; mask: n bytes), holding no point twice. */
static long long samples_needed(const fmi_matches *m,
                                const fmi_search_config *cfg,
                                const fmi_hypothesis *best,
                                unsigned char *mask)
{
  int size = cfg->solve ? cfg->sample_size : FMI_SAMPLE_SIZE;
  size_t i, inliers = best->support;
  if (mask) {
    double tau2 = cfg->score.threshold * cfg->score.threshold;
    for (i = 0, inliers = 0; i < m->n; i++) {
      mask[i] = fmi_match_residual(cfg->score.residual, m, best->F, i) < tau2;
      inliers += mask[i];
    }
  }
  return fmi_samples_needed_for(
      fmi_good_sample_probability(cfg->groups, mask, m->n, inliers, size),
      cfg->confidence, cfg->max_samples);
}

/* The order in which the scorer verifies the matches: a permutation drawn
 * from the seed, so that the SPRT sees a fair sample of them first however
 * the input is sorted (outliers first, say). */
static size_t *verification_order(size_t n, uint64_t seed)
{
  size_t *order = malloc(n * sizeof *order), i;
  fmi_rng rng;
  if (!order)
    return NULL;
  fmi_rng_init(&rng, seed, FMI_ORDER_STREAM);
  for (i = 0; i < n; i++)
    order[i] = i;
  for (i = n; i > 1; i--) { /* Fisher-Yates */
    size_t j = (size_t)(fmi_rng_uniform(&rng) * (double)i), t;
    j = j < i ? j : i - 1;
    t = order[i - 1];
    order[i - 1] = order[j];
    order[j] = t;
  }
  return order;
}

fm_status fmi_search(const fmi_matches *m, const fmi_search_config *cfg,
                     fmi_search_report *out)
{
  int threads = cfg->threads < 1 ? 1 : (cfg->threads > 1024 ? 1024
                                                            : cfg->threads);
  long long needed = cfg->max_samples, last_improved = -1;
  fmi_score_config score = cfg->score;
  fmi_score_tally tally = {0, 0, 0};
  worker *workers = new_workers(m, cfg, threads);
  size_t *order = verification_order(m->n, cfg->seed);
  int grouped = cfg->groups && !cfg->solve;
  unsigned char *mask = grouped ? malloc(m->n) : NULL;
  if (!workers || !order || (grouped && !mask)) {
    if (workers)
      free_workers(workers, threads);
    free(order);
    free(mask);
    return FM_ENOMEM;
  }
  score.order = order;
  memset(out, 0, sizeof *out);
  out->best.score = HUGE_VAL;
  out->best.sample = -1;
  out->runner = out->best;
  out->stop = FMI_STOP_ALL_DRAWN;
  while (out->drawn < needed) {
    long long size = out->drawn / 2, start = out->drawn;
    size = size < FMI_BATCH_MIN ? FMI_BATCH_MIN
                                : (size > FMI_BATCH_MAX ? FMI_BATCH_MAX : size);
    if (size > needed - out->drawn)
      size = needed - out->drawn;
    if (start == 0 && cfg->adaptive && score.sprt_A > 0 && size > FMI_PILOT)
      start = run_first_rounds(workers, threads, m, size, &score, out,
                               &tally);
    reset_workers(workers, threads, out, &score);
    run_batch(workers, threads, start, out->drawn + size);
    out->drawn += size;
    merge_batch(workers, threads, out, &tally, last_improved);
    if (out->best.sample != last_improved && out->best.score < HUGE_VAL) {
      if (cfg->improve)
        improve_two(cfg, out);
      last_improved = out->best.sample;
    }
    out->runner.score = HUGE_VAL;
    out->runner.sample = -1;
    if (out->degenerate == out->drawn &&
        out->drawn >= fmi_samples_degenerate_limit(cfg->confidence)) {
      out->stop = FMI_STOP_ALL_DEGENERATE;
      break;
    }
    if (cfg->adaptive) {
      if (score.sprt_A > 0 || cfg->score.sprt_A > 0)
        update_sprt(&score, &tally, &out->best, m->n);
      /* The test rejected every hypothesis so far: its guess of epsilon
       * was too high for these data. Without a best model there is
       * nothing to compare against; the next batch scores in full. */
      if (!(out->best.score < HUGE_VAL))
        score.sprt_A = 0;
      if (out->best.score < HUGE_VAL) {
        long long k = samples_needed(m, cfg, &out->best, mask);
        if (k < needed)
          needed = k;
      }
    }
  }
  if (cfg->adaptive && out->stop != FMI_STOP_ALL_DEGENERATE)
    out->stop = needed < cfg->max_samples ? FMI_STOP_CONFIDENCE
                                          : FMI_STOP_MAX_ITERATIONS;
  free_workers(workers, threads);
  free(order);
  free(mask);
  return FM_OK;
}
