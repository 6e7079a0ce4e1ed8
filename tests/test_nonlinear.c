/* Method nonlinear (Sect. 3.4-3.6): convergence from perturbed starts, a
 * cost that never increases, map switching (also away from a small fixed
 * coefficient), exact starts, the evaluation limit over all map switches,
 * rank-3 starts, the reweighting of criterion iterative-linear, epipoles at
 * infinity, repeatability, the NLopt backend reaching MINPACK's minimum,
 * accuracy beyond the linear methods, and per-match covariances. */
#include <string.h>

#include "test.h"
#include "scenes.h"
#include "internal.h"

static const char *const criteria[] = {"epipolar", "sampson", "reprojection",
                                       "iterative-linear"};

static fm_estimator *nonlinear(const char *criterion, const char *optimizer)
{
  fm_estimator *e = fm_estimator_new();
  fm_estimator_set_string(e, "method", "nonlinear");
  fm_estimator_set_string(e, "criterion", criterion);
  fm_estimator_set_string(e, "optimizer", optimizer);
  return e;
}

/* A problem in Hartley-normalised coordinates, as refine.c builds it. */
static void normalised_problem(const scene *s, int criterion, double *work,
                               double T1[9], double T2[9], fmi_problem *pb)
{
  fmi_point_stats st;
  size_t i;
  fmi_point_stats_compute(s->n, s->x1, &st);
  fmi_normalization(FMI_NORM_ISOTROPIC, &st, T1);
  fmi_point_stats_compute(s->n, s->x2, &st);
  fmi_normalization(FMI_NORM_ISOTROPIC, &st, T2);
  for (i = 0; i < s->n; i++) {
    work[2 * i] = T1[0] * s->x1[2 * i] + T1[2];
    work[2 * i + 1] = T1[4] * s->x1[2 * i + 1] + T1[5];
    work[2 * s->n + 2 * i] = T2[0] * s->x2[2 * i] + T2[2];
    work[2 * s->n + 2 * i + 1] = T2[4] * s->x2[2 * i + 1] + T2[5];
  }
  pb->n = s->n;
  pb->x1 = work;
  pb->x2 = work + 2 * s->n;
  pb->idx = NULL;
  pb->T1 = pb->T2 = NULL;
  pb->cov1 = pb->cov2 = NULL;
  pb->var1 = T1[0] * T1[0];
  pb->var2 = T2[0] * T2[0];
  pb->criterion = criterion;
}

/* F in the normalised coordinates of T1, T2. */
static void to_normalised(const double F[9], const double T1[9],
                          const double T2[9], double Fn[9])
{
  double A[9], B[9], Bt[9];
  fmi_inverse3(T1, A);
  fmi_inverse3(T2, B);
  fmi_transpose3(B, Bt);
  fmi_mul3(Bt, F, Fn);
  fmi_mul3(Fn, A, Fn);
  fm_normalize_F(Fn, Fn);
}

static const fmi_refine_config config = {1e-12, 2000, 0.5};

/* Noise-free matches, a start far from the truth: every criterion and
 * optimizer lands on the true F; LM's cost never increases. */
