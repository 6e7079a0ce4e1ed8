#!/usr/bin/env bash
# The ABI of libfmatrix against the committed baseline (libabigail):
# additions pass, an incompatible change fails unless the SOVERSION changed.
# Usage: abi_test.sh LIBRARY SOURCE_DIR        (the check)
#        abi_test.sh --update LIBRARY SOURCE_DIR (new baseline, on purpose,
#        from a RelWithDebInfo build: cmake --preset default)
set -u
update=0
if [ "$1" = --update ]; then update=1; shift; fi
lib=$1 src=$2
baseline="$src/tests/abi/libfmatrix.abi"
headers=()
for h in "$src"/libfm/fm_*.h "$src"/libfm/fmatrix.h; do headers+=(--hf "$h"); done
dump() { abidw --no-show-locs --no-corpus-path --no-comp-dir-path "${headers[@]}" --out-file "$1" "$lib"; }
if [ "$update" = 1 ]; then dump "$baseline"; echo "wrote $baseline"; exit; fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
dump "$work/current.abi" || { echo "FAIL: abidw could not read $lib" >&2; exit 1; }
abidiff --no-show-locs "$baseline" "$work/current.abi" > "$work/report.txt" 2>&1
code=$?
cat "$work/report.txt"
# abidiff's status is a bit field: 1 error, 2 usage, 4 a change, 8 an
# incompatible change.
if [ $((code & 3)) -ne 0 ]; then echo "FAIL: abidiff failed ($code)" >&2; exit 1; fi
if [ $((code & 8)) -ne 0 ]; then
  old=$(grep -o "soname='[^']*'" "$baseline" | head -1)
  new=$(grep -o "soname='[^']*'" "$work/current.abi" | head -1)
  if [ "$old" = "$new" ]; then
    echo "FAIL: incompatible ABI change with the same $new: change the SOVERSION (FM_VERSION_MAJOR) or restore the ABI" >&2
    exit 1
  fi
  echo "incompatible change, with a new SOVERSION ($old -> $new)"
fi
echo "ABI compatible with tests/abi/libfmatrix.abi"
