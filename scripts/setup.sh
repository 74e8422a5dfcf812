#!/usr/bin/env bash
# Installs the Debian packages fieldcov needs, skipping those already present. Idempotent.
# --torch also installs PyTorch (python3-torch, large) for the DQN example (docs/python.md).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libtomlplusplus-dev libcli11-dev nlohmann-json3-dev libabsl-dev libeigen3-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libbox2d-dev libstb-dev libosmesa6-dev ffmpeg fonts-dejavu-core
  clang libclang-rt-14-dev
  python3-dev pybind11-dev python3-numpy python3-pytest python3-pandas
  libopenmpi-dev openmpi-bin
)
for arg in "$@"; do
  case "$arg" in
    --torch) packages+=(python3-torch) ;;
    *) echo "setup: unknown option '$arg' (known: --torch)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
