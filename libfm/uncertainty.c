/* Uncertainty of F, Sect. 3.8: option "uncertainty" dispatched, and the
 * analytical covariance (3.8.2), first-order propagation of the noise of
 * the matches through the minimisation of the criterion.
 *
 * F minimises C(p) = sum_i w_i |r_i(x_i, p)|^2 over the 7 parameters p of
 * a map of the 36-map parameterisation (Sect. 3.4.2), so phi(x, p) =
 * sum w_i J_i^T r_i = 0 (J_i = d r_i / d p), and the implicit function
 * theorem gives Lambda_p = A^-1 B Lambda_x B^T A^-T with A = d phi / d p
 * and B = d phi / d x. Both are taken whole, by central differences of
 * the analytic gradient: the Gauss-Newton forms A = J^T J and B = J^T
 * dr/dx, which give the review's (2 C / (n - 7)) H^-1, drop terms in r_i
 * times the curvature of r_i, and a match near an epipole, where the
 * residuals bend on the scale of its distance to it, makes those large
 * (in a forward motion, a quarter of F's variance from one match 10 px
 * from e1, at 0.1 px of noise). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

double fmi_result_weight(const fm_result *r, size_t i)
{
  if (r->weights)
    return r->weights[i];
  return r->inliers ? r->inliers[i] : 1;
}

/* The level of the matches of nonzero weight by eq. (29)'s rule on their
 * Sampson distances, 1.4826 (1 + 5 / (n - 7)) times their median; NaN
 * when no more than 7 carry weight, or out of memory. */
static double robust_level(const fm_result *r)
{
  double *d = malloc((r->n ? r->n : 1) * sizeof *d), level = NAN;
  size_t i, k = 0;
  if (!d)
    return NAN;
  for (i = 0; i < r->n; i++)
    if (fmi_result_weight(r, i) != 0)
      d[k++] = fmi_sampson(r->F[0], &r->x1[2 * i], &r->x2[2 * i]);
  if (k > 7)
    level = 1.4826 * (1 + 5.0 / (double)(k - 7)) * fmi_select(d, k, k / 2);
  free(d);
  return level;
}

/* The degrees of freedom of the estimate: 7, or 4 for the affine F of
 * Sect. 5.3. */
static int estimate_dof(const fm_result *r)
{
  return r->method == FMI_METHOD_AFFINE ||
                 r->method == FMI_METHOD_RANSAC_AFFINE
             ? 4
             : 7;
}

double fmi_uncertainty_sigma(const fm_result *r)
{
  double sum = 0, count = 0, dof = estimate_dof(r);
  size_t i;
  /* The weights of an M-estimator fall with the residual: the squares
   * weighted by them would take the level too low (Tukey's: 0.9 sigma),
   * and unweighted, the false matches it keeps would take it too high. */
  if (r->weights && !r->cov1)
    return robust_level(r);
  for (i = 0; i < r->n; i++) {
    double d, w = fmi_result_weight(r, i);
    if (w == 0)
      continue;
    d = fmi_sampson(r->F[0], &r->x1[2 * i], &r->x2[2 * i]);
    sum += w * d * d;
    count += w;
  }
  if (!(count > dof))
    return NAN;
  return r->cov1 ? 1 : sqrt(sum / (count - dof));
}

/* The criterion (FMI_CRIT_*) whose minimiser r->F[0] is, or -1 when the
 * method minimises none. */
static int minimised_criterion(const fm_estimator *self, const fm_result *r)
{
  int criterion = (int)self->options[FMI_EST_CRITERION].integer;
  int refine = (int)self->options[FMI_EST_REFINE].integer;
  /* The reweighted 8-point solves (criterion iterative-linear, method
   * m-estimator) stop near a minimiser, not on it: the propagation through
   * a minimum would describe another estimator (variances off by half on
   * forward motion), so they take the statistical covariance only. */
  switch (r->method) {
  case FMI_METHOD_NONLINEAR:
    return criterion == FMI_CRIT_ITERATIVE_LINEAR ? -1 : criterion;
  case FMI_METHOD_LMEDS:
  case FMI_METHOD_RANSAC:
    return refine == FMI_REFINE_NONE ? -1 : refine - 1;
  default:
    return -1;
  }
}