static void perturbed_starts(void)
{
  static scene s;
  static double work[4 * 60];
  double T1[9], T2[9], truth[9], start[9];
  int c, k, trial;
  CHECK(make_scene(&s, SCENE_GENERAL, 60, 0, 0, 21));
  for (c = 0; c < 3; c++) {
    fmi_problem pb;
    normalised_problem(&s, c, work, T1, T2, &pb);
    to_normalised(s.F, T1, T2, truth);
    for (trial = 0; trial < 3; trial++) {
      double F[9], trace[200];
      fmi_refine_report rep;
      char msg[FMI_MESSAGE_SIZE];
      fmi_rng rng;
      fmi_rng_init(&rng, 5, (uint64_t)(10 * c + trial));
      for (k = 0; k < 9; k++)
        start[k] = truth[k] + 0.01 * fmi_rng_gaussian(&rng);
      fm_closest_singular(start, start);
      memcpy(F, start, sizeof F);
      memset(&rep, 0, sizeof rep);
      rep.trace = trace;
      rep.trace_size = 200;
      CHECK_STATUS(fmi_refine_minpack(&pb, &config, F, &rep, msg), FM_OK);
      if (!(F_distance(F, truth) < 1e-8))
        fprintf(stderr, "criterion %d trial %d: error %.3g cost %.3g -> %.3g, "
                "%d iterations, termination %d, %d switches\n", c, trial,
                F_distance(F, truth), rep.initial_cost, rep.cost,
                rep.iterations, (int)rep.termination, rep.map_switches);
      CHECK(F_distance(F, truth) < 1e-8);
      CHECK(rep.cost < 1e-16);
      CHECK(rep.initial_cost > 1);
      CHECK(rep.termination > 0);
      for (k = 1; k < rep.trace_count; k++)
        CHECK(trace[k] <= trace[k - 1] * (1 + 1e-12));
      memcpy(F, start, sizeof F);
      memset(&rep, 0, sizeof rep);
      CHECK_STATUS(fmi_refine_nlopt(&pb, &config, F, &rep, msg), FM_OK);
      CHECK(F_distance(F, truth) < 1e-7);
    }
  }
}

/* Started in the worst usable map, LM switches map and reaches the same
 * minimum as from the best one. */
static void map_switching(void)
{
  static scene s;
  static double work[4 * 80];
  double T1[9], T2[9], F0[9], Fa[9], Fb[9], worst = HUGE_VAL;
  fmi_problem pb;
  fmi_refine_report ra, rb;
  fmi_map map, bad = {0, 0, 0};
  char msg[FMI_MESSAGE_SIZE];
  fm_result *r = NULL;
  int i0, j0;
  CHECK(make_scene(&s, SCENE_FORWARD, 80, 1, 0, 22));
  CHECK_STATUS(estimate_with("8point", "isotropic", s.n, s.x1, s.x2, &r),
               FM_OK);
  fm_result_get_F(r, F0);
  fm_result_free(r);
  normalised_problem(&s, FMI_CRIT_SAMPSON, work, T1, T2, &pb);
  to_normalised(F0, T1, T2, F0);
  for (i0 = 0; i0 < 3; i0++)
    for (j0 = 0; j0 < 3; j0++) {
      fmi_map m = {i0, j0, 0};
      double q = fmi_map_quality(F0, &m), p[7];
      fmi_map_choose(F0, &map, NULL);
      m.fixed = map.fixed;
      if (q > 0 && q < worst && fmi_map_from_F(&m, F0, p) == FM_OK) {
        worst = q;
        bad = m;
      }
    }
  memcpy(Fa, F0, sizeof Fa);
  memcpy(Fb, F0, sizeof Fb);
  memset(&ra, 0, sizeof ra);
  memset(&rb, 0, sizeof rb);
  CHECK_STATUS(fmi_refine_minpack(&pb, &config, Fa, &ra, msg), FM_OK);
  CHECK_STATUS(fmi_refine_minpack_from(&pb, &config, &bad, Fb, &rb, msg),
               FM_OK);
  CHECK(rb.map_switches >= 1);
  CHECK_NEAR(rb.cost, ra.cost, 1e-9 * ra.cost);
  CHECK(F_distance(Fa, Fb) < 1e-6);
}

/* The coefficient of map m at index k (a, b, c, d) in F. */
static double map_coefficient(const double F[9], const fmi_map *m, int k)
{
  int i1 = m->i0 == 0 ? 1 : 0, i2 = m->i0 == 2 ? 1 : 2;
  int j1 = m->j0 == 0 ? 1 : 0, j2 = m->j0 == 2 ? 1 : 2;
  const int rows[4] = {i1, i2, i1, i2}, cols[4] = {j1, j1, j2, j2};
  return F[3 * rows[k] + cols[k]];
}

/* Forward motion, sigma 2: the 8-point start F0 of a Sampson problem in
 * normalised coordinates, its best map, and the same (i0, j0) with the
 * coefficient nearest 7e-3 of the largest fixed instead; returns that
 * share. */
