#!/usr/bin/env bash
# Command-line cases for fmatrix and fmsynth: exact exit codes, messages
# with file and line, and outputs. Usage: cli_tests.sh BIN_DIR SOURCE_DIR CASE
set -u
bin=$1 src=$2 case=$3
fmatrix="$bin/fmatrix" fmsynth="$bin/fmsynth"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1

fail() { echo "FAIL [$case]: $*" >&2; exit 1; }

# run CMD...: runs it, keeping stdout, stderr and the exit code.
run() { "$@" >out.txt 2>err.txt; code=$?; }

expect_code() { [ "$code" -eq "$1" ] || fail "exit code $code, expected $1 (stderr: $(cat err.txt))"; }
expect_err() { grep -qF -- "$1" err.txt || fail "stderr lacks '$1': $(cat err.txt)"; }
expect_no_stdout() { [ ! -s out.txt ] || fail "stdout not empty: $(head -3 out.txt)"; }

# Compares two files of numbers entry by entry: |a - b| <= tol.
same_numbers() {
  awk -v tol="$3" 'NR == FNR { for (i = 1; i <= NF; i++) a[++n] = $i; next }
    { for (i = 1; i <= NF; i++) { m++; d = a[m] - $i; if (d < 0) d = -d;
        if (d > tol) { printf "entry %d: %s vs %s\n", m, a[m], $i; bad = 1 } } }
    END { if (m != n || n == 0) { print "sizes differ: " n " vs " m; bad = 1 }
          exit bad }' "$1" "$2"
}

# An input error: exit 3, "fmatrix: error: FILE:LINE: what", no F.
input_error() {
  printf '%b' "$1" > bad.txt
  run "$fmatrix" bad.txt
  expect_code 3
  expect_err "fmatrix: error: bad.txt:$2: $3"
  expect_no_stdout
}

# An estimation failure: exit 1, the reason, no F.
estimation_error() {
  run "$fmatrix" "${@:2}"
  expect_code 1
  expect_err "$1"
  expect_no_stdout
}

# n matches "x1 y1 x2 y2" from an awk expression of i.
matches() { awk -v n="$1" "BEGIN { for (i = 0; i < n; i++) print $2 }"; }

case $case in
help)
  run "$fmatrix" --help; expect_code 0
  for opt in method normalization enforce-rank2 rank-tolerance seed; do
    grep -q -- "--$opt " out.txt || fail "--help lacks --$opt"
  done
  run "$fmsynth" --help; expect_code 0
  grep -q -- "--baseline-x " out.txt || fail "fmsynth --help lacks --baseline-x" ;;
version)
  run "$fmatrix" --version; expect_code 0
  grep -qE '^fmatrix \(libfm\) [0-9]+\.[0-9]+\.[0-9]+$' out.txt || fail "bad version: $(cat out.txt)"
  run "$fmsynth" --version; expect_code 0 ;;
golden)
  # The bundled example's F from the default method, to 1e-9 per entry (it
  # ends with a minimisation that stops at a relative change of 1e-10), and
  # from the linear 8-point, to 1e-12.
  run "$fmatrix" "$src/examples/scene.matches"; expect_code 0
  [ "$(wc -l < out.txt)" -eq 3 ] || fail "F is not three lines"
  same_numbers out.txt "$src/tests/cli/scene.F" 1e-9 || fail "F differs from tests/cli/scene.F"
  run "$fmatrix" --method 8point "$src/examples/scene.matches"; expect_code 0
  same_numbers out.txt "$src/tests/cli/scene-8point.F" 1e-12 || fail "F differs from tests/cli/scene-8point.F" ;;
pipeline)
  # Noise-free synthetic matches: every method recovers the true F.
  "$fmsynth" --n 40 --seed 4 --F true.txt > m.txt || fail "fmsynth failed"
  for method in 7point 8point 8point-fixed rank2; do
    "$fmatrix" --method "$method" < m.txt > est.txt || fail "$method failed"
    same_numbers est.txt true.txt 1e-9 || fail "$method: F differs from the truth"
  done
  # The header of fmsynth's output holds the same true F.
  grep '^#   ' m.txt | sed 's/^#//' > header.txt
  same_numbers header.txt true.txt 0 || fail "header F differs from --F" ;;
nonlinear)
  # Noise-free matches: every criterion and optimizer gives the true F.
  "$fmsynth" --n 40 --seed 6 --F true.txt > m.txt
  for criterion in epipolar sampson reprojection iterative-linear; do
    "$fmatrix" --method nonlinear --criterion "$criterion" m.txt > est.txt || fail "$criterion failed"
    same_numbers est.txt true.txt 1e-9 || fail "$criterion: F differs from the truth"
  done
  "$fmatrix" --method nonlinear --criterion reprojection --optimizer nlopt m.txt > est.txt || fail "nlopt failed"
  same_numbers est.txt true.txt 1e-8 || fail "nlopt: F differs from the truth"
  "$fmsynth" --n 60 --seed 6 --sigma 1 > noisy.txt
  run "$fmatrix" --json --method nonlinear --criterion reprojection noisy.txt; expect_code 0
  for key in '"refinement": {"criterion": "reprojection"' '"optimizer": "minpack"' \
             '"termination": "converged"' '"iterations"' '"map_switches"' '"initial_cost"'; do
    grep -qF -- "$key" out.txt || fail "JSON lacks $key"
  done
  run "$fmatrix" --method 8point --json noisy.txt; expect_code 0
  grep -qF '"refinement": null' out.txt || fail "linear methods must report no refinement"
  # The robust methods report their final refinement over the inliers.
  run "$fmatrix" --json noisy.txt; expect_code 0
  grep -qF '"criterion": "sampson"' out.txt || fail "ransac must report its refinement"
  run "$fmatrix" --verbose --method nonlinear noisy.txt; expect_code 0
  expect_err "criterion sampson by minpack: converged"
  run "$fmatrix" --method nonlinear --criterion iterative-linear --optimizer nlopt noisy.txt
  expect_code 2; expect_err "takes no optimizer 'nlopt'"; expect_no_stdout
  # Covariances: 4 I everywhere gives the unweighted minimiser.
  awk '!/^#/ { print "4 0 4 4 0 4" }' noisy.txt > cov.txt
  "$fmatrix" --method nonlinear --criterion reprojection noisy.txt > a.txt
  "$fmatrix" --method nonlinear --criterion reprojection --covariances cov.txt noisy.txt > b.txt || fail "covariances failed"
  same_numbers a.txt b.txt 1e-9 || fail "isotropic covariances change F"
  head -5 cov.txt > short.txt
  run "$fmatrix" --method nonlinear --covariances short.txt noisy.txt
  expect_code 3; expect_err "short.txt: 5 covariance rows for 60 matches"
  printf '1 0 1 1 0\n' > bad.txt
  run "$fmatrix" --method nonlinear --covariances bad.txt noisy.txt
  expect_code 3; expect_err "bad.txt:1: expected 6 numbers"
  # Covariances that are not positive definite are bad input, named by
  # their file and line.
  awk '!/^#/ { print "1 2 1 1 0 1" }' noisy.txt > indefinite.txt
  run "$fmatrix" --method nonlinear --covariances indefinite.txt noisy.txt
  expect_code 3; expect_no_stdout
  expect_err "fmatrix: error: indefinite.txt:1: 'vx1 cxy1 vy1' = 1 2 1 is not a positive definite covariance"
  awk '!/^#/ { k++; print (k == 3 ? "1 0 1 1 0 0" : "1 0 1 1 0 1") }' noisy.txt > flat.txt
  run "$fmatrix" --method nonlinear --covariances flat.txt noisy.txt
  expect_code 3; expect_err "fmatrix: error: flat.txt:3: 'vx2 cxy2 vy2' = 1 0 0 is not a positive definite covariance"
  # Definiteness is tested scale-free: variances of 1e-300 and 1e200 (whose
  # determinants under- and overflow) pass the reader.
  awk '!/^#/ { print "1e-300 5e-301 1e-300 1e200 -9e199 1e200" }' noisy.txt > extreme.txt
  run "$fmatrix" --method nonlinear --covariances extreme.txt noisy.txt
  ! grep -qF "extreme.txt:" err.txt || fail "the reader refuses valid covariances: $(cat err.txt)"
  expect_code 0
  run "$fmatrix" --covariances cov.txt noisy.txt
  expect_code 2; expect_err "nonlinear only"
  run "$fmatrix" --method nonlinear --max-evaluations 1 noisy.txt
  expect_code 0; expect_err "warning: noisy.txt: the minimisation stopped: evaluation limit reached"
  run "$fmatrix" --method nonlinear --criterion gold noisy.txt
  expect_code 2; expect_err "takes one of epipolar|sampson|reprojection|iterative-linear" ;;
