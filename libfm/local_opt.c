/* Local optimisation of a promising hypothesis (LO-RANSAC, Chum, Matas
 * and Kittler 2003; Lebeda, Matas and Chum 2012): inner subsamples of its
 * inliers, each fitted by least squares, then iteratively reweighted least
 * squares with the marginal score's weights from the best of them. Every
 * candidate is kept only when it scores better. */
#include <math.h>
#include <string.h>

#include "internal.h"

/* Inner subsamples per local optimisation, their size (twice the minimal
 * sample), and the reweighting iterations from the best of them. */
#define FMI_LO_INNER 10
#define FMI_LO_SAMPLE 14
#define FMI_LO_IRLS 4
/* The local optimisation takes every k-th match, about this many in all,
 * for its fits and its scores: it has only to reach the basin of the best
 * F (Lebeda, Matas and Chum 2012 bound its least squares likewise), and
 * its inner fits and scores then cost the same for any number of matches
 * (only the final rescoring of its result visits every match); the final
 * fit takes every inlier. */
#define FMI_LO_ROWS 1000
/* Stream numbers of the inner subsamples, apart from the outer ones. */
#define FMI_LO_STREAM UINT64_C(0x4c4f000000000000)

/* Row weight of match i for F: sqrt(w) / |grad|, so that the weighted
 * algebraic residual is sqrt(w) times the Sampson distance (Sect. 3.4.1). */
static double sampson_row_weight(const fmi_matches *m, const double F[9],
                                 const double p1[2], const double p2[2],
                                 double w)
{
  double alg = fmi_algebraic(F, p1, p2);
  double s2 = fmi_squared_residual(FMI_RES_SAMPSON, F, p1, p2, m->s1, m->s2);
  return (w > 0 && s2 > 0 && alg != 0) ? sqrt(w * s2) / fabs(alg)
                                       : (w > 0 ? sqrt(w) : 0);
}

/* F from the rank-2 8-point solution of the reduced system R. */
static int solve_reduced(const double R[81], double out[9])
{
  double s[9], Vt[81];
  if (fmi_svd9(R, s, Vt) != FM_OK)
    return 0;
  fmi_eight_point(Vt, out);
  fm_closest_singular(out, out);
  return fm_normalize_F(out, out) == FM_OK;
}

/* The reweighted fits take every stride-th of n matches. */
static size_t lo_stride(size_t n)
{
  return n > FMI_LO_ROWS ? n / FMI_LO_ROWS : 1;
}

size_t fmi_lo_row_count(size_t n)
{
  size_t stride = lo_stride(n);
  return (n + stride - 1) / stride;
}

/* One reweighted least-squares step over every match, with the marginal
 * score's weights of the residuals under F. */
static int reweighted_fit(const fmi_lo_context *c, const double F[9],
                          double out[9])
{
  const fmi_matches *m = c->m;
  size_t i, k = 0, stride = lo_stride(m->n);
  double R[81], *p1 = c->rows, *p2 = c->rows + 2 * fmi_lo_row_count(m->n);
  /* Only the matches of nonzero weight enter the design matrix. */
  for (i = 0; i < m->n; i += stride) {
    double r2 = fmi_match_residual(c->score->residual, m, F, i), w;
    fmi_match_u(m, i, &p1[2 * k], &p2[2 * k]);
    w = sampson_row_weight(m, F, &p1[2 * k], &p2[2 * k],
                           fmi_marginal_weight(r2, c->score->threshold));
    if (!(w > 0))
      continue;
    c->weights[k] = w;
    k++;
  }
  if (k < 8)
    return 0;
  fmi_design_reduce(k, p1, p2, fmi_identity3, fmi_identity3, c->weights, R);
  return solve_reduced(R, out);
}