/* The matches in the isotropically normalised coordinates of T1, T2, with
 * their covariances there (pixel distances, as in refine.c). */
typedef struct normalised_problem {
  fmi_problem pb;
  double T1[9], T2[9];
  double *work;
} normalised_problem;

static fm_status normalise_problem(const fm_result *r, int criterion,
                                   normalised_problem *np)
{
  fmi_point_stats st1, st2;
  size_t i, n = r->n;
  double s1, s2;
  fmi_point_stats_compute(n, r->x1, &st1);
  fmi_point_stats_compute(n, r->x2, &st2);
  if (fmi_normalization(FMI_NORM_ISOTROPIC, &st1, np->T1) != FM_OK ||
      fmi_normalization(FMI_NORM_ISOTROPIC, &st2, np->T2) != FM_OK)
    return FM_EDEGENERATE;
  np->work = malloc(10 * (n ? n : 1) * sizeof *np->work);
  if (!np->work)
    return FM_ENOMEM;
  s1 = np->T1[0];
  s2 = np->T2[0];
  for (i = 0; i < n; i++) {
    np->work[2 * i] = s1 * r->x1[2 * i] + np->T1[2];
    np->work[2 * i + 1] = s1 * r->x1[2 * i + 1] + np->T1[5];
    np->work[2 * n + 2 * i] = s2 * r->x2[2 * i] + np->T2[2];
    np->work[2 * n + 2 * i + 1] = s2 * r->x2[2 * i + 1] + np->T2[5];
  }
  np->pb.n = n;
  np->pb.x1 = np->work;
  np->pb.x2 = np->work + 2 * n;
  np->pb.idx = NULL; /* the normalised copies in work */
  np->pb.T1 = np->pb.T2 = NULL;
  np->pb.cov1 = np->pb.cov2 = NULL;
  np->pb.var1 = s1 * s1;
  np->pb.var2 = s2 * s2;
  np->pb.criterion = criterion;
  if (r->cov1) {
    for (i = 0; i < 3 * n; i++) {
      np->work[4 * n + i] = s1 * s1 * r->cov1[i];
      np->work[7 * n + i] = s2 * s2 * r->cov2[i];
    }
    np->pb.cov1 = np->work + 4 * n;
    np->pb.cov2 = np->work + 7 * n;
  }
  return FM_OK;
}

/* One match of the problem at the data x (x1, y1, x2, y2): a problem of
 * one match with match i's covariances. */
static fmi_problem one_match(const fmi_problem *pb, size_t i, const double x[4])
{
  fmi_problem one = *pb;
  one.n = 1;
  one.x1 = x;
  one.x2 = x + 2;
  if (pb->cov1) {
    one.cov1 = &pb->cov1[3 * i];
    one.cov2 = &pb->cov2[3 * i];
  }
  return one;
}

/* g = J^T r of one match, half the gradient of its squared residuals in
 * the parameters, J = d r / d F dF / dp. */
static void match_gradient(const fmi_problem *one, const double F[9],
                           const double Jmap[63], double g[7])
{
  double res[2], grad[18];
  int a, k, q, count = fmi_criterion_residuals(one, F, 0, res, grad);
  for (k = 0; k < 7; k++) {
    g[k] = 0;
    for (a = 0; a < count; a++)
      for (q = 0; q < 9; q++)
        g[k] += res[a] * grad[9 * a + q] * Jmap[7 * q + k];
  }
}

/* The data of match i (x1, y1, x2, y2). */
static void match_data(const fmi_problem *pb, size_t i, double x[4])
{
  x[0] = pb->x1[2 * i];
  x[1] = pb->x1[2 * i + 1];
  x[2] = pb->x2[2 * i];
  x[3] = pb->x2[2 * i + 1];
}

