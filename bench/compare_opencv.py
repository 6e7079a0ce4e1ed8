#!/usr/bin/env python3
"""libfm's linear estimators side by side with OpenCV's, in one run.

Benchmark only (never a dependency of libfm or its tests). Set up once:
    python3 -m venv venv && venv/bin/pip install opencv-python-headless numpy
Run:
    venv/bin/python bench/compare_opencv.py build/libfm/libfmatrix.so

Both libraries are called in-process from Python (libfm through ctypes), on
the same synthetic scenes made by libfm's generator:
- time per call (median of 7 batches) of the 7-point at n = 7 and the
  8-point at n = 8, 100, 10 000;
- accuracy: the RMS symmetric epipolar distance of the noise-free matches
  under each estimate (pixels; 0 is perfect), averaged over many noise draws.
"""
import ctypes as C
import statistics
import sys
import time

import cv2
import numpy as np

lib = C.CDLL(sys.argv[1] if len(sys.argv) > 1 else "build/libfm/libfmatrix.so")
vp, dp = C.c_void_p, C.POINTER(C.c_double)
lib.fm_synth_new.restype = vp
lib.fm_estimator_new.restype = vp
lib.fm_synth_set_string.argtypes = [vp, C.c_char_p, C.c_char_p]
lib.fm_estimator_set_string.argtypes = [vp, C.c_char_p, C.c_char_p]
lib.fm_synth_generate.argtypes = [vp, dp, dp, C.c_void_p, C.c_void_p, dp]
lib.fm_estimate.argtypes = [vp, C.c_size_t, dp, dp, C.POINTER(vp)]
lib.fm_result_get_F.argtypes = [vp, dp]
lib.fm_result_free.argtypes = [vp]
lib.fm_version_string.restype = C.c_char_p


def ptr(a):
    return a.ctypes.data_as(dp)


def scene(n, sigma, seed, forward=False):
    """(x1, x2, F) from libfm's generator: n x 2 arrays and the true F."""
    s = lib.fm_synth_new()
    opts = {"n": n, "sigma": sigma, "seed": seed}
    if forward:
        opts.update({"baseline-x": 0.15, "baseline-y": -0.1, "baseline-z": 1,
                     "pan": 2})
    for k, v in opts.items():
        assert lib.fm_synth_set_string(s, k.encode(), str(v).encode()) == 0
    x1, x2, F = np.zeros((n, 2)), np.zeros((n, 2)), np.zeros(9)
    assert lib.fm_synth_generate(s, ptr(x1), ptr(x2), None, None, ptr(F)) == 0
    return x1, x2, F.reshape(3, 3)


class Libfm:
    def __init__(self, method):
        self.e = lib.fm_estimator_new()
        assert lib.fm_estimator_set_string(self.e, b"method", method.encode()) == 0

    def __call__(self, x1, x2):
        r = vp()
        status = lib.fm_estimate(self.e, len(x1), ptr(x1), ptr(x2), C.byref(r))
        if status != 0:
            return None
        F = np.zeros(9)
        lib.fm_result_get_F(r, ptr(F))
        lib.fm_result_free(r)
        return F.reshape(3, 3)


def opencv(flag):
    def run(x1, x2):
        F, _ = cv2.findFundamentalMat(x1, x2, flag)
        return None if F is None else F[:3]
    return run


def sym_rms(F, x1, x2):
    h1 = np.c_[x1, np.ones(len(x1))]
    h2 = np.c_[x2, np.ones(len(x2))]
    g, h = h1 @ F.T, h2 @ F          # F x1 (image 2), F^T x2 (image 1)
    r = np.sum(h2 * g, axis=1)
    d2 = r**2 / (g[:, 0]**2 + g[:, 1]**2) + r**2 / (h[:, 0]**2 + h[:, 1]**2)
    return np.sqrt(np.mean(d2 / 2))


def time_call(f, x1, x2):
    f(x1, x2)
    batches = []
    for _ in range(7):
        reps, start = 0, time.perf_counter()
        while time.perf_counter() - start < 0.05:
            f(x1, x2)
            reps += 1
        batches.append((time.perf_counter() - start) / reps)
    return 1e6 * statistics.median(batches)


def main():
    print(f"libfm {lib.fm_version_string().decode()}, OpenCV {cv2.__version__}")
    print("\ntime per call, microseconds (median of 7 batches)")
    print(f"{'case':<14}{'libfm':>12}{'OpenCV':>12}")
    cases = [("7point", 7, cv2.FM_7POINT), ("8point", 8, cv2.FM_8POINT),
             ("8point", 100, cv2.FM_8POINT), ("8point", 10000, cv2.FM_8POINT)]
    for method, n, flag in cases:
        x1, x2, _ = scene(n, 0.5, 1)
        t_fm = time_call(Libfm(method), x1, x2)
        t_cv = time_call(opencv(flag), x1, x2)
        print(f"{method + ' n=' + str(n):<14}{t_fm:>12.1f}{t_cv:>12.1f}")

    trials = 300
    print(f"\naccuracy: RMS symmetric distance of the noise-free matches under "
          f"the estimate, px, mean of {trials} draws (standard error in ())")
    estimators = [("libfm 8point", Libfm("8point")),
                  ("libfm 8point-fixed", Libfm("8point-fixed")),
                  ("libfm rank2", Libfm("rank2")),
                  ("libfm 8point none", None),
                  ("OpenCV FM_8POINT", opencv(cv2.FM_8POINT))]
    raw = Libfm("8point")
    lib.fm_estimator_set_string(raw.e, b"normalization", b"none")
    estimators[3] = ("libfm 8point none", raw)
    for forward in (False, True):
        for n in (15, 50, 200):
            for sigma in (0.5, 1.0, 2.0):
                errs = {name: [] for name, _ in estimators}
                for t in range(trials):
                    x1, x2, _ = scene(n, sigma, 5000 + t, forward)
                    c1, c2, _ = scene(n, 0.0, 5000 + t, forward)
                    for name, f in estimators:
                        F = f(x1, x2)
                        errs[name].append(np.inf if F is None else sym_rms(F, c1, c2))
                label = f"{'forward' if forward else 'general'} n={n} sigma={sigma}"
                cells = []
                for name, _ in estimators:
                    e = np.array(errs[name])
                    cells.append(f"{name}: {e.mean():.3f} ({e.std() / np.sqrt(trials):.3f})")
                print(f"{label:<28}" + "  ".join(cells))


if __name__ == "__main__":
    main()
