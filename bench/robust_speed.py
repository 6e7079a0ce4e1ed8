#!/usr/bin/env python3
"""Speed and accuracy of robust F estimation, single thread, libfm
configurations (threads = 1 and 2 when the method has the option) and the
PyPI peers in one run.

Scenes from libfm's generator: 30 % outliers, sigma = 1 px, n = 1000 and
10 000, one scene per trial (scene seed = method seed = trial). Per method
and n: the median over scenes of the wall time per call (the fastest of
--repeat calls on the scene, as other load on the machine only adds time), the median over trials of the RMS
Sampson distance of the true inliers' noise-free points under the estimate
(px; the true F scores 0), and the trials with that RMS below 2 px.

Time per subsample, for the LMedS methods: OpenCV's FM_LMEDS draws
round(log(1 - P) / log(1 - 0.55^7)) subsamples whatever the data (300 at
P = 0.99; peers.lmeds_subsamples), so its time per call over that count is
the first figure; the second is the slope between P = 0.99 and P = 0.9
(150 subsamples): (t(0.99) - t(0.9)) / (300 - 150), which leaves out what
does not depend on the count (set-up and final refinement). libfm: time
per call over the subsamples the result reports, or over eq. (30) from the
estimator's options for "lmeds" when the library does not report them.

Peers run single-threaded: OMP/OpenBLAS/MKL pools at 1 (peers.py),
cv2.setNumThreads(1), COLMAP num_threads = 1; PoseLib, pymagsac and
SupeRANSAC run one thread in these calls. The cpu/wall column (process CPU
time over wall time) checks it: about 1 for one thread.

usage: robust_speed.py LIB [--libfm CONFIG ...] [--peers LIST]
       [--sizes 1000,10000] [--outliers 0.3] [--sigma 1] [--threshold 3]
       [--trials 20] [--repeat 3] [--confidence P] [--max-iterations N] [--out FILE.md]
       [--quick]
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
from robust_synthetic import SUCCESS_PX, WIDTH, HEIGHT, rms_inlier_error  # noqa: E402


def timed_call(est, s, threshold, seed):
    """(F or None, wall s, cpu s) of one call."""
    c0, t0 = time.process_time(), time.perf_counter()
    try:
        F = est(s["x1"], s["x2"], threshold, seed)
    except (RuntimeError, ValueError):
        F = None
    return F, time.perf_counter() - t0, time.process_time() - c0


def measure(est, scenes, threshold, repeat):
    """(median over scenes of the fastest of `repeat` calls (s), median RMS
    px, successes, cpu/wall of those calls)."""
    walls, cpus, errors = [], [], []
    for t, s in enumerate(scenes):
        calls = [timed_call(est, s, threshold, t) for _ in range(repeat)]
        F, wall, cpu = min(calls, key=lambda c: c[1])
        walls.append(wall)
        cpus.append(cpu)
        errors.append(rms_inlier_error(F, s, "noise-free"))
    return (statistics.median(walls), statistics.median(errors),
            sum(e < SUCCESS_PX for e in errors), sum(cpus) / sum(walls))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("lib")
    ap.add_argument("--libfm", action="append", default=[], metavar="CONFIG")
    ap.add_argument("--peers", default=",".join(P.PEER_NAMES))
    ap.add_argument("--sizes", default="1000,10000")
    ap.add_argument("--outliers", type=float, default=0.3)
    ap.add_argument("--sigma", type=float, default=1.0)
    ap.add_argument("--threshold", type=float, default=3.0,
                    help="of the peers; libfm configurations keep their own")
    ap.add_argument("--trials", type=int, default=20)
    ap.add_argument("--repeat", type=int, default=3,
                    help="calls per scene, the fastest counts (other load on the machine)")
    ap.add_argument("--confidence", type=float, default=0.99)
    ap.add_argument("--max-iterations", type=int, default=100000)
    ap.add_argument("--out")
    ap.add_argument("--quick", action="store_true", help="5 trials")
    a = ap.parse_args()
    if a.quick:
        a.trials = 5
    sizes = [int(n) for n in a.sizes.split(",") if n]

    fm = Libfm(a.lib)
    methods = {}  # label: (est, threshold, subsample count function or None)
    for config in a.libfm:
        for threads in (1, 2):
            lm = P.LibfmMethod(fm, config, threads=threads)
            if not lm.accepts_threads and threads == 2:
                break
            label = lm.label() + (f" threads={threads}" if lm.accepts_threads else "")
            methods[label] = (lm, None, lm.subsample_count)
    image_size = lambda x1, x2: (WIDTH, HEIGHT, WIDTH, HEIGHT)  # noqa: E731
    for name, est in P.make_peers([p for p in a.peers.split(",") if p], a.confidence,
                                  a.max_iterations, image_size).items():
        count = None
        if name == "cv-lmeds":
            m = P.lmeds_subsamples(a.confidence)
            count = lambda m=m: (m, "OpenCV's formula")  # noqa: E731
        methods[name] = (est, a.threshold, count)
    slope_peer = None
    if "cv-lmeds" in methods:
        slope_peer = P.make_peers(["cv-lmeds"], 0.9, a.max_iterations, image_size)["cv-lmeds"]

    rows = {label: [] for label in methods}
    for n in sizes:
        scenes = [fm.scene_truth(n=n, sigma=a.sigma, outliers=a.outliers, seed=t,
                                 width=WIDTH, height=HEIGHT) for t in range(a.trials)]
        for label, (est, threshold, count) in methods.items():
            print(f"{label} n={n}", file=sys.stderr)
            wall, rms, ok, ratio = measure(est, scenes, threshold, a.repeat)
            per = "—"
            if count is not None:
                m, source = count()
                if m:
                    per = f"{1e6 * wall / m:.1f} ({m}, {source})"
            if label == "cv-lmeds" and slope_peer is not None:
                wall90 = measure(slope_peer, scenes, threshold, a.repeat)[0]
                m99, m90 = P.lmeds_subsamples(a.confidence), P.lmeds_subsamples(0.9)
                per += f"; slope {1e6 * (wall - wall90) / (m99 - m90):.1f}"
            rows[label].append((wall, per, rms, ok, ratio))

    head = ["method"]
    for n in sizes:
        head += [f"n={n} ms/call", "µs/subsample", "RMS px", f"ok/{a.trials}", "cpu/wall"]
    out = [f"Synthetic (libfm {fm.version()} generator), {100 * a.outliers:g} % outliers, "
           f"sigma = {a.sigma:g} px, {a.trials} trials, one thread unless stated; peers at "
           f"{a.threshold:g} px, confidence {a.confidence}, max iterations {a.max_iterations}; "
           "libfm at its own threshold. RMS: median over trials of the RMS Sampson distance "
           f"of the true inliers' noise-free points; ok: trials with it < {SUCCESS_PX:g} px.\n",
           "| " + " | ".join(head) + " |", "|---" * len(head) + "|"]
    for label, cells in rows.items():
        line = [label]
        for wall, per, rms, ok, ratio in cells:
            line += [f"{1e3 * wall:.3f}", per, f"{rms:.3f}" if np.isfinite(rms) else "inf",
                     str(ok), f"{ratio:.2f}"]
        out.append("| " + " | ".join(line) + " |")
    P.write_markdown(out, a.out)


if __name__ == "__main__":
    main()
