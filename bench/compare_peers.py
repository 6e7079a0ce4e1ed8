#!/usr/bin/env python3
"""Robust F estimation on real matches: libfm configurations next to the
peers from PyPI, on the 16 pairs of kusvod2, in one run.

Protocol: each method estimates F from a pair's .matches; the error of an
estimate is the mean over the pair's .gt points of the symmetric epipolar
distance sqrt((d1^2 + d2^2) / 2) (x2^T F x1 = 0). Every pair is run with
10 seeds; seed s feeds the matches in a permutation derived from (s, pair)
-- the same for every method -- and is passed to the methods that take a
seed. A run without F has error inf. Per method and threshold: the mean
over pairs of the per-pair median error, and the number of runs above 5 px
(of pairs x seeds). Thresholds 0.5, 1, 2, 3 px for every method that has
one, and "default" for the libfm configurations at their own threshold.

usage: compare_peers.py LIB [--libfm CONFIG ...] [--peers LIST]
       [--thresholds 0.5,1,2,3] [--seeds 10] [--data DIR] [--out FILE.md]
       [--first-seed S] [--pair-threshold T] [--confidence P]
       [--max-iterations N] [--quick] [--per-threshold] [--unique]
CONFIG is a method and options set by name, e.g. "lmeds" or
"magsac:threshold=1,confidence=0.999".
"""
import argparse
import os
import statistics
import sys
import time
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import peers as P  # noqa: E402  (before numpy: single-thread pools)
import numpy as np  # noqa: E402
from libfm_ctypes import Libfm  # noqa: E402

LOST_PX = 5.0
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "shared", "data",
                    "kusvod2")


def first_of_each_row(m):
    """The rows of m without exact repeats, the first of each kept, in
    their order."""
    _, first = np.unique(m, axis=0, return_index=True)
    return m[np.sort(first)]


def load_pairs(data, unique=False):
    """[(name, width, height, matches x1 x2, gt x1 x2)] from index.tsv;
    unique: without the matches' exactly repeated rows."""
    pairs = []
    with open(os.path.join(data, "index.tsv")) as f:
        next(f)
        for line in f:
            name, w, h = line.split("\t")[:3]
            m = np.loadtxt(os.path.join(data, name + ".matches"), comments="#", ndmin=2)
            if unique:
                m = first_of_each_row(m)
            g = np.loadtxt(os.path.join(data, name + ".gt"), comments="#", ndmin=2)
            pairs.append((name, float(w), float(h), m, g))
    return pairs


def permutation(seed, name, n):
    return np.random.default_rng([seed, zlib.crc32(name.encode())]).permutation(n)


def gt_error(F, gt):
    F = P.usable(F)
    if F is None:
        return float("inf")
    return float(np.mean(P.symmetric_distance(F, gt[:, :2], gt[:, 2:])))


def run_method(est, pairs, threshold, seeds):
    """{pair: [error per seed]} and the list of call times (s)."""
    errors, times = {}, []
    for name, _, _, m, g in pairs:
        errors[name] = []
        for seed in seeds:
            p = permutation(seed, name, len(m))
            x1 = np.ascontiguousarray(m[p, :2])
            x2 = np.ascontiguousarray(m[p, 2:])
            t0 = time.perf_counter()
            try:
                F = est(x1, x2, threshold, seed)
            except (RuntimeError, ValueError) as error:  # a peer refusing the input
                print(f"  {name} seed {seed}: {error}", file=sys.stderr)
                F = None
            times.append(time.perf_counter() - t0)
            errors[name].append(gt_error(F, g))
    return errors, times


def summary(errors):
    medians = [statistics.median(e) for e in errors.values()]
    lost = sum(e > LOST_PX for v in errors.values() for e in v)
    return float(np.mean(medians)), lost


