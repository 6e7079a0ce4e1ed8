/* The statistical covariance of F, Sect. 3.8.1: the estimate repeated on
 * perturbations of the matches by Gaussian noise of the estimated level
 * (or of the matches' own covariances), every F brought to unit norm and
 * to the sign of the estimate, and the sample mean and covariance taken.
 *
 * Run k perturbs with the random stream (seed, FMI_MC_STREAM + k), and the
 * runs are summed in index order once all are done, so that no split of
 * the runs over threads changes a bit. */
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

/* Streams from 2^63 on: apart from the subsample streams (0, 1, ...) of
 * the robust methods under the same seed. */
#define FMI_MC_STREAM (UINT64_C(1) << 63)

/* Fewest successful runs a covariance is taken from. */
#define FMI_MC_LEAST 10

/* What every run shares: the estimator it runs, the matches it perturbs
 * (the inliers for lmeds and ransac) and the noise. */
typedef struct mc_plan {
  fm_estimator run;
  size_t m;               /* matches perturbed and re-estimated */
  double *x1, *x2;        /* m x 2 */
  double *cov1, *cov2;    /* m x 3, or NULL: sigma^2 I */
  double sigma;
  uint64_t seed;
  long long runs;
  double *F, *e1, *e2;    /* per run: 9, 3, 3 values */
  unsigned char *ok;      /* per run */
  /* Runs done by all threads, which the calling thread reports. */
  fm_progress_fn progress;
  void *progress_user;
  pthread_mutex_t lock;
  long long done, reported;
} mc_plan;

typedef struct mc_worker {
  mc_plan *plan;
  int reports;            /* the calling thread's worker */
  long long first, last;
  double *y1, *y2;        /* m x 2 each: the perturbed matches */
} mc_worker;

/* x + L g for the Cholesky factor L of covariance c (xx, xy, yy). */
static void perturb_point(fmi_rng *rng, const double x[2], const double *c,
                          double sigma, double y[2])
{
  double g0 = fmi_rng_gaussian(rng), g1 = fmi_rng_gaussian(rng);
  if (!c) {
    y[0] = x[0] + sigma * g0;
    y[1] = x[1] + sigma * g1;
    return;
  }
  {
    double l00 = sqrt(c[0]), l10 = c[1] / l00;
    double l11 = sqrt(fmax(c[2] - l10 * l10, 0));
    y[0] = x[0] + l00 * g0;
    y[1] = x[1] + l10 * g0 + l11 * g1;
  }
}

static void run_one(const mc_plan *plan, long long k, double *y1, double *y2)
{
  fmi_rng rng;
  fm_result *res = NULL;
  fm_estimator run = plan->run;
  size_t i;
  fmi_rng_init(&rng, plan->seed, FMI_MC_STREAM + (uint64_t)k);
  for (i = 0; i < plan->m; i++) {
    perturb_point(&rng, &plan->x1[2 * i], plan->cov1 ? &plan->cov1[3 * i] : NULL,
                  plan->sigma, &y1[2 * i]);
    perturb_point(&rng, &plan->x2[2 * i], plan->cov2 ? &plan->cov2[3 * i] : NULL,
                  plan->sigma, &y2[2 * i]);
  }
  plan->ok[k] = fm_estimate_weighted(&run, plan->m, y1, y2, plan->cov1,
                                     plan->cov2, &res) == FM_OK;
  if (plan->ok[k]) {
    fm_result_get_F(res, &plan->F[9 * k]);
    fm_result_get_epipoles(res, &plan->e1[3 * k], &plan->e2[3 * k]);
  }
  fm_result_free(res);
}

/* One more run done; the calling thread reports every hundredth of them
 * (and the last it sees). */
static void count_run(mc_worker *w)
{
  mc_plan *plan = w->plan;
  long long done;
  if (!plan->progress)
    return;
  pthread_mutex_lock(&plan->lock);
  done = ++plan->done;
  pthread_mutex_unlock(&plan->lock);
  if (w->reports && (done - plan->reported >= plan->runs / 100 ||
                     done == plan->runs)) {
    plan->reported = done;
    plan->progress(plan->progress_user, done, plan->runs);
  }
}

static void *run_worker(void *arg)
{
  mc_worker *w = arg;
  long long k;
  for (k = w->first; k < w->last; k++) {
    run_one(w->plan, k, w->y1, w->y2);
    count_run(w);
  }
  return NULL;
}

/* The runs split over at most FMI_MC_THREADS threads (a thread that
 * cannot start has its share run by the caller; no split changes a bit). */
