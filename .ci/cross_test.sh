#!/usr/bin/env bash
# The cross-platform checks of make test-cross (docs/platforms.md), for one target already built
# by the Makefile into build/cross/<triple>/{main,nomalloc}:
#   - ctest under qemu-user: the whole suite (TESTS=all) or the tests matching TESTS (a ctest -R
#     regex), always including the golden logs (GoldenLog.*: bit-identical to the x86-64 digests);
#   - the EIGEN_RUNTIME_NO_MALLOC build's EigenNoMalloc tests;
#   - examples/c_host under qemu, its output identical to the committed x86-64 output
#     (tests/cpp/golden/c_host_*.txt, which make test-cross also checks natively);
#   - examples/rt_host runs for a second under qemu;
#   - the sizes: libantisway.a and a stripped c_host.
#   .ci/cross_test.sh TRIPLE QEMU TESTS
set -euo pipefail
cd "$(dirname "$0")/.."
triple="$1" qemu="$2" tests="$3"
main="build/cross/$triple/main" nomalloc="build/cross/$triple/nomalloc"
run() { "$qemu" -L "/usr/$triple" "$@"; }

echo "== $triple: ctest under $(basename "$qemu") (${tests})"
if [[ "$tests" == all ]]; then
  ctest --test-dir "$main" --output-on-failure --no-tests=error -j 2
else
  # The subset build compiles only some test files (ANTISWAY_TEST_FILES): it must hold every test of
  # the subset that the native build of the whole suite finds.
  listed() { ctest --test-dir "$1" -N -R "$tests|GoldenLog" | sed -n 's/^ *Test *#[0-9]*: //p' | sort; }
  if ! diff <(listed build/cpp) <(listed "$main") >/dev/null; then
    echo "cross_test: the $triple build lacks tests of '$tests' that the native suite has (add their files to CROSS_TEST_FILES_$triple in the Makefile):" >&2
    comm -23 <(listed build/cpp) <(listed "$main") >&2
    exit 1
  fi
  ctest --test-dir "$main" --output-on-failure --no-tests=error -j 2 -R "$tests|GoldenLog"
fi
echo "== $triple: EIGEN_RUNTIME_NO_MALLOC build"
ctest --test-dir "$nomalloc" --output-on-failure --no-tests=error -R '^nomalloc\.EigenNoMalloc'

echo "== $triple: c_host under emulation, output identical to x86-64"
for args in "asmc_tde 40" "tde_lqr 20"; do
  expected="tests/cpp/golden/c_host_${args// /_}.txt"
  # shellcheck disable=SC2086
  run "$main/examples/c_host/c_host" $args > "$main/c_host_${args// /_}.txt"
  diff -u "$expected" "$main/c_host_${args// /_}.txt" || { echo "cross_test: c_host $args differs from x86-64 on $triple" >&2; exit 1; }
  echo "c_host $args: identical to $expected"
done
echo "== $triple: rt_host under emulation for 1 s (its timing is the emulator's, not the target's)"
run "$main/examples/rt_host/rt_host" --duration 1 --second-goal-at 0.5 | tail -3

echo "== $triple: sizes"
strip="$triple-strip"
"$strip" -o "$main/c_host.stripped" "$main/examples/c_host/c_host"
printf '%s: libantisway.a %s bytes, stripped c_host %s bytes\n' "$triple" \
  "$(stat -c %s "$main/cpp/libantisway.a")" "$(stat -c %s "$main/c_host.stripped")" | tee "$main/sizes.txt"
