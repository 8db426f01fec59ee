#!/usr/bin/env bash
# Installs the Debian packages ObjIK needs that are missing (apt-get, quietly).
# Used by `make run` / `make test`; safe to run again (installs nothing then).
set -euo pipefail

PACKAGES=(
  cmake g++ make
  libmujoco-dev libmujoco-samples   # MuJoCo 2.2.2 (+ its sample models)
  libqhull-dev libgl-dev            # named by Debian's MuJoCo CMake config
  libglm-dev libeigen3-dev          # ik/ math
  libcli11-dev nlohmann-json3-dev   # CLI and JSON
  libglfw3-dev libegl-dev libosmesa6-dev libpng-dev  # viewer, offscreen
  libgl1-mesa-dri libegl-mesa0      # software OpenGL for headless rendering
  ffmpeg                            # --record
  gnuplot-nox                       # PNG plots of `objik run` (REPORT.md)
  libgtest-dev libgmock-dev libbenchmark-dev         # tests, objik_bench
)

missing=()
for package in "${PACKAGES[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$package")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "objik: all ${#PACKAGES[@]} Debian packages present"
  exit 0
fi

echo "objik: installing ${#missing[@]} missing Debian packages: ${missing[*]}"
SUDO=""
[[ $(id -u) -eq 0 ]] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "objik: packages installed"
