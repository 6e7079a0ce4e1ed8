/* The distance between two fundamental matrices, Sect. 4.1 of the review
 * ("Fdiff"): the mean, over points drawn through the part of the 3D space
 * both images see, of their distances to the epipolar lines of the other
 * matrix. In libfm's convention (x2^T F x1 = 0) the epipolar line of x1 in
 * image 2 is F x1 and that of x2 in image 1 is F^T x2.
 *
 * One sample, from matrix A towards matrix B:
 *   1. x1 uniform in image 1; its line F_A x1 in image 2, redrawn until
 *      the line crosses image 2;
 *   2. x2 uniform on the part of that line inside image 2 (x1 and x2
 *      correspond exactly under F_A);
 *   3. d2 = distance of x2 to F_B x1, d1 = distance of x1 to F_B^T x2.
 * Each of the N samples does this from F1 towards F2 and from F2 towards
 * F1: 4 N distances, whose mean is the measure. */
#include <math.h>
#include <string.h>

#include "internal.h"

/* The measure is undefined when the lines of one F cross image 2 for
 * fewer than one point of image 1 in FMI_FDIFF_MIN_RATE: views that hardly
 * overlap. That is judged over all the draws of the samples; a sample
 * gives up after FMI_FDIFF_MAX_DRAWS draws, which at that rate happens
 * with probability exp(-100). */
#define FMI_FDIFF_MIN_RATE 10000
#define FMI_FDIFF_MAX_DRAWS 1000000
#define FMI_FDIFF_STREAM UINT64_C(0x4644000000000000)

typedef struct fdiff_setup {
  double F[2][9];  /* unit norm, in the canonical order (see below) */
  double Ft[2][9]; /* their transposes */
  double size1[2], size2[2];
  uint64_t seed;
} fdiff_setup;

/* The line l = (a, b, c) scaled to a^2 + b^2 = 1; 0 when undefined. */
static int unit_line(double l[3])
{
  double norm = hypot(l[0], l[1]);
  if (!(norm > 0) || !isfinite(norm))
    return 0;
  l[0] /= norm;
  l[1] /= norm;
  l[2] /= norm;
  return 1;
}

/* Clips the parameter range [*t0, *t1] of p + t d to lo <= coordinate <=
 * hi along one axis (Liang-Barsky); 0 when nothing is left. */
static int clip_axis(double p, double d, double hi, double *t0, double *t1)
{
  double a, b;
  if (d == 0)
    return p >= 0 && p <= hi;
  a = (0 - p) / d;
  b = (hi - p) / d;
  if (a > b) {
    double t = a;
    a = b;
    b = t;
  }
  if (a > *t0)
    *t0 = a;
  if (b < *t1)
    *t1 = b;
  return *t0 < *t1;
}

/* A point drawn uniformly on the part of the unit line l inside the image
 * [0, size[0]] x [0, size[1]]; 0 when the line misses the image. */
static int point_on_line(const double l[3], const double size[2], double u,
                         double p[2])
{
  /* The foot of the origin on l and the line's direction. */
  const double foot[2] = {-l[2] * l[0], -l[2] * l[1]}, dir[2] = {-l[1], l[0]};
  double t0 = -HUGE_VAL, t1 = HUGE_VAL, t;
  if (!clip_axis(foot[0], dir[0], size[0], &t0, &t1) ||
      !clip_axis(foot[1], dir[1], size[1], &t0, &t1))
    return 0;
  t = t0 + u * (t1 - t0);
  p[0] = foot[0] + t * dir[0];
  p[1] = foot[1] + t * dir[1];
  return 1;
}

/* The two distances of one sample drawn under matrix a and measured under
 * matrix b = 1 - a, from the random stream rng, and the points of image 1
 * drawn for it into *draws; 0 when FMI_FDIFF_MAX_DRAWS points of image 1
 * all had lines missing image 2. */
static int sample_direction(const fdiff_setup *s, int a, fmi_rng *rng,
                            double d[2], long long *draws)
{
  long draw;
  int b = 1 - a;
  for (draw = 0; draw < FMI_FDIFF_MAX_DRAWS; draw++) {
    double x1[3], x2[3], l2[3], lb2[3], lb1[3];
    x1[0] = fmi_rng_uniform(rng) * s->size1[0];
    x1[1] = fmi_rng_uniform(rng) * s->size1[1];
    x1[2] = 1;
    fmi_mul3v(s->F[a], x1, l2);
    if (!unit_line(l2) || !point_on_line(l2, s->size2, fmi_rng_uniform(rng),
                                         x2))
      continue;
    x2[2] = 1;
    fmi_mul3v(s->F[b], x1, lb2);
    fmi_mul3v(s->Ft[b], x2, lb1);
    /* A point at an epipole of F_B (probability zero) has no line there:
     * draw again rather than invent a distance. */
    if (!unit_line(lb2) || !unit_line(lb1))
      continue;
    d[0] = fabs(lb1[0] * x1[0] + lb1[1] * x1[1] + lb1[2]);
    d[1] = fabs(lb2[0] * x2[0] + lb2[1] * x2[1] + lb2[2]);
    *draws += draw + 1;
    return 1;
  }
  return 0;
}

