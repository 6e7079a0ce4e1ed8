/* The linear methods on noise-free synthetic scenes: every method, with
 * every normalisation, recovers the true F (Sect. 3.1-3.3). */
#include "test.h"
#include "scenes.h"

static const char *const methods[] = {"7point", "8point", "8point-fixed",
                                      "rank2"};
static const char *const norms[] = {"none", "isotropic", "affine"};

/* The closest of the result's solutions to the true F. */
static double best_solution_error(const fm_result *r, const double F[9])
{
  double best = HUGE_VAL, G[9];
  int k;
  for (k = 0; k < fm_result_solution_count(r); k++) {
    fm_result_get_solution(r, k, G);
    if (F_distance(F, G) < best)
      best = F_distance(F, G);
  }
  return best;
}

static void check_exact_recovery(scene_kind kind, size_t n, long long seed)
{
  scene s;
  size_t m, k;
  CHECK(make_scene(&s, kind, n, 0, 0, seed));
  for (m = 0; m < 4; m++)
    for (k = 0; k < 3; k++) {
      fm_result *r = NULL;
      /* Pixel coordinates without normalisation are ill-conditioned
       * (kappa ~ 1e13 here, Sect. 3.2.5): allow for it. */
      double tol = k == 0 ? 1e-7 : 1e-9;
      CHECK_STATUS(estimate_with(methods[m], norms[k], n, s.x1, s.x2, &r),
                   FM_OK);
      if (!r)
        continue;
      if (best_solution_error(r, s.F) > tol)
        fprintf(stderr, "scene %d n %zu: %s/%s error %.3g\n", (int)kind, n,
                methods[m], norms[k], best_solution_error(r, s.F));
      CHECK(best_solution_error(r, s.F) <= tol);
      fm_result_free(r);
    }
}

/* The estimate's epipoles are the projections of the other camera's centre
 * (Sect. 2.2). */
static void check_epipoles(scene_kind kind)
{
  scene s;
  fm_result *r = NULL;
  double e1[3], e2[3], c1[3], c2[3];
  double C1[4] = {0, 0, 0, 1}, C2[4];
  int i, j;
  CHECK(make_scene(&s, kind, 50, 0, 0, 5));
  CHECK_STATUS(estimate_with("8point", "isotropic", 50, s.x1, s.x2, &r),
               FM_OK);
  if (!r)
    return;
  fm_result_get_epipoles(r, e1, e2);
  /* Camera 2's centre: the null vector of P2 = K R [I | -C]. Solve from the
   * left 3x3 block M and last column p: C = -M^-1 p. */
  {
    const double *P = s.P2;
    double M[9] = {P[0], P[1], P[2], P[4], P[5], P[6], P[8], P[9], P[10]};
    double det = M[0] * (M[4] * M[8] - M[5] * M[7]) -
                 M[1] * (M[3] * M[8] - M[5] * M[6]) +
                 M[2] * (M[3] * M[7] - M[4] * M[6]);
    double p[3] = {P[3], P[7], P[11]}, inv[9];
    inv[0] = (M[4] * M[8] - M[5] * M[7]) / det;
    inv[1] = (M[2] * M[7] - M[1] * M[8]) / det;
    inv[2] = (M[1] * M[5] - M[2] * M[4]) / det;
    inv[3] = (M[5] * M[6] - M[3] * M[8]) / det;
    inv[4] = (M[0] * M[8] - M[2] * M[6]) / det;
    inv[5] = (M[2] * M[3] - M[0] * M[5]) / det;
    inv[6] = (M[3] * M[7] - M[4] * M[6]) / det;
    inv[7] = (M[1] * M[6] - M[0] * M[7]) / det;
    inv[8] = (M[0] * M[4] - M[1] * M[3]) / det;
    for (i = 0; i < 3; i++)
      C2[i] = -(inv[3 * i] * p[0] + inv[3 * i + 1] * p[1] +
                inv[3 * i + 2] * p[2]);
    C2[3] = 1;
  }
  for (i = 0; i < 3; i++) {
    c1[i] = c2[i] = 0;
    for (j = 0; j < 4; j++) {
      c1[i] += s.P1[4 * i + j] * C2[j]; /* e1 = P1 C2 */
      c2[i] += s.P2[4 * i + j] * C1[j]; /* e2 = P2 C1 */
    }
  }
  /* Compare as directions: the cross product of unit vectors vanishes. */
  {
    double n1 = sqrt(c1[0] * c1[0] + c1[1] * c1[1] + c1[2] * c1[2]);
    double n2 = sqrt(c2[0] * c2[0] + c2[1] * c2[1] + c2[2] * c2[2]);
    for (i = 0; i < 3; i++) {
      int a = (i + 1) % 3, b = (i + 2) % 3;
      CHECK_NEAR(e1[a] * c1[b] / n1 - e1[b] * c1[a] / n1, 0, 1e-9);
      CHECK_NEAR(e2[a] * c2[b] / n2 - e2[b] * c2[a] / n2, 0, 1e-9);
    }
  }
  fm_result_free(r);
}

