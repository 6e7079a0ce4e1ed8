/* Minimising a criterion with MINPACK's Levenberg-Marquardt (cminpack
 * lmstr, analytic Jacobian) over the 7 parameters of a map of Sect. 3.4.2,
 * re-choosing the map when the current one degrades. lmstr takes the
 * Jacobian one row at a time into a 7 x 7 triangular factor, where lmder
 * would store all of it (7 doubles a residual): its memory is two doubles
 * a residual. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <cminpack.h>

#include "internal.h"

/* Restarts from a new map at most this many times: the quality measure
 * cannot cycle for long, this only bounds a pathological case. */
#define FMI_MAX_MAP_SWITCHES 10

typedef struct lm_context {
  const fmi_problem *pb;
  fmi_map map;
  double switch_ratio;
  int want_switch;
  /* Evaluations left over all lmstr runs: a run that would exceed them is
   * stopped, with out_of_budget set. */
  int budget, out_of_budget;
  /* The lowest cost seen and its F: restarts and rounding cannot lose it. */
  double best_cost, best_F[9];
  fmi_refine_report *report;
  /* The Jacobian being taken: F and dF/dp at its iterate, the residuals'
   * gradients of match grad_match (residuals per match: per_match). */
  double F[9], J[63], grad[18];
  size_t grad_match;
  int per_match;
} lm_context;

/* Once per iteration (iflag 0, p the current iterate): record the cost and
 * keep the best F, and ask for a new map when the current one has become
 * poor for the current F. lmstr also calls this just before it returns. */
static int lm_iteration(lm_context *c, int m, const double *p,
                        const double *fvec)
{
  fmi_refine_report *rep = c->report;
  double cost = 0;
  int k;
  for (k = 0; k < m; k++)
    cost += fvec[k] * fvec[k];
  if (rep->trace && rep->trace_count < rep->trace_size)
    rep->trace[rep->trace_count++] = cost;
  if (cost < c->best_cost) {
    c->best_cost = cost;
    fmi_map_to_F(&c->map, p, c->best_F);
  }
  if (!(c->switch_ratio > 0))
    return 0;
  {
    double F[9];
    fmi_map_to_F(&c->map, p, F);
    if (fmi_map_quality_ratio(F, &c->map) < c->switch_ratio) {
      c->want_switch = 1;
      return -1;
    }
  }
  return 0;
}

/* The residuals at p into fvec (iflag 1). */
static int lm_residuals(lm_context *c, const double *p, double *fvec)
{
  const fmi_problem *pb = c->pb;
  double F[9], res[2];
  size_t i, row = 0;
  int k;
  if (c->budget <= 0) {
    c->out_of_budget = 1;
    return -1;
  }
  c->budget--;
  fmi_map_to_F(&c->map, p, F);
  for (i = 0; i < pb->n; i++) {
    int count = fmi_criterion_residuals(pb, F, i, res, NULL);
    for (k = 0; k < count; k++)
      fvec[row++] = res[k];
  }
  return 0;
}

/* Row `row` of the Jacobian at p into fjrow. lmstr asks for the rows in
 * order from 0, so F and dF/dp are those of row 0, and the gradients of a
 * match serve each of its residuals. */
static void lm_jacobian_row(lm_context *c, const double *p, size_t row,
                            double fjrow[7])
{
  size_t i = row / (size_t)c->per_match;
  int k = (int)(row % (size_t)c->per_match), q, e;
  if (row == 0) {
    fmi_map_to_F(&c->map, p, c->F);
    fmi_map_jacobian(&c->map, p, c->J);
  }
  if (row == 0 || i != c->grad_match) {
    double res[2];
    fmi_criterion_residuals(c->pb, c->F, i, res, c->grad);
    c->grad_match = i;
  }
  /* Chain rule: d res / d p = (d res / d F) (d F / d p). */
  for (q = 0; q < 7; q++) {
    double sum = 0;
    for (e = 0; e < 9; e++)
      sum += c->grad[9 * k + e] * c->J[7 * e + q];
    fjrow[q] = sum;
  }
}

static int lm_callback(void *user, int m, int n, const double *p,
                       double *fvec, double *fjrow, int iflag)
{
  lm_context *c = user;
  (void)n;
  if (iflag == 0)
    return lm_iteration(c, m, p, fvec);
  if (iflag == 1)
    return lm_residuals(c, p, fvec);
  lm_jacobian_row(c, p, (size_t)(iflag - 2), fjrow);
  return 0;
}

/* MINPACK's info (lmstr.c documents each) as libfm's termination. */
static fm_status termination_of(int info)
{
  switch (info) {
  case 1: case 2: case 3: return FM_CONVERGED;
  case 4: return FM_STOP_GRADIENT;
  case 5: return FM_STOP_MAXEVAL;
  case 6: case 7: case 8: return FM_STOP_PRECISION;
  }
  return FM_ENUMERIC; /* 0: improper input */
}

