/* Distinct objects may be used from different threads at once: estimates
 * made concurrently equal, bit for bit, the one made alone. */
#include <pthread.h>
#include <string.h>

#include "test.h"
#include "scenes.h"

#define THREADS 4
#define ROUNDS 50

static scene shared_scene;

typedef struct job {
  const char *method;
  double F[9];
  int ok;
} job;

static void *run(void *arg)
{
  job *j = arg;
  fm_estimator *e = fm_estimator_new();
  int k;
  j->ok = e != NULL;
  fm_estimator_set_string(e, "method", j->method);
  for (k = 0; k < ROUNDS && j->ok; k++) {
    fm_result *r = NULL;
    double F[9];
    if (fm_estimate(e, shared_scene.n, shared_scene.x1, shared_scene.x2, &r) !=
        FM_OK) {
      j->ok = 0;
      break;
    }
    fm_result_get_F(r, F);
    if (k > 0 && memcmp(F, j->F, sizeof F) != 0)
      j->ok = 0;
    memcpy(j->F, F, sizeof F);
    fm_result_free(r);
  }
  fm_estimator_free(e);
  return NULL;
}

int main(void)
{
  static const char *const methods[] = {"8point", "rank2", "7point",
                                        "8point-fixed"};
  pthread_t threads[THREADS];
  job jobs[THREADS], alone[THREADS];
  int i;
  CHECK(make_scene(&shared_scene, SCENE_GENERAL, 300, 1, 0, 3));
  for (i = 0; i < THREADS; i++) {
    alone[i].method = methods[i];
    run(&alone[i]);
    jobs[i].method = methods[i];
    CHECK(pthread_create(&threads[i], NULL, run, &jobs[i]) == 0);
  }
  for (i = 0; i < THREADS; i++) {
    CHECK(pthread_join(threads[i], NULL) == 0);
    CHECK(jobs[i].ok && alone[i].ok);
    CHECK(memcmp(jobs[i].F, alone[i].F, sizeof jobs[i].F) == 0);
  }
  return test_finish("test_threads");
}
