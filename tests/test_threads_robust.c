/* The robust and nonlinear methods from many threads at once, each
 * sampling on threads of its own: on distinct estimators the estimates
 * equal, bit for bit, those made alone; on one shared configured estimator
 * every thread gets the estimate made alone. Run under ThreadSanitizer by
 * the preset "tsan", which sees the data races themselves. */
#include <pthread.h>
#include <string.h>

#include "test.h"
#include "scenes.h"

#define THREADS 4
#define ROUNDS 3

static scene outlier_scene;

typedef struct job {
  fm_estimator *estimator; /* shared, or NULL for one of the job's own */
  const char *method;
  double F[9];
  unsigned char inliers[200];
  int ok;
} job;

static fm_estimator *robust_estimator(const char *method)
{
  fm_estimator *e = fm_estimator_new();
  if (e && (fm_estimator_set_string(e, "method", method) != FM_OK ||
            fm_estimator_set_int(e, "threads", 2) != FM_OK ||
            fm_estimator_set_int(e, "seed", 9) != FM_OK)) {
    fm_estimator_free(e);
    return NULL;
  }
  return e;
}

/* ROUNDS estimates, which must all agree; the last kept in the job. */
static void *run(void *arg)
{
  job *j = arg;
  fm_estimator *e = j->estimator ? j->estimator : robust_estimator(j->method);
  int k;
  j->ok = e != NULL;
  for (k = 0; k < ROUNDS && j->ok; k++) {
    fm_result *r = NULL;
    double F[9];
    if (fm_estimate(e, outlier_scene.n, outlier_scene.x1, outlier_scene.x2,
                    &r) != FM_OK) {
      j->ok = 0;
      break;
    }
    fm_result_get_F(r, F);
    if (k > 0 && memcmp(F, j->F, sizeof F) != 0)
      j->ok = 0;
    memcpy(j->F, F, sizeof F);
    fm_result_get_inliers(r, j->inliers);
    fm_result_free(r);
  }
  if (!j->estimator)
    fm_estimator_free(e);
  return NULL;
}

static void same_as_alone(job *jobs, const job *alone)
{
  pthread_t threads[THREADS];
  int i;
  for (i = 0; i < THREADS; i++)
    CHECK(pthread_create(&threads[i], NULL, run, &jobs[i]) == 0);
  for (i = 0; i < THREADS; i++) {
    CHECK(pthread_join(threads[i], NULL) == 0);
    CHECK(jobs[i].ok && alone[i].ok);
    CHECK(memcmp(jobs[i].F, alone[i].F, sizeof jobs[i].F) == 0);
    CHECK(memcmp(jobs[i].inliers, alone[i].inliers, outlier_scene.n) == 0);
  }
}

int main(void)
{
  static const char *const methods[THREADS] = {"ransac", "lmeds",
                                               "m-estimator", "nonlinear"};
  job jobs[THREADS], alone[THREADS];
  fm_estimator *shared;
  int i;
  CHECK(make_scene(&outlier_scene, SCENE_GENERAL, 200, 0.5, 0.3, 4));
  /* distinct estimators, one per method */
  memset(jobs, 0, sizeof jobs);
  memset(alone, 0, sizeof alone);
  for (i = 0; i < THREADS; i++) {
    alone[i].method = jobs[i].method = methods[i];
    run(&alone[i]);
  }
  same_as_alone(jobs, alone);
  /* one shared lmeds, then one shared ransac */
  for (i = 0; i < 2; i++) {
    int k;
    shared = robust_estimator(methods[i]);
    CHECK(shared != NULL);
    for (k = 0; k < THREADS; k++) {
      jobs[k] = alone[i];
      jobs[k].estimator = shared;
      jobs[k].ok = 0;
    }
    {
      job same[THREADS];
      for (k = 0; k < THREADS; k++)
        same[k] = alone[i];
      same_as_alone(jobs, same);
    }
    fm_estimator_free(shared);
  }
  return test_finish("test_threads_robust");
}