/* phi(p) = sum w_i J_i^T r_i, half the gradient of the criterion. */
static void criterion_gradient(const fm_result *r, const fmi_problem *pb,
                               const fmi_map *map, const double p[7],
                               double phi[7])
{
  double F[9], Jmap[63], x[4], g[7];
  size_t i;
  int k;
  fmi_map_to_F(map, p, F);
  fmi_map_jacobian(map, p, Jmap);
  memset(phi, 0, 7 * sizeof *phi);
  for (i = 0; i < pb->n; i++) {
    double w = fmi_result_weight(r, i);
    fmi_problem one;
    if (w == 0)
      continue;
    match_data(pb, i, x);
    one = one_match(pb, i, x);
    match_gradient(&one, F, Jmap, g);
    for (k = 0; k < 7; k++)
      phi[k] += w * g[k];
  }
}

/* Central differences of the analytic gradients: the steps are far above
 * its rounding errors and far below the scale on which it bends (the
 * coordinates are normalised, the parameters of order one or more). */
#define FMI_STEP 1e-6

/* A = d phi / d p, symmetrised (the Hessian of the criterion over 2). */
static void criterion_hessian(const fm_result *r, const fmi_problem *pb,
                              const fmi_map *map, const double p[7],
                              double A[49])
{
  double plus[7], minus[7], q[7];
  int j, k;
  for (k = 0; k < 7; k++) {
    double h = FMI_STEP * fmax(1, fabs(p[k]));
    memcpy(q, p, sizeof q);
    q[k] = p[k] + h;
    criterion_gradient(r, pb, map, q, plus);
    q[k] = p[k] - h;
    criterion_gradient(r, pb, map, q, minus);
    for (j = 0; j < 7; j++)
      A[7 * j + k] = (plus[j] - minus[j]) / (2 * h);
  }
  for (j = 0; j < 7; j++)
    for (k = 0; k < j; k++)
      A[7 * j + k] = A[7 * k + j] = 0.5 * (A[7 * j + k] + A[7 * k + j]);
}

/* The covariance (xx, xy, yy) of the two points of match i for unit noise
 * in the problem's coordinates. */
static void match_covariances(const fmi_problem *pb, size_t i, double c[2][3])
{
  if (pb->cov1) {
    memcpy(c[0], &pb->cov1[3 * i], sizeof c[0]);
    memcpy(c[1], &pb->cov2[3 * i], sizeof c[1]);
    return;
  }
  c[0][0] = c[0][2] = pb->var1;
  c[1][0] = c[1][2] = pb->var2;
  c[0][1] = c[1][1] = 0;
}

/* M = sum B_i Lambda_i B_i^T with B_i = d phi / d x_i (7 x 4) the
 * sensitivity of the gradient to the data of match i. */
static void data_sensitivity(const fm_result *r, const fmi_problem *pb,
                             const fmi_map *map, const double p[7],
                             double M[49])
{
  double F[9], Jmap[63];
  size_t i;
  fmi_map_to_F(map, p, F);
  fmi_map_jacobian(map, p, Jmap);
  memset(M, 0, 49 * sizeof *M);
  for (i = 0; i < pb->n; i++) {
    double w = fmi_result_weight(r, i), x[4], B[7][4], c[2][3];
    int j, k, col;
    if (w == 0)
      continue;
    for (col = 0; col < 4; col++) {
      double plus[7], minus[7], saved;
      fmi_problem one;
      match_data(pb, i, x);
      saved = x[col];
      one = one_match(pb, i, x);
      x[col] = saved + FMI_STEP;
      match_gradient(&one, F, Jmap, plus);
      x[col] = saved - FMI_STEP;
      match_gradient(&one, F, Jmap, minus);
      for (k = 0; k < 7; k++)
        B[k][col] = w * (plus[k] - minus[k]) / (2 * FMI_STEP);
    }
    match_covariances(pb, i, c);
    for (j = 0; j < 7; j++)
      for (k = 0; k < 7; k++) {
        int img;
        for (img = 0; img < 2; img++) {
          const double *bj = &B[j][2 * img], *bk = &B[k][2 * img];
          const double *ci = c[img];
          M[7 * j + k] += bj[0] * (ci[0] * bk[0] + ci[1] * bk[1]) +
                          bj[1] * (ci[1] * bk[0] + ci[2] * bk[1]);
        }
      }
  }
}

