/* The 36-map parameterisation of Sect. 3.4.2: parameters and F agree both
 * ways in every map, dF/dp matches finite differences, the map chosen suits
 * F, and epipoles at infinity are represented. */
#include <string.h>

#include "test.h"
#include "scenes.h"
#include "internal.h"

/* F and G equal up to scale. */
static double scale_free_distance(const double F[9], const double G[9])
{
  double a[9], b[9];
  fm_normalize_F(F, a);
  fm_normalize_F(G, b);
  return F_distance(a, b);
}

/* Returns how many of the 36 maps represent F. */
static int round_trip_every_map(const double F[9])
{
  int i0, j0, fixed, usable = 0;
  for (i0 = 0; i0 < 3; i0++)
    for (j0 = 0; j0 < 3; j0++)
      for (fixed = 0; fixed < 4; fixed++) {
        fmi_map map = {i0, j0, fixed};
        double p[7], G[9];
        if (fmi_map_from_F(&map, F, p) != FM_OK)
          continue;
        usable++;
        fmi_map_to_F(&map, p, G);
        CHECK(scale_free_distance(F, G) < 1e-10);
        {
          double Gn[9];
          fm_normalize_F(G, Gn);
          CHECK_NEAR(fmi_det3(Gn), 0, 1e-13);
        }
      }
  return usable;
}

static void jacobian_every_map(void)
{
  const double p[7] = {0.3, -1.2, 2.5, 0.7, -0.4, 1.3, 0.8};
  int i0, j0, fixed, e, k;
  for (i0 = 0; i0 < 3; i0++)
    for (j0 = 0; j0 < 3; j0++)
      for (fixed = 0; fixed < 4; fixed++) {
        fmi_map map = {i0, j0, fixed};
        double J[63], q[7], Fp[9], Fm[9], F[9], e1[3];
        fmi_map_jacobian(&map, p, J);
        for (k = 0; k < 7; k++) {
          const double h = 1e-6;
          memcpy(q, p, sizeof q);
          q[k] = p[k] + h;
          fmi_map_to_F(&map, q, Fp);
          q[k] = p[k] - h;
          fmi_map_to_F(&map, q, Fm);
          for (e = 0; e < 9; e++)
            CHECK_NEAR(J[7 * e + k], (Fp[e] - Fm[e]) / (2 * h), 1e-8);
        }
        /* The right null vector is the map's epipole: 1 at j0. */
        fmi_map_to_F(&map, p, F);
        CHECK_STATUS(fm_epipoles(F, e1, NULL), FM_OK);
        {
          int j1 = j0 == 0 ? 1 : 0, j2 = j0 == 2 ? 1 : 2;
          CHECK_NEAR(e1[j1] / e1[j0], p[0], 1e-9);
          CHECK_NEAR(e1[j2] / e1[j0], p[1], 1e-9);
        }
      }
}

/* Epipoles at infinity (pure sideways motion): e[2] = 0, so maps with the
 * third coordinate fixed to 1 cannot represent F; the chosen one can. */
static void epipole_at_infinity(void)
{
  scene s;
  fmi_map map;
  double e1[3], e2[3], p[7], G[9], quality;
  CHECK(make_scene(&s, SCENE_SIDEWAYS, 10, 0, 0, 1));
  CHECK_STATUS(fm_epipoles(s.F, e1, e2), FM_OK);
  CHECK(fabs(e1[2]) < 1e-12 && fabs(e2[2]) < 1e-12);
  CHECK_STATUS(fmi_map_choose(s.F, &map, &quality), FM_OK);
  CHECK(quality > 0);
  CHECK(map.j0 != 2 && map.i0 != 2);
  CHECK_STATUS(fmi_map_from_F(&map, s.F, p), FM_OK);
  fmi_map_to_F(&map, p, G);
  CHECK(scale_free_distance(s.F, G) < 1e-10);
  CHECK(round_trip_every_map(s.F) >= 1);
}

