/* The iterative linear method, Sect. 3.4.1: the 8-point method on rows
 * weighted by w_i of eq. (16), computed from the previous estimate, until
 * F settles. It minimises the epipolar criterion (15) at its fixed point. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

fm_status fmi_refine_iterative(const fmi_problem *pb,
                               const fmi_refine_config *cfg, double F[9],
                               fmi_refine_report *report,
                               char msg[FMI_MESSAGE_SIZE])
{
  static const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  fmi_problem epipolar = *pb;
  double *w = malloc((pb->n ? pb->n : 1) * sizeof *w);
  double R[81], s[9], Vt[81], G[9];
  int it;
  if (!w) {
    fmi_message_set(msg, "out of memory");
    return FM_ENOMEM;
  }
  epipolar.criterion = FMI_CRIT_EPIPOLAR;
  fm_normalize_F(F, F);
  report->map_switches = 0;
  report->initial_cost = fmi_criterion_cost(&epipolar, F);
  report->termination = FM_STOP_MAXEVAL;
  for (it = 0; it < cfg->max_evaluations; it++) {
    double change = 0, flip = 0;
    int k;
    size_t i;
    for (i = 0; i < pb->n; i++)
      w[i] = fmi_epipolar_weight(pb, F, i);
    fmi_design_reduce(pb->n, pb->x1, pb->x2, I, I, w, R);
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
      report->trace[report->trace_count++] = fmi_criterion_cost(&epipolar, F);
    if (sqrt(fmin(change, flip)) <= cfg->tolerance) {
      report->termination = FM_CONVERGED;
      it++;
      break;
    }
  }
  free(w);
  report->iterations = report->evaluations = it;
  report->cost = fmi_criterion_cost(&epipolar, F);
  return FM_OK;
}
