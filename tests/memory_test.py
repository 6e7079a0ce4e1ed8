#!/usr/bin/env python3
"""Peak memory of fmatrix per match, every method: at most LIMIT bytes.

Writes fmsynth's matches (sigma 0.5, 20 % outliers, seed 1), runs
`fmatrix --method M` on them for each method and compares its peak
resident set size, beyond the tool's peak on the 60 matches of
examples/scene.matches, with LIMIT bytes per match (the input arrays
alone are 32). bench/memory_scale.py measures the same for n up to 1e7.

usage: tests/memory_test.py BIN_DIR SOURCE_DIR [N [LIMIT]]
"""
import os
import subprocess
import sys
import tempfile

METHODS = ["8point", "nonlinear", "m-estimator", "lmeds", "ransac"]


def peak_rss(args):
    """Exit status and peak RSS (bytes) of one run of args."""
    with open(os.devnull, "wb") as null:
        child = subprocess.Popen(args, stdout=null, stderr=null)
        _, status, usage = os.wait4(child.pid, 0)
    child.returncode = os.waitstatus_to_exitcode(status)
    return child.returncode, usage.ru_maxrss * 1024


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    bindir, srcdir = sys.argv[1], sys.argv[2]
    n = int(float(sys.argv[3])) if len(sys.argv) > 3 else 300000
    limit = float(sys.argv[4]) if len(sys.argv) > 4 else 100
    fmatrix = os.path.join(bindir, "fmatrix")
    small = os.path.join(srcdir, "examples", "scene.matches")
    _, base = peak_rss([fmatrix, "--method", "8point", small])
    failed = 0
    with tempfile.TemporaryDirectory() as scratch:
        path = os.path.join(scratch, "matches.txt")
        with open(path, "w") as f:
            subprocess.run([os.path.join(bindir, "fmsynth"), "--n", str(n),
                            "--sigma", "0.5", "--outliers", "0.2", "--seed",
                            "1"], stdout=f, check=True)
        for method in METHODS:
            code, peak = peak_rss([fmatrix, "--method", method, path])
            per_match = (peak - base) / n
            ok = code == 0 and per_match <= limit
            failed += not ok
            print(f"{'ok  ' if ok else 'FAIL'} {method:>12}: exit {code}, "
                  f"{per_match:.1f} bytes per match beyond the baseline "
                  f"(limit {limit:g}) at n = {n}")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
