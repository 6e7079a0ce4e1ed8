#!/usr/bin/env bash
# The documentation agrees with the options table: every option, its default
# and its allowed values appear in the man page and the --help of its tool
# (and the estimator's in libfm(3)); the man pages are lint-clean.
# Usage: docs_tests.sh LIST_OPTIONS BIN_DIR SOURCE_DIR
set -u
list=$1 bin=$2 src=$3
bad=0
fail() { echo "FAIL: $*" >&2; bad=1; }

"$bin/fmatrix" --help > fmatrix-help.txt || fail "fmatrix --help"
"$bin/fmsynth" --help > fmsynth-help.txt || fail "fmsynth --help"
# --help wraps lines: join them before searching.
tr '\n' ' ' < fmatrix-help.txt | tr -s ' ' > fmatrix-help.flat
tr '\n' ' ' < fmsynth-help.txt | tr -s ' ' > fmsynth-help.flat

count=0
while read -r table name default values; do
  count=$((count + 1))
  case $table in
    estimator) page=$src/man/fmatrix.1 help=fmatrix-help.flat ;;
    synth) page=$src/man/fmsynth.1 help=fmsynth-help.flat ;;
  esac
  # In the page: the flag as ".It Fl Fl NAME", the default and the values.
  grep -q "^\.It Fl Fl $name " "$page" || fail "$page lacks option --$name"
  awk -v n="$name" -v d="$default" -v v="$values" '
    $0 ~ "^\\.It Fl Fl " n " " { on = 1; next }
    on && /^\.It / { exit }
    on { text = text " " $0 }
    END {
      if (index(text, "default " d) == 0 && index(text, "default .Cm " d) == 0) {
        print "default"; exit 1 }
      if (index(text, v) == 0) { print "values"; exit 1 } }' "$page" > what.txt ||
    fail "$page: --$name does not state its $(cat what.txt) ($default; $values)"
  grep -qF -- "--$name " "$help" || fail "$help lacks --$name"
  grep -qF -- "(default $default; $values)" "$help" || fail "$help: --$name lacks its default/values"
  if [ "$table" = estimator ]; then
    grep -q "^\.It Cm $name\$" "$src/man/libfm.3" || fail "libfm.3 lacks option $name"
  fi
done < <("$list")
[ "$count" -gt 10 ] || fail "only $count options listed"

if command -v mandoc > /dev/null; then
  mandoc -Tlint -Wwarning "$src"/man/*.1 "$src"/man/*.3 || fail "mandoc -Tlint reports warnings"
else
  fail "mandoc is not installed (apt-get install mandoc)"
fi
[ $bad -eq 0 ] && echo "docs: $count options consistent, man pages lint-clean"
exit $bad