/* With exactly 7 matches every solution is singular and fits all 7. */
static void check_seven_point_solutions(void)
{
  long long seed;
  int total = 0, multi = 0;
  for (seed = 0; seed < 40; seed++) {
    scene s;
    fm_result *r = NULL;
    int k, count;
    CHECK(make_scene(&s, SCENE_GENERAL, 7, 0, 0, seed));
    CHECK_STATUS(estimate_with("7point", "isotropic", 7, s.x1, s.x2, &r),
                 FM_OK);
    if (!r)
      continue;
    count = fm_result_solution_count(r);
    CHECK(count >= 1 && count <= 3);
    total += count;
    multi += count > 1;
    CHECK(best_solution_error(r, s.F) < 1e-9);
    for (k = 0; k < count; k++) {
      double G[9], d[7], U[9];
      size_t i;
      CHECK_STATUS(fm_result_get_solution(r, k, G), FM_OK);
      CHECK_NEAR(G[0] * (G[4] * G[8] - G[5] * G[7]) -
                     G[1] * (G[3] * G[8] - G[5] * G[6]) +
                     G[2] * (G[3] * G[7] - G[4] * G[6]),
                 0, 1e-12);
      CHECK_STATUS(fm_distances(G, FM_DISTANCE_SAMPSON, 7, s.x1, s.x2, d),
                   FM_OK);
      for (i = 0; i < 7; i++)
        CHECK(d[i] < 1e-8);
      (void)U;
    }
    CHECK_STATUS(fm_result_get_solution(r, count, NULL), FM_EINVAL);
    fm_result_free(r);
  }
  /* Three real roots are common: the sweep must meet some. */
  CHECK(multi > 0);
  CHECK(total > 40);
}

/* Without rank-2 enforcement the noisy linear F is not singular; with it
 * (the default) it is, to working precision (Sect. 3.2.3). */
static void check_rank2_enforcement(void)
{
  scene s;
  fm_estimator *e = fm_estimator_new();
  fm_result *r = NULL;
  double F[9], e1[3], lines[3];
  int m;
  CHECK(make_scene(&s, SCENE_GENERAL, 100, 1.0, 0, 11));
  for (m = 0; m < 2; m++) {
    double det;
    fm_estimator_set_string(e, "method", m ? "8point-fixed" : "8point");
    CHECK_STATUS(fm_estimator_set_string(e, "enforce-rank2", "false"), FM_OK);
    CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &r), FM_OK);
    fm_result_get_F(r, F);
    det = F[0] * (F[4] * F[8] - F[5] * F[7]) -
          F[1] * (F[3] * F[8] - F[5] * F[6]) +
          F[2] * (F[3] * F[7] - F[4] * F[6]);
    CHECK(fabs(det) > 1e-14);
    fm_result_free(r);
    CHECK_STATUS(fm_estimator_set_string(e, "enforce-rank2", "true"), FM_OK);
    CHECK_STATUS(fm_estimate(e, s.n, s.x1, s.x2, &r), FM_OK);
    fm_result_get_F(r, F);
    fm_result_get_epipoles(r, e1, NULL);
    /* F e1 = 0 holds for a singular F. */
    lines[0] = F[0] * e1[0] + F[1] * e1[1] + F[2] * e1[2];
    lines[1] = F[3] * e1[0] + F[4] * e1[1] + F[5] * e1[2];
    lines[2] = F[6] * e1[0] + F[7] * e1[1] + F[8] * e1[2];
    CHECK(fabs(lines[0]) + fabs(lines[1]) + fabs(lines[2]) < 1e-13);
    fm_result_free(r);
  }
  fm_estimator_free(e);
}

