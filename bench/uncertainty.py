#!/usr/bin/env python3
"""Validation of the uncertainty of F (Sect. 3.8): the analytical covariance
against the statistical one and against the empirical spread of the
estimator, and the coverage of the 95 % epipole ellipses and epipolar
bands, on synthetic scenes (general and forward motion) across n and sigma.

    python3 bench/uncertainty.py build/libfm/libfmatrix.so [DRAWS] [RUNS]

Per scene, n and sigma, the noise-free matches of one scene get DRAWS
independent Gaussian noise draws (default 2000), each estimated by method
nonlinear (Sampson) with uncertainty analytic:
  - cov_emp:  the trace of the empirical covariance of those estimates
              (unit norm, sign of the true F);
  - an/emp:   the mean analytic trace over the draws, divided by cov_emp;
  - med/emp:  the same with the median analytic trace (robust to the few
              draws whose geometry makes the first order blow up);
  - an/stat:  on the first draw, the analytic trace over that of the
              statistical method with RUNS runs (default 2000), and the
              same ratio for the major and minor semi-axes of each
              epipole's 95 % ellipse (e1 and e2; - when not finite);
  - cov e1, cov e2: the fraction of draws whose true epipole lies inside
              the estimated 95 % ellipse (over the draws where it is
              finite; the share of those in brackets);
  - hom e1, hom e2: the same with the homogeneous covariance of the unit
              epipole (every draw; valid at infinity too);
  - band:     the fraction of draws whose true epipolar line of the image-1
              point at the image centre lies inside the 95 % band.
Pure Python besides libfm (no numpy); a markdown table on stdout.
"""
import ctypes as C
import math
import random
import sys

_vp, _dp = C.c_void_p, C.POINTER(C.c_double)
K2_95 = -2 * math.log(0.05)  # chi-square, 2 degrees of freedom


def arr(n, values=None):
    a = (C.c_double * n)()
    if values is not None:
        for i, v in enumerate(values):
            a[i] = v
    return a


class Lib:
    def __init__(self, path):
        lib = C.CDLL(path)
        for name in ("fm_synth_new", "fm_estimator_new"):
            getattr(lib, name).restype = _vp
        lib.fm_synth_set_string.argtypes = [_vp, C.c_char_p, C.c_char_p]
        lib.fm_synth_generate.argtypes = [_vp, _dp, _dp, _vp, _vp, _dp]
        lib.fm_synth_free.argtypes = [_vp]
        lib.fm_estimator_set_string.argtypes = [_vp, C.c_char_p, C.c_char_p]
        lib.fm_estimator_free.argtypes = [_vp]
        lib.fm_estimator_message.argtypes = [_vp]
        lib.fm_estimator_message.restype = C.c_char_p
        lib.fm_estimate.argtypes = [_vp, C.c_size_t, _dp, _dp, C.POINTER(_vp)]
        lib.fm_result_free.argtypes = [_vp]
        lib.fm_result_get_F.argtypes = [_vp, _dp]
        lib.fm_result_get_epipoles.argtypes = [_vp, _dp, _dp]
        lib.fm_result_get_F_covariance.argtypes = [_vp, _dp, _dp]
        lib.fm_result_get_epipole_covariance.argtypes = [_vp, C.c_int, _dp]
        lib.fm_result_epipole_ellipse.argtypes = [_vp, C.c_int, C.c_double,
                                                  _dp, _dp, _dp]
        lib.fm_result_epipolar_band.argtypes = [_vp, C.c_int, _dp, C.c_double,
                                                _dp, _dp]
        lib.fm_result_get_epipole_covariance_homogeneous.argtypes = [_vp, C.c_int, _dp]
        self.lib = lib

    def clean_scene(self, n, forward):
        s = self.lib.fm_synth_new()
        opts = {"n": n, "sigma": 0, "seed": 1}
        if forward:
            opts.update({"baseline-x": 0.15, "baseline-y": -0.1,
                         "baseline-z": 1.0, "pan": 2})
        for k, v in opts.items():
            assert self.lib.fm_synth_set_string(s, k.encode(), str(v).encode()) == 0
        x1, x2, F = arr(2 * n), arr(2 * n), arr(9)
        assert self.lib.fm_synth_generate(s, x1, x2, None, None, F) == 0
        self.lib.fm_synth_free(s)
        return list(x1), list(x2), list(F)

    def estimator(self, kind, runs=1000):
        e = self.lib.fm_estimator_new()
        for k, v in (("method", "nonlinear"), ("uncertainty", kind),
                     ("uncertainty-runs", runs)):
            assert self.lib.fm_estimator_set_string(e, k.encode(), str(v).encode()) == 0
        return e

    def estimate(self, e, x1, x2):
        n = len(x1) // 2
        r = _vp()
        status = self.lib.fm_estimate(e, n, arr(2 * n, x1), arr(2 * n, x2),
                                      C.byref(r))
        return r if status == 0 else None