stdin)
  "$fmsynth" --n 20 --seed 2 > m.txt
  "$fmatrix" m.txt > a.txt && "$fmatrix" - < m.txt > b.txt && "$fmatrix" < m.txt > c.txt || fail "run failed"
  cmp -s a.txt b.txt && cmp -s a.txt c.txt || fail "file and stdin differ" ;;
json)
  run "$fmatrix" --json --method 7point "$src/examples/scene.matches"; expect_code 0
  for key in '"F": [[' '"solutions": [' '"epipoles"' '"image1"' '"pixel"' \
             '"condition_number"' '"symmetric": {"mean"' '"sampson"' \
             '"per_match"' '"method": "7point"' '"seed": 0' '"n": 60' \
             '"estimate_seconds"' '"rank_tolerance": 1e-10'; do
    grep -qF -- "$key" out.txt || fail "JSON lacks $key"
  done
  # Balanced brackets and no bare nan/inf.
  awk '{ o += gsub(/[[{]/, "&"); c += gsub(/[]}]/, "&") } END { exit o != c }' out.txt || fail "unbalanced JSON"
  ! grep -qiE '(^|[^a-z])(nan|inf)([^a-z]|$)' out.txt || fail "non-finite number in JSON" ;;
comments)
  # Comments, blank lines, trailing comments, tabs and CRLF endings.
  "$fmsynth" --n 12 --seed 5 | grep -v '^#' > plain.txt
  { echo "# header"; echo; awk '{ print $0 "  # note\r" }' plain.txt | sed 's/ /\t/'; } > fancy.txt
  "$fmatrix" plain.txt > a.txt && "$fmatrix" fancy.txt > b.txt || fail "run failed: $(cat err.txt 2>/dev/null)"
  cmp -s a.txt b.txt || fail "comments change the result" ;;
bad-lines)
  input_error '1 2 3 4\n1 2 3\n' 2 "expected 4 numbers 'x1 y1 x2 y2', found fewer"
  input_error '# c\n\nabc 1 2 3\n' 3 "expected 4 numbers"
  input_error '1 2 3 4x\n' 1 "malformed number"
  input_error '1 2 3 4\n1,5 2 3 4\n' 2 "malformed number"
  input_error '1 2 3 4 5\n' 1 "more than 4 values"
  input_error '1 2 3 4\n5 6 7 8\nnan 1 2 3\n' 3 "coordinate is NaN or infinite"
  input_error '1 2 inf 3\n' 1 "coordinate is NaN or infinite"
  # Beyond the range of normal doubles: refused, not rounded.
  input_error '1 2 3 1e999\n' 1 "number '1e999' is out of range: its magnitude is above 1.8e308"
  input_error '1 2 3 4\n1e-400 2 3 4\n' 2 "number '1e-400' is out of range: its magnitude is below 2.2e-308"
  input_error '1 2 -1e-310 4\n' 1 "number '-1e-310' is out of range" ;;
binary-input)
  # Bytes that are not text: NUL (a binary file, or two lines merged),
  # control characters, and non-ASCII outside comments, with the line.
  run timeout 20 "$fmatrix" /dev/zero
  expect_code 3; expect_err "fmatrix: error: /dev/zero:1: NUL byte at column 1: not a text file"
  { printf '100 200 \0junk\n300 400\n'; "$fmsynth" --n 8 | grep -v '^#'; } > nul.txt
  run "$fmatrix" --json nul.txt
  expect_code 3; expect_err "fmatrix: error: nul.txt:1: NUL byte at column 9"; expect_no_stdout
  input_error '# c\n1 2 3 4\n5 6\0 7 8\n' 3 "NUL byte at column 4"
  input_error '1 2 3 4 # \0\n' 1 "NUL byte at column 11"
  input_error '1 2 3 4\n\001\n' 2 "control character 0x01 at column 1"
  input_error '1 2 3\f4\n' 1 "control character 0x0C at column 6"
  input_error '1 2 3 4\n1 2 3 4\302\240\n' 2 "non-ASCII byte 0xC2 at column 8"
  # Comments may hold any text: UTF-8 or Latin-1.
  "$fmsynth" --n 12 --seed 5 | grep -v '^#' > plain.txt
  note=$(printf ' # \303\251t\303\251')
  { printf '# Z\303\274rich\n# Z\374rich\n'; awk -v s="$note" '{ print $0 s }' plain.txt; } > accents.txt
  "$fmatrix" plain.txt > a.txt && "$fmatrix" accents.txt > b.txt || fail "comments in UTF-8 or Latin-1 refused"
  cmp -s a.txt b.txt || fail "comments change the result"
  # Lines are bounded (65536 bytes, newline included): no endless line.
  # "1 2 3 4", then spaces and a newline: a line of $1 bytes.
  line_of() { printf '1 2 3 4'; head -c $(($1 - 8)) /dev/zero | tr '\0' ' '; echo; }
  { line_of 65536; cat plain.txt; } > long-ok.txt
  run "$fmatrix" long-ok.txt; expect_code 0
  { cat plain.txt; line_of 65537; } > bad.txt
  run "$fmatrix" bad.txt
  expect_code 3; expect_err "fmatrix: error: bad.txt:13: line longer than 65536 bytes"
  run sh -c "yes 1 | tr -d '\n' | timeout 20 '$fmatrix'"
  expect_code 3; expect_err "fmatrix: error: <stdin>:1: line longer than 65536 bytes"
  mkdir dir
  run "$fmatrix" dir
  expect_code 3; expect_err "fmatrix: error: dir: cannot read: Is a directory" ;;
