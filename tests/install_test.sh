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

# The installed program on its own: the source tree (and the build inside
# it) hidden under an empty folder, only its Python environment (.venv/, the
# interpreter of the plots) left. It finds its models and plotting scripts
# in share/finwing, runs a bundled model and draws the Ch. 4 figures of a
# small optimization.
mkdir -p "$TMP/data" "$TMP/venv"
cp -r "$SOURCE/tests/bad_inputs/good/optimize" "$SOURCE/tests/bad_inputs/good/sweep" \
  "$TMP/data/"
run_installed() {
  # cart-fin runs its bundled model, found through share/finwing/models.
  "$TMP/prefix/bin/finwing" cart-fin --duration 7 --no-plots --quiet \
    --out "$TMP/cart_fin" >/dev/null
  "$TMP/prefix/bin/finwing" plot "$TMP/data/optimize" --sweep "$TMP/data/sweep" \
    --out "$TMP/plots" >/dev/null
}
export -f run_installed
export TMP SOURCE
if unshare -m true 2>/dev/null; then
  unshare -m bash -c '
    set -euo pipefail
    mount --bind "$SOURCE/.venv" "$TMP/venv"
    mount -t tmpfs none "$SOURCE"
    mkdir -p "$SOURCE/.venv"
    mount --bind "$TMP/venv" "$SOURCE/.venv"
    test ! -e "$SOURCE/CMakeLists.txt"
    run_installed'
else
  echo "install_test: no mount namespace here; the installed program runs" \
    "beside the source tree" >&2
  run_installed
fi
test -s "$TMP/plots/fig4_6_contours.png"
test -s "$TMP/cart_fin/cart_fin.json"
