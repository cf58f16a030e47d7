#!/usr/bin/env bash
# Builds and runs the closed-loop comparison of the laws on a changing rope length
# (benchmarks/rope_schedule.cpp): residual payload swing, payload position error, rope error and
# the largest force step, scheduled vs fixed-length vs rebuilt every 0.5 m vs a static end rope.
#   benchmarks/rope_schedule.sh [build-dir]     (default build/bench; JOBS=2 by default)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build/bench}"
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DANTISWAY_BUILD_BENCHMARKS=ON -DANTISWAY_BUILD_TESTS=OFF >/dev/null
cmake --build "$BUILD" -j "${JOBS:-2}" --target antisway_rope_schedule >/dev/null
"$BUILD/benchmarks/antisway_rope_schedule"