def trace(c, m):
    return sum(c[m * i + i] for i in range(m))


def epipole_pixel(F, image):
    """The pixel epipole of a row-major F (None at infinity)."""
    # e1: F e1 = 0, the cross product of two rows; e2: of two columns.
    if image == 1:
        a, b = F[0:3], F[3:6]
    else:
        a, b = F[0::3], F[1::3]
    e = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
         a[0] * b[1] - a[1] * b[0]]
    return None if e[2] == 0 else (e[0] / e[2], e[1] / e[2])


def in_ellipse(lib, r, image, truth):
    c, e1, e2 = arr(4), arr(3), arr(3)
    if truth is None or lib.fm_result_get_epipole_covariance(r, image, c) != 0:
        return None
    lib.fm_result_get_epipoles(r, e1, e2)
    e = e1 if image == 1 else e2
    d0, d1 = truth[0] - e[0] / e[2], truth[1] - e[1] / e[2]
    det = c[0] * c[3] - c[1] * c[2]
    return (c[3] * d0 * d0 - 2 * c[1] * d0 * d1 + c[0] * d1 * d1) / det <= K2_95


def unit(v):
    s = math.sqrt(sum(x * x for x in v))
    return [x / s for x in v]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0]]


def in_tangent_region(l, t, L):
    """Whether the unit 3-vector t (either sign) lies in the 95 % region of
    the unit vector l of covariance L (rank 2, tangent at l)."""
    l, t = unit(l), unit(t)
    if sum(p * q for p, q in zip(l, t)) < 0:
        t = [-v for v in t]
    d = [p - q for p, q in zip(t, l)]
    u = unit(cross(l, [1, 0, 0]))
    v = unit(cross(l, u))
    q = lambda a, b: sum(a[i] * L[3 * i + j] * b[j] for i in range(3) for j in range(3))
    a_, b_, c_ = q(u, u), q(u, v), q(v, v)
    du, dv = sum(p * w for p, w in zip(d, u)), sum(p * w for p, w in zip(d, v))
    return (c_ * du * du - 2 * b_ * du * dv + a_ * dv * dv) / (a_ * c_ - b_ * b_) <= K2_95


def line_in_band(lib, r, F_true, x):
    """The true epipolar line of x within the 95 % region of the estimated
    line (the band is the union of those lines)."""
    Cb, L, F = arr(9), arr(9), arr(9)
    if lib.fm_result_epipolar_band(r, 1, arr(2, x), 0.95, Cb, L) != 0:
        return False
    lib.fm_result_get_F(r, F)
    xh = [x[0], x[1], 1]
    l = [sum(F[3 * a + j] * xh[j] for j in range(3)) for a in range(3)]
    t = [sum(F_true[3 * a + j] * xh[j] for j in range(3)) for a in range(3)]
    return in_tangent_region(l, t, L)


def epipole_homogeneous(F, image):
    if image == 1:
        a, b = F[0:3], F[3:6]
    else:
        a, b = F[0::3], F[1::3]
    return cross(a, b)


def in_homogeneous_region(lib, r, image, F_true):
    """The true unit epipole within the 95 % region of the homogeneous
    covariance (valid at infinity too)."""
    e1, e2, L = arr(3), arr(3), arr(9)
    lib.fm_result_get_epipoles(r, e1, e2)
    lib.fm_result_get_epipole_covariance_homogeneous(r, image, L)
    return in_tangent_region(list(e1 if image == 1 else e2),
                             epipole_homogeneous(F_true, image), L)


def axes(lib, r, image):
    c, ax, ang = arr(2), arr(2), arr(1)
    if lib.fm_result_epipole_ellipse(r, image, 0.95, c, ax, ang) != 0:
        return None
    return ax[0], ax[1]


def noisy(rng, x, sigma):
    return [v + rng.gauss(0, sigma) for v in x]


def aligned(F, ref):
    s = -1 if sum(a * b for a, b in zip(F, ref)) < 0 else 1
    return [s * v for v in F]


