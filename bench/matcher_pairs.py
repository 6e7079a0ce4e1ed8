#!/usr/bin/env python3
"""Robust F estimation on the matches of another matcher: OpenCV's SIFT and
ORB run on the image pairs kusvod2 ships (images/NAMEA.png, NAMEB.png:
corr and kampa), scored on the pairs' .gt points by compare_peers.py's
protocol, libfm configurations next to the peers in one run.

Matches per detector: each image-1 descriptor's nearest image-2 one
(brute force), kept when its distance is below `ratio` times the second
nearest's (Lowe's ratio test; 1 keeps every nearest). Ratios 0.8, 0.9 and 1
give sets from mostly true to mostly false matches; SIFT lists a keypoint
once per dominant orientation, so some matches repeat. The share of each
set within 3 px of the F of the .gt points (the maximum-likelihood F of
those points) is printed beside it. The matches are made at run time:
nothing derived from the data is stored.

usage: matcher_pairs.py LIB [--libfm CONFIG ...] [--peers LIST]
       [--thresholds 0.5,1,2,3] [--seeds 10] [--features 4000]
       [--data DIR] [--out FILE.md]
"""
import argparse
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import peers as P  # noqa: E402  (before numpy: single-thread pools)
import numpy as np  # noqa: E402
import cv2  # noqa: E402
from libfm_ctypes import Libfm  # noqa: E402
from compare_peers import DATA, LOST_PX, fmt, load_pairs, run_method  # noqa: E402

RATIOS = (0.8, 0.9, 1.0)


def detectors(features):
    """(name, detector, descriptor norm) of the detectors this OpenCV has."""
    found = []
    if hasattr(cv2, "SIFT_create"):
        found.append(("sift", cv2.SIFT_create(nfeatures=features), cv2.NORM_L2))
    if hasattr(cv2, "ORB_create"):
        found.append(("orb", cv2.ORB_create(nfeatures=features), cv2.NORM_HAMMING))
    return found


def match_sets(images, pair, features):
    """[(set name, matches x1 y1 x2 y2)] of one image pair."""
    a = cv2.imread(os.path.join(images, pair + "A.png"), cv2.IMREAD_GRAYSCALE)
    b = cv2.imread(os.path.join(images, pair + "B.png"), cv2.IMREAD_GRAYSCALE)
    if a is None or b is None:
        return []
    sets = []
    for name, detector, norm in detectors(features):
        k1, d1 = detector.detectAndCompute(a, None)
        k2, d2 = detector.detectAndCompute(b, None)
        if d1 is None or d2 is None:
            continue
        knn = cv2.BFMatcher(norm).knnMatch(d1, d2, k=2)
        for ratio in RATIOS:
            kept = [p[0] for p in knn
                    if p and (ratio >= 1 or (len(p) == 2 and p[0].distance < ratio * p[1].distance))]
            m = np.array([[*k1[t.queryIdx].pt, *k2[t.trainIdx].pt] for t in kept])
            if len(m) >= 8:
                sets.append((f"{pair} {name} {ratio:g}", m))
    return sets


def true_share(fm, m, gt):
    """Share of the matches within 3 px (Sampson) of the ML F of gt."""
    F = fm.estimator(method="nonlinear")(np.ascontiguousarray(gt[:, :2]),
                                         np.ascontiguousarray(gt[:, 2:]))
    if F is None:
        return float("nan")
    return float(np.mean(P.sampson_distance(F, m[:, :2], m[:, 2:]) < 3))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("lib")
    ap.add_argument("--libfm", action="append", default=[], metavar="CONFIG")
    ap.add_argument("--peers", default="cv-magsac,poselib,colmap,superansac")
    ap.add_argument("--thresholds", default="0.5,1,2,3")
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--features", type=int, default=4000)
    ap.add_argument("--confidence", type=float, default=0.99)
    ap.add_argument("--max-iterations", type=int, default=10000)
    ap.add_argument("--data", default=DATA)
    ap.add_argument("--out", help="write the markdown here (default: stdout)")
    a = ap.parse_args()
    thresholds = [float(t) for t in a.thresholds.split(",") if t]
    fm = Libfm(a.lib)
    # (set name, width, height, matches, gt) in compare_peers' pair layout
    sets = []
    for name, w, h, _, gt in load_pairs(a.data):
        for label, m in match_sets(os.path.join(a.data, "images"), name, a.features):
            sets.append((label, w, h, m, gt))
    if not sets:
        sys.exit("no image pairs (or no detector) found under " + os.path.join(a.data, "images"))
    shares = {name: true_share(fm, m, gt) for name, _, _, m, gt in sets}
    size_of = {}

    def image_size(x1, x2):
        return size_of["current"]

    methods = {}
    for config in a.libfm:
        lm = P.LibfmMethod(fm, config)
        methods[lm.label()] = lm
    methods.update(P.make_peers([p for p in a.peers.split(",") if p], a.confidence,
                                a.max_iterations, image_size))
    seeds = range(a.seeds)
    errors = {}
    for label, est in methods.items():
        for t in thresholds:
            print(f"{label} @ {t}", file=sys.stderr)
            errors[label, t] = {}
            for s in sets:
                size_of["current"] = (s[1], s[2], s[1], s[2])
                errors[label, t].update(run_method(est, [s], t, seeds)[0])
    out = [f"Matches of OpenCV {cv2.__version__}'s detectors on kusvod2's image pairs, "
           f"{a.seeds} seeds; cells: median error over the seeds (px) / runs above "
           f"{LOST_PX:g} px; libfm {fm.version()}.\n"]
    for t in thresholds:
        labels = list(methods)
        out.append(f"\nAt {t:g} px.\n")
        out.append("| set | n | true share | " + " | ".join(labels) + " |")
        out.append("|---" * (len(labels) + 3) + "|")
        for name, _, _, m, gt in sets:
            cells = []
            for lab in labels:
                e = errors[lab, t][name]
                cells.append(f"{fmt(statistics.median(e))} / {sum(x > LOST_PX for x in e)}")
            out.append(f"| {name} | {len(m)} | {shares[name]:.2f} | " + " | ".join(cells) + " |")
        lost = [sum(x > LOST_PX for s in errors[lab, t].values() for x in s) for lab in labels]
        out.append("| runs above %g px | | | " % LOST_PX + " | ".join(str(x) for x in lost) + " |")
    P.write_markdown(out, a.out)


if __name__ == "__main__":
    main()
