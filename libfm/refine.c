/* Method nonlinear: the linear start refined by minimising a criterion
 * (Sect. 3.4-3.6) in Hartley-normalised coordinates, with every distance
 * kept in pixels (or in the given covariances' metric). */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

/* Isotropic normalisation for the optimiser: a similarity, so that pixel
 * covariances map to scale^2 times themselves. */
static double similarity(const fmi_point_stats *st, double T[9])
{
  if (fmi_normalization(FMI_NORM_ISOTROPIC, st, T) != FM_OK)
    return 0;
  return T[0];
}

static void scale_covariances(size_t n, const double *cov, double s2,
                              double *out)
{
  size_t k;
  for (k = 0; k < 3 * n; k++)
    out[k] = s2 * cov[k];
}

/* Rounding alone leaves |x2^T F x1| <= 9 eps |x2| |F| |x1| or so for
 * noise-free matches (measured on random scenes, the coordinates
 * normalised); a start within this bound for every match is exact. */
#define FMI_EXACT_RESIDUAL (32 * DBL_EPSILON)

/* Whether every match satisfies x2^T F x1 = 0 up to rounding: then no
 * criterion can improve on F, and an optimiser would only chase rounding
 * noise (and, in the maps, switch on it). */
static int exact_start(const fmi_problem *pb, const double F[9])
{
  double norm = 0;
  size_t i;
  int k;
  for (k = 0; k < 9; k++)
    norm += F[k] * F[k];
  norm = sqrt(norm);
  for (i = 0; i < pb->n; i++) {
    double x1[3], x2[3], g[3], scale;
    fmi_problem_points(pb, i, x1, x2);
    x1[2] = x2[2] = 1;
    fmi_mul3v(F, x1, g);
    scale = norm * sqrt((x1[0] * x1[0] + x1[1] * x1[1] + 1) *
                        (x2[0] * x2[0] + x2[1] * x2[1] + 1));
    if (!(fabs(x2[0] * g[0] + x2[1] * g[1] + g[2]) <=
          FMI_EXACT_RESIDUAL * scale))
      return 0;
  }
  return 1;
}

/* The report of a start no optimiser needs to move. */
static fm_status exact_result(const fmi_problem *pb, const double F[9],
                              fmi_refine_report *report)
{
  fmi_problem cost_pb = *pb;
  if (pb->criterion == FMI_CRIT_ITERATIVE_LINEAR)
    cost_pb.criterion = FMI_CRIT_EPIPOLAR;
  report->initial_cost = report->cost = fmi_criterion_cost(&cost_pb, F);
  report->termination = FM_CONVERGED;
  return FM_OK;
}

static fm_status minimise(fm_estimator *self, const fmi_problem *pb,
                          double F[9], fmi_refine_report *report)
{
  int iterative = pb->criterion == FMI_CRIT_ITERATIVE_LINEAR;
  int optimizer = (int)self->options[FMI_EST_OPTIMIZER].integer;
  fmi_refine_config cfg;
  if (iterative && optimizer != FMI_OPTIMIZER_MINPACK) {
    fmi_message_set(self->message, "criterion 'iterative-linear' is its "
                    "own algorithm: it takes no optimizer 'nlopt'");
    return FM_EINVAL;
  }
  if (iterative)
    report->algorithm = "reweighted-8point";
  /* Every optimiser works on the rank-2 matrices: a rank-3 start (option
   * enforce-rank2 false) begins at the closest of them (Sect. 3.2.3), whose
   * cost is the initial one. */
  if (fm_closest_singular(F, F) != FM_OK || fm_normalize_F(F, F) != FM_OK) {
    fmi_message_set(self->message, "the initial estimate has rank below 2");
    return FM_EDEGENERATE;
  }
  if (exact_start(pb, F))
    return exact_result(pb, F, report);
  cfg.tolerance = self->options[FMI_EST_TOLERANCE].real;
  cfg.max_evaluations = (int)self->options[FMI_EST_MAX_EVALUATIONS].integer;
  cfg.switch_ratio = self->options[FMI_EST_MAP_SWITCH_RATIO].real;
  if (iterative)
    return fmi_refine_iterative(pb, &cfg, F, report, self->message);
  if (optimizer == FMI_OPTIMIZER_NLOPT)
    return fmi_refine_nlopt(pb, &cfg, F, report, self->message);
  return fmi_refine_minpack(pb, &cfg, F, report, self->message);
}