write-errors)
  # A write that fails (full disk, closed standard output) is exit 4 with
  # the reason, for the data, the JSON, the help text and fmsynth's files.
  "$fmsynth" --n 20 --seed 2 > m.txt
  for args in "m.txt" "--json m.txt" "--help"; do
    # shellcheck disable=SC2086
    "$fmatrix" $args > /dev/full 2> err.txt; code=$?
    expect_code 4; expect_err "fmatrix: error: <stdout>: cannot write: No space left on device"
    # shellcheck disable=SC2086
    "$fmatrix" $args >&- 2> err.txt; code=$?
    expect_code 4; expect_err "fmatrix: error: <stdout>: cannot write: Bad file descriptor"
  done
  for n in 10 100000; do
    "$fmsynth" --n $n > /dev/full 2> err.txt; code=$?
    expect_code 4; expect_err "fmsynth: error: <stdout>: cannot write: No space left on device"
  done
  run "$fmsynth" --n 10 --mask /dev/full
  expect_code 4; expect_err "fmsynth: error: /dev/full: cannot write: No space left on device"
  run "$fmsynth" --n 10 --F /dev/full
  expect_code 4; expect_err "fmsynth: error: /dev/full: cannot write: No space left on device" ;;
locale)
  # The tools run in the C locale whatever the environment says: a decimal
  # comma locale (when installed) changes neither reading nor writing.
  "$fmsynth" --n 30 --seed 3 --sigma 0.5 > m.txt
  "$fmatrix" --json --method nonlinear m.txt > a.json || fail "run failed"
  LC_ALL=de_DE.UTF-8 "$fmsynth" --n 30 --seed 3 --sigma 0.5 > m2.txt
  cmp -s m.txt m2.txt || fail "fmsynth output depends on the locale"
  LC_ALL=de_DE.UTF-8 "$fmatrix" --json --method nonlinear m.txt > b.json || fail "run failed"
  sed '/estimate_seconds/d' a.json > a2.json; sed '/estimate_seconds/d' b.json > b2.json
  cmp -s a2.json b2.json || fail "fmatrix output depends on the locale"
  grep -qF '"map_switch_ratio": 0.5' b.json || fail "options written with the locale's point" ;;
missing-file)
  run "$fmatrix" no-such-file.txt
  expect_code 3; expect_err "fmatrix: error: no-such-file.txt: cannot open" ;;
too-few)
  matches 5 '10*i, i*i, 3*i, 7' > five.txt
  estimation_error "method 'ransac' needs at least 8 matches, got 5" five.txt
  estimation_error "method '8point' needs at least 8 matches, got 5" --method 8point five.txt
  estimation_error "method 'lmeds' needs at least 8 matches, got 5" --method lmeds five.txt
  estimation_error "method '7point' needs at least 7 matches, got 5" --method 7point five.txt
  : > empty.txt
  estimation_error "needs at least 8 matches, got 0" empty.txt ;;
degenerate)
  matches 20 '"5 5", 3*i, i*i' > same.txt
  estimation_error "all points of image 1 are identical" same.txt
  matches 20 '2*i, 3*i+1, i*i, 50-i*i' > line.txt
  estimation_error "the points of image 1 are collinear" line.txt
  # A homography (coplanar scene, noise-free): F is not determined.
  matches 40 '(i%8)*37+11, int(i/8)*29+7, 1.1*((i%8)*37+11)+12, 0.9*(int(i/8)*29+7)-3' > plane.txt
  for method in 7point 8point 8point-fixed rank2 m-estimator; do
    estimation_error "leave F undetermined" --method "$method" plane.txt
  done
  # The sampling methods find no subsample that determines F.
  for method in lmeds ransac; do
    estimation_error "subsamples was degenerate: the matches do not determine F" --method "$method" plane.txt
  done
  # Stopped by max-iterations before that can be told: the message says so.
  estimation_error "drawn before max-iterations stopped the sampling was degenerate" --max-iterations 5 plane.txt
  "$fmsynth" --n 7 --seed 3 | grep -v '^#' > seven.txt
  cat seven.txt seven.txt > dup.txt
  estimation_error "only 7 of the 14 matches are distinct" --method 8point dup.txt
  estimation_error "only 7 of the 14 matches are distinct" dup.txt ;;
usage)
  run "$fmatrix" --bogus; expect_code 2; expect_err "unknown option '--bogus'"
  run "$fmatrix" --method 9point x.txt; expect_code 2; expect_err "takes one of 7point|8point|8point-fixed|rank2"
  run "$fmatrix" --method; expect_code 2; expect_err "option --method needs a value"
  run "$fmatrix" --rank-tolerance 2; expect_code 2; expect_err "outside [0, 0.1]"
  run "$fmatrix" --seed=-3; expect_code 2; expect_err "needs an integer"
  run "$fmatrix" a.txt b.txt; expect_code 2; expect_err "more than one input file"
  run "$fmsynth" --n 0; expect_code 2; expect_err "needs an integer in [1, 100000000], not 0"
  # Integer options take integers: no fraction, even one that rounds away.
  run "$fmatrix" --seed 9007199254740991.4 m.txt; expect_code 2
  expect_err "fmatrix: error: option 'seed' needs an integer in [0, 9007199254740991], not '9007199254740991.4'"
  run "$fmsynth" --n 1e3; expect_code 2; expect_err "option 'n' needs an integer in [1, 100000000], not '1e3'"
  # Options that do not go together.
  run "$fmsynth" --depth-min 8 --depth-max 4; expect_code 2; expect_err "depth-min must be below depth-max"
  # Flags take no value.
  run "$fmatrix" --json=yes m.txt; expect_code 2; expect_err "option --json takes no value"
  run "$fmsynth" extra; expect_code 2; expect_err "unknown argument 'extra'" ;;
equals-form)
  "$fmsynth" --n 30 --seed 8 --sigma=1 > m.txt
  "$fmatrix" --method=rank2 --normalization=affine m.txt > a.txt &&
    "$fmatrix" --method rank2 --normalization affine m.txt > b.txt || fail "run failed"
  cmp -s a.txt b.txt || fail "--name=value and --name value differ"
  # The tools' own options too.
  "$fmsynth" --n 30 --seed 8 --F=F1.txt --mask=mask1.txt > /dev/null &&
    "$fmsynth" --n 30 --seed 8 --F F2.txt --mask mask2.txt > /dev/null || fail "fmsynth --F=FILE failed"
  cmp -s F1.txt F2.txt && cmp -s mask1.txt mask2.txt || fail "--F=FILE and --F FILE differ"
  awk '!/^#/ { print "2 0 2 2 0 2" }' m.txt > cov.txt
  "$fmatrix" --method=nonlinear --covariances=cov.txt m.txt > a.txt &&
    "$fmatrix" --method nonlinear --covariances cov.txt m.txt > b.txt || fail "--covariances=FILE failed"
  cmp -s a.txt b.txt || fail "--covariances=FILE and --covariances FILE differ"
  run "$fmatrix" --covariances= m.txt; expect_code 2; expect_err "option --covariances needs a file name"
  run "$fmsynth" --mask; expect_code 2; expect_err "option --mask needs a file name" ;;