static double small_coefficient_start(scene *s, double *work, fmi_problem *pb,
                                      double F0[9], fmi_map *best,
                                      fmi_map *shrunk)
{
  double T1[9], T2[9], ratio = 1;
  fm_result *r = NULL;
  int k;
  CHECK(make_scene(s, SCENE_FORWARD, 60, 2, 0, 26));
  CHECK_STATUS(estimate_with("8point", "isotropic", s->n, s->x1, s->x2, &r),
               FM_OK);
  fm_result_get_F(r, F0);
  fm_result_free(r);
  normalised_problem(s, FMI_CRIT_SAMPSON, work, T1, T2, pb);
  to_normalised(F0, T1, T2, F0);
  CHECK_STATUS(fmi_map_choose(F0, best, NULL), FM_OK);
  *shrunk = *best;
  for (k = 0; k < 4; k++) {
    double q = fabs(map_coefficient(F0, best, k) /
                    map_coefficient(F0, best, best->fixed));
    if (fabs(log(q / 7e-3)) < fabs(log(ratio / 7e-3))) {
      ratio = q;
      shrunk->fixed = k;
    }
  }
  return ratio;
}

/* Started in the best (i0, j0) but with a coefficient about 7e-3 of the
 * largest fixed to 1, LM leaves that map at once: it reaches the minimum
 * from the best map, for one more evaluation (the restart's), where
 * staying in the map crawls to a worse point. */
static void small_fixed_coefficient(void)
{
  static scene s;
  static double work[4 * 60];
  double F0[9], Fa[9], Fb[9], Fc[9], ratio;
  fmi_problem pb;
  fmi_refine_report ra, rb, rc;
  fmi_map best, shrunk;
  fmi_refine_config stay = config;
  char msg[FMI_MESSAGE_SIZE];
  ratio = small_coefficient_start(&s, work, &pb, F0, &best, &shrunk);
  CHECK(ratio > 6e-3 && ratio < 8e-3);
  memcpy(Fa, F0, sizeof Fa);
  memcpy(Fb, F0, sizeof Fb);
  memcpy(Fc, F0, sizeof Fc);
  memset(&ra, 0, sizeof ra);
  memset(&rb, 0, sizeof rb);
  memset(&rc, 0, sizeof rc);
  stay.switch_ratio = 0;
  CHECK_STATUS(fmi_refine_minpack(&pb, &config, Fa, &ra, msg), FM_OK);
  CHECK_STATUS(fmi_refine_minpack_from(&pb, &config, &shrunk, Fb, &rb, msg),
               FM_OK);
  CHECK_STATUS(fmi_refine_minpack_from(&pb, &stay, &shrunk, Fc, &rc, msg),
               FM_OK);
  CHECK(rb.map_switches >= 1);
  CHECK(rb.termination == FM_CONVERGED);
  CHECK(rb.evaluations <= ra.evaluations + 1);
  CHECK(rb.evaluations < rc.evaluations);
  CHECK_NEAR(rb.cost, ra.cost, 1e-9 * ra.cost);
  CHECK(rc.cost > rb.cost * (1 + 1e-4));
  CHECK(F_distance(Fa, Fb) < 1e-6);
}

/* Noise-free matches: the linear start is exact up to rounding, so method
 * nonlinear stops there at once, converged; LM itself, run from it, chases
 * rounding noise through the maps but never ends above the start. */
static void exact_start(void)
{
  static scene s;
  static double work[4 * 50];
  double T1[9], T2[9], F[9];
  fmi_problem pb;
  fmi_refine_report rep;
  char msg[FMI_MESSAGE_SIZE];
  fm_result *r = NULL;
  int c;
  CHECK(make_scene(&s, SCENE_SIDEWAYS, 50, 0, 0, 0));
  for (c = 0; c < 4; c++) {
    fm_estimator *e = nonlinear(criteria[c], "minpack");
    CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &r), FM_OK);
    CHECK(fm_result_termination(r) == FM_CONVERGED);
    CHECK(fm_result_evaluations(r) == 0);
    CHECK(fm_result_cost(r) == fm_result_initial_cost(r));
    CHECK(fm_result_cost(r) < 1e-20);
    fm_result_free(r);
    fm_estimator_free(e);
  }
  CHECK_STATUS(estimate_with("8point", "isotropic", s.n, s.x1, s.x2, &r),
               FM_OK);
  fm_result_get_F(r, F);
  fm_result_free(r);
  normalised_problem(&s, FMI_CRIT_SAMPSON, work, T1, T2, &pb);
  to_normalised(F, T1, T2, F);
  memset(&rep, 0, sizeof rep);
  CHECK_STATUS(fmi_refine_minpack(&pb, &config, F, &rep, msg), FM_OK);
  CHECK(rep.cost <= rep.initial_cost);
  CHECK(rep.evaluations <= config.max_evaluations);
}

