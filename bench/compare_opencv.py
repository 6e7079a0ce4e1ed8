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
import statistics
import sys
import time

import cv2
import numpy as np

from libfm_ctypes import Libfm

fm = Libfm(sys.argv[1] if len(sys.argv) > 1 else "build/libfm/libfmatrix.so")


def scene(n, sigma, seed, forward=False):
    opts = {"n": n, "sigma": sigma, "seed": seed}
    if forward:
        opts.update({"baseline_x": 0.15, "baseline_y": -0.1, "baseline_z": 1,
                     "pan": 2})
    return fm.scene(**opts)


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
    print(f"libfm {fm.version()}, OpenCV {cv2.__version__}")
    print("\ntime per call, microseconds (median of 7 batches)")
    print(f"{'case':<14}{'libfm':>12}{'OpenCV':>12}")
    cases = [("7point", 7, cv2.FM_7POINT), ("8point", 8, cv2.FM_8POINT),
             ("8point", 100, cv2.FM_8POINT), ("8point", 10000, cv2.FM_8POINT)]
    for method, n, flag in cases:
        x1, x2, _ = scene(n, 0.5, 1)
        t_fm = time_call(fm.estimator(method=method), x1, x2)
        t_cv = time_call(opencv(flag), x1, x2)
        print(f"{method + ' n=' + str(n):<14}{t_fm:>12.1f}{t_cv:>12.1f}")

    trials = 300
    print(f"\naccuracy: RMS symmetric distance of the noise-free matches under "
          f"the estimate, px, mean of {trials} draws (standard error in ())")
    estimators = [("libfm 8point", fm.estimator(method="8point")),
                  ("libfm 8point-fixed", fm.estimator(method="8point-fixed")),
                  ("libfm rank2", fm.estimator(method="rank2")),
                  ("libfm 8point none", fm.estimator(method="8point", normalization="none")),
                  ("OpenCV FM_8POINT", opencv(cv2.FM_8POINT))]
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