/* The inverse of a symmetric positive definite 7 x 7 matrix by Cholesky;
 * FM_EDEGENERATE when it is not positive definite (the matches do not
 * determine the parameters). */
static fm_status spd_inverse7(const double A[49], double Ainv[49])
{
  double L[49] = {0}, col[7];
  int i, j, k;
  for (j = 0; j < 7; j++) {
    double d = A[7 * j + j];
    for (k = 0; k < j; k++)
      d -= L[7 * j + k] * L[7 * j + k];
    if (!(d > 1e-14 * fabs(A[7 * j + j])) || !(d > 0))
      return FM_EDEGENERATE;
    L[7 * j + j] = sqrt(d);
    for (i = j + 1; i < 7; i++) {
      double s = A[7 * i + j];
      for (k = 0; k < j; k++)
        s -= L[7 * i + k] * L[7 * j + k];
      L[7 * i + j] = s / L[7 * j + j];
    }
  }
  for (j = 0; j < 7; j++) {
    /* Column j of A^-1: solve L y = e_j, then L^T x = y. */
    for (i = 0; i < 7; i++) {
      double s = i == j ? 1 : 0;
      for (k = 0; k < i; k++)
        s -= L[7 * i + k] * col[k];
      col[i] = s / L[7 * i + i];
    }
    for (i = 6; i >= 0; i--) {
      double s = col[i];
      for (k = i + 1; k < 7; k++)
        s -= L[7 * k + i] * Ainv[7 * k + j];
      Ainv[7 * i + j] = s / L[7 * i + i];
    }
  }
  return FM_OK;
}

/* C = X Y Z for square matrices of size m (row-major). */
static void product3(int m, const double *X, const double *Y, const double *Z,
                     double *C)
{
  double T[81];
  int i, j, k;
  for (i = 0; i < m; i++)
    for (j = 0; j < m; j++) {
      T[m * i + j] = 0;
      for (k = 0; k < m; k++)
        T[m * i + j] += X[m * i + k] * Y[m * k + j];
    }
  for (i = 0; i < m; i++)
    for (j = 0; j < m; j++) {
      C[m * i + j] = 0;
      for (k = 0; k < m; k++)
        C[m * i + j] += T[m * i + k] * Z[m * k + j];
    }
}

/* D = d F_pixel / d p (9 x 7) for F_pixel = sign G / |G|, G = T2^T F T1:
 * each column dF of the map's Jacobian taken to pixels, dG = T2^T dF T1,
 * and projected on the tangent of the unit sphere at G / |G|. */
static void pixel_jacobian(const double T1[9], const double T2[9],
                           const double F[9], const double Jmap[63],
                           const double F_pixel[9], double D[63])
{
  double T2t[9], G[9], norm = 0, dot = 0, sign;
  int e, k;
  fmi_transpose3(T2, T2t);
  fmi_mul3(T2t, F, G);
  fmi_mul3(G, T1, G);
  for (e = 0; e < 9; e++) {
    norm += G[e] * G[e];
    dot += G[e] * F_pixel[e];
  }
  norm = sqrt(norm);
  sign = dot < 0 ? -1 : 1;
  for (e = 0; e < 9; e++)
    G[e] /= norm;
  for (k = 0; k < 7; k++) {
    double dF[9], dG[9], along = 0;
    for (e = 0; e < 9; e++)
      dF[e] = Jmap[7 * e + k];
    fmi_mul3(T2t, dF, dG);
    fmi_mul3(dG, T1, dG);
    for (e = 0; e < 9; e++)
      along += dG[e] * G[e];
    for (e = 0; e < 9; e++)
      D[7 * e + k] = sign * (dG[e] - along * G[e]) / norm;
  }
}

/* The covariance of the parameters in the best map of the normalised F,
 * and of F in pixels. */