fmsynth)
  run "$fmsynth" --n 200 --outliers 0.3 --mask mask.txt --seed 9; expect_code 0
  [ "$(grep -vc '^#' out.txt)" -eq 200 ] || fail "not 200 matches"
  [ "$(grep -c '^0$' mask.txt)" -eq 60 ] || fail "mask does not mark 60 outliers"
  "$fmsynth" --n 50 --seed 9 > a.txt; "$fmsynth" --n 50 --seed 9 > b.txt
  cmp -s a.txt b.txt || fail "same seed, different output"
  run "$fmsynth" --pan 180; expect_code 1; expect_err "do not overlap"
  run "$fmsynth" --baseline-x 0 --baseline-y 0 --baseline-z 0; expect_code 1; expect_err "camera centres coincide"
  run "$fmsynth" --focal 1e-6; expect_code 1; expect_err "use a larger focal length"
  run "$fmsynth" --F /no/such/dir/F.txt; expect_code 4
  expect_err "fmsynth: error: /no/such/dir/F.txt: cannot write: No such file or directory"; expect_no_stdout ;;
mask)
  # One 0/1 line per match in input order: the robust methods find the
  # outliers fmsynth put in (at most 2 of 200 misclassified), the others
  # mark every match as an inlier.
  "$fmsynth" --n 200 --outliers 0.3 --sigma 0.5 --seed 9 --mask truth.txt > m.txt
  for method in ransac lmeds m-estimator; do
    run "$fmatrix" --method "$method" --mask est.txt m.txt; expect_code 0
    [ "$(wc -l < out.txt)" -eq 3 ] || fail "$method: F is not printed with --mask"
    [ "$(grep -cxE '[01]' est.txt)" -eq 200 ] && [ "$(wc -l < est.txt)" -eq 200 ] ||
      fail "$method: the mask is not 200 lines of 0 or 1"
    wrong=$(paste -d ' ' truth.txt est.txt | awk '$1 != $2 { d++ } END { print d + 0 }')
    [ "$wrong" -le 2 ] || fail "$method: $wrong of 200 matches misclassified"
  done
  # The same mask as the JSON's inliers, in input order.
  "$fmatrix" --method lmeds --json --mask est.txt m.txt > j.json || fail "lmeds --json failed"
  tr '\n' ',' < est.txt | sed 's/,$//; s/,/, /g' > est.flat
  grep -qF "\"inliers\": [$(cat est.flat)]," j.json || fail "--mask differs from the JSON inliers"
  grep -qF "\"inlier_count\": $(grep -c 1 est.txt)," j.json || fail "inlier_count differs from the mask"
  run "$fmatrix" --method 8point --mask all.txt m.txt; expect_code 0
  [ "$(grep -cx 1 all.txt)" -eq 200 ] || fail "8point does not mark all 200 matches as inliers"
  # Comments and blank lines are not matches: one line per match still.
  { echo "# header"; echo; grep -v '^#' m.txt; } > commented.txt
  run "$fmatrix" --method 8point --mask all2.txt commented.txt; expect_code 0
  cmp -s all.txt all2.txt || fail "comments change the mask"
  # Write errors are exit 4 with the reason, and F is not printed.
  run "$fmatrix" --mask /dev/full m.txt
  expect_code 4; expect_err "fmatrix: error: /dev/full: cannot write: No space left on device"
  [ ! -s out.txt ] || fail "F printed although its mask could not be written"
  run "$fmatrix" --mask no/such/dir/mask.txt m.txt
  expect_code 4; expect_err "fmatrix: error: no/such/dir/mask.txt: cannot write: No such file or directory"
  # A failed estimate writes no mask.
  matches 5 '10*i, i*i, 3*i, 7' > five.txt
  run "$fmatrix" --mask none.txt five.txt; expect_code 1
  [ ! -e none.txt ] || fail "a failed estimate wrote a mask"
  run "$fmatrix" --mask= m.txt; expect_code 2; expect_err "option --mask needs a file name"
  "$fmatrix" --mask=a.txt m.txt > /dev/null && "$fmatrix" --mask b.txt m.txt > /dev/null || fail "--mask failed"
  cmp -s a.txt b.txt || fail "--mask=FILE and --mask FILE differ" ;;
robust-json)
  # The robust outputs in the JSON and the --verbose summary.
  "$fmsynth" --n 100 --outliers 0.3 --sigma 0.5 --seed 4 > m.txt
  for method in ransac lmeds; do
    run "$fmatrix" --json --method "$method" m.txt; expect_code 0
    for key in '"inliers": [' '"weights": [' '"warning": ""'; do
      grep -qF -- "$key" out.txt || fail "$method: JSON lacks $key"
    done
    grep -qE '"sigma": [0-9.e-]+,' out.txt || fail "$method: sigma is not a number"
    grep -qE '"samples": [1-9][0-9]*,' out.txt || fail "$method: no samples counted"
    grep -qE '"degenerate_samples": [0-9]+,' out.txt || fail "$method: no degenerate_samples"
    grep -qE '"stop_reason": "[a-z]' out.txt || fail "$method: no stop_reason"
    grep -qE '"inlier_count": (6[5-9]|7[0-5]),' out.txt || fail "$method: inlier_count not about 70"
    awk '{ o += gsub(/[[{]/, "&"); c += gsub(/[]}]/, "&") } END { exit o != c }' out.txt || fail "unbalanced JSON"
    ! grep -qiE '(^|[^a-z])(nan|inf)([^a-z]|$)' out.txt || fail "non-finite number in JSON"
    # Weights are the 0/1 inlier flags of these methods.
    w=$(grep -F '"weights": ' out.txt | sed 's/.*: \[//; s/\],$//; s/\.0*//g')
    i=$(grep -F '"inliers": ' out.txt | sed 's/.*: \[//; s/\],$//')
    [ "$w" = "$i" ] || fail "$method: weights differ from the inliers"
    run "$fmatrix" --verbose --method "$method" m.txt; expect_code 0
    expect_err "fmatrix: inliers "
    expect_err " of 100, sigma "
    expect_err " subsamples drawn, "
    expect_err ", stopped: "
  done
  run "$fmatrix" --json --method lmeds m.txt
  grep -qF '"stop_reason": "every subsample of eq. (30) drawn"' out.txt || fail "lmeds: wrong stop_reason"
  # Beyond LMedS's breakdown point: F with a warning on stderr, exit 0, and
  # the same warning in the JSON; a plane's matches: no F, exit 1.
  "$fmsynth" --n 300 --outliers 0.6 --sigma 0.5 --seed 0 > far.txt
  run "$fmatrix" --method lmeds --seed 7 far.txt; expect_code 0
  expect_err "fmatrix: warning: far.txt: "
  expect_err "breakdown point of LMedS"
  run "$fmatrix" --json --method lmeds --seed 7 far.txt; expect_code 0
  grep -qF '"warning": "the median residual' out.txt || fail "lmeds: no warning in the JSON"
  "$fmsynth" --n 100 --sigma 0.5 --depth-min 5 --depth-max 5.000001 > plane.txt
  for method in ransac lmeds; do
    run "$fmatrix" --method "$method" plane.txt; expect_code 1
    expect_err "all fit one homography"
    [ ! -s out.txt ] || fail "$method: an F for matches on one plane"
  done
  # The M-estimator: weights w(r / sigma) in [0, 1], no subsamples.
  run "$fmatrix" --json --method m-estimator m.txt; expect_code 0
  grep -qF '"samples": 0,' out.txt || fail "m-estimator drew subsamples"
  grep -F '"weights": ' out.txt | grep -qE '0\.[0-9]' || fail "m-estimator: no fractional weight"
  # The linear methods: all inliers, weight 1, sigma null, no sampling.
  run "$fmatrix" --json --method 8point m.txt; expect_code 0
  for key in '"inlier_count": 100,' '"sigma": null,' '"samples": 0,' \
             '"degenerate_samples": 0,' '"stop_reason": "",' '"warning": "",'; do
    grep -qF -- "$key" out.txt || fail "8point: JSON lacks $key"
  done
  ! grep -F '"inliers": ' out.txt | grep -qF '0' || fail "8point: an outlier in the mask"
  run "$fmatrix" --verbose --method 8point m.txt; expect_code 0
  ! grep -qF "inliers" err.txt || fail "8point: --verbose reports inliers" ;;
