#!/usr/bin/env bash
# Rewrites the stored reference images of the rendering tests
# (tests/data/render/*.png) from the current build. Run it after a change
# that alters the pictures on purpose, look at the new images, commit them.
#   scripts/update-render-references.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
cmake --build "$BUILD" --target render_image_test -j"$(nproc)" >/dev/null
FINWING_UPDATE_REFERENCES=1 FINWING_MODELS="$PWD/models" \
  "$BUILD/tests/render_image_test" --gtest_filter='*Reference*'
git status --short tests/data/render
