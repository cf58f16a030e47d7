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

echo "== every public declaration is exported from a shared build (ANTISWAY_API)"
python3 .ci/check_exports.py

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

echo "== SIGINT and SIGTERM end rt_host with its statistics and exit code 0"
for sig in INT TERM; do
  "$tmp/example/rt_host" --duration 60 > "$tmp/rt_host_$sig.txt" 2>&1 &
  pid=$!
  sleep 1
  kill -s "$sig" "$pid"
  rc=0; wait "$pid" || rc=$?
  [[ $rc -eq 0 ]] || { echo "check_install: rt_host exited $rc on SIG$sig" >&2; cat "$tmp/rt_host_$sig.txt" >&2; exit 1; }
  grep -q "stopped by a signal" "$tmp/rt_host_$sig.txt" && grep -q "wake-up latency" "$tmp/rt_host_$sig.txt" \
    || { echo "check_install: rt_host printed no statistics on SIG$sig" >&2; cat "$tmp/rt_host_$sig.txt" >&2; exit 1; }
done

echo "== build and run examples/custom_controller against the installed package"
cmake -S examples/custom_controller -B "$tmp/custom" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF
cmake --build "$tmp/custom" -j "$jobs"
"$tmp/custom/custom_controller"

echo "== build examples/c_host (C99, the C ABI only) against the installed package with CMake"
cmake -S examples/c_host -B "$tmp/c_host" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" \
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF
cmake --build "$tmp/c_host" -j "$jobs"
"$tmp/c_host/c_host" asmc_tde 40
"$tmp/c_host/c_host" tde_lqr 20

echo "== the same program by gcc and pkg-config alone (static library)"
pc="$(dirname "$(find "$prefix" -name antisway.pc -print -quit)")"
[[ -n "$pc" && "$pc" != "." ]] || { echo "check_install: antisway.pc not installed" >&2; exit 1; }
PKG_CONFIG_PATH="$pc" pkg-config --exists 'antisway >= 0.2' || { echo "check_install: pkg-config does not find antisway >= 0.2" >&2; exit 1; }
# shellcheck disable=SC2046
gcc -std=c99 -Wall -Wextra -pedantic -Werror -O2 examples/c_host/main.c -o "$tmp/c_host_gcc" \
    $(PKG_CONFIG_PATH="$pc" pkg-config --cflags --libs antisway) -lstdc++ -lm
"$tmp/c_host_gcc" asmc_tde 40

echo "== a shared build (BUILD_SHARED_LIBS=ON): only the marked symbols are exported"
cmake -S . -B "$tmp/shared" -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=ON \
      -DANTISWAY_BUILD_TESTS=OFF -DANTISWAY_BUILD_PYTHON=OFF -DANTISWAY_BUILD_EXAMPLES=OFF
cmake --build "$tmp/shared" -j "$jobs"
cmake --install "$tmp/shared" --prefix "$tmp/shared_prefix"
so="$(find "$tmp/shared_prefix" -name 'libantisway.so.0.2' -print -quit)"
[[ -n "$so" ]] || { echo "check_install: libantisway.so.0.2 (SONAME) not installed" >&2; exit 1; }
# The symbol lists go through files: `nm | grep -q` under pipefail fails when grep stops reading
# at its first match and nm, still writing a long table, dies of SIGPIPE.
nm -D --defined-only "$so" > "$tmp/symbols.txt"
nm -DC --defined-only "$so" > "$tmp/symbols_demangled.txt"
grep -q ' T as_controller_update$' "$tmp/symbols.txt" || { echo "check_install: as_controller_update not exported" >&2; exit 1; }
if grep -q 'AnyConfig' "$tmp/symbols_demangled.txt"; then echo "check_install: internal symbols are exported" >&2; exit 1; fi
spc="$(dirname "$(find "$tmp/shared_prefix" -name antisway.pc -print -quit)")"
# shellcheck disable=SC2046
gcc -std=c99 -Wall -Wextra -pedantic -Werror -O2 examples/c_host/main.c -o "$tmp/c_host_shared" \
    $(PKG_CONFIG_PATH="$spc" pkg-config --cflags --libs antisway) -lm -Wl,-rpath,"$(dirname "$so")"
"$tmp/c_host_shared" tde_lqr 20
echo "== the C++ example against the shared library"
cmake -S examples/rt_host -B "$tmp/rt_shared" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$tmp/shared_prefix" \
      -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF
cmake --build "$tmp/rt_shared" -j "$jobs"
ldd "$tmp/rt_shared/rt_host" > "$tmp/rt_host_ldd.txt"
grep -q "libantisway.so.0.2" "$tmp/rt_host_ldd.txt" || { echo "check_install: rt_host is not linked to the shared library" >&2; exit 1; }
"$tmp/rt_shared/rt_host" --duration 1 --second-goal-at 0.5
echo "check_install: OK"
