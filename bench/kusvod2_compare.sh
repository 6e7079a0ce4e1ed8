#!/usr/bin/env bash
# The degeneracy diagnosis and the distance to a ground-truth F on the
# kusvod2 pairs: per pair, the default estimate's GRIC of F and of a
# homography, and fdiff(1) between that estimate and the maximum-likelihood
# F of the manually verified matches (.gt), with fmscore(1)'s RMS Sampson
# distance of the .gt matches under the estimate.
# Usage: bench/kusvod2_compare.sh BIN_DIR DATA_DIR
#   e.g. bench/kusvod2_compare.sh build/cli ../shared/data/kusvod2
set -eu
bin=$1 data=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
printf '%-9s %9s %11s %-10s %8s %8s %10s\n' pair gric_F gric_H preferred fdiff spread gt_sampson
tail -n +2 "$data/index.tsv" | while IFS=$'\t' read -r name width height _ _; do
  "$bin/fmatrix" --json "$data/$name.matches" 2> /dev/null > "$work/est.json"
  "$bin/fmatrix" "$data/$name.matches" 2> /dev/null > "$work/est.F"
  "$bin/fmatrix" --method nonlinear --criterion reprojection "$data/$name.gt" > "$work/gt.F"
  gric=$(sed -n 's/.*"gric": {"F": \([^,]*\), "homography": \([^,]*\), "sigma": [^,]*, "preferred": "\([^"]*\)".*/\1 \2 \3/p' "$work/est.json")
  read -r mean spread _ < <("$bin/fdiff" --width "$width" --height "$height" "$work/est.F" "$work/gt.F")
  rms=$("$bin/fmscore" --summary "$work/est.F" "$data/$name.gt" | awk '$1 == "sampson" { print $3 }')
  read -r gF gH pref <<< "$gric"
  printf '%-9s %9.1f %11.1f %-10s %8.3g %8.3g %10.3g\n' "$name" "$gF" "$gH" "$pref" "$mean" "$spread" "$rms"
done