def fmt(x):
    return "inf" if not np.isfinite(x) else f"{x:.2f}"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("lib")
    ap.add_argument("--libfm", action="append", default=[], metavar="CONFIG")
    ap.add_argument("--peers", default=",".join(P.PEER_NAMES))
    ap.add_argument("--thresholds", default="0.5,1,2,3")
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--first-seed", type=int, default=0,
                    help="seeds are FIRST ... FIRST + SEEDS - 1 (another set shows the scatter)")
    ap.add_argument("--data", default=DATA)
    ap.add_argument("--out", help="write the markdown here (default: stdout)")
    ap.add_argument("--pair-threshold", type=float, default=2.0,
                    help="threshold of the peers in the per-pair table (libfm: its default)")
    ap.add_argument("--confidence", type=float, default=0.99)
    ap.add_argument("--max-iterations", type=int, default=10000)
    ap.add_argument("--quick", action="store_true", help="3 seeds, thresholds 1,3")
    ap.add_argument("--unique", action="store_true",
                    help="drop the exactly repeated rows of the matches (kusvod2's matcher "
                    "lists some matches two to four times; a matcher that does not)")
    ap.add_argument("--per-threshold", action="store_true",
                    help="also a per-pair table at each threshold, every method at it")
    a = ap.parse_args()
    if a.quick:
        a.seeds, a.thresholds = 3, "1,3"
    thresholds = [float(t) for t in a.thresholds.split(",") if t]
    if a.pair_threshold not in thresholds:
        thresholds.append(a.pair_threshold)
        thresholds.sort()

    pairs = load_pairs(a.data, a.unique)
    size_of = {}  # the image sizes of the pair being run (pymagsac, superansac)

    def image_size(x1, x2):
        return size_of["current"]

    fm = Libfm(a.lib)
    methods = {}
    for config in a.libfm:
        lm = P.LibfmMethod(fm, config)
        methods[lm.label()] = (lm, lm.accepts_threshold, True)
    for name, est in P.make_peers([p for p in a.peers.split(",") if p], a.confidence,
                                  a.max_iterations, image_size).items():
        methods[name] = (est, True, False)

    # per method: {threshold or "default": (errors, times)}
    results = {}
    for label, (est, has_threshold, is_libfm) in methods.items():
        results[label] = {}
        columns = (thresholds if has_threshold else []) + (["default"] if is_libfm else [])
        for t in columns:
            print(f"{label} @ {t}", file=sys.stderr)
            res_errors, res_times = {}, []
            for pair in pairs:
                size_of["current"] = (pair[1], pair[2], pair[1], pair[2])
                e, ts = run_method(est, [pair], None if t == "default" else t,
                                   range(a.first_seed, a.first_seed + a.seeds))
                res_errors.update(e)
                res_times += ts
            results[label][t] = (res_errors, res_times)

    out = []
    w = out.append
    w(f"kusvod2{' without repeated rows' if a.unique else ''}, {len(pairs)} pairs x {a.seeds} seeds (from {a.first_seed}); cells: mean over pairs of the "
      f"per-pair median error (px) / runs above {LOST_PX:g} px of {len(pairs) * a.seeds}; "
      f"peers at confidence {a.confidence}, max iterations {a.max_iterations}; "
      f"libfm {fm.version()}.\n")
    cols = [f"{t:g} px" for t in thresholds] + ["default"]
    w("| method | " + " | ".join(cols) + " | median ms/call |")
    w("|---" * (len(cols) + 2) + "|")
    for label, by_t in results.items():
        cells = []
        for t in thresholds + ["default"]:
            if t in by_t:
                mean, lost = summary(by_t[t][0])
                cells.append(f"{fmt(mean)} / {lost}")
            else:
                cells.append("—")
        all_times = [x for _, ts in by_t.values() for x in ts]
        w(f"| {label} | " + " | ".join(cells) + f" | {1e3 * statistics.median(all_times):.3f} |")

    w(f"\nPer pair: median error over the seeds (px); peers at {a.pair_threshold:g} px, "
      "libfm configurations at their default threshold.\n")
    labels = list(results)
    w("| pair | n | " + " | ".join(labels) + " |")
    w("|---" * (len(labels) + 2) + "|")
    pick = {lab: by_t.get("default", by_t.get(a.pair_threshold)) for lab, by_t in results.items()}
    for name, _, _, m, _ in pairs:
        cells = [fmt(statistics.median(pick[lab][0][name])) for lab in labels]
        w(f"| {name} | {len(m)} | " + " | ".join(cells) + " |")
    if a.per_threshold:
        for t in thresholds:
            at = [lab for lab in labels if t in results[lab]]
            w(f"\nPer pair at {t:g} px: median error over the seeds (px).\n")
            w("| pair | n | " + " | ".join(at) + " |")
            w("|---" * (len(at) + 2) + "|")
            for name, _, _, m, _ in pairs:
                cells = [fmt(statistics.median(results[lab][t][0][name])) for lab in at]
                w(f"| {name} | {len(m)} | " + " | ".join(cells) + " |")
    P.write_markdown(out, a.out)


if __name__ == "__main__":
    main()
