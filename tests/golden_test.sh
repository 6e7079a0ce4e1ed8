#!/usr/bin/env bash
# Golden outputs: fmatrix --json for fixed inputs and methods against
# tests/golden/json.golden, so that a change of any result between versions
# is seen. Timing, version and the options echo are left out; numbers
# compare to 1e-8 relative (and 1e-15 absolute) (LAPACK's kernels differ across processors),
# everything else exactly; a key the output has and the file lacks is
# reported but passes (new fields), a key the file has must be there.
# Usage: golden_test.sh BIN_DIR SOURCE_DIR            (the check)
#        golden_test.sh --update BIN_DIR SOURCE_DIR   (rewrite the file, on
#        purpose, after a change of results: review its diff)
set -u
update=0
if [ "$1" = --update ]; then update=1; shift; fi
bin=$1 src=$2
golden="$src/tests/golden/json.golden"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scene="$src/examples/scene.matches"
"$bin/fmsynth" --n 200 --sigma 0.5 --outliers 0.3 --seed 5 > "$work/outliers.matches" || exit 1

cases() {
  local m
  for m in 7point 8point 8point-fixed rank2 nonlinear lmeds m-estimator ransac; do
    echo "scene.matches --method $m"
  done
  echo "scene.matches --method nonlinear --criterion epipolar"
  echo "scene.matches --method nonlinear --criterion reprojection"
  echo "scene.matches --method nonlinear --criterion iterative-linear"
  echo "scene.matches --method nonlinear --optimizer nlopt"
  echo "scene.matches --method 8point --normalization affine"
  for m in lmeds ransac; do
    echo "outliers.matches --method $m --seed 3"
  done
  echo "outliers.matches --method m-estimator"
  echo "outliers.matches --method ransac --seed 3 --threads 2"
}

# Every case as "== ARGS" and its JSON lines, one top-level key each.
generate() {
  local args file
  while read -r file args; do
    echo "== $file $args"
    case $file in
      scene.matches) path=$scene ;;
      *) path=$work/$file ;;
    esac
    # shellcheck disable=SC2086
    "$bin/fmatrix" --json $args "$path" | awk '
      function flush() { if (key != "" && key !~ /^(timing|version|options)$/) { sub(/,$/, "", value); print key " " value } }
      /^  "/ { flush(); key = $0; sub(/^  "/, "", key); sub(/".*/, "", key)
               value = $0; sub(/^  "[^"]*": /, "", value); next }
      /^}/ { flush(); key = ""; next }
      { line = $0; sub(/^ +/, "", line); value = value line }'
  done < <(cases)
}

generate > "$work/current.txt" || exit 1
if [ "$update" = 1 ]; then
  cp "$work/current.txt" "$golden"
  echo "wrote $golden"
  exit 0
fi
awk -v current="$work/current.txt" '
  function load(file, table,   c, line, key) {
    while ((getline line < file) > 0) {
      if (line ~ /^== /) { c = line; continue }
      key = line; sub(/ .*/, "", key)
      table[c SUBSEP key] = substr(line, length(key) + 2)
    }
  }
  function same(a, b,   ta, tb, na, nb, i, x, y, d) {
    na = split(a, ta, /[][{},: ]+/); nb = split(b, tb, /[][{},: ]+/)
    if (na != nb) return 0
    for (i = 1; i <= na; i++) {
      if (ta[i] == tb[i]) continue
      if (ta[i] !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/ || tb[i] !~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/) return 0
      x = ta[i] + 0; y = tb[i] + 0; d = x - y; if (d < 0) d = -d
      if (x < 0) x = -x; if (y < 0) y = -y
      if (d > 1e-8 * (x > y ? x : y) + 1e-15) return 0
    }
    return 1
  }
  BEGIN {
    load(ARGV[1], want); load(current, have); ARGV[1] = ""
    for (k in want) {
      split(k, p, SUBSEP)
      if (!(k in have)) { printf "FAIL %s: no key %s\n", p[1], p[2]; bad++ }
      else if (!same(want[k], have[k])) {
        printf "FAIL %s: %s differs\n  golden: %.200s\n  now:    %.200s\n", p[1], p[2], want[k], have[k]; bad++
      }
    }
    for (k in have) if (!(k in want)) { split(k, p, SUBSEP); printf "new key %s in %s (passes; refresh the file to keep it)\n", p[2], p[1] }
    n = 0; for (k in want) n++
    printf "%d golden values compared, %d differ\n", n, bad
    exit bad > 0
  }' "$golden"
