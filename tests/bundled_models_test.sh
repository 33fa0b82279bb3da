#!/usr/bin/env bash
# The bundled fish models are exactly what scripts/generate-models.sh makes.
set -euo pipefail
FINWING=$1
SOURCE=$2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
"$SOURCE/scripts/generate-models.sh" "$FINWING" "$TMP" 2>/dev/null
status=0
for f in "$TMP"/*.xml; do
  if ! diff -u "$SOURCE/models/$(basename "$f")" "$f"; then
    echo "models/$(basename "$f") differs from the generator's output"
    status=1
  fi
done
exit $status