option-not-read)
  # An option the chosen method does not read is refused (exit 2, no F),
  # naming the methods that read it; the same option with such a method
  # is accepted.
  "$fmsynth" --n 40 --seed 3 --sigma 0.5 > m.txt
  run "$fmatrix" --criterion reprojection m.txt; expect_code 2; expect_no_stdout
  expect_err "fmatrix: error: option --criterion is not read by method ransac, only by nonlinear (choose one with --method)"
  run "$fmatrix" --method 8point --seed 4 m.txt; expect_code 2
  expect_err "option --seed is not read by method 8point, only by lmeds, ransac and ransac-affine"
  run "$fmatrix" --normalization affine m.txt; expect_code 2
  expect_err "only by 7point, 8point, 8point-fixed, rank2, nonlinear and m-estimator"
  run "$fmatrix" --method lmeds --threshold=2 m.txt; expect_code 2; expect_err "only by ransac"
  # The order of --method and the option does not matter.
  run "$fmatrix" --criterion reprojection --method nonlinear m.txt; expect_code 0
  run "$fmatrix" --method m-estimator --weight huber --inlier-sigmas 3 m.txt; expect_code 0
  # --help says which methods read an option.
  "$fmatrix" --help | tr '\n' ' ' | tr -s ' ' | grep -qF "Read by methods: nonlinear." ||
    fail "--help does not list the methods of --criterion" ;;
batch)
  # One JSON line per pair in list order, the same as --json of each pair
  # on its own (but the timing); failures on their own line; the largest
  # exit status.
  for k in 1 2 3 4 5; do
    "$fmsynth" --n 60 --sigma 0.5 --outliers 0.2 --seed $k > p$k.txt
  done
  printf '# pairs\np1.txt\n\np2.txt --method 8point\nmissing.txt\np3.txt --method 8point --seed 2\np4.txt --threshold=1\n  p5.txt\n' > list.txt
  run "$fmatrix" --batch list.txt --threads 2; expect_code 3
  [ "$(wc -l < out.txt)" -eq 6 ] || fail "$(wc -l < out.txt) lines for 6 pairs"
  untimed() { sed 's/"timing": {[^}]*}//; s/"threads": [0-9]*//'; }
  line() { sed -n "$1p" out.txt; }
  # --json's lines joined: indentation dropped, a space after a comma.
  joined() { awk '{ sub(/^ +/, ""); printf "%s%s", $0, (/,$/ ? " " : "") } END { print "" }'; }
  for spec in "1:p1.txt" "2:p2.txt --method 8point" "5:p4.txt --threshold=1" "6:p5.txt"; do
    at=${spec%%:*} args=${spec#*:}
    "$fmatrix" --json $args | joined | untimed > a.txt
    line "$at" | sed 's/^{"file": "[^"]*", "exit_status": 0, /{/' | untimed > b.txt
    cmp -s a.txt b.txt || fail "line $at differs from --json of $args: $(diff a.txt b.txt | head -3)"
  done
  line 3 | grep -qF '{"file": "missing.txt", "exit_status": 3, "error": "missing.txt: cannot open' || fail "line 3: $(line 3)"
  line 4 | grep -qF '{"file": "p3.txt", "exit_status": 2, "error": "option --seed is not read by method 8point' || fail "line 4: $(line 4)"
  # Standard input, and one thread, give the same lines.
  untimed < out.txt > all.txt
  "$fmatrix" --batch - < list.txt | untimed > stdin.txt
  cmp -s all.txt stdin.txt || fail "--batch - differs from --batch FILE"
  # A failed estimate is exit status 1, on its own line.
  matches 5 '"1 2 3 4"' > few.txt
  printf 'p1.txt\nfew.txt\n' > list2.txt
  run "$fmatrix" --batch list2.txt; expect_code 1
  sed -n 2p out.txt | grep -qF '"exit_status": 1, "error": "method' || fail "few.txt: $(sed -n 2p out.txt)"
  # Lines that cannot be written are status 4, whatever the pairs'.
  if [ -w /dev/full ]; then
    "$fmatrix" --batch list2.txt > /dev/full 2> err.txt; code=$?
    [ "$code" -eq 4 ] || fail "--batch to /dev/full: exit $code, expected 4"
    grep -qF "cannot write" err.txt || fail "--batch to /dev/full: $(cat err.txt)"
  fi
  # Bad command lines.
  run "$fmatrix" --batch list.txt p1.txt; expect_code 2; expect_err "--batch takes its files from the list"
  run "$fmatrix" --batch list.txt --batch list2.txt; expect_code 2; expect_err "option --batch given twice"; expect_no_stdout
  # Bytes that are not UTF-8 in a list: still JSON.
  printf 'p1.txt --method \377\nno\377ne.txt\ncaf\303\251.txt\n' > latin.txt
  run "$fmatrix" --batch latin.txt; expect_code 3
  python3 -c 'import json, sys
lines = [json.loads(l.decode("utf-8")) for l in open(sys.argv[1], "rb")]
assert [l["file"] for l in lines] == ["p1.txt", "no\ufffdne.txt", "caf\u00e9.txt"], lines' out.txt || fail "--batch JSON of non-UTF-8 bytes: $(cat out.txt)"
  cp p1.txt own.txt
  run "$fmatrix" --mask own.txt own.txt; expect_code 2; expect_err "is also an input"
  cmp -s p1.txt own.txt || fail "--mask overwrote its input"
  ln -sf own.txt link.txt
  run "$fmatrix" --mask link.txt own.txt; expect_code 2; expect_err "is also an input"
  run "$fmatrix" --mask - own.txt; expect_code 2; expect_err "not '-'"; expect_no_stdout
  run "$fmatrix" --covariances - - < own.txt; expect_code 2; expect_err "cannot both come from standard input"
  run "$fmsynth" --F same.txt --mask same.txt; expect_code 2; expect_err "name one file"
  run "$fmatrix" --batch nolist.txt; expect_code 3; expect_err "nolist.txt: cannot read the list"
  printf 'p1.txt\np1.txt\0junk\n' > nul.txt
  run "$fmatrix" --batch nul.txt; expect_code 3; expect_err "nul.txt:2: NUL byte: not a text list"; expect_no_stdout
  run "$fmatrix" --batch /; expect_code 3; expect_err "/: cannot read the list"
  # An endless line (it was read whole: gigabytes, then a hang).
  run "$fmatrix" --batch /dev/zero; expect_code 3; expect_err "/dev/zero:1: line longer than 65536 bytes"; expect_no_stdout
  printf -- '-\n' > dash.txt
  run "$fmatrix" --batch dash.txt; expect_code 2
  grep -qF '"error": "a pair'"'"'s matches come from a file, not from standard input"' out.txt || fail "'-' in a list: $(cat out.txt)"
  printf 'p1.txt --json\n' > list3.txt
  run "$fmatrix" --batch list3.txt; expect_code 2
  grep -qF "'--json' is no estimation option" out.txt || fail "--json in a line: $(cat out.txt)" ;;
batch-parallel)
  # GNU parallel splits a list over jobs (here local ones, as --sshlogin
  # does over machines): the same lines, in the same order, as one run.
  command -v parallel > /dev/null || fail "GNU parallel is not installed (apt-get install parallel)"
  for k in 1 2 3 4 5 6 7; do
    "$fmsynth" --n 50 --sigma 0.5 --outliers 0.2 --seed $k > p$k.txt
  done
  printf 'p%s.txt\n' 1 2 3 4 5 6 7 > list.txt
  echo 'p1.txt --method 8point' >> list.txt
  untimed() { sed 's/"timing": {[^}]*}//'; }
  "$fmatrix" --batch list.txt | untimed > one.txt || fail "--batch failed"
  parallel --will-cite --pipe -N 3 -k -j 3 "$fmatrix" --batch - < list.txt | untimed > par.txt ||
    fail "parallel failed"
  [ "$(wc -l < par.txt)" -eq 8 ] || fail "parallel gave $(wc -l < par.txt) lines"
  cmp -s one.txt par.txt || fail "parallel --pipe differs from one --batch run" ;;
