#!/usr/bin/env bash
# Sets up a fresh Debian bookworm machine for mrpt_rpv and builds it (Release).
#   bash share/scripts/setup.sh [BUILD_DIR]      (default: build)
# Installs with apt-get (as root, or through sudo): MRPT 2.5 dev packages,
# OpenCV, Eigen, GEOS, nlohmann-json, GoogleTest, Google Benchmark, cmake,
# ninja, python3-ezdxf (the tests read the DXF with it), libsdformat-dev and
# libyaml-cpp-dev (the tests read the Gazebo worlds, OpenRMF buildings and
# Nav2 parameters with them); then configures
# and builds everything into BUILD_DIR.
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}

packages=(
	build-essential cmake ninja-build pkg-config
	libmrpt-maps-dev libmrpt-slam-dev libmrpt-tclap-dev
	libopencv-dev libeigen3-dev nlohmann-json3-dev libgeos-dev
	libgtest-dev libbenchmark-dev
	python3-ezdxf libsdformat-dev libyaml-cpp-dev
)
missing=()
for p in "${packages[@]}"; do
	dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
	sudo=""
	if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
	echo "setup: installing ${missing[*]}"
	$sudo apt-get update -qq
	DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

generator=()
command -v ninja >/dev/null && generator=(-G Ninja)
if [ -f "$build/CMakeCache.txt" ]; then generator=(); fi
cmake -S . -B "$build" "${generator[@]}" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j"$(nproc)"
echo "setup: built into $build/"
