/* Synthetic two-view scenes with known F (see fm_synth.h for the model). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "internal.h"

/* Draws of a 3D point before the views are declared not to overlap. */
#define FMI_SYNTH_MAX_DRAWS 1000

struct fm_synth {
  fmi_option_value options[FMI_SYN_COUNT];
  char message[FMI_MESSAGE_SIZE];
};

fm_synth *fm_synth_new(void)
{
  fm_synth *self = calloc(1, sizeof *self);
  if (self)
    fmi_options_reset(FM_TABLE_SYNTH, self->options);
  return self;
}

void fm_synth_free(fm_synth *self) { free(self); }

const char *fm_synth_message(const fm_synth *self)
{
  return self ? self->message : "no scene (NULL)";
}

static void clear_message(fm_synth *self) { self->message[0] = '\0'; }

FMI_DEFINE_OPTION_ACCESSORS(fm_synth, fm_synth, FM_TABLE_SYNTH, clear_message)

size_t fm_synth_match_count(const fm_synth *self)
{
  return self ? (size_t)self->options[FMI_SYN_N].integer : 0;
}

static double opt(const fm_synth *self, int k)
{
  return self->options[k].real;
}

static double degrees(double d) { return d * 3.14159265358979323846 / 180; }

/* Camera 2's world-to-camera rotation: the transpose of its orientation
 * Ry(pan) Rx(tilt) Rz(roll). */
static void camera2_rotation(const fm_synth *self, double R[9])
{
  double p = degrees(opt(self, FMI_SYN_PAN)), t = degrees(opt(self, FMI_SYN_TILT));
  double r = degrees(opt(self, FMI_SYN_ROLL));
  const double Ry[9] = {cos(p), 0, sin(p), 0, 1, 0, -sin(p), 0, cos(p)};
  const double Rx[9] = {1, 0, 0, 0, cos(t), -sin(t), 0, sin(t), cos(t)};
  const double Rz[9] = {cos(r), -sin(r), 0, sin(r), cos(r), 0, 0, 0, 1};
  double O[9];
  fmi_mul3(Ry, Rx, O);
  fmi_mul3(O, Rz, O);
  fmi_transpose3(O, R);
}

static void intrinsics(const fm_synth *self, double K[9])
{
  double f = opt(self, FMI_SYN_FOCAL);
  double w = (double)self->options[FMI_SYN_WIDTH].integer;
  double h = (double)self->options[FMI_SYN_HEIGHT].integer;
  const double k[9] = {f, 0, w / 2, 0, f, h / 2, 0, 0, 1};
  memcpy(K, k, sizeof k);
}

/* P = K [R | -R C] as 3x4 row-major. */
static void projection(const double K[9], const double R[9], const double C[3],
                       double P[12])
{
  double KR[9], t[3];
  int i;
  fmi_mul3(K, R, KR);
  fmi_mul3v(KR, C, t);
  for (i = 0; i < 3; i++) {
    P[4 * i] = KR[3 * i];
    P[4 * i + 1] = KR[3 * i + 1];
    P[4 * i + 2] = KR[3 * i + 2];
    P[4 * i + 3] = -t[i];
  }
}

/* The scale of an affine camera at the depth of the scene's centre,
 * (depth-min + depth-max) / 2 in front of camera 1. */
static double scene_depth(const fm_synth *self)
{
  return (opt(self, FMI_SYN_DEPTH_MIN) + opt(self, FMI_SYN_DEPTH_MAX)) / 2;
}

/* An affine camera x = m R_(1:2) (X - C) + principal point: the last row of
 * P is (0, 0, 0, 1). Weak perspective takes m = focal / (depth of the
 * scene's centre in this camera), orthographic m = focal / (that depth of
 * camera 1) for both cameras. */
static int affine_projection(const fm_synth *self, const double R[9],
                             const double C[3], int weak, double P[12])
{
  double K[9], d = scene_depth(self), m, RC[3];
  int i, j;
  intrinsics(self, K);
  if (weak) /* the depth of (0, 0, d) in this camera: r3 . (X - C) */
    d = R[6] * -C[0] + R[7] * -C[1] + R[8] * (d - C[2]);
  if (!(d > 0))
    return 0;
  m = K[0] / d;
  fmi_mul3v(R, C, RC);
  for (i = 0; i < 2; i++) {
    for (j = 0; j < 3; j++)
      P[4 * i + j] = m * R[3 * i + j];
    P[4 * i + 3] = -m * RC[i] + K[3 * i + 2];
  }
  P[8] = P[9] = P[10] = 0;
  P[11] = 1;
  return 1;
}