example-outliers)
  # The README's first example: the bundled matches with false ones are
  # fmsynth's, as their header says; the default method finds every planted
  # inlier and few of the false matches, and its inliers fit within the
  # noise.
  ex=$src/examples
  args=$(sed -n '1s/^# fmsynth (libfm) [0-9.]*: //p' "$ex/outliers.matches")
  "$fmsynth" $args --mask planted.txt > m.txt || fail "fmsynth $args failed"
  cmp -s m.txt "$ex/outliers.matches" || fail "examples/outliers.matches is not fmsynth $args"
  cmp -s planted.txt "$ex/outliers.mask" || fail "examples/outliers.mask is not fmsynth's mask"
  run "$fmatrix" --verbose --mask found.txt "$ex/outliers.matches"; expect_code 0
  [ "$(paste -d ' ' found.txt planted.txt | grep -c '^0 1$')" -eq 0 ] || fail "a planted inlier was missed"
  [ "$(paste -d ' ' found.txt planted.txt | grep -c '^1 0$')" -le 3 ] || fail "more than 3 false matches taken as inliers"
  expect_err "fmatrix: inliers 142 of 200"
  grep -E 'sampson distance of the inliers \(px\): mean [0-9.]+, rms 0\.[3-6]' err.txt > /dev/null ||
    fail "the inliers' Sampson RMS is not about the noise: $(grep inliers err.txt)" ;;
uncertainty)
  # The covariances of F and of the epipoles in the JSON, the ellipses with
  # --verbose, an epipole at infinity, and the refusal of a linear method.
  "$fmsynth" --n 100 --sigma 1 --seed 3 --baseline-x 0.15 --baseline-z 1 > m.txt
  for kind in analytic statistical; do
    runs=""
    [ $kind = statistical ] && runs="--uncertainty-runs 50"
    run "$fmatrix" --json --method nonlinear --uncertainty $kind $runs m.txt
    expect_code 0
    for key in "\"uncertainty\": {" "\"method\": \"$kind\"" '"F": {"covariance": [' \
               '"image1": {"status": "finite", "covariance": [[' \
               '"image2": {"status": "finite", "covariance": [[' \
               '"homogeneous_covariance": [[' '"ellipse": {"probability": 0.95'; do
      grep -qF -- "$key" out.txt || fail "$kind: JSON lacks $key"
    done
    awk '{ o += gsub(/[[{]/, "&"); c += gsub(/[]}]/, "&") } END { exit o != c }' out.txt || fail "unbalanced JSON"
    ! grep -qiE '(^|[^a-z])(nan|inf)([^a-z]|$)' out.txt || fail "non-finite number in JSON"
  done
  run "$fmatrix" --verbose --method nonlinear --uncertainty analytic m.txt; expect_code 0
  expect_err "fmatrix: uncertainty analytic, sigma "
  expect_err "fmatrix: e1 95 % ellipse: centre ("
  run "$fmatrix" --json --uncertainty analytic m.txt; expect_code 0
  grep -qF '"uncertainty": {' out.txt || fail "ransac: no uncertainty"
  run "$fmatrix" --json m.txt; expect_code 0
  grep -qF '"uncertainty": null,' out.txt || fail "uncertainty not null by default"
  "$fmsynth" --n 60 --sigma 1 --seed 3 --baseline-x 1 --baseline-y 0 --baseline-z 0 \
    --pan 0 --tilt 0 --roll 0 > side.txt
  run "$fmatrix" --json --method nonlinear --uncertainty analytic side.txt; expect_code 0
  grep -qE '"image1": \{"status": "(near-infinity|at-infinity)", "covariance": null' out.txt ||
    fail "sideways: epipole 1 not reported at infinity"
  run "$fmatrix" --verbose --method nonlinear --uncertainty analytic side.txt; expect_code 0
  expect_err "no bounded ellipse"
  run "$fmatrix" --method 8point --uncertainty analytic m.txt; expect_code 2
  expect_err "uncertainty 'analytic' needs a method that minimises a criterion"
  run "$fmatrix" --uncertainty-runs 5 m.txt; expect_code 2
  # The runs are read only by uncertainty statistical, which reads the seed
  # with every method.
  run "$fmatrix" --uncertainty-runs 50 m.txt; expect_code 2
  expect_err "option --uncertainty-runs is not read with these settings"
  run "$fmatrix" --method 8point --uncertainty statistical --uncertainty-runs 20 --seed 4 m.txt
  expect_code 0 ;;
