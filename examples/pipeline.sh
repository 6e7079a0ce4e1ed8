#!/bin/sh
# Shell pipeline: synthetic matches with known F, estimated by two methods,
# and the epipole read from the JSON output.
set -e
fmsynth --n 200 --sigma 0.5 --seed 7 --F true.F > matches.txt
echo "true F:";            cat true.F
echo "8-point estimate:";  fmatrix --method 8point matches.txt
echo "rank-2 estimate:";   fmatrix --method rank2 --verbose matches.txt
fmatrix --json matches.txt | grep -A1 '"image2"'