/* The four distances of sample k: a pure function of (seed, k) and of the
 * two matrices, whatever order the samples are drawn in; the points of
 * image 1 drawn under each matrix are added to draws. */
static int fdiff_sample(const fdiff_setup *s, long long k, double d[4],
                        long long draws[2])
{
  int a;
  for (a = 0; a < 2; a++) {
    fmi_rng rng;
    fmi_rng_init(&rng, s->seed, FMI_FDIFF_STREAM + 2 * (uint64_t)k + a);
    if (!sample_direction(s, a, &rng, d + 2 * a, &draws[a]))
      return 0;
  }
  return 1;
}

/* Orders the two normalised matrices lexicographically, so that the
 * measure of (F1, F2) draws exactly the samples of (F2, F1). */
static void canonical_order(fdiff_setup *s)
{
  int i;
  for (i = 0; i < 9 && s->F[0][i] == s->F[1][i]; i++)
    ;
  if (i < 9 && s->F[0][i] > s->F[1][i]) {
    double t[9];
    memcpy(t, s->F[0], sizeof t);
    memcpy(s->F[0], s->F[1], sizeof t);
    memcpy(s->F[1], t, sizeof t);
  }
}

static int valid_size(const double size[2])
{
  return size && isfinite(size[0]) && isfinite(size[1]) && size[0] > 0 &&
         size[1] > 0;
}

/* Checks the arguments and prepares the samples' common data. */
static fm_status setup_init(fdiff_setup *s, const double F1[9],
                            const double F2[9], const double size1[2],
                            const double size2[2], long long seed)
{
  fm_status status;
  if (!F1 || !F2 || !valid_size(size1) || !valid_size(size2) || seed < 0)
    return FM_EINVAL;
  if ((status = fm_normalize_F(F1, s->F[0])) != FM_OK ||
      (status = fm_normalize_F(F2, s->F[1])) != FM_OK)
    return status;
  canonical_order(s);
  fmi_transpose3(s->F[0], s->Ft[0]);
  fmi_transpose3(s->F[1], s->Ft[1]);
  memcpy(s->size1, size1, sizeof s->size1);
  memcpy(s->size2, size2, sizeof s->size2);
  s->seed = (uint64_t)seed;
  return FM_OK;
}

fm_status fmi_fdiff_sample(const double F1[9], const double F2[9],
                           const double size1[2], const double size2[2],
                           long long seed, long long k, double d[4])
{
  fdiff_setup s;
  long long draws[2] = {0, 0};
  fm_status status = setup_init(&s, F1, F2, size1, size2, seed);
  if (status != FM_OK)
    return status;
  if (k < 0 || !d)
    return FM_EINVAL;
  return fdiff_sample(&s, k, d, draws) ? FM_OK : FM_EDEGENERATE;
}

fm_status fm_fdiff(const double F1[9], const double F2[9],
                   const double size1[2], const double size2[2],
                   long long samples, long long seed, double *mean,
                   double *spread, double *max)
{
  fdiff_setup s;
  double m = 0, m2 = 0, top = 0, count, unit;
  long long k, draws[2] = {0, 0};
  fm_status status;
  int j;
  if (samples < 1 || samples > FM_FDIFF_MAX_SAMPLES)
    return FM_EINVAL;
  if ((status = setup_init(&s, F1, F2, size1, size2, seed)) != FM_OK)
    return status;
  /* The distances are summed in units of the largest image side, so that
   * neither their sum nor their squares overflow for any finite size, and
   * their spread by Welford's update, free of the cancellation of
   * sum d^2 / N - mean^2. */
  unit = fmax(fmax(size1[0], size1[1]), fmax(size2[0], size2[1]));
  for (k = 0; k < samples; k++) {
    double d[4];
    /* Past samples FMI_FDIFF_MIN_RATE draws, the rate can only be lower. */
    if (!fdiff_sample(&s, k, d, draws) ||
        (double)samples * FMI_FDIFF_MIN_RATE < (double)draws[0] ||
        (double)samples * FMI_FDIFF_MIN_RATE < (double)draws[1])
      return FM_EDEGENERATE;
    for (j = 0; j < 4; j++) {
      double x = d[j] / unit, delta = x - m;
      if (!isfinite(d[j]))
        return FM_EINVAL; /* sizes near the largest double overflow */
      m += delta / (double)(4 * k + j + 1);
      m2 += delta * (x - m);
      top = d[j] > top ? d[j] : top;
    }
  }
  count = 4.0 * (double)samples;
  if (mean)
    *mean = m * unit;
  /* The standard deviation of the 4 N distances (their sample spread, not
   * the standard error of the mean). */
  if (spread)
    *spread = sqrt(fmax(0, m2) / (count - 1)) * unit;
  if (max)
    *max = top;
  return FM_OK;
}