/* Normalisation improves the condition number by orders of magnitude, and
 * the result reports it (Sect. 3.2.5). */
static void check_condition_number(void)
{
  scene s;
  fm_result *raw = NULL, *iso = NULL, *aff = NULL;
  CHECK(make_scene(&s, SCENE_GENERAL, 100, 0.5, 0, 2));
  CHECK_STATUS(estimate_with("8point", "none", s.n, s.x1, s.x2, &raw), FM_OK);
  CHECK_STATUS(estimate_with("8point", "isotropic", s.n, s.x1, s.x2, &iso),
               FM_OK);
  CHECK_STATUS(estimate_with("8point", "affine", s.n, s.x1, s.x2, &aff),
               FM_OK);
  if (raw && iso && aff) {
    CHECK(fm_result_condition_number(raw) > 1e6 *
                                                fm_result_condition_number(iso));
    CHECK(fm_result_condition_number(iso) < 1e4);
    CHECK(fm_result_condition_number(aff) < 1e4);
    CHECK(strcmp(fm_result_normalization(raw), "none") == 0);
    CHECK(strcmp(fm_result_method(iso), "8point") == 0);
  }
  fm_result_free(raw);
  fm_result_free(iso);
  fm_result_free(aff);
}

/* Repeated runs give the same bits, and the output F follows the sign and
 * norm rule. */
static void check_repeatable_and_normalised(void)
{
  scene s;
  size_t m;
  CHECK(make_scene(&s, SCENE_FORWARD, 60, 0.7, 0, 9));
  for (m = 0; m < 4; m++) {
    fm_result *a = NULL, *b = NULL;
    double Fa[9], Fb[9], norm = 0, big = 0;
    int i, arg = 0;
    CHECK_STATUS(estimate_with(methods[m], "isotropic", s.n, s.x1, s.x2, &a),
                 FM_OK);
    CHECK_STATUS(estimate_with(methods[m], "isotropic", s.n, s.x1, s.x2, &b),
                 FM_OK);
    if (!a || !b)
      continue;
    fm_result_get_F(a, Fa);
    fm_result_get_F(b, Fb);
    CHECK(memcmp(Fa, Fb, sizeof Fa) == 0);
    for (i = 0; i < 9; i++) {
      norm += Fa[i] * Fa[i];
      if (fabs(Fa[i]) > big) {
        big = fabs(Fa[i]);
        arg = i;
      }
    }
    CHECK_NEAR(norm, 1, 1e-14);
    CHECK(Fa[arg] > 0);
    fm_result_free(a);
    fm_result_free(b);
  }
}

int main(void)
{
  long long seed;
  for (seed = 1; seed <= 3; seed++) {
    check_exact_recovery(SCENE_GENERAL, 8, seed);
    check_exact_recovery(SCENE_GENERAL, 100, seed);
    check_exact_recovery(SCENE_FORWARD, 30, seed);
    check_exact_recovery(SCENE_SIDEWAYS, 30, seed);
  }
  check_epipoles(SCENE_GENERAL);
  check_epipoles(SCENE_FORWARD);
  check_seven_point_solutions();
  check_rank2_enforcement();
  check_condition_number();
  check_repeatable_and_normalised();
  return test_finish("test_linear");
}
