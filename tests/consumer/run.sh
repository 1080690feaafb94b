#!/usr/bin/env bash
# Builds and runs the consumer project against mrpt_rpv, either from the
# build tree (-Dmrpt_rpv_DIR) or after `cmake --install` into a prefix.
# usage: run.sh build-tree|install PROJECT_BINARY_DIR WORK_DIR
set -euo pipefail
mode=$1 bin=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work"
case $mode in
build-tree) args=(-Dmrpt_rpv_DIR="$bin") ;;
install)
	cmake --install "$bin" --prefix "$work/prefix" >/dev/null
	args=(-DCMAKE_PREFIX_PATH="$work/prefix")
	;;
*) echo "run.sh: unknown mode $mode" >&2; exit 2 ;;
esac
cmake -S "$here" -B "$work/build" -DCMAKE_BUILD_TYPE=Release "${args[@]}" >/dev/null
cmake --build "$work/build" >/dev/null
"$work/build/consumer"
