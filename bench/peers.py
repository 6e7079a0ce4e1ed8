"""Robust F estimators from PyPI next to libfm's, behind one calling
convention, for the robust benchmarks (benchmark-only: none of these is a
dependency of libfm).

Import this module before numpy or any peer: it pins every thread pool it
can to one thread, so that times are single-thread times.

Each estimator is a callable est(x1, x2, threshold, seed) -> F (3 x 3, with
x2^T F x1 = 0) or None when it found none. threshold is in pixels (None:
the method's own default, used for libfm configurations); seed is passed to
the methods that take one (the others only see the seed-derived order of
the matches). Every peer's convention was checked to be x2^T F x1 = 0 on a
synthetic scene (F^T gives errors of tens of pixels).

What each peer gets besides the threshold (confidence and max_iterations
are the same for all, from make_peers(); the minimum number of iterations
stays each peer's default, capped at the maximum):
  cv-magsac, cv-accurate, cv-ransac  cv2.findFundamentalMat(x1, x2, flag,
        threshold, confidence, max_iterations); no seed (OpenCV's RANSAC
        and USAC start every call from a fixed RNG state).
  cv-lmeds  cv2.findFundamentalMat(..., FM_LMEDS, ...): ignores the
        threshold and max_iterations; its number of subsamples comes from
        confidence and a fixed outlier ratio of 0.45 (lmeds_subsamples()).
  poselib  poselib.estimate_fundamental with ransac_opt max_epipolar_error
        (Sampson distance, pixels), success_prob, max_iterations, seed.
  colmap  pycolmap.estimate_fundamental_matrix with RANSACOptions max_error,
        confidence, max_num_trials, random_seed, num_threads = 1.
  pymagsac  pymagsac.findFundamentalMatrix (MAGSAC++) with sigma_th =
        threshold (its maximum noise scale), conf, max_iters, the uniform
        sampler (sampler 0: the others need match scores), image sizes from
        the data; no seed.
  superansac  pysuperansac.estimateFundamentalMatrix with RANSACSettings
        inlier_threshold, confidence, max_iterations, otherwise its
        defaults (PROSAC sampler on the given order, MAGSAC scoring, nested
        RANSAC local optimisation, IRLS final step); no seed.
"""
import math
import os
import sys

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

PEER_NAMES = ("cv-magsac", "cv-accurate", "cv-ransac", "cv-lmeds", "poselib",
              "colmap", "pymagsac", "superansac")


def write_markdown(lines, path=None):
    """The lines of a benchmark's markdown to path (when given) and stdout."""
    text = "\n".join(lines) + "\n"
    if path:
        with open(path, "w") as f:
            f.write(text)
    print(text)


def homogeneous(x):
    return np.c_[x, np.ones(len(x))]


def symmetric_distance(F, x1, x2):
    """sqrt((d1^2 + d2^2) / 2) per match, d1 (d2) the distance of x1 (x2) to
    its epipolar line F^T x2 (F x1)."""
    h1, h2 = homogeneous(x1), homogeneous(x2)
    l2, l1 = h1 @ F.T, h2 @ F
    r = np.sum(h2 * l2, axis=1)
    d2 = r / np.hypot(l2[:, 0], l2[:, 1])
    d1 = r / np.hypot(l1[:, 0], l1[:, 1])
    return np.sqrt((d1 ** 2 + d2 ** 2) / 2)


def sampson_distance(F, x1, x2):
    """First-order geometric distance per match (the review's eq. 21 in
    pixels): r / sqrt(|F x1|_12^2 + |F^T x2|_12^2)."""
    h1, h2 = homogeneous(x1), homogeneous(x2)
    l2, l1 = h1 @ F.T, h2 @ F
    r = np.sum(h2 * l2, axis=1)
    return np.abs(r) / np.sqrt(l2[:, 0] ** 2 + l2[:, 1] ** 2 + l1[:, 0] ** 2 + l1[:, 1] ** 2)


def usable(F):
    """F as a float 3 x 3 array, or None when a method returned no F."""
    if F is None:
        return None
    F = np.asarray(F, dtype=float)
    if F.shape != (3, 3) or not np.all(np.isfinite(F)) or not np.any(F):
        return None
    return F


def lmeds_subsamples(confidence, outlier_ratio=0.45, sample=7):
    """Subsamples OpenCV's LMedS draws: it fixes the outlier ratio at 0.45 and
    rounds log(1 - P) / log(1 - (1 - eps)^7) (300 at P = 0.99)."""
    return int(round(math.log(1 - confidence) /
                     math.log(1 - (1 - outlier_ratio) ** sample)))


def make_peers(names, confidence, max_iterations, image_size):
    """{name: est} for the peers in names that import; image_size(x1, x2)
    gives (w1, h1, w2, h2) for the peers that want it. Peers that fail to
    import are reported on stderr and left out."""
    peers = {}
    for name in names:
        try:
            peers[name] = _PEER_FACTORIES[name](confidence, max_iterations, image_size)
        except ImportError as error:
            print(f"peer {name} left out: {error}", file=sys.stderr)
    return peers


def _opencv(flag_name):
    def factory(confidence, max_iterations, image_size):
        import cv2
        cv2.setNumThreads(1)
        flag = getattr(cv2, flag_name)

        def est(x1, x2, threshold, seed):
            F, _ = cv2.findFundamentalMat(x1, x2, flag, threshold, confidence,
                                          max_iterations)
            if F is None or F.shape != (3, 3):  # no F, or several (7 matches)
                return None
            return F
        return est
    return factory


