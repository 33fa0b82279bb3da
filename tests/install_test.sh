#!/usr/bin/env bash
# cmake --install into a temporary prefix, then build and run a program that
# uses find_package(finwing), built with the compiler and sanitizer flags of
# BUILD (a sanitized libfinwing needs a sanitized program).
#   install_test.sh BUILD SOURCE [CXX [FLAGS]]
set -euo pipefail
BUILD=$1
SOURCE=$2
CXX_COMPILER=${3:-c++}
FLAGS=${4:-}
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
cmake --install "$BUILD" --prefix "$TMP/prefix" >/dev/null
cmake -S "$SOURCE/tests/install_consumer" -B "$TMP/consumer" \
  -DCMAKE_PREFIX_PATH="$TMP/prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$CXX_COMPILER" -DCMAKE_CXX_FLAGS="$FLAGS" \
  -DCMAKE_EXE_LINKER_FLAGS="$FLAGS" >/dev/null
cmake --build "$TMP/consumer" >/dev/null
LD_LIBRARY_PATH="$TMP/prefix/lib:${LD_LIBRARY_PATH:-}" \
  "$TMP/consumer/consumer" "$TMP/prefix/share/finwing/models/bench_three_foils.xml"
test -x "$TMP/prefix/bin/finwing"