/* max-evaluations bounds the evaluations over all of LM's runs, map
 * switches included; 1 allows the start's evaluation and no step. */
static void evaluation_budget(void)
{
  static scene s;
  static double work[4 * 60];
  double F0[9];
  fmi_problem pb;
  fmi_map best, shrunk;
  fm_result *r = NULL;
  fm_estimator *e = nonlinear("sampson", "minpack");
  int budget, switched = 0;
  small_coefficient_start(&s, work, &pb, F0, &best, &shrunk);
  fm_estimator_set_int(e, "max-evaluations", 1);
  CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &r), FM_OK);
  CHECK(fm_result_termination(r) == FM_STOP_MAXEVAL);
  CHECK(fm_result_evaluations(r) <= 1);
  CHECK(fm_result_cost(r) <= fm_result_initial_cost(r));
  fm_result_free(r);
  fm_estimator_free(e);
  for (budget = 1; budget <= 30; budget++) {
    fmi_refine_config cfg = config;
    fmi_refine_report rep;
    char msg[FMI_MESSAGE_SIZE];
    double F[9];
    cfg.max_evaluations = budget;
    memcpy(F, F0, sizeof F);
    memset(&rep, 0, sizeof rep);
    CHECK_STATUS(fmi_refine_minpack_from(&pb, &cfg, &shrunk, F, &rep, msg),
                 FM_OK);
    CHECK(rep.evaluations <= budget);
    CHECK(rep.cost <= rep.initial_cost);
    /* Measured: converged after 21 evaluations, one map switch. */
    CHECK(rep.termination == (budget < 21 ? FM_STOP_MAXEVAL : FM_CONVERGED));
    switched |= rep.map_switches > 0;
  }
  CHECK(switched);
}

/* Forward motion along the optical axis with enforce-rank2 false: the
 * rank-3 linear F is not a point of the maps; the refinement starts from
 * its closest rank-2 matrix, so it matches enforce-rank2 true. */
static void rank3_start(void)
{
  static double x1[2 * 100], x2[2 * 100];
  fm_synth *g = fm_synth_new();
  fm_result *a = NULL, *b = NULL;
  fm_estimator *e = nonlinear("epipolar", "minpack");
  double Fa[9], Fb[9];
  fm_synth_set_int(g, "n", 100);
  fm_synth_set_double(g, "sigma", 1);
  fm_synth_set_double(g, "baseline-x", 0);
  fm_synth_set_double(g, "baseline-y", 0);
  fm_synth_set_double(g, "baseline-z", 1);
  fm_synth_set_double(g, "pan", 0);
  fm_synth_set_double(g, "tilt", 0);
  fm_synth_set_double(g, "roll", 0);
  CHECK_STATUS(fm_synth_generate(g, x1, x2, NULL, NULL, NULL), FM_OK);
  fm_synth_free(g);
  CHECK_STATUS(fm_estimate(e, 100, x1, x2, &a), FM_OK);
  fm_estimator_set_string(e, "enforce-rank2", "false");
  CHECK_STATUS(fm_estimate(e, 100, x1, x2, &b), FM_OK);
  fm_result_get_F(a, Fa);
  fm_result_get_F(b, Fb);
  CHECK_NEAR(fm_result_initial_cost(b), fm_result_initial_cost(a),
             1e-9 * fm_result_initial_cost(a));
  CHECK(fm_result_cost(b) <= fm_result_initial_cost(b));
  CHECK_NEAR(fm_result_cost(b), fm_result_cost(a), 1e-9 * fm_result_cost(a));
  CHECK(F_distance(Fa, Fb) < 1e-8);
  CHECK(fm_result_termination(b) == FM_CONVERGED);
  fm_result_free(a);
  fm_result_free(b);
  fm_estimator_free(e);
}

