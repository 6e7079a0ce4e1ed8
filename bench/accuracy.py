#!/usr/bin/env python3
"""Accuracy of libfm's estimators against the KCR lower bound, with
OpenCV's FM_8POINT in the same table (benchmark only).

    venv/bin/python bench/accuracy.py build/libfm/libfmatrix.so [DRAWS]

For each scene, n and sigma: one fixed scene (noise-free matches from
libfm's generator), DRAWS independent Gaussian noise draws of sigma pixels
on every coordinate (numpy, fixed seeds). Errors are measured in canonical
coordinates x_c = (x - c) / f0 (c the image centre, f0 = 600 px), the same
for every estimator: F_c = T^-T F T^-1 as a unit 9-vector, sign-aligned
with the truth and projected on the tangent space of the rank-2 manifold at
the true F. The KCR bound (Kanatani) for that error is
    V = sigma_c^2 (sum_a P xi_a xi_a^T P / theta^T V0[xi_a] theta)^-_7
with xi_a the design rows of the true matches, V0 their normalised
covariance and P the tangent projection; the table gives
RMS error / sqrt(trace V) and the standard error of that ratio.
"""
import sys

import cv2
import numpy as np

from libfm_ctypes import Libfm

fm = Libfm(sys.argv[1] if len(sys.argv) > 1 else "build/libfm/libfmatrix.so")
DRAWS = int(sys.argv[2]) if len(sys.argv) > 2 else 2000
F0 = 600.0

SCENES = {
    # sideways baseline, wide field of view (focal 400 px on 640 x 480)
    "general": dict(focal=400, baseline_x=1, baseline_y=0.1, baseline_z=0.2,
                    pan=-8, tilt=2, roll=3),
    # forward motion: the epipole inside the image
    "forward": dict(focal=800, baseline_x=0.15, baseline_y=-0.1, baseline_z=1,
                    pan=2, tilt=2, roll=3),
}


def design(x1, x2):
    a, b = x1[:, 0], x1[:, 1]
    c, d = x2[:, 0], x2[:, 1]
    one = np.ones_like(a)
    return np.stack([c * a, c * b, c, d * a, d * b, d, a, b, one], axis=1)


def cofactor(f):
    F = f.reshape(3, 3)
    return np.array([np.cross(F[1], F[2]), np.cross(F[2], F[0]),
                     np.cross(F[0], F[1])]).reshape(9)


def tangent_projection(theta):
    dagger = cofactor(theta)
    dagger -= dagger @ theta * theta
    dagger /= np.linalg.norm(dagger)
    return np.eye(9) - np.outer(theta, theta) - np.outer(dagger, dagger)


def kcr_rms(theta, x1, x2, sigma_c):
    """sqrt(trace V_KCR) in canonical coordinates."""
    P = tangent_projection(theta)
    xi = design(x1, x2)
    M = np.zeros((9, 9))
    for (a, b), (c, d), row in zip(x1, x2, xi):
        J = np.array([[c, 0, 0, d, 0, 0, 1, 0, 0],
                      [0, c, 0, 0, d, 0, 0, 1, 0],
                      [a, b, 1, 0, 0, 0, 0, 0, 0],
                      [0, 0, 0, a, b, 1, 0, 0, 0]], dtype=float)
        w = np.sum((J @ theta) ** 2)
        v = P @ row
        M += np.outer(v, v) / w
    u, s, vt = np.linalg.svd(M)
    return sigma_c * np.sqrt(np.sum(1 / s[:7]))


def canonical(F, T):
    Ti = np.linalg.inv(T)
    G = (Ti.T @ F @ Ti).reshape(9)
    return G / np.linalg.norm(G)


def opencv_8point(x1, x2):
    F, _ = cv2.findFundamentalMat(x1, x2, cv2.FM_8POINT)
    return None if F is None else F[:3]


ESTIMATORS = [
    ("8point", fm.estimator(method="8point")),
    ("iter-linear", fm.estimator(method="nonlinear", criterion="iterative-linear")),
    ("epipolar", fm.estimator(method="nonlinear", criterion="epipolar")),
    ("sampson", fm.estimator(method="nonlinear", criterion="sampson")),
    ("reprojection", fm.estimator(method="nonlinear", criterion="reprojection")),
    ("OpenCV-8pt", opencv_8point),
]


def run(name, n, sigma, seed):
    opts = dict(SCENES[name], n=n, seed=seed, width=640, height=480)
    x1t, x2t, Ft = fm.scene(**opts)
    T = np.array([[1 / F0, 0, -320 / F0], [0, 1 / F0, -240 / F0], [0, 0, 1]])
    theta = canonical(Ft, T)
    c1 = (x1t - [320, 240]) / F0
    c2 = (x2t - [320, 240]) / F0
    bound = kcr_rms(theta, c1, c2, sigma / F0)
    P = tangent_projection(theta)
    rng = np.random.default_rng(seed * 7919 + n * 31 + int(sigma * 100))
    sq = {k: [] for k, _ in ESTIMATORS}
    fails = {k: 0 for k, _ in ESTIMATORS}
    for _ in range(DRAWS):
        x1 = x1t + sigma * rng.standard_normal(x1t.shape)
        x2 = x2t + sigma * rng.standard_normal(x2t.shape)
        for key, est in ESTIMATORS:
            F = est(x1, x2)
            if F is None:
                fails[key] += 1
                continue
            t = canonical(F, T)
            if t @ theta < 0:
                t = -t
            e = P @ (t - theta)
            sq[key].append(e @ e)
    row = []
    for key, _ in ESTIMATORS:
        e2 = np.array(sq[key])
        ms = e2.mean()
        ratio = np.sqrt(ms) / bound
        se = 0.5 * e2.std() / np.sqrt(len(e2)) / np.sqrt(ms) / bound
        row.append((key, ratio, se, fails[key]))
    return bound, row


def main():
    print(f"libfm {fm.version()}, OpenCV {cv2.__version__}, {DRAWS} noise draws "
          "per cell; RMS error / KCR bound (standard error)")
    header = "".join(f"{k:>19}" for k, _ in ESTIMATORS)
    for name in SCENES:
        print(f"\nscene {name}")
        print(f"{'n':>4}{'sigma':>6}{'bound':>10}" + header)
        for n in (15, 50, 200):
            for sigma in (0.25, 0.5, 1.0, 2.0):
                bound, row = run(name, n, sigma, seed=1)
                cells = "".join(
                    f"{r:>11.3f} ({se:.3f})" + (f"!{f}" if f else "")
                    for _, r, se, f in row)
                print(f"{n:>4}{sigma:>6}{bound:>10.2e}{cells}", flush=True)


if __name__ == "__main__":
    main()