fdiff)
  # Lines y2 = y1 and y2 = y1 + 2.5: every distance is 2.5 px.
  fdiff="$bin/fdiff"
  printf '0 0 0\n0 0 1\n0 -1 0\n' > a.txt
  printf '# shifted\n0 0 0\n0 0 -2\n0 2 5\n' > b.txt
  run "$fdiff" --width 640 --height 480 --samples 1000 a.txt b.txt; expect_code 0
  read -r mean spread max < out.txt
  awk -v m="$mean" -v s="$spread" -v x="$max" 'BEGIN { exit !(m > 2.4999999 && m < 2.5000001 && s < 1e-6 && x < 2.5000001) }' ||
    fail "fdiff of shifted rows: $(cat out.txt)"
  # Symmetric to the last digit, one matrix from stdin, and JSON.
  run "$fdiff" --width 640 --height 480 --width2 500 b.txt - < a.txt; cp out.txt ba.txt
  run "$fdiff" --width=640 --height=480 --width2=500 a.txt b.txt
  cmp -s out.txt ba.txt || fail "fdiff is not symmetric: $(cat out.txt) vs $(cat ba.txt)"
  run "$fdiff" --json --width 640 --height 480 --seed 3 a.txt b.txt; expect_code 0
  for key in '"fdiff": 2.5' '"spread": ' '"samples": 50000,' '"seed": 3,' '"size2": [640, 480]'; do
    grep -qF -- "$key" out.txt || fail "fdiff --json lacks $key: $(cat out.txt)"
  done
  # The truth of a synthetic scene against its 8-point estimate.
  "$fmsynth" --sigma 1 --F true.txt | "$fmatrix" --method 8point > est.txt
  run "$fdiff" --width 640 --height 480 true.txt est.txt; expect_code 0
  awk '{ exit !($1 > 0.05 && $1 < 10) }' out.txt || fail "fdiff of an estimate: $(cat out.txt)"
  # Bad command lines and inputs.
  run "$fdiff" a.txt b.txt; expect_code 2; expect_err "fdiff: error: the size of image 1 is needed"
  run "$fdiff" --width 640 --height 0 a.txt b.txt; expect_code 2; expect_err "--height needs a positive number"
  run "$fdiff" --width 640 --height 480 --samples 1.5 a.txt b.txt; expect_code 2; expect_err "--samples needs an integer"
  for size in 0x10 ' 640' inf nan; do
    run "$fdiff" --width "$size" --height 480 a.txt b.txt; expect_code 2; expect_err "--width needs a positive number"
  done
  printf '1e-7 1e-6 1e-3\n5e-6 1e-6 -2e-2\n-3e-3 2e-2 1\n' > c.txt
  run "$fdiff" --width 1.7e308 --height 1.7e308 a.txt c.txt; expect_code 2; expect_err "the image sizes are too large"; expect_no_stdout
  run "$fdiff" --width 640 --height 480 --seed -1 a.txt b.txt; expect_code 2; expect_err "--seed needs an integer"
  run "$fdiff" --width 640 --height 480 a.txt; expect_code 2; expect_err "two files of F are needed"
  run "$fdiff" --width 640 --height 480 - - < a.txt; expect_code 2; expect_err "only one of the two"
  run "$fdiff" --width 640 --height 480 --bogus a.txt b.txt; expect_code 2; expect_err "unknown option '--bogus'"
  printf '1 2 3\n4 5 6\n' > short.txt
  run "$fdiff" --width 640 --height 480 a.txt short.txt; expect_code 3; expect_err "fdiff: error: short.txt: 2 rows, but F has 3"
  printf '1 2 3\n4 nan 6\n7 8 9\n' > nan.txt
  run "$fdiff" --width 640 --height 480 a.txt nan.txt; expect_code 3; expect_err "fdiff: error: nan.txt:2: "
  printf '0 0 0\n0 0 0\n0 0 0\n' > zero.txt
  run "$fdiff" --width 640 --height 480 a.txt zero.txt; expect_code 1; expect_err "fdiff: error: zero.txt: F is zero"
  expect_no_stdout
  # Lines y = -1000 never cross image 2.
  printf '0 0 0\n0 0 1\n0 0 1000\n' > away.txt
  run "$fdiff" --width 640 --height 480 a.txt away.txt; expect_code 1; expect_err "never cross the other image"
  run "$fdiff" --width 640 --height 480 a.txt missing.txt; expect_code 3; expect_err "missing.txt: cannot open" ;;
fmscore)
  # A true F scores its noise-free matches at 0; shifted rows score 2.5.
  fmscore="$bin/fmscore"
  "$fmsynth" --n 30 --F true.txt > clean.txt
  run "$fmscore" true.txt clean.txt; expect_code 0
  [ "$(grep -vc '^#' out.txt)" -eq 30 ] || fail "not one line per match"
  grep -qF '# per match (x2^T F x1 = 0; pixels but algebraic): algebraic symmetric sampson max-epipolar' out.txt || fail "no header: $(head -1 out.txt)"
  awk '!/^#/ { for (i = 1; i <= 4; i++) if ($i > 1e-6 || $i < -1e-6) bad = 1 } END { exit bad }' out.txt || fail "true F: nonzero distances"
  printf '0 0 0\n0 0 -2\n0 2 5\n' > b.txt
  printf '10 20 30 22.5\n# comment\n100 200 50 202.5\n5 5 5 5\n' > m.txt
  run "$fmscore" --summary b.txt m.txt; expect_code 0
  grep -qF 'distance mean rms median max (3 matches; algebraic: of |x2^T F x1|)' out.txt || fail "summary header: $(cat out.txt)"
  # Two matches on their lines, one 2.5 px off in each image.
  grep -qE '^max-epipolar 0\.833333 1\.44338 0 2\.5$' out.txt || fail "max-epipolar: $(cat out.txt)"
  grep -qE '^symmetric 0\.833333 1\.44338 0 2\.5$' out.txt || fail "symmetric: $(cat out.txt)"
  grep -qE '^sampson 0\.589256 1\.02062 0 1\.76777$' out.txt || fail "sampson: $(cat out.txt)"
  run "$fmscore" --json b.txt - < m.txt; expect_code 0
  for key in '"n": 3,' '"max_epipolar": {"mean": 0.83333333333333' '"median": 0,'; do
    grep -qF -- "$key" out.txt || fail "--json lacks $key: $(cat out.txt)"
  done
  grep -qE '"max_epipolar": .*"per_match": \[0, 0, 2\.(5|49999999999999)' out.txt || fail "--json: max-epipolar per match"
  # The same names as fmatrix --json.
  run "$fmatrix" --json --method 8point clean.txt; expect_code 0
  for name in algebraic symmetric sampson max_epipolar; do
    grep -qF "\"$name\": {\"mean\": " out.txt || fail "fmatrix --json lacks $name"
  done
  # Bad command lines and inputs.
  run "$fmscore"; expect_code 2; expect_err "the file of F is needed"
  run "$fmscore" - < m.txt; expect_code 2; expect_err "cannot both come from standard input"
  run "$fmscore" --bogus b.txt m.txt; expect_code 2; expect_err "unknown option '--bogus'"
  run "$fmscore" b.txt m.txt m.txt; expect_code 2; expect_err "more than one matches file"
  run "$fmscore" --json=1 b.txt m.txt; expect_code 2; expect_err "takes no value"
  run "$fmscore" --json --summary b.txt m.txt; expect_code 2; expect_err "do not go together"; expect_no_stdout
  printf '# nothing\n' > empty.txt
  run "$fmscore" b.txt empty.txt; expect_code 3; expect_err "fmscore: error: empty.txt: no matches to score"; expect_no_stdout
  printf '1 2 3\n' > short.txt
  run "$fmscore" short.txt m.txt; expect_code 3; expect_err "short.txt: 1 rows, but F has 3"
  printf '1 2 3 4\n4 5\n' > bad.txt
  run "$fmscore" b.txt bad.txt; expect_code 3; expect_err "fmscore: error: bad.txt:2: "
  printf '1 2 inf 4\n' > inf.txt
  run "$fmscore" b.txt inf.txt; expect_code 3; expect_err "fmscore: error: inf.txt:1: "
  printf '0 0 0\n0 0 0\n0 0 0\n' > zero.txt
  run "$fmscore" zero.txt m.txt; expect_code 1; expect_err "F is zero"; expect_no_stdout
  run "$fmscore" b.txt missing.txt; expect_code 3; expect_err "missing.txt: cannot open"
  # Far matches: statistics without overflow, and no NaN taken for a number.
  printf '1e100 1e100 -1e100 1e100\n1 2 3 4\n' > far.txt
  run "$fmscore" --summary true.txt far.txt; expect_code 0
  grep -qE '^algebraic [0-9.e+]+ [0-9.e+]+ ' out.txt && ! grep -qE 'inf|nan' out.txt || fail "far matches: $(cat out.txt)"
  printf '1e160 1e160 -1e160 1e160\n1 2 3 4\n' > farther.txt
  run "$fmscore" --summary true.txt farther.txt; expect_code 3; expect_err "farther.txt: match 1: its algebraic distance overflows"; expect_no_stdout ;;