/* Criterion iterative-linear is the review's reweighting (Sect. 3.4.1),
 * reported as its own algorithm. Its fixed point is not the minimiser of
 * eq. (15): started there, the iterations climb away from it; the result
 * is the best iterate, never above the start. */
static void reweighting(void)
{
  static scene s;
  static double work[4 * 100];
  fm_estimator *e = nonlinear("iterative-linear", "minpack");
  fm_estimator *m = nonlinear("epipolar", "minpack");
  fm_result *ri = NULL, *rm = NULL;
  double T1[9], T2[9], F[9], start[9], trace[100];
  fmi_problem pb;
  fmi_refine_report rep;
  char msg[FMI_MESSAGE_SIZE];
  CHECK(make_scene(&s, SCENE_GENERAL, 100, 1, 0, 1));
  CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &ri), FM_OK);
  CHECK_STATUS(fm_estimate(m, s.n, s.x1, s.x2, &rm), FM_OK);
  CHECK(strcmp(fm_result_optimizer(ri), "reweighted-8point") == 0);
  CHECK(strcmp(fm_result_optimizer(rm), "minpack") == 0);
  CHECK(fm_result_cost(ri) <= fm_result_initial_cost(ri));
  CHECK(fm_result_cost(ri) > fm_result_cost(rm) * (1 + 1e-3));
  /* From the minimiser of eq. (15), in the optimiser's coordinates. */
  fm_result_get_F(rm, F);
  normalised_problem(&s, FMI_CRIT_ITERATIVE_LINEAR, work, T1, T2, &pb);
  to_normalised(F, T1, T2, start);
  memcpy(F, start, sizeof F);
  memset(&rep, 0, sizeof rep);
  rep.trace = trace;
  rep.trace_size = 100;
  CHECK_STATUS(fmi_refine_iterative(&pb, &config, F, &rep, msg), FM_OK);
  CHECK(rep.trace_count > 1);
  CHECK(trace[rep.trace_count - 1] > rep.initial_cost * (1 + 1e-3));
  CHECK(rep.cost == rep.initial_cost);
  CHECK(F_distance(F, start) < 1e-15);
  fm_result_free(ri);
  fm_result_free(rm);
  fm_estimator_free(e);
  fm_estimator_free(m);
}

/* Sideways motion: both epipoles at infinity, every criterion converges,
 * to an estimate at least as good as the linear start. */
static void epipoles_at_infinity(void)
{
  static scene s, clean;
  fm_result *lin = NULL;
  double linear_error = HUGE_VAL, F[9];
  int c;
  CHECK(make_scene(&s, SCENE_SIDEWAYS, 100, 0.5, 0, 23));
  CHECK(make_scene(&clean, SCENE_SIDEWAYS, 100, 0, 0, 23));
  CHECK_STATUS(estimate_with("8point", "isotropic", s.n, s.x1, s.x2, &lin),
               FM_OK);
  if (lin) {
    fm_result_get_F(lin, F);
    linear_error = truth_error(F, &clean);
  }
  fm_result_free(lin);
  for (c = 0; c < 4; c++) {
    fm_estimator *e = nonlinear(criteria[c], "minpack");
    fm_result *r = NULL;
    double e1[3], e2[3];
    CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &r), FM_OK);
    if (r) {
      fm_result_get_F(r, F);
      fm_result_get_epipoles(r, e1, e2);
      CHECK(fabs(e1[2]) < 2e-3 && fabs(e2[2]) < 2e-3);
      CHECK(fm_result_termination(r) == FM_CONVERGED);
      CHECK(fm_result_cost(r) <= fm_result_initial_cost(r));
      CHECK(truth_error(F, &clean) <= 1.05 * linear_error);
      CHECK(truth_error(F, &clean) < 0.2);
    }
    fm_result_free(r);
    fm_estimator_free(e);
  }
}