#define FMI_MC_THREADS 64
static fm_status run_all(mc_plan *plan, int threads)
{
  mc_worker workers[FMI_MC_THREADS];
  pthread_t id[FMI_MC_THREADS];
  int t, started[FMI_MC_THREADS] = {0};
  fm_status status = FM_OK;
  if (threads > FMI_MC_THREADS)
    threads = FMI_MC_THREADS;
  if (threads > plan->runs)
    threads = (int)plan->runs;
  for (t = 0; t < threads; t++) {
    workers[t].plan = plan;
    workers[t].reports = t == 0;
    workers[t].first = plan->runs * t / threads;
    workers[t].last = plan->runs * (t + 1) / threads;
    workers[t].y1 = malloc(4 * (plan->m ? plan->m : 1) * sizeof(double));
    workers[t].y2 = workers[t].y1 ? workers[t].y1 + 2 * plan->m : NULL;
    if (!workers[t].y1)
      status = FM_ENOMEM;
  }
  if (status == FM_OK) {
    for (t = 1; t < threads; t++)
      started[t] = pthread_create(&id[t], NULL, run_worker, &workers[t]) == 0;
    run_worker(&workers[0]);
    for (t = 1; t < threads; t++) {
      if (started[t])
        pthread_join(id[t], NULL);
      else
        run_worker(&workers[t]);
    }
    /* The last runs may have ended in other threads. */
    if (plan->progress && plan->reported < plan->runs)
      plan->progress(plan->progress_user, plan->runs, plan->runs);
  }
  for (t = 0; t < threads; t++)
    free(workers[t].y1);
  return status;
}

/* v scaled to the sign of ref (dot product non-negative). */
static void align(double *v, const double *ref, int size)
{
  double dot = 0;
  int k;
  for (k = 0; k < size; k++)
    dot += v[k] * ref[k];
  if (dot < 0)
    for (k = 0; k < size; k++)
      v[k] = -v[k];
}

/* Mean and covariance (divided by count - 1) of the size-vectors v[k] of
 * the successful runs, in run order. */
static void sample_moments(const mc_plan *plan, const double *v, int size,
                           long long count, double *mean, double *cov)
{
  long long k;
  int a, b;
  memset(mean, 0, (size_t)size * sizeof *mean);
  memset(cov, 0, (size_t)(size * size) * sizeof *cov);
  for (k = 0; k < plan->runs; k++)
    if (plan->ok[k])
      for (a = 0; a < size; a++)
        mean[a] += v[size * k + a] / (double)count;
  for (k = 0; k < plan->runs; k++)
    if (plan->ok[k])
      for (a = 0; a < size; a++)
        for (b = 0; b < size; b++)
          cov[size * a + b] += (v[size * k + a] - mean[a]) *
                               (v[size * k + b] - mean[b]) /
                               (double)(count - 1);
}

/* The covariance of the epipoles' pixel positions over the runs, from
 * their homogeneous unit vectors (NaN when one is at infinity). */
static void pixel_moments(const mc_plan *plan, const double *e,
                          long long count, double cov[4])
{
  double *xy = malloc(2 * (size_t)plan->runs * sizeof *xy), mean[2];
  long long k;
  if (!xy) {
    cov[0] = cov[1] = cov[2] = cov[3] = NAN;
    return;
  }
  for (k = 0; k < plan->runs; k++) {
    xy[2 * k] = plan->ok[k] ? e[3 * k] / e[3 * k + 2] : 0;
    xy[2 * k + 1] = plan->ok[k] ? e[3 * k + 1] / e[3 * k + 2] : 0;
  }
  sample_moments(plan, xy, 2, count, mean, cov);
  free(xy);
}

static void summarise(const fm_result *r, const mc_plan *plan,
                      long long count, fmi_uncertainty *u)
{
  long long k;
  int a;
  double mean[3];
  for (k = 0; k < plan->runs; k++)
    if (plan->ok[k]) {
      align(&plan->F[9 * k], r->F[0], 9);
      align(&plan->e1[3 * k], r->e1, 3);
      align(&plan->e2[3 * k], r->e2, 3);
    }
  sample_moments(plan, plan->F, 9, count, u->mean_F, u->cov_F);
  sample_moments(plan, plan->e1, 3, count, mean, u->cov_e_h[0]);
  sample_moments(plan, plan->e2, 3, count, mean, u->cov_e_h[1]);
  for (a = 0; a < 2; a++) {
    const double *e = a == 0 ? r->e1 : r->e2;
    u->epipole_status[a] = fmi_epipole_status(e, u->cov_e_h[a]);
    if (u->epipole_status[a] == FM_EPIPOLE_AT_INFINITY)
      fmi_epipole_pixel_covariance(e, u->cov_e_h[a], u->cov_e[a]);
    else
      pixel_moments(plan, a == 0 ? plan->e1 : plan->e2, count, u->cov_e[a]);
  }
}