/* One lmstr run in the map of c from p, with the evaluations left;
 * returns MINPACK's info. work: 2 m doubles. */
static int run_lmstr(lm_context *c, const fmi_refine_config *cfg, int m,
                     double p[7], double *work)
{
  double *fvec = work, *wa4 = work + m;
  double fjac[49], diag[7], qtf[7], wa1[7], wa2[7], wa3[7];
  int ipvt[7], nfev = 0, njev = 0, info;
  info = lmstr(lm_callback, c, m, 7, p, fvec, fjac, 7, cfg->tolerance,
               cfg->tolerance, 0, c->budget, diag, 1, 100, 1, &nfev, &njev,
               ipvt, qtf, wa1, wa2, wa3, wa4);
  c->report->iterations += njev;
  return info;
}

/* The minimisation from the map of c and F: lmstr runs, each restarted
 * from the best F in a new map when the current one degrades, until one
 * ends by itself or the evaluations run out. Returns the termination, or
 * FM_EDEGENERATE when F leaves the rank-2 matrices. */
static fm_status minimise_in_maps(lm_context *c, const fmi_refine_config *cfg,
                                  int m, double *work)
{
  int switches;
  for (switches = 0;; switches++) {
    double p[7];
    int info;
    if (fmi_map_from_F(&c->map, c->best_F, p) != FM_OK)
      return FM_EDEGENERATE;
    c->want_switch = 0;
    c->switch_ratio = switches < FMI_MAX_MAP_SWITCHES ? cfg->switch_ratio : 0;
    info = run_lmstr(c, cfg, m, p, work);
    if (c->out_of_budget)
      return FM_STOP_MAXEVAL;
    /* A switch asked for at lmstr's final call, after it stopped by its
     * own tests, is not taken: the run is over. */
    if (info >= 0 || !c->want_switch)
      return termination_of(info);
    /* A new run needs its start and at least one step. */
    if (c->budget < 2)
      return FM_STOP_MAXEVAL;
    c->report->map_switches++;
    if (fmi_map_choose(c->best_F, &c->map, NULL) != FM_OK)
      return FM_EDEGENERATE;
  }
}

fm_status fmi_refine_minpack_from(const fmi_problem *pb,
                                  const fmi_refine_config *cfg,
                                  const fmi_map *start, double F[9],
                                  fmi_refine_report *report,
                                  char msg[FMI_MESSAGE_SIZE])
{
  int per_match = fmi_criterion_residual_count(pb->criterion);
  int m = per_match * (int)pb->n;
  double *work = malloc((size_t)m * 2 * sizeof *work);
  lm_context c;
  fm_status termination;
  if (!work) {
    fmi_message_set(msg, "out of memory");
    return FM_ENOMEM;
  }
  c.pb = pb;
  c.per_match = per_match;
  c.map = *start;
  c.report = report;
  c.budget = cfg->max_evaluations;
  c.out_of_budget = 0;
  fm_normalize_F(F, F);
  memcpy(c.best_F, F, sizeof c.best_F);
  report->iterations = report->evaluations = report->map_switches = 0;
  report->initial_cost = c.best_cost = fmi_criterion_cost(pb, F);
  termination = minimise_in_maps(&c, cfg, m, work);
  free(work);
  report->evaluations = cfg->max_evaluations - c.budget;
  if (termination == FM_EDEGENERATE) {
    fmi_message_set(msg, "the estimate left the rank-2 matrices");
    return FM_EDEGENERATE;
  }
  if (termination == FM_ENUMERIC) {
    fmi_message_set(msg, "MINPACK lmstr rejected its input");
    return FM_ENUMERIC;
  }
  /* The best F, unless rounding in the maps made it worse than the start
   * (F itself is not exactly of rank 2 in any map). */
  fm_normalize_F(c.best_F, c.best_F);
  report->cost = fmi_criterion_cost(pb, c.best_F);
  if (report->cost <= report->initial_cost)
    memcpy(F, c.best_F, sizeof c.best_F);
  else
    report->cost = report->initial_cost;
  report->termination = termination;
  return FM_OK;
}

fm_status fmi_refine_minpack(const fmi_problem *pb,
                             const fmi_refine_config *cfg, double F[9],
                             fmi_refine_report *report,
                             char msg[FMI_MESSAGE_SIZE])
{
  fmi_map map;
  if (fmi_map_choose(F, &map, NULL) != FM_OK) {
    fmi_message_set(msg, "the initial estimate has rank below 2");
    return FM_EDEGENERATE;
  }
  return fmi_refine_minpack_from(pb, cfg, &map, F, report, msg);
}