/* The same input gives the same bits. */
static void repeatable(void)
{
  static scene s;
  int c;
  CHECK(make_scene(&s, SCENE_GENERAL, 50, 1, 0, 24));
  for (c = 0; c < 4; c++) {
    fm_estimator *e = nonlinear(criteria[c], "minpack");
    fm_result *a = NULL, *b = NULL;
    double Fa[9], Fb[9];
    CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &a), FM_OK);
    CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &b), FM_OK);
    fm_result_get_F(a, Fa);
    fm_result_get_F(b, Fb);
    CHECK(memcmp(Fa, Fb, sizeof Fa) == 0);
    CHECK(fm_result_iterations(a) == fm_result_iterations(b));
    CHECK(strcmp(fm_result_criterion(a), criteria[c]) == 0);
    fm_result_free(a);
    fm_result_free(b);
    fm_estimator_free(e);
  }
}

/* NLopt's constrained formulation reaches MINPACK's minimum. */
static void nlopt_agrees(void)
{
  static scene s;
  int c, seed;
  for (seed = 0; seed < 4; seed++) {
    CHECK(make_scene(&s, seed % 2 ? SCENE_FORWARD : SCENE_GENERAL, 40 + 20 * seed,
                     1, 0, 30 + seed));
    for (c = 0; c < 3; c++) {
      fm_estimator *m = nonlinear(criteria[c], "minpack");
      fm_estimator *n = nonlinear(criteria[c], "nlopt");
      fm_result *rm = NULL, *rn = NULL;
      fm_estimator_set_double(m, "tolerance", 1e-12);
      fm_estimator_set_double(n, "tolerance", 1e-12);
      CHECK_STATUS(fm_estimate(m, s.n, s.x1, s.x2, &rm), FM_OK);
      CHECK_STATUS(fm_estimate(n, s.n, s.x1, s.x2, &rn), FM_OK);
      if (rm && rn) {
        double a = fm_result_cost(rm), b = fm_result_cost(rn);
        if (!(fabs(a - b) <= 1e-6 * a))
          fprintf(stderr, "seed %d %s: minpack %.12g nlopt %.12g\n", seed,
                  criteria[c], a, b);
        CHECK(fabs(a - b) <= 1e-6 * a);
        CHECK(strcmp(fm_result_optimizer(rn), "nlopt") == 0);
      }
      fm_result_free(rm);
      fm_result_free(rn);
      fm_estimator_free(m);
      fm_estimator_free(n);
    }
  }
}

/* Forward motion, sigma = 1: the nonlinear criteria beat the 8-point. */
static void more_accurate(void)
{
  static scene noisy, clean;
  double linear = 0, err[4] = {0};
  int t, c;
  for (t = 0; t < 40; t++) {
    fm_result *r = NULL;
    double F[9];
    CHECK(make_scene(&noisy, SCENE_FORWARD, 50, 1, 0, 500 + t));
    CHECK(make_scene(&clean, SCENE_FORWARD, 50, 0, 0, 500 + t));
    CHECK_STATUS(estimate_with("8point", "isotropic", 50, noisy.x1, noisy.x2,
                               &r), FM_OK);
    fm_result_get_F(r, F);
    linear += truth_error(F, &clean) / 40;
    fm_result_free(r);
    for (c = 0; c < 4; c++) {
      fm_estimator *e = nonlinear(criteria[c], "minpack");
      CHECK_STATUS(fm_estimate(e, 50, noisy.x1, noisy.x2, &r), FM_OK);
      fm_result_get_F(r, F);
      err[c] += truth_error(F, &clean) / 40;
      fm_result_free(r);
      fm_estimator_free(e);
    }
  }
  printf("forward, sigma 1, n 50: 8point %.3f px; epipolar %.3f, sampson "
         "%.3f, reprojection %.3f, iterative-linear %.3f\n", linear, err[0],
         err[1], err[2], err[3]);
  for (c = 0; c < 4; c++)
    CHECK(err[c] < 0.9 * linear);
}