def config(lib, forward, n, sigma, draws, runs):
    x1, x2, F_true = lib.clean_scene(n, forward)
    F_true = unit(F_true)
    t1, t2 = epipole_pixel(F_true, 1), epipole_pixel(F_true, 2)
    ana, stat = lib.estimator("analytic"), lib.estimator("statistical", runs)
    rng = random.Random(1000 * n + int(10 * sigma) + (7 if forward else 0))
    sums, sq, count = [0.0] * 9, [[0.0] * 9 for _ in range(9)], 0
    an_traces, cov1, cov2, band, hom = [], [0, 0], [0, 0], 0, [0, 0]
    ratios = None
    cov = arr(81)
    centre = [320.0, 240.0]
    for k in range(draws):
        y1, y2 = noisy(rng, x1, sigma), noisy(rng, x2, sigma)
        r = lib.estimate(ana, y1, y2)
        if not r:
            continue
        F = arr(9)
        lib.lib.fm_result_get_F(r, F)
        Fa = aligned(list(F), F_true)
        count += 1
        for i in range(9):
            sums[i] += Fa[i]
            for j in range(9):
                sq[i][j] += Fa[i] * Fa[j]
        lib.lib.fm_result_get_F_covariance(r, cov, None)
        an_traces.append(trace(cov, 9))
        for image, truth, tally in ((1, t1, cov1), (2, t2, cov2)):
            inside = in_ellipse(lib.lib, r, image, truth)
            if inside is not None:
                tally[0] += inside
                tally[1] += 1
        band += line_in_band(lib.lib, r, F_true, centre)
        for image in (1, 2):
            hom[image - 1] += in_homogeneous_region(lib.lib, r, image, F_true)
        if k == 0:
            rs = lib.estimate(stat, y1, y2)
            if rs:
                cs = arr(81)
                lib.lib.fm_result_get_F_covariance(rs, cs, None)
                ratios = [an_traces[0] / trace(cs, 9)]
                for image in (1, 2):
                    a, s = axes(lib.lib, r, image), axes(lib.lib, rs, image)
                    ratios.append(None if not a or not s else
                                  (a[0] / s[0], a[1] / s[1]))
                lib.lib.fm_result_free(rs)
        lib.lib.fm_result_free(r)
    mean = [s / count for s in sums]
    emp = sum(sq[i][i] / count - mean[i] * mean[i] for i in range(9)) * count / (count - 1)
    lib.lib.fm_estimator_free(ana)
    lib.lib.fm_estimator_free(stat)
    med = sorted(an_traces)[len(an_traces) // 2]
    return dict(count=count, emp=emp, an_emp=sum(an_traces) / len(an_traces) / emp,
                med_emp=med / emp,
                ratios=ratios, cov1=cov1, cov2=cov2, band=band / count,
                hom=[h / count for h in hom])


def fmt_axes(a):
    return "-" if a is None else "%.2f/%.2f" % a


def fmt_cov(c, draws):
    if c[1] == 0:
        return "- (0 %)"
    return "%.1f %% (%.0f %%)" % (100.0 * c[0] / c[1], 100.0 * c[1] / draws)


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    lib = Lib(sys.argv[1])
    draws = int(sys.argv[2]) if len(sys.argv) > 2 else 2000
    runs = int(sys.argv[3]) if len(sys.argv) > 3 else 2000
    print("draws %d, statistical runs %d; method nonlinear (sampson), "
          "uncertainty analytic\n" % (draws, runs))
    print("| scene | n | sigma | cov_emp | an/emp | med/emp | an/stat | e1 axes an/stat "
          "| e2 axes an/stat | cov e1 | cov e2 | hom e1 | hom e2 | band |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for forward in (False, True):
        for n in (20, 50, 200):
            for sigma in (0.5, 1, 2):
                c = config(lib, forward, n, sigma, draws, runs)
                rt = c["ratios"] or [float("nan"), None, None]
                print("| %s | %d | %g | %.3g | %.3f | %.3f | %.3f | %s | %s | %s | %s | %.1f %% | %.1f %% | %.1f %% |" % (
                    "forward" if forward else "general", n, sigma, c["emp"],
                    c["an_emp"], c["med_emp"], rt[0], fmt_axes(rt[1]), fmt_axes(rt[2]),
                    fmt_cov(c["cov1"], c["count"]), fmt_cov(c["cov2"], c["count"]),
                    100 * c["hom"][0], 100 * c["hom"][1], 100 * c["band"]))
                sys.stdout.flush()


if __name__ == "__main__":
    main()