/* Least squares over FMI_LO_SAMPLE of the pool's matches. */
static int inner_fit(const fmi_lo_context *c, const double F[9], size_t pool,
                     uint64_t stream, double out[9])
{
  const fmi_matches *m = c->m;
  double x1[2 * FMI_LO_SAMPLE], x2[2 * FMI_LO_SAMPLE], w[FMI_LO_SAMPLE];
  double R[81];
  size_t chosen[FMI_LO_SAMPLE];
  fmi_rng rng;
  int k = 0, j;
  fmi_rng_init(&rng, c->seed, stream);
  while (k < FMI_LO_SAMPLE) {
    size_t i = c->pool[(size_t)(fmi_rng_uniform(&rng) * (double)pool)];
    for (j = 0; j < k && chosen[j] != i; j++)
      ;
    if (j < k)
      continue;
    chosen[k] = i;
    fmi_match_u(m, i, &x1[2 * k], &x2[2 * k]);
    w[k] = sampson_row_weight(m, F, &x1[2 * k], &x2[2 * k], 1);
    k++;
  }
  fmi_design_reduce(FMI_LO_SAMPLE, x1, x2, fmi_identity3, fmi_identity3, w,
                    R);
  return solve_reduced(R, out);
}

/* The score of F over every match, or HUGE_VAL as soon as it exceeds
 * bound. */
static double full_score(const fmi_lo_context *c, const double F[9],
                         double bound, size_t *support)
{
  fmi_score_config full = *c->score;
  fmi_score_tally tally = {0, 0, 0};
  full.sprt_A = 0;
  return fmi_score(&full, c->m, F, bound, c->scratch, support, &tally);
}

/* The same over every lo_stride-th match (every match when the stride is
 * 1, with the same sum). */
static double subset_score(const fmi_lo_context *c, const double F[9],
                           double bound, size_t *support)
{
  const fmi_matches *m = c->m;
  double tau = c->score->threshold, tau2 = tau * tau, sum = 0;
  size_t i, stride = lo_stride(m->n), inliers = 0;
  if (stride == 1)
    return full_score(c, F, bound, support);
  for (i = 0; i < m->n; i += stride) {
    double r2 = fmi_match_residual(c->score->residual, m, F, i);
    inliers += r2 < tau2;
    sum += fmi_marginal_loss(r2, tau);
    if (sum > bound)
      return HUGE_VAL;
  }
  *support = inliers;
  return sum;
}

/* Replaces *h by F when F scores better on the subset. */
static int try_model(const fmi_lo_context *c, const double F[9],
                     fmi_hypothesis *h)
{
  size_t support;
  double score;
  if (fmi_rank_below_two(F))
    return 0;
  score = subset_score(c, F, h->score, &support);
  if (!(score < h->score))
    return 0;
  memcpy(h->F, F, 9 * sizeof *F);
  h->score = score;
  h->support = support;
  return 1;
}

/* The local optimisation with `inner` inner subsamples (0: only the
 * reweighting). */
static void optimise(fmi_lo_context *c, fmi_hypothesis *best, int inner_count)
{
  const fmi_matches *m = c->m;
  fmi_hypothesis h = *best;
  double tau2 = c->score->threshold * c->score->threshold, F[9];
  size_t pool = 0, stride = lo_stride(m->n), support;
  int inner, it, changed = 1, improved = 0;
  if (stride > 1)
    h.score = subset_score(c, h.F, HUGE_VAL, &h.support);
  for (inner = 0; inner < inner_count; inner++) {
    size_t i;
    if (changed) { /* the inliers of the current h */
      for (i = 0, pool = 0; i < m->n; i += stride)
        if (fmi_match_residual(c->score->residual, m, h.F, i) < tau2)
          c->pool[pool++] = i;
      changed = 0;
    }
    if (pool < 2 * FMI_LO_SAMPLE)
      break; /* too few inliers for a subsample of them */
    if (!inner_fit(c, h.F, pool, FMI_LO_STREAM +
                   (uint64_t)best->sample * FMI_LO_INNER + (uint64_t)inner,
                   F))
      continue;
    changed = try_model(c, F, &h);
    improved |= changed;
  }
  for (it = 0; it < FMI_LO_IRLS && reweighted_fit(c, h.F, F); it++) {
    if (!try_model(c, F, &h))
      break;
    improved = 1;
  }
  if (!improved)
    return;
  if (stride == 1) {
    *best = h;
    return;
  }
  /* Scored on the subset, kept only when better over every match. */
  h.score = full_score(c, h.F, best->score, &support);
  h.support = support;
  if (h.score < best->score)
    *best = h;
}

void fmi_local_optimisation(void *context, fmi_hypothesis *best)
{
  optimise(context, best, FMI_LO_INNER);
}

void fmi_reweighted_optimisation(void *context, fmi_hypothesis *best)
{
  optimise(context, best, 0);
}
