/* The iterative linear method, Sect. 3.4.1: the review's reweighting
 * scheme, the 8-point method on rows weighted by w_i of eq. (16) computed
 * from the previous estimate, until F settles. Its fixed point is not the
 * minimiser of the epipolar criterion (15): each solve holds the weights
 * fixed, so the fixed point F* minimises sum_i w_i(F*)^2 r_i(F)^2 over F,
 * whose stationarity condition lacks the terms r_i^2 w_i dw_i/dF of that of
 * eq. (15). It ends near the minimiser, not on it, and its cost (reported
 * as the epipolar one) may even rise along the way; the iterate of lowest
 * cost, the start included, is the result. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

/* The epipolar cost of F, eq. (15), as sum_i (w_i x2_i^T F x1_i)^2 with
 * the w_i of eq. (16), which go to w when it is not NULL: the weights of
 * the next solve and the cost of the current iterate in one pass. */
static double weighted_cost(const fmi_problem *pb, const double F[9],
                            double *w)
{
  double cost = 0;
  size_t i;
  for (i = 0; i < pb->n; i++) {
    double p1[2], p2[2], r, wi;
    fmi_problem_points(pb, i, p1, p2);
    r = fmi_algebraic(F, p1, p2);
    wi = fmi_epipolar_weight(pb, F, i);
    if (w)
      w[i] = wi;
    cost += wi * wi * r * r;
  }
  return cost;
}

fm_status fmi_refine_iterative(const fmi_problem *pb,
                               const fmi_refine_config *cfg, double F[9],
                               fmi_refine_report *report,
                               char msg[FMI_MESSAGE_SIZE])
{
  static const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  double *w = malloc((pb->n ? pb->n : 1) * sizeof *w);
  double R[81], s[9], Vt[81], G[9], best[9], cost;
  int it, settled = 0;
  /* The design matrix below takes the first n matches, not an index. */
  if (pb->idx) {
    free(w);
    fmi_message_set(msg, "criterion iterative-linear takes no index of "
                    "the matches");
    return FM_EINVAL;
  }
  if (!w) {
    fmi_message_set(msg, "out of memory");
    return FM_ENOMEM;
  }
  fm_normalize_F(F, F);
  memcpy(best, F, sizeof best);
  report->map_switches = 0;
  report->initial_cost = report->cost = HUGE_VAL;
  for (it = 0; it < cfg->max_evaluations && !settled; it++) {
    double change = 0, flip = 0;
    int k;
    cost = weighted_cost(pb, F, w);
    if (it == 0)
      report->initial_cost = cost;
    if (cost < report->cost) {
      report->cost = cost;
      memcpy(best, F, sizeof best);
    }
    fmi_design_reduce(pb->n, pb->x1, pb->x2, pb->T1 ? pb->T1 : I,
                      pb->T2 ? pb->T2 : I, w, R);
    if (fmi_svd9(R, s, Vt) != FM_OK) {
      free(w);
      fmi_message_set(msg, "LAPACK failed on the weighted design matrix");
      return FM_ENUMERIC;
    }
    fmi_eight_point(Vt, G);
    fm_closest_singular(G, G);
    fm_normalize_F(G, G);
    for (k = 0; k < 9; k++) {
      change += (G[k] - F[k]) * (G[k] - F[k]);
      flip += (G[k] + F[k]) * (G[k] + F[k]);
    }
    memcpy(F, G, sizeof G);
    if (report->trace && report->trace_count < report->trace_size)
      report->trace[report->trace_count++] = weighted_cost(pb, F, NULL);
    /* Converged: the reweighting reached its fixed point. */
    settled = sqrt(fmin(change, flip)) <= cfg->tolerance;
  }
  free(w);
  cost = weighted_cost(pb, F, NULL);
  if (cost < report->cost) {
    report->cost = cost;
    memcpy(best, F, sizeof best);
  }
  memcpy(F, best, sizeof best);
  report->iterations = report->evaluations = it;
  report->termination = settled ? FM_CONVERGED : FM_STOP_MAXEVAL;
  return FM_OK;
}