gric)
  # The degeneracy diagnosis in the JSON, the summary and the warning.
  "$fmsynth" --n 100 --sigma 0.5 --seed 3 > general.txt
  run "$fmatrix" --json general.txt; expect_code 0
  grep -qE '"gric": \{"F": [0-9.e+]+, "homography": [0-9.e+]+, "sigma": [0-9.e+-]+, "preferred": "F"\},' out.txt || fail "general: $(grep gric out.txt)"
  [ ! -s err.txt ] || fail "general: stderr: $(cat err.txt)"
  "$fmsynth" --n 100 --sigma 0.5 --depth-min 5 --depth-max 5.000001 > plane.txt
  run "$fmatrix" --json --method 8point plane.txt; expect_code 0
  grep -qF '"preferred": "homography"}' out.txt || fail "plane: $(grep gric out.txt)"
  grep -qF '"warning": "the inliers are explained as well by one homography' out.txt || fail "plane: no warning in the JSON"
  expect_err "fmatrix: warning: plane.txt: the inliers are explained as well by one homography (GRIC "
  run "$fmatrix" --verbose --method 8point plane.txt; expect_code 0
  expect_err "the matches are better explained by a homography"
  run "$fmatrix" --verbose general.txt; expect_code 0
  expect_err "fmatrix: GRIC F "
  expect_err "the matches are better explained by F"
  # Too few matches to compare: null scores, no preference.
  "$fmsynth" --n 7 --sigma 0.5 --seed 3 > seven.txt
  run "$fmatrix" --json --method 7point seven.txt; expect_code 0
  grep -qF '"gric": {"F": null, "homography": null, "sigma": null, "preferred": "F"},' out.txt || fail "7 matches: $(grep gric out.txt)"
  run "$fmatrix" --verbose --method 7point seven.txt; expect_code 0
  expect_err "fmatrix: GRIC: F and a homography not compared"
  ! grep -q "GRIC F nan" err.txt || fail "7 matches: GRIC printed as nan" ;;
reconstruct)
  # Cameras and points in the JSON, the same points as text; every point of
  # a clean scene in front of both cameras at a finite distance.
  "$fmsynth" --n 30 --sigma 0.5 --seed 4 > m.txt
  run "$fmatrix" --reconstruct --json m.txt; expect_code 0
  python3 - out.txt <<'PY' || fail "reconstruction JSON"
import json, sys
r = json.load(open(sys.argv[1]))["reconstruction"]
assert r["triangulation"] == "optimal"
assert len(r["P1"]) == 3 and len(r["P2"][0]) == 4
assert len(r["points"]) == 30 and len(r["points"][0]) == 4
assert len(r["reprojection_errors"]) == 30 and r["flags"] == [0] * 30
assert r["behind"] == 0 and r["at_infinity"] == 0
assert 0.1 < r["mean_reprojection_error"] < 1
PY
  run "$fmatrix" --reconstruct --triangulation linear m.txt; expect_code 0
  [ "$(grep -vc '^#' out.txt)" -eq 30 ] || fail "30 point lines expected"
  grep -qF '# projective reconstruction, triangulation linear' out.txt ||
    fail "no header"
  # The reconstruction of affine cameras' matches by method affine.
  "$fmsynth" --n 30 --sigma 0.5 --seed 4 --projection orthographic > a.txt
  run "$fmatrix" --method affine --reconstruct a.txt; expect_code 0
  # A failed reconstruction names the file, as a failed estimate does.
  awk '!/^#/ { printf "%.17g %.17g %.17g %.17g\n", $1 + 1e8, $2 + 1e8, $3 + 1e8, $4 + 1e8 }' m.txt > far.txt
  run "$fmatrix" --reconstruct far.txt; expect_code 1
  expect_err "fmatrix: error: far.txt: the reconstruction failed (degenerate configuration)"; expect_no_stdout
  # Bad command lines.
  run "$fmatrix" --triangulation optimal m.txt; expect_code 2
  expect_err "--triangulation goes with --reconstruct"
  run "$fmatrix" --reconstruct --triangulation fast m.txt; expect_code 2
  expect_err "--triangulation takes linear, iterative, nonlinear or optimal"
  expect_no_stdout
  run "$fmatrix" --reconstruct --triangulation; expect_code 2
  # Too few matches: no reconstruction, exit 1.
  head -5 m.txt > few.txt
  run "$fmatrix" --reconstruct few.txt; expect_code 1
  expect_no_stdout ;;
affine)
  # Affine cameras: the affine form, its inliers among outliers.
  "$fmsynth" --n 100 --seed 2 --projection weak-perspective --outliers 0.3 > w.txt
  run "$fmatrix" --method ransac-affine --json w.txt; expect_code 0
  python3 - out.txt <<'PY' || fail "ransac-affine JSON"
import json, sys
d = json.load(open(sys.argv[1]))
F = d["F"]
assert F[0][0] == F[0][1] == F[1][0] == F[1][1] == 0
assert d["method"] == "ransac-affine" and d["inlier_count"] == 70
PY
  run "$fmatrix" --method affine w.txt; expect_code 0
  "$fmsynth" --n 3 --seed 2 --projection orthographic > three.txt
  run "$fmatrix" --method affine three.txt; expect_code 1
  expect_err "method 'affine' needs at least 4 matches, got 3"
  "$fmsynth" --projection orthographic --pan 0 --tilt 0 > none.txt
  [ $? -eq 1 ] || fail "fmsynth: affine cameras of one direction" ;;
*)
  fail "unknown case" ;;
esac
echo "ok [$case]"
