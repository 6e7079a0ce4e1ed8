#!/usr/bin/env bash
# Installs the build tree into a temporary prefix, moves it (the package must
# be relocatable), then builds examples/embed.c against it with CMake's
# find_package (shared and static) and with pkg-config, and runs each.
# Also checks the shared library's ABI surface: SONAME and exported names.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR
set -eu
build=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$work/first" > /dev/null
mv "$work/first" "$work/moved"
prefix=$work/moved
lib=$(dirname "$(find "$prefix" -name 'libfmatrix.so.1' | head -1)")
[ -n "$lib" ] || fail "libfmatrix.so.1 not installed"
[ -f "$prefix/include/fmatrix/fmatrix.h" ] || fail "fmatrix.h not installed"
[ -f "$prefix/share/man/man1/fmatrix.1" ] || fail "fmatrix.1 not installed"
[ -x "$prefix/bin/fmatrix" ] || fail "fmatrix not installed"

# ABI: soname, and only fm_ names exported, never fm_init / fm_version.
objdump -p "$lib/libfmatrix.so" | grep -q 'SONAME *libfmatrix.so.1$' || fail "SONAME is not libfmatrix.so.1"
nm -D --defined-only "$lib/libfmatrix.so" | awk '$2 ~ /[TDRB]/ { print $3 }' > "$work/exports.txt"
[ -s "$work/exports.txt" ] || fail "no exported symbols"
! grep -qv '^fm_' "$work/exports.txt" || fail "exports outside fm_: $(grep -v '^fm_' "$work/exports.txt" | head)"
! grep -qxE 'fm_init|fm_version' "$work/exports.txt" || fail "exports fm_init or fm_version"

for kind in shared static; do
  static=$([ $kind = static ] && echo ON || echo OFF)
  cmake -S "$src/examples" -B "$work/cmake-$kind" -DCMAKE_PREFIX_PATH="$prefix" \
        -DEXAMPLE_STATIC=$static > "$work/log" 2>&1 || { cat "$work/log"; fail "find_package($kind) configure"; }
  cmake --build "$work/cmake-$kind" > "$work/log" 2>&1 || { cat "$work/log"; fail "find_package($kind) build"; }
  LD_LIBRARY_PATH=$lib "$work/cmake-$kind/embed" > "$work/out-$kind.txt" || fail "embed ($kind) failed"
  grep -q 'RMS Sampson distance' "$work/out-$kind.txt" || fail "embed ($kind) output"
done

export PKG_CONFIG_PATH=$lib/pkgconfig
[ "$(pkg-config --modversion fmatrix)" = "$("$prefix/bin/fmatrix" --version | awk '{print $3}')" ] || fail "pkg-config version"
cc -std=c99 -o "$work/embed-pc" "$src/examples/embed.c" $(pkg-config --cflags --libs fmatrix) || fail "pkg-config build"
LD_LIBRARY_PATH=$lib "$work/embed-pc" "$src/examples/scene.matches" > "$work/out-pc.txt" || fail "embed (pkg-config) failed"
grep -q '60 matches' "$work/out-pc.txt" || fail "embed (pkg-config) did not read the example"
cmp -s "$work/out-shared.txt" "$work/out-static.txt" || fail "shared and static results differ"
echo "install: find_package (shared, static) and pkg-config builds run from a moved prefix"