def _poselib(confidence, max_iterations, image_size):
    import poselib

    def est(x1, x2, threshold, seed):
        opt = {"max_epipolar_error": threshold, "success_prob": confidence,
               "max_iterations": max_iterations,
               "min_iterations": min(1000, max_iterations), "seed": seed}
        F, _ = poselib.estimate_fundamental(x1, x2, opt)
        return F
    return est


def _colmap(confidence, max_iterations, image_size):
    import pycolmap

    def est(x1, x2, threshold, seed):
        opt = pycolmap.RANSACOptions(
            max_error=threshold, confidence=confidence,
            max_num_trials=max_iterations,
            min_num_trials=min(1000, max_iterations), random_seed=seed,
            num_threads=1)
        r = pycolmap.estimate_fundamental_matrix(x1, x2, opt)
        return None if r is None else r["F"]
    return est


def _pymagsac(confidence, max_iterations, image_size):
    import pymagsac

    def est(x1, x2, threshold, seed):
        if len(x1) < 7:
            return None
        c = np.ascontiguousarray(np.c_[x1, x2], dtype=float)
        w1, h1, w2, h2 = image_size(x1, x2)
        F, _ = pymagsac.findFundamentalMatrix(
            c, w1, h1, w2, h2, np.ones(len(c)), sampler=0,
            use_magsac_plus_plus=True, sigma_th=threshold, conf=confidence,
            min_iters=min(50, max_iterations), max_iters=max_iterations)
        return F
    return est


def _superansac(confidence, max_iterations, image_size):
    import pysuperansac

    def est(x1, x2, threshold, seed):
        cfg = pysuperansac.RANSACSettings()
        cfg.inlier_threshold = threshold
        cfg.confidence = confidence
        cfg.max_iterations = max_iterations
        cfg.min_iterations = min(cfg.min_iterations, max_iterations)
        c = np.ascontiguousarray(np.c_[x1, x2], dtype=float)
        F = pysuperansac.estimateFundamentalMatrix(
            c, [float(v) for v in image_size(x1, x2)], config=cfg)[0]
        return F
    return est


_PEER_FACTORIES = {
    "cv-magsac": _opencv("USAC_MAGSAC"),
    "cv-accurate": _opencv("USAC_ACCURATE"),
    "cv-ransac": _opencv("FM_RANSAC"),
    "cv-lmeds": _opencv("FM_LMEDS"),
    "poselib": _poselib,
    "colmap": _colmap,
    "pymagsac": _pymagsac,
    "superansac": _superansac,
}


def parse_libfm(config):
    """'lmeds' or 'magsac:threshold=1,buckets=0' -> ('lmeds', {options})."""
    method, _, rest = config.partition(":")
    options = {}
    for item in filter(None, rest.split(",")):
        key, _, value = item.partition("=")
        options[key.strip()] = value.strip()
    return method.strip(), options


class LibfmMethod:
    """A libfm configuration as an estimator of the same convention: the
    threshold and the seed are set per call when the method accepts them
    (fm_estimator_set_string refuses unknown options); threshold None keeps
    the configuration's own (its default unless the configuration sets it).
    accepts_threshold tells whether the threshold columns mean anything;
    threads is set when given and the method has the option."""

    def __init__(self, fm, config, threads=None):
        self.config = config
        self.method, self.options = parse_libfm(config)
        self.fm = fm
        self.accepts_threads = self._accepts("threads", "1")
        if threads is not None and self.accepts_threads:
            self.options.setdefault("threads", threads)
        self.accepts_threshold = self._accepts("threshold", "1")
        self.accepts_seed = self._accepts("seed", "1")
        _, rejected = fm.try_estimator(method=self.method, **self.options)
        if rejected:
            raise ValueError(f"libfm {config}: options {rejected} refused")
        self._runs = {}
        self.subsamples = None

    def _accepts(self, name, value):
        _, rejected = self.fm.try_estimator(method=self.method, **{name: value})
        return not rejected

    def _run_for(self, threshold, seed):
        options = dict(self.options)
        if threshold is not None and self.accepts_threshold:
            options["threshold"] = threshold
        if self.accepts_seed:
            options["seed"] = seed
        key = tuple(sorted(options.items()))
        if key not in self._runs:
            self._runs[key] = self.fm.try_estimator(method=self.method, **options)[0]
        return self._runs[key]

    def __call__(self, x1, x2, threshold, seed):
        run = self._run_for(threshold, seed)
        status, F, _ = run(x1, x2)
        self.subsamples = run.subsamples
        self.last_run = run
        return F if status == 0 else None

    def subsample_count(self):
        """(subsamples of the last call, where the number comes from): the
        result's getter when the library has one; for "lmeds" without it,
        eq. (30) of the review from the estimator's outlier-fraction and
        confidence, rounded up; (None, None) otherwise."""
        if self.subsamples is not None:
            return self.subsamples, "reported"
        if self.method != "lmeds":
            return None, None
        eps = self.fm.option(self.last_run.estimator, "outlier-fraction")
        conf = self.fm.option(self.last_run.estimator, "confidence")
        if eps is None or conf is None:
            return None, None
        m = math.log(1 - float(conf)) / math.log(1 - (1 - float(eps)) ** 7)
        return math.ceil(m), "eq. 30"

    def label(self):
        return f"libfm {self.config}"