/* The chosen map has the largest quality of the nine (i0, j0). */
static void choice_is_best(void)
{
  scene s;
  fmi_map map;
  double best;
  int i0, j0;
  CHECK(make_scene(&s, SCENE_FORWARD, 10, 0, 0, 2));
  CHECK_STATUS(fmi_map_choose(s.F, &map, &best), FM_OK);
  CHECK_NEAR(fmi_map_quality(s.F, &map), best, 1e-12 * best);
  for (i0 = 0; i0 < 3; i0++)
    for (j0 = 0; j0 < 3; j0++) {
      fmi_map other = {i0, j0, 0};
      CHECK(fmi_map_quality(s.F, &other) <= best * (1 + 1e-12));
    }
  {
    const double rank1[9] = {1, 2, 3, 2, 4, 6, 3, 6, 9};
    CHECK_STATUS(fmi_map_choose(rank1, &map, &best), FM_EDEGENERATE);
  }
}

/* Determinant of an 8x8 matrix (row-major) by elimination with partial
 * pivoting. */
static double det8(double A[64])
{
  double det = 1;
  int i, j, k;
  for (k = 0; k < 8; k++) {
    int pivot = k;
    for (i = k + 1; i < 8; i++)
      if (fabs(A[8 * i + k]) > fabs(A[8 * pivot + k]))
        pivot = i;
    if (A[8 * pivot + k] == 0)
      return 0;
    if (pivot != k) {
      for (j = 0; j < 8; j++) {
        double t = A[8 * k + j];
        A[8 * k + j] = A[8 * pivot + j];
        A[8 * pivot + j] = t;
      }
      det = -det;
    }
    det *= A[8 * k + k];
    for (i = k + 1; i < 8; i++) {
      double f = A[8 * i + k] / A[8 * k + k];
      for (j = k; j < 8; j++)
        A[8 * i + j] -= f * A[8 * k + j];
    }
  }
  return det;
}

/* F of the 8 parameters (x, y, x', y', a, b, c, d) of map (i0, j0): the
 * 7-parameter map with a fixed, scaled by a. */
static void F_of_eight(int i0, int j0, const double q[8], double F[9])
{
  fmi_map map = {i0, j0, 0};
  const double p[7] = {q[0], q[1], q[2], q[3], q[5] / q[4], q[6] / q[4],
                       q[7] / q[4]};
  int e;
  fmi_map_to_F(&map, p, F);
  for (e = 0; e < 9; e++)
    F[e] *= q[4];
}

/* The quality of Sect. 3.4.2 is the norm of the nine 8x8 minors of the 9x8
 * Jacobian dF/dp (eq. (20)), with a, b, c, d scaled so that the largest is
 * 1: checked against that definition with a finite-difference Jacobian. */
static void quality_is_norm_of_minors(void)
{
  const double q[8] = {0.7, -1.4, 2.1, 0.3, 1.0, -0.6, 0.45, 0.8};
  int i0, j0, k, e, r;
  for (i0 = 0; i0 < 3; i0++)
    for (j0 = 0; j0 < 3; j0++) {
      double J[72], F[9], norm2 = 0;
      fmi_map map = {i0, j0, 0};
      for (k = 0; k < 8; k++) {
        double a[8], Fp[9], Fm[9], h = 1e-6;
        memcpy(a, q, sizeof a);
        a[k] += h;
        F_of_eight(i0, j0, a, Fp);
        a[k] -= 2 * h;
        F_of_eight(i0, j0, a, Fm);
        for (e = 0; e < 9; e++)
          J[8 * e + k] = (Fp[e] - Fm[e]) / (2 * h);
      }
      for (r = 0; r < 9; r++) {
        double M[64], d;
        int row = 0;
        for (e = 0; e < 9; e++)
          if (e != r)
            memcpy(&M[8 * row++], &J[8 * e], 8 * sizeof(double));
        d = det8(M); /* in place: once */
        norm2 += d * d;
      }
      F_of_eight(i0, j0, q, F);
      CHECK_NEAR(fmi_map_quality(F, &map), sqrt(norm2), 1e-7 * sqrt(norm2));
    }
}

int main(void)
{
  scene s;
  /* A general F: every map represents it. */
  CHECK(make_scene(&s, SCENE_GENERAL, 10, 0, 0, 3));
  CHECK(round_trip_every_map(s.F) == 36);
  CHECK(make_scene(&s, SCENE_FORWARD, 10, 0, 0, 4));
  CHECK(round_trip_every_map(s.F) == 36);
  jacobian_every_map();
  epipole_at_infinity();
  choice_is_best();
  quality_is_norm_of_minors();
  return test_finish("test_param");
}