/* The start est->F in the coordinates of T1, T2 instead: Fn =
 * (A2)^T est->F A1 with A = T_est T^-1, which leaves a similarity of the
 * same centroid well scaled whatever the pixel coordinates. */
fm_status fmi_normalized_F_in(const fmi_normalized_F *est, const double T1[9],
                              const double T2[9], double Fn[9])
{
  double inv[9], A1[9], A2t[9];
  if (fmi_inverse3(T1, inv) != FM_OK)
    return FM_EDEGENERATE;
  fmi_mul3(est->T1, inv, A1);
  if (fmi_inverse3(T2, inv) != FM_OK)
    return FM_EDEGENERATE;
  fmi_mul3(est->T2, inv, A2t);
  fmi_transpose3(A2t, A2t);
  fmi_mul3(A2t, est->F, Fn);
  fmi_mul3(Fn, A1, Fn);
  return fm_normalize_F(Fn, Fn);
}

fm_status fmi_refine_result(fm_estimator *self, fm_result *r,
                            const size_t *idx, const fmi_point_stats *st1,
                            const fmi_point_stats *st2, fmi_normalized_F *est)
{
  double T1[9], T2[9], Fn[9];
  double s1 = similarity(st1, T1), s2 = similarity(st2, T2);
  size_t n = r->n;
  double *work = r->cov1 ? malloc(6 * (n ? n : 1) * sizeof *work) : NULL;
  fmi_problem pb;
  fm_status status;
  if (r->cov1 && !work) {
    fmi_message_set(self->message, "out of memory");
    return FM_ENOMEM;
  }
  /* The scaled covariances are those of the first n matches, not of an
   * index of them. */
  if (r->cov1 && idx) {
    free(work);
    fmi_message_set(self->message, "covariances of an indexed subset of "
                    "the matches are not supported");
    return FM_EINVAL;
  }
  if (!(s1 > 0) || !(s2 > 0) || fmi_normalized_F_in(est, T1, T2, Fn) != FM_OK) {
    free(work);
    fmi_message_set(self->message, "cannot normalise the points");
    return FM_EDEGENERATE;
  }
  /* The optimiser reads the points through T1 and T2. */
  pb.n = n;
  pb.x1 = r->x1;
  pb.x2 = r->x2;
  pb.idx = idx;
  pb.T1 = T1;
  pb.T2 = T2;
  pb.cov1 = pb.cov2 = NULL;
  pb.var1 = s1 * s1;
  pb.var2 = s2 * s2;
  if (r->cov1) { /* only method nonlinear's: idx is NULL */
    scale_covariances(n, r->cov1, s1 * s1, work);
    scale_covariances(n, r->cov2, s2 * s2, work + 3 * n);
    pb.cov1 = work;
    pb.cov2 = work + 3 * n;
  }
  pb.criterion = (int)self->options[FMI_EST_CRITERION].integer;
  memset(&r->refine, 0, sizeof r->refine);
  status = minimise(self, &pb, Fn, &r->refine);
  r->refine.ran = status == FM_OK;
  free(work);
  if (status != FM_OK)
    return status;
  memcpy(est->T1, T1, sizeof est->T1);
  memcpy(est->T2, T2, sizeof est->T2);
  memcpy(est->F, Fn, sizeof est->F);
  r->count = 1;
  return fmi_denormalize(T1, T2, Fn, r->F[0]);
}
