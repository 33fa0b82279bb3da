#!/usr/bin/env bash
# Installs what finwing needs and does nothing when it is all there:
#  - the Debian packages below;
#  - .venv/ at the repository root, with the Python packages pinned in
#    scripts/requirements.txt (MuJoCo's official wheel among them: its
#    headers and libmujoco are what CMake builds against).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)

PACKAGES=(
  build-essential cmake pkg-config make
  libeigen3-dev libcli11-dev nlohmann-json3-dev libtomlplusplus-dev
  libboost-dev libnlopt-cxx-dev libtbb-dev
  libopenmpi-dev openmpi-bin
  libosmesa6-dev libassimp-dev liblodepng-dev libtinyxml2-dev
  libavcodec-dev libavformat-dev libavutil-dev libswscale-dev ffmpeg
  libgtest-dev libgmock-dev libbenchmark-dev
  libssl-dev
  python3 python3-venv python3-dev
  clang-14 libclang-rt-14-dev clang-tidy-14 clang-format-14 cppcheck llvm-14
  ccache
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "install-deps: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The Python environment: made once, then brought to the pins whenever
# scripts/requirements.txt changes (its copy in .venv/ is the stamp).
VENV="$ROOT/.venv"
REQS="$ROOT/scripts/requirements.txt"
if [ ! -x "$VENV/bin/python" ]; then
  echo "install-deps: creating $VENV"
  python3 -m venv "$VENV"
fi
if ! cmp -s "$REQS" "$VENV/finwing-requirements.txt"; then
  echo "install-deps: installing the pinned Python packages into $VENV"
  "$VENV/bin/python" -m pip install -q --disable-pip-version-check \
    -r "$REQS"
  cp "$REQS" "$VENV/finwing-requirements.txt"
fi
