#!/usr/bin/env python3
"""Time and peak memory of fmatrix against n, through the command line.

For each n (default 1e3 ... 1e7) writes fmsynth's matches (sigma 0.5, 20 %
outliers, seed 1) to a scratch file, runs `fmatrix --method M` on it for
each method, and prints the wall time, the peak resident set size and the
bytes per match beyond the tool's baseline (its peak on 60 matches). The
input arrays alone are 32 bytes per match; the target is <= 100 for every
method, linear in n.

usage: bench/memory_scale.py BIN_DIR [MAX_N] [METHOD ...]
  e.g. bench/memory_scale.py build/cli 1e6 8point nonlinear ransac
"""
import os
import resource
import subprocess
import sys
import tempfile
import time

METHODS = ["8point", "nonlinear", "m-estimator", "lmeds", "ransac"]


def peak_rss(args):
    """Peak RSS (bytes) and wall time of one run, in a child of its own."""
    probe = ("import resource, subprocess, sys\n"
             "code = subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL,"
             " stderr=subprocess.DEVNULL).returncode\n"
             "print(code, resource.getrusage(resource.RUSAGE_CHILDREN)"
             ".ru_maxrss)\n")
    start = time.monotonic()
    out = subprocess.run([sys.executable, "-c", probe] + args,
                         capture_output=True, text=True, check=True).stdout
    code, kib = out.split()
    return int(code), int(kib) * 1024, time.monotonic() - start


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    bindir = sys.argv[1]
    max_n = float(sys.argv[2]) if len(sys.argv) > 2 else 1e7
    methods = sys.argv[3:] or METHODS
    fmatrix = os.path.join(bindir, "fmatrix")
    fmsynth = os.path.join(bindir, "fmsynth")
    here = os.path.dirname(os.path.abspath(__file__))
    small = os.path.join(here, "..", "examples", "scene.matches")
    _, base, _ = peak_rss([fmatrix, "--method", "8point", small])
    print(f"baseline peak RSS {base / 2**20:.1f} MiB")
    print(f"{'n':>10} {'method':>12} {'exit':>4} {'seconds':>8} "
          f"{'peak MiB':>9} {'bytes/match':>11}")
    n = 1000
    with tempfile.TemporaryDirectory() as scratch:
        path = os.path.join(scratch, "matches.txt")
        while n <= max_n:
            with open(path, "w") as f:
                subprocess.run([fmsynth, "--n", str(n), "--sigma", "0.5",
                                "--outliers", "0.2", "--seed", "1"],
                               stdout=f, check=True)
            for m in methods:
                code, peak, secs = peak_rss([fmatrix, "--method", m, path])
                print(f"{n:>10} {m:>12} {code:>4} {secs:>8.2f} "
                      f"{peak / 2**20:>9.1f} {(peak - base) / n:>11.1f}",
                      flush=True)
            n *= 10


if __name__ == "__main__":
    main()
