#!/usr/bin/env bash
# Checks that the installed CMake package works: builds the library, installs it into a
# temporary prefix, builds examples/rt_host against that prefix alone (find_package(antisway))
# and runs it for about a second. Run from anywhere; needs cmake, ninja, g++, libeigen3-dev.
set -euo pipefail
cd "$(dirname "$0")/.."

tmp="$(mktemp -d "${TMPDIR:-/tmp}/antisway-install.XXXXXX")"
trap 'rm -rf "$tmp"' EXIT
prefix="$tmp/prefix"
jobs="${JOBS:-$(nproc 2>/dev/null || echo 2)}"

echo "== configure and build the library"
cmake -S . -B "$tmp/lib" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DANTISWAY_BUILD_TESTS=OFF -DANTISWAY_BUILD_PYTHON=OFF -DANTISWAY_BUILD_EXAMPLES=OFF
cmake --build "$tmp/lib" -j "$jobs"

echo "== install into $prefix"
cmake --install "$tmp/lib" --prefix "$prefix"
config="$(find "$prefix" -name antiswayConfig.cmake -print -quit)"
for f in "$config" "$(dirname "$config")/antiswayConfigVersion.cmake" \
         "$(dirname "$config")/antiswayTargets.cmake" \
         "$prefix/include/antisway/rt/realtime_loop.hpp" "$prefix/include/antisway/control/asmc_tde.hpp" \
         "$prefix/include/antisway/antisway.hpp" "$prefix/include/antisway/version.hpp"; do
  [[ -n "$f" && -f "$f" ]] || { echo "check_install: missing installed file: ${f:-antiswayConfig.cmake}" >&2; exit 1; }
done
[[ -n "$(find "$prefix" -name 'libantisway.a' -print -quit)" ]] || { echo "check_install: libantisway.a not installed" >&2; exit 1; }

echo "== build examples/rt_host against the installed package only"
# No package registries: the example must find antisway through CMAKE_PREFIX_PATH alone.
cmake -S examples/rt_host -B "$tmp/example" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF
grep -q "antisway_DIR:PATH=$prefix/" "$tmp/example/CMakeCache.txt" \
  || { echo "check_install: the example did not use the installed package" >&2; grep antisway_DIR "$tmp/example/CMakeCache.txt" >&2; exit 1; }
cmake --build "$tmp/example" -j "$jobs"

echo "== run it for 1 s"
"$tmp/example/rt_host" --duration 1 --second-goal-at 0.5

echo "== build and run examples/custom_controller against the installed package"
cmake -S examples/custom_controller -B "$tmp/custom" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF
cmake --build "$tmp/custom" -j "$jobs"
"$tmp/custom/custom_controller"
echo "check_install: OK"