static void covariances(void)
{
  static scene s;
  static double iso[3 * 2 * 60], aniso[3 * 2 * 60];
  fm_estimator *e = nonlinear("reprojection", "minpack");
  fm_result *a = NULL, *b = NULL, *c = NULL;
  double Fa[9], Fb[9], Fc[9];
  size_t i;
  CHECK(make_scene(&s, SCENE_GENERAL, 60, 1, 0, 25));
  for (i = 0; i < 2 * 60; i++) {
    iso[3 * i] = iso[3 * i + 2] = 4; /* sigma 2 everywhere: same minimiser */
    iso[3 * i + 1] = 0;
    aniso[3 * i] = 1;
    aniso[3 * i + 1] = 0.5;
    aniso[3 * i + 2] = i % 2 ? 9 : 1;
  }
  CHECK_STATUS(fm_estimate(e, 60, s.x1, s.x2, &a), FM_OK);
  CHECK_STATUS(fm_estimate_weighted(e, 60, s.x1, s.x2, iso, iso + 180, &b),
               FM_OK);
  CHECK_STATUS(fm_estimate_weighted(e, 60, s.x1, s.x2, aniso, aniso + 180, &c),
               FM_OK);
  fm_result_get_F(a, Fa);
  fm_result_get_F(b, Fb);
  fm_result_get_F(c, Fc);
  CHECK(F_distance(Fa, Fb) < 1e-8);
  CHECK_NEAR(fm_result_cost(b), fm_result_cost(a) / 4, 1e-6 * fm_result_cost(b));
  CHECK(F_distance(Fa, Fc) > 1e-6);
  fm_result_free(a);
  fm_result_free(b);
  fm_result_free(c);
  aniso[3 * 7 + 2] = 0.1; /* xx yy - xy^2 < 0 */
  CHECK_STATUS(fm_estimate_weighted(e, 60, s.x1, s.x2, aniso, aniso + 180, &c),
               FM_EINVAL);
  CHECK(strstr(fm_estimator_message(e), "match 8 of 60") != NULL);
  CHECK_STATUS(fm_estimate_weighted(e, 60, s.x1, s.x2, iso, NULL, &c),
               FM_EINVAL);
  fm_estimator_set_string(e, "method", "8point");
  CHECK_STATUS(fm_estimate_weighted(e, 60, s.x1, s.x2, iso, iso + 180, &c),
               FM_EINVAL);
  CHECK(strstr(fm_estimator_message(e), "nonlinear only") != NULL);
  fm_estimator_free(e);
}

static void options_and_reports(void)
{
  static scene s;
  fm_estimator *e = nonlinear("sampson", "minpack");
  fm_result *r = NULL;
  CHECK(make_scene(&s, SCENE_GENERAL, 40, 1, 0, 26));
  fm_estimator_set_int(e, "max-evaluations", 1);
  CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &r), FM_OK);
  CHECK(fm_result_termination(r) == FM_STOP_MAXEVAL);
  fm_result_free(r);
  fm_estimator_set_string(e, "criterion", "iterative-linear");
  fm_estimator_set_string(e, "optimizer", "nlopt");
  CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &r), FM_EINVAL);
  CHECK(strstr(fm_estimator_message(e), "iterative-linear") != NULL);
  fm_estimator_free(e);
  /* Linear methods report no refinement. */
  CHECK_STATUS(estimate_with("8point", "isotropic", s.n, s.x1, s.x2, &r),
               FM_OK);
  CHECK(fm_result_termination(r) == FM_OK && isnan(fm_result_cost(r)));
  CHECK(strcmp(fm_result_criterion(r), "") == 0);
  fm_result_free(r);
  CHECK(strcmp(fm_status_string(FM_CONVERGED), "converged") == 0);
}

int main(void)
{
  perturbed_starts();
  map_switching();
  small_fixed_coefficient();
  exact_start();
  evaluation_budget();
  rank3_start();
  reweighting();
  epipoles_at_infinity();
  repeatable();
  nlopt_agrees();
  more_accurate();
  covariances();
  options_and_reports();
  return test_finish("test_nonlinear");
}