static int projection_kind(const fm_synth *self)
{
  return (int)self->options[FMI_SYN_PROJECTION].integer;
}

fm_status fm_synth_cameras(fm_synth *self, double P1[12], double P2[12],
                           double F[9])
{
  const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, origin[3] = {0, 0, 0};
  double C2[3], K[9], R[9], Q1[12], Q2[12], G[9];
  int kind;
  fm_status status;
  if (!self)
    return FM_EINVAL;
  kind = projection_kind(self);
  C2[0] = opt(self, FMI_SYN_BASELINE_X);
  C2[1] = opt(self, FMI_SYN_BASELINE_Y);
  C2[2] = opt(self, FMI_SYN_BASELINE_Z);
  intrinsics(self, K);
  camera2_rotation(self, R);
  if (kind == FMI_PROJ_PERSPECTIVE) {
    projection(K, I, origin, Q1);
    projection(K, R, C2, Q2);
  } else if (!affine_projection(self, I, origin,
                                kind == FMI_PROJ_WEAK_PERSPECTIVE, Q1) ||
             !affine_projection(self, R, C2,
                                kind == FMI_PROJ_WEAK_PERSPECTIVE, Q2)) {
    fmi_message_set(self->message, "the scene's centre is not in front of "
                    "camera 2: its weak-perspective scale is undefined");
    return FM_EDEGENERATE;
  }
  status = fm_from_projections(Q1, Q2, G);
  if (status != FM_OK) {
    if (kind != FMI_PROJ_PERSPECTIVE)
      fmi_message_set(self->message, "the affine cameras share their "
                      "viewing direction: rotate camera 2 (pan or tilt)");
    else if (C2[0] == 0 && C2[1] == 0 && C2[2] == 0)
      fmi_message_set(self->message, "the camera centres coincide: set a "
                      "non-zero baseline");
    else /* a focal length so small that the cameras are singular */
      fmi_message_set(self->message, "the cameras do not determine F to "
                      "working precision (focal length %g px, baseline "
                      "(%g, %g, %g)): use a larger focal length",
                      opt(self, FMI_SYN_FOCAL), C2[0], C2[1], C2[2]);
    return status;
  }
  if (P1)
    memcpy(P1, Q1, sizeof Q1);
  if (P2)
    memcpy(P2, Q2, sizeof Q2);
  if (F)
    memcpy(F, G, sizeof G);
  return FM_OK;
}

/* Projects X with P; 0 when X is behind the camera or outside the image. */
static int project_inside(const double P[12], const double X[3], double w,
                          double h, double x[2])
{
  double p[3];
  int i;
  for (i = 0; i < 3; i++)
    p[i] = P[4 * i] * X[0] + P[4 * i + 1] * X[1] + P[4 * i + 2] * X[2] +
           P[4 * i + 3];
  if (!(p[2] > 0))
    return 0;
  x[0] = p[0] / p[2];
  x[1] = p[1] / p[2];
  return x[0] >= 0 && x[0] < w && x[1] >= 0 && x[1] < h;
}

/* Match i from stream i: a visible point, its two noisy projections, and a
 * random image-2 pixel should it be an outlier. 0 when no draw is
 * visible in image 2. */
