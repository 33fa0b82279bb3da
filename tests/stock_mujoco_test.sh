#!/usr/bin/env bash
# Every bundled model loads in stock MuJoCo (mujoco-compile from
# libmujoco-samples): finwing's configuration is standard MJCF.
set -euo pipefail
SOURCE=$1
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
for f in "$SOURCE"/models/*.xml; do
  mujoco-compile "$f" "$TMP/$(basename "$f" .xml).mjb" >/dev/null
  test -s "$TMP/$(basename "$f" .xml).mjb"
done
