#!/usr/bin/env bash
# Pairs per second of fmatrix --batch with the default robust method: a list
# of PAIRS lines cycling over the kusvod2 pairs, on one core, on every core,
# and split over jobs by GNU parallel (when installed). Wall-clock pairs per
# second, and pairs per CPU second (user + system), which a loaded machine
# changes less.
# Usage: bench/batch_speed.sh [FMATRIX [DATA_DIR [PAIRS]]]
set -eu
fmatrix=${1:-build/cli/fmatrix}
data=${2:-../shared/data/kusvod2}
pairs=${3:-1000}
list=$(mktemp)
trap 'rm -f "$list"' EXIT
ls "$data"/*.matches > "$list.all"
awk -v n="$pairs" '{ f[NR] = $0 } END { for (i = 0; i < n; i++) print f[i % NR + 1] }' \
  "$list.all" > "$list"
rm -f "$list.all"
cores=$(getconf _NPROCESSORS_ONLN)
echo "$pairs pairs from $(ls "$data"/*.matches | wc -l) kusvod2 pairs of $(awk '!/^#/ && NF' "$data"/*.matches | wc -l) matches in all; $cores cores"
rate() {
  local t
  t=$( { TIMEFORMAT='%R %U %S'; time "$@" > /dev/null; } 2>&1 )
  awk -v t="$t" -v n="$pairs" 'BEGIN { split(t, a, " ");
    printf "%.0f pairs/s (%.2f s), %.0f pairs per CPU second", n / a[1], a[1], n / (a[2] + a[3]) }'
}
echo "--batch, --threads 1:       $(rate "$fmatrix" --batch "$list" --threads 1)"
echo "--batch, --threads 0 ($cores):   $(rate "$fmatrix" --batch "$list" --threads 0)"
if command -v parallel > /dev/null; then
  echo "parallel --pipe, $cores jobs:    $(rate sh -c "parallel --will-cite --pipe -N 100 -k -j $cores $fmatrix --batch - < $list")"
fi