/* The estimator each run uses: the same options, without uncertainty and
 * on one thread; lmeds and ransac re-run only their final refinement
 * (method nonlinear with criterion refine) on their inliers. */
static void plan_estimator(const fm_estimator *self, const fm_result *r,
                           fm_estimator *run)
{
  memcpy(run->options, self->options, sizeof run->options);
  run->message[0] = '\0';
  run->options[FMI_EST_UNCERTAINTY].integer = FMI_UNCERTAINTY_NONE;
  run->options[FMI_EST_THREADS].integer = 1;
  run->progress = NULL;
  if (r->method == FMI_METHOD_LMEDS || r->method == FMI_METHOD_RANSAC) {
    run->options[FMI_EST_METHOD].integer = FMI_METHOD_NONLINEAR;
    run->options[FMI_EST_CRITERION].integer =
        self->options[FMI_EST_REFINE].integer - 1;
    run->options[FMI_EST_INITIAL].integer = FMI_INITIAL_8POINT;
  }
}

/* The matches the runs perturb: all of them, or the inliers of lmeds and
 * ransac. */
static fm_status plan_matches(const fm_result *r, mc_plan *plan)
{
  int subset = r->method == FMI_METHOD_LMEDS || r->method == FMI_METHOD_RANSAC;
  size_t i, m = 0, n = r->n;
  plan->x1 = malloc(4 * (n ? n : 1) * sizeof *plan->x1);
  if (!plan->x1)
    return FM_ENOMEM;
  plan->x2 = plan->x1 + 2 * n;
  for (i = 0; i < n; i++)
    if (!subset || fmi_result_weight(r, i) != 0) {
      memcpy(&plan->x1[2 * m], &r->x1[2 * i], 2 * sizeof(double));
      memcpy(&plan->x2[2 * m], &r->x2[2 * i], 2 * sizeof(double));
      m++;
    }
  plan->m = m;
  plan->cov1 = r->cov1; /* only method nonlinear has covariances */
  plan->cov2 = r->cov2;
  return FM_OK;
}

static fm_status allocate_runs(mc_plan *plan)
{
  size_t runs = (size_t)plan->runs;
  plan->F = malloc(15 * runs * sizeof *plan->F);
  plan->ok = malloc(runs);
  if (!plan->F || !plan->ok)
    return FM_ENOMEM;
  plan->e1 = plan->F + 9 * runs;
  plan->e2 = plan->F + 12 * runs;
  return FM_OK;
}

fm_status fmi_uncertainty_statistical(fm_estimator *self, fm_result *r,
                                      fmi_uncertainty *u)
{
  mc_plan plan;
  long long k, count = 0;
  fm_status status;
  if ((r->method == FMI_METHOD_LMEDS || r->method == FMI_METHOD_RANSAC) &&
      self->options[FMI_EST_REFINE].integer == FMI_REFINE_NONE) {
    fmi_message_set(self->message, "uncertainty 'statistical' of method "
                    "'%s' re-runs its refinement over the inliers: it needs "
                    "a refine criterion", r->method_name);
    return FM_EINVAL;
  }
  memset(&plan, 0, sizeof plan);
  plan_estimator(self, r, &plan.run);
  plan.sigma = u->sigma;
  plan.seed = (uint64_t)self->options[FMI_EST_SEED].integer;
  plan.runs = self->options[FMI_EST_UNCERTAINTY_RUNS].integer;
  plan.progress = self->progress;
  plan.progress_user = self->progress_user;
  if (plan.progress && pthread_mutex_init(&plan.lock, NULL) != 0)
    plan.progress = NULL; /* no reports rather than no covariance */
  status = plan_matches(r, &plan);
  if (status == FM_OK)
    status = allocate_runs(&plan);
  if (status == FM_OK)
    status = run_all(&plan,
                     fmi_thread_count(self->options[FMI_EST_THREADS].integer));
  if (status == FM_OK) {
    for (k = 0; k < plan.runs; k++)
      count += plan.ok[k];
    u->runs = plan.runs;
    u->failures = plan.runs - count;
    if (count >= FMI_MC_LEAST)
      summarise(r, &plan, count, u);
    else {
      fmi_message_set(self->message, "uncertainty 'statistical': only %lld "
                      "of %lld perturbed re-estimations succeeded",
                      count, plan.runs);
      status = FM_EDEGENERATE;
    }
  } else
    fmi_message_set(self->message, "out of memory");
  if (plan.progress)
    pthread_mutex_destroy(&plan.lock);
  free(plan.x1);
  free(plan.F);
  free(plan.ok);
  return status;
}
