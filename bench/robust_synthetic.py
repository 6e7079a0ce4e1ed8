#!/usr/bin/env python3
"""Breakdown on synthetic scenes: success rate per method and outlier
fraction, libfm configurations and the PyPI peers in one run.

Scenes from libfm's generator (fm_synth: n matches, Gaussian noise sigma on
both images, a fraction `outliers` of the matches with their image-2 point
replaced by a uniform random pixel), trial t with scene seed t and method
seed t. A trial succeeds when the RMS Sampson distance of the true inliers
under the estimate is below 2 px; the distance is taken on the noise-free
projections of the inliers' scene points (so it measures the error of F,
not the noise: the true F scores 0; --points noisy takes the noisy points
instead, where the true F scores about sigma). No F is a failure.

usage: robust_synthetic.py LIB [--libfm CONFIG ...] [--peers LIST]
       [--n 200] [--sigma 1] [--threshold 3] [--trials 50]
       [--fractions 0,0.1,...,0.8] [--points noise-free|noisy]
       [--confidence P] [--max-iterations N] [--out FILE.md] [--quick]
"""
import argparse
import os
import statistics
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import peers as P  # noqa: E402  (before numpy: single-thread pools)
import numpy as np  # noqa: E402
from libfm_ctypes import Libfm  # noqa: E402

SUCCESS_PX = 2.0
WIDTH, HEIGHT = 640, 480  # fm_synth's default image size


def rms_inlier_error(F, scene, points):
    F = P.usable(F)
    if F is None:
        return float("inf")
    a, b = ("clean1", "clean2") if points == "noise-free" else ("x1", "x2")
    m = scene["inlier"]
    d = P.sampson_distance(F, scene[a][m], scene[b][m])
    return float(np.sqrt(np.mean(d ** 2)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("lib")
    ap.add_argument("--libfm", action="append", default=[], metavar="CONFIG")
    ap.add_argument("--peers", default=",".join(P.PEER_NAMES))
    ap.add_argument("--n", type=int, default=200)
    ap.add_argument("--sigma", type=float, default=1.0)
    ap.add_argument("--threshold", type=float, default=3.0)
    ap.add_argument("--trials", type=int, default=50)
    ap.add_argument("--fractions", default="0,0.1,0.2,0.3,0.4,0.5,0.6,0.7,0.8")
    ap.add_argument("--points", choices=("noise-free", "noisy"), default="noise-free")
    ap.add_argument("--confidence", type=float, default=0.99)
    ap.add_argument("--max-iterations", type=int, default=100000)
    ap.add_argument("--out")
    ap.add_argument("--quick", action="store_true", help="10 trials")
    a = ap.parse_args()
    if a.quick:
        a.trials = 10
    fractions = [float(f) for f in a.fractions.split(",") if f]

    fm = Libfm(a.lib)
    methods = {}
    for config in a.libfm:
        lm = P.LibfmMethod(fm, config)
        methods[lm.label()] = lm
    methods.update(P.make_peers([p for p in a.peers.split(",") if p], a.confidence,
                                a.max_iterations, lambda x1, x2: (WIDTH, HEIGHT, WIDTH, HEIGHT)))

    success = {label: {} for label in methods}
    times = {label: [] for label in methods}
    for f in fractions:
        scenes = [fm.scene_truth(n=a.n, sigma=a.sigma, outliers=f, seed=t,
                                 width=WIDTH, height=HEIGHT) for t in range(a.trials)]
        for label, est in methods.items():
            print(f"{label} @ {f:g}", file=sys.stderr)
            ok = 0
            for t, s in enumerate(scenes):
                t0 = time.perf_counter()
                try:
                    F = est(s["x1"], s["x2"], a.threshold, t)
                except (RuntimeError, ValueError):
                    F = None
                times[label].append(time.perf_counter() - t0)
                ok += rms_inlier_error(F, s, a.points) < SUCCESS_PX
            success[label][f] = ok / a.trials

    out = [f"Synthetic (libfm {fm.version()} generator): n = {a.n}, sigma = {a.sigma:g} px, "
           f"threshold {a.threshold:g} px (libfm: when the method has one), {a.trials} trials; "
           f"success = RMS Sampson distance of the true inliers ({a.points} points) "
           f"< {SUCCESS_PX:g} px; peers at confidence {a.confidence}, "
           f"max iterations {a.max_iterations}.\n",
           "| method | " + " | ".join(f"{100 * f:g} %" for f in fractions) + " | median ms/call |",
           "|---" * (len(fractions) + 2) + "|"]
    for label in methods:
        cells = [f"{100 * success[label][f]:.0f}" for f in fractions]
        out.append(f"| {label} | " + " | ".join(cells) +
                   f" | {1e3 * statistics.median(times[label]):.3f} |")
    P.write_markdown(out, a.out)


if __name__ == "__main__":
    main()