static fm_status propagate(const fm_result *r, const normalised_problem *np,
                           double sigma, fmi_uncertainty *u)
{
  double inv[9], invt[9], Fn[9], p[7], Fm[9], Jmap[63], A[49], M[49];
  double Ainv[49], D[63];
  int k;
  if (fmi_inverse3(np->T1, inv) != FM_OK)
    return FM_EDEGENERATE;
  fmi_mul3(r->F[0], inv, Fn);
  if (fmi_inverse3(np->T2, inv) != FM_OK)
    return FM_EDEGENERATE;
  fmi_transpose3(inv, invt);
  fmi_mul3(invt, Fn, Fn);
  if (fm_normalize_F(Fn, Fn) != FM_OK ||
      fmi_map_choose(Fn, &u->map, NULL) != FM_OK ||
      fmi_map_from_F(&u->map, Fn, p) != FM_OK)
    return FM_EDEGENERATE;
  fmi_map_to_F(&u->map, p, Fm);
  fmi_map_jacobian(&u->map, p, Jmap);
  criterion_hessian(r, &np->pb, &u->map, p, A);
  data_sensitivity(r, &np->pb, &u->map, p, M);
  if (spd_inverse7(A, Ainv) != FM_OK)
    return FM_EDEGENERATE;
  product3(7, Ainv, M, Ainv, u->cov_p); /* A is symmetric */
  for (k = 0; k < 49; k++)
    u->cov_p[k] *= sigma * sigma;
  u->has_parameters = 1;
  pixel_jacobian(np->T1, np->T2, Fm, Jmap, r->F[0], D);
  fmi_propagate(9, 7, D, u->cov_p, u->cov_F);
  memcpy(u->mean_F, r->F[0], sizeof u->mean_F);
  return fmi_all_finite(81, u->cov_F) ? FM_OK : FM_ENUMERIC;
}

static fm_status analytic(fm_estimator *self, fm_result *r,
                          fmi_uncertainty *u)
{
  int criterion = minimised_criterion(self, r);
  normalised_problem np;
  fm_status status;
  if (criterion < 0) {
    fmi_message_set(self->message, "uncertainty 'analytic' needs a method "
                    "that minimises a criterion (nonlinear but with "
                    "criterion iterative-linear, or lmeds and ransac with a "
                    "refine criterion), not '%s' (use 'statistical')",
                    r->method_name);
    return FM_EINVAL;
  }
  status = normalise_problem(r, criterion, &np);
  if (status == FM_OK) {
    status = propagate(r, &np, u->sigma, u);
    free(np.work);
  }
  if (status == FM_ENOMEM)
    fmi_message_set(self->message, "out of memory");
  else if (status != FM_OK)
    fmi_message_set(self->message, "the matches do not determine the "
                    "parameters of F: no covariance (Sect. 3.8.2)");
  return status;
}

static fm_status estimate_sigma(fm_estimator *self, const fm_result *r,
                                fmi_uncertainty *u)
{
  u->sigma = fmi_uncertainty_sigma(r);
  if (u->sigma != u->sigma) {
    int dof = estimate_dof(r);
    fmi_message_set(self->message, "the uncertainty of F needs more than %d "
                    "matches (inliers) with weight: %s has %d degrees of "
                    "freedom", dof, dof == 7 ? "F" : "the affine F", dof);
    return FM_ETOOFEW;
  }
  return FM_OK;
}

fm_status fmi_uncertainty_compute(fm_estimator *self, fm_result *r)
{
  int kind = (int)self->options[FMI_EST_UNCERTAINTY].integer;
  fmi_uncertainty *u;
  fm_status status;
  if (kind == FMI_UNCERTAINTY_NONE)
    return FM_OK;
  u = calloc(1, sizeof *u);
  if (!u) {
    fmi_message_set(self->message, "out of memory");
    return FM_ENOMEM;
  }
  u->kind = kind;
  status = estimate_sigma(self, r, u);
  if (status == FM_OK)
    status = kind == FMI_UNCERTAINTY_ANALYTIC
                 ? analytic(self, r, u)
                 : fmi_uncertainty_statistical(self, r, u);
  if (status == FM_OK && kind == FMI_UNCERTAINTY_ANALYTIC)
    status = fmi_epipole_covariances(r, u);
  if (status != FM_OK && status != FM_ENOMEM && !self->message[0])
    fmi_message_set(self->message, "the uncertainty of F could not be "
                    "computed");
  if (status != FM_OK) {
    free(u);
    return status;
  }
  r->uncertainty = u;
  return FM_OK;
}