static int make_match(const fm_synth *self, const double P2[12], size_t i,
                      double p1[2], double p2[2], double X[3],
                      double outlier_pixel[2])
{
  double w = (double)self->options[FMI_SYN_WIDTH].integer;
  double h = (double)self->options[FMI_SYN_HEIGHT].integer;
  double f = opt(self, FMI_SYN_FOCAL), sigma = opt(self, FMI_SYN_SIGMA);
  double dmin = opt(self, FMI_SYN_DEPTH_MIN), dmax = opt(self, FMI_SYN_DEPTH_MAX);
  fmi_rng rng;
  int draw;
  fmi_rng_init(&rng, (uint64_t)self->options[FMI_SYN_SEED].integer, i);
  for (draw = 0; draw < FMI_SYNTH_MAX_DRAWS; draw++) {
    double u = w * fmi_rng_uniform(&rng), v = h * fmi_rng_uniform(&rng);
    double z = dmin + (dmax - dmin) * fmi_rng_uniform(&rng);
    /* The ray of pixel (u, v): through camera 1's centre, or parallel to
     * its axis for the affine models. */
    double d = projection_kind(self) == FMI_PROJ_PERSPECTIVE
                   ? z : scene_depth(self);
    X[0] = d * (u - w / 2) / f;
    X[1] = d * (v - h / 2) / f;
    X[2] = z;
    if (project_inside(P2, X, w, h, p2)) {
      p1[0] = u + sigma * fmi_rng_gaussian(&rng);
      p1[1] = v + sigma * fmi_rng_gaussian(&rng);
      p2[0] += sigma * fmi_rng_gaussian(&rng);
      p2[1] += sigma * fmi_rng_gaussian(&rng);
      outlier_pixel[0] = w * fmi_rng_uniform(&rng);
      outlier_pixel[1] = h * fmi_rng_uniform(&rng);
      return 1;
    }
  }
  return 0;
}

/* Marks round(fraction * n) matches as outliers, chosen uniformly by a
 * partial Fisher-Yates shuffle on a stream of their own. */
static fm_status choose_outliers(const fm_synth *self, size_t n,
                                 unsigned char *is_outlier)
{
  size_t count = (size_t)floor(opt(self, FMI_SYN_OUTLIERS) * (double)n + 0.5);
  size_t *order = malloc((n ? n : 1) * sizeof *order), i;
  fmi_rng rng;
  if (!order)
    return FM_ENOMEM;
  fmi_rng_init(&rng, (uint64_t)self->options[FMI_SYN_SEED].integer,
               UINT64_MAX);
  for (i = 0; i < n; i++)
    order[i] = i;
  memset(is_outlier, 0, n);
  for (i = 0; i < count; i++) {
    size_t j = i + (size_t)(fmi_rng_uniform(&rng) * (double)(n - i)), t;
    t = order[i]; order[i] = order[j]; order[j] = t;
    is_outlier[order[i]] = 1;
  }
  free(order);
  return FM_OK;
}

fm_status fm_synth_generate(fm_synth *self, double *x1, double *x2,
                            unsigned char *inlier, double *points, double F[9])
{
  double P2[12], G[9];
  unsigned char *is_outlier;
  size_t n, i;
  fm_status status;
  if (!self)
    return FM_EINVAL;
  self->message[0] = '\0';
  if (!x1 || !x2) {
    fmi_message_set(self->message, "fm_synth_generate: NULL argument");
    return FM_EINVAL;
  }
  if (!(opt(self, FMI_SYN_DEPTH_MIN) < opt(self, FMI_SYN_DEPTH_MAX))) {
    fmi_message_set(self->message, "depth-min must be below depth-max");
    return FM_EINVAL;
  }
  status = fm_synth_cameras(self, NULL, P2, G);
  if (status != FM_OK)
    return status;
  n = fm_synth_match_count(self);
  if (!(is_outlier = malloc(n ? n : 1))) {
    fmi_message_set(self->message, "out of memory");
    return FM_ENOMEM;
  }
  status = choose_outliers(self, n, is_outlier);
  for (i = 0; i < n && status == FM_OK; i++) {
    double X[3], out[2];
    if (!make_match(self, P2, i, &x1[2 * i], &x2[2 * i], X, out)) {
      fmi_message_set(self->message, "no point in front of both cameras "
                      "projects into both images after %d draws: the views "
                      "do not overlap", FMI_SYNTH_MAX_DRAWS);
      status = FM_EDEGENERATE;
      break;
    }
    if (is_outlier[i])
      memcpy(&x2[2 * i], out, sizeof out);
    if (inlier)
      inlier[i] = !is_outlier[i];
    if (points)
      memcpy(&points[3 * i], X, sizeof X);
  }
  free(is_outlier);
  if (status == FM_OK && F)
    memcpy(F, G, sizeof G);
  return status;
}
