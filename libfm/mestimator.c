/* Method m-estimator, Sect. 3.7.1: iteratively reweighted least squares,
 * eq. (28), from the 8-point start. Each iteration solves the weighted
 * 8-point problem whose rows are the algebraic residuals divided by their
 * gradient norm (so that they are the distances of option "distance") and
 * weighted by w(r_i / sigma), sigma the robust standard deviation of
 * eq. (29) re-estimated from the previous residuals. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

/* The weight functions w(x) = psi(x) / x of x = r / sigma, with the tuning
 * constants that give 95 % asymptotic efficiency on Gaussian noise (Zhang,
 * "Parameter estimation techniques", 1997), Tukey's c = 4.6851 as in
 * Sect. 4, and the review's tri-weight. */
static double weight_of(int kind, double x)
{
  double a = fabs(x), t;
  switch (kind) {
  case FMI_WEIGHT_HUBER:
    return a <= 1.345 ? 1 : 1.345 / a;
  case FMI_WEIGHT_CAUCHY:
    t = x / 2.3849;
    return 1 / (1 + t * t);
  case FMI_WEIGHT_FAIR:
    return 1 / (1 + a / 1.3998);
  case FMI_WEIGHT_L1_L2:
    return 1 / sqrt(1 + x * x / 2);
  case FMI_WEIGHT_GEMAN_MCCLURE:
    t = 1 + x * x;
    return 1 / (t * t);
  case FMI_WEIGHT_WELSCH:
    t = x / 2.9846;
    return exp(-t * t);
  case FMI_WEIGHT_TUKEY:
    if (a > 4.6851)
      return 0;
    t = 1 - (x / 4.6851) * (x / 4.6851);
    return t * t;
  default: /* tri-weight, Sect. 3.7.1 */
    return a <= 1 ? 1 : (a <= 3 ? 1 / a : 0);
  }
}

typedef struct irls {
  fmi_matches m;
  int residual, weight;
  double *r, *rows, *scratch; /* n each */
} irls;


/* Residuals (pixels) of every match under F (normalised coordinates), and
 * sigma of eq. (29). */
static double residuals(irls *s, const double F[9])
{
  size_t i, n = s->m.n;
  for (i = 0; i < n; i++) {
    s->r[i] = sqrt(fmi_match_residual(s->residual, &s->m, F, i));
    s->scratch[i] = s->r[i];
  }
  return 1.4826 * (1 + 5.0 / (double)(n - FMI_SAMPLE_SIZE)) *
         fmi_select(s->scratch, n, n / 2);
}

/* One step of eq. (28): F from the weighted 8-point problem. */
static fm_status reweighted_step(irls *s, double F[9], double sigma)
{
  double R[81], sv[9], Vt[81];
  size_t i;
  for (i = 0; i < s->m.n; i++) {
    double u1[2], u2[2], alg, g, w;
    fmi_match_u(&s->m, i, u1, u2);
    alg = fabs(fmi_algebraic(F, u1, u2));
    /* r_i = alg_i / g_i, so the row u_i / g_i has residual r_i. */
    g = s->r[i] > 0 ? alg / s->r[i] : 0;
    w = sigma > 0 ? weight_of(s->weight, s->r[i] / sigma) : (s->r[i] == 0);
    s->rows[i] = g > 0 ? sqrt(w) / g : sqrt(w);
  }
  fmi_design_reduce(s->m.n, s->m.x1, s->m.x2, s->m.T1, s->m.T2, s->rows, R);
  if (fmi_svd9(R, sv, Vt) != FM_OK)
    return FM_ENUMERIC;
  fmi_eight_point(Vt, F);
  fm_closest_singular(F, F);
  return fm_normalize_F(F, F) == FM_OK ? FM_OK : FM_EDEGENERATE;
}

static double change(const double A[9], const double B[9])
{
  double plus = 0, minus = 0;
  int k;
  for (k = 0; k < 9; k++) {
    plus += (A[k] + B[k]) * (A[k] + B[k]);
    minus += (A[k] - B[k]) * (A[k] - B[k]);
  }
  return sqrt(fmin(plus, minus));
}

/* The reweighting from the 8-point start est until F settles; F, sigma and
 * the iterations into r, F in s's coordinates into est. */
static fm_status iterate(fm_estimator *self, fm_result *r, irls *s,
                         fmi_normalized_F *est)
{
  double F[9], previous[9], sigma = 0;
  double tolerance = self->options[FMI_EST_TOLERANCE].real;
  double k = self->options[FMI_EST_INLIER_SIGMAS].real;
  int it, limit = (int)self->options[FMI_EST_MAX_EVALUATIONS].integer;
  size_t i;
  fm_status status = fmi_normalized_F_in(est, s->m.T1, s->m.T2, F);
  for (it = 0; it < limit && status == FM_OK; it++) {
    memcpy(previous, F, sizeof F);
    sigma = residuals(s, F);
    status = reweighted_step(s, F, sigma);
    if (status == FM_OK && change(F, previous) <= tolerance)
      break;
  }
  r->refine.iterations = it < limit ? it + 1 : limit;
  r->refine.termination = it < limit ? FM_CONVERGED : FM_STOP_MAXEVAL;
  if (status != FM_OK) {
    fmi_message_set(self->message, "the reweighted least squares failed: "
                    "the weighted matches are degenerate");
    return status;
  }
  sigma = residuals(s, F);
  for (i = 0; i < r->n; i++) {
    r->weights[i] = sigma > 0 ? weight_of(s->weight, s->r[i] / sigma)
                              : (s->r[i] == 0);
    r->inliers[i] = s->r[i] <= k * sigma;
  }
  r->sigma = sigma;
  r->count = 1;
  /* A noise level that is a sizeable share of the points' spread is not
   * noise: the start was too far off for the reweighting (Sect. 3.7.1). */
  if (sigma > FMI_IMPLAUSIBLE_NOISE * fmi_matches_scale(&s->m))
    fmi_message_set(r->warning, "the robust standard deviation (%g px) is "
                    "implausibly large: false matches have likely drawn the "
                    "least-squares start beyond what the reweighting "
                    "recovers; F may be wrong (method ransac withstands "
                    "them)", sigma);
  memcpy(est->T1, s->m.T1, sizeof est->T1);
  memcpy(est->T2, s->m.T2, sizeof est->T2);
  memcpy(est->F, F, sizeof est->F);
  return fmi_denormalize(s->m.T1, s->m.T2, F, r->F[0]);
}

fm_status fmi_m_estimate(fm_estimator *self, fm_result *r,
                         fmi_normalized_F *est)
{
  irls s;
  size_t n = r->n ? r->n : 1;
  fm_status status;
  double *work = malloc(3 * n * sizeof *work);
  memset(&s, 0, sizeof s);
  r->inliers = malloc(n);
  r->weights = malloc(n * sizeof *r->weights);
  status = work && r->inliers && r->weights ? fmi_matches_init(&s.m, r)
                                            : FM_ENOMEM;
  if (status == FM_OK) {
    s.residual = self->options[FMI_EST_DISTANCE].integer ==
                         FMI_DIST_SYMMETRIC
                     ? FMI_RES_SYMMETRIC : FMI_RES_SAMPSON;
    s.weight = (int)self->options[FMI_EST_WEIGHT].integer;
    s.r = work;
    s.rows = work + n;
    s.scratch = work + 2 * n;
    status = iterate(self, r, &s, est);
  } else if (status == FM_ENOMEM) {
    fmi_message_set(self->message, "out of memory");
  } else {
    fmi_message_set(self->message, "cannot normalise the points");
  }
  free(work);
  return status;
}
