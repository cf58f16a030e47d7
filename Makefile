# The two set-up commands of the README: `make run` and `make test`. Both install what is
# missing (Debian packages, a .venv with the Python package) and build before they run.
SHELL := /bin/bash
.DEFAULT_GOAL := help

PYTHON   ?= python3
VENV     := .venv
VPY      := $(VENV)/bin/python
BUILD    := build/cpp
JOBS     ?= $(shell nproc)
DEB_PKGS := libeigen3-dev libgtest-dev libbenchmark-dev cmake ninja-build g++ gcc make pkg-config stress-ng
OUT      ?= out
# ccache, when present, serves every build dir of every worktree (CMake reads this variable).
export CMAKE_CXX_COMPILER_LAUNCHER ?= $(shell command -v ccache 2>/dev/null)
# Paths inside this checkout are hashed relative to it, so a fresh clone (CI) hits the cache
# that an earlier build in another folder filled.
export CCACHE_BASEDIR ?= $(CURDIR)


.PHONY: docs-fmu
.PHONY: help deps venv install cpp cpp-nomalloc run test test-cpp test-nomalloc test-install test-python check-length test-sanitize test-tsan fuzz fuzz-ci clean mutation mutation-py mutation-cpp

help:
	@echo "make run   - install what is missing, build, run the main job (results in $(OUT)/)"
	@echo "make test  - the same set-up, then ctest and pytest"
	@echo "make test-sanitize - C++ tests under ASan + UBSan;  make fuzz - libFuzzer + atheris (FUZZ_SECONDS=60)"
	@echo "make test-tsan - the threaded C++ tests (Mailbox, RealtimeLoop) under ThreadSanitizer"
	@echo "make mutation - mutation testing of the C++ core and of every Python module, seeded samples ($(OUT)/mutation/)"

# Debian packages, installed only when one is missing (needs root, as on a fresh machine).
deps:
	@missing=""; for p in $(DEB_PKGS); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing; \
	fi
	@$(PYTHON) -c "import venv, ensurepip" 2>/dev/null || (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq python3-venv)

$(VPY):
	$(PYTHON) -m venv $(VENV)
	$(VPY) -m pip install -q --upgrade pip

venv: deps $(VPY)
	$(VPY) -m pip install -q -r requirements-dev.txt

install: venv
	$(VPY) -m pip install -q --no-build-isolation .

cpp: deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DANTISWAY_BUILD_TESTS=ON
	cmake --build $(BUILD) -j $(JOBS)

# The main job: both scenarios of the paper with every controller; results in $(OUT)/.
run: install
	$(VENV)/bin/antisway run scenario1 --out $(OUT)/scenario1
	$(VENV)/bin/antisway run scenario2 --out $(OUT)/scenario2
	$(VENV)/bin/antisway run scenario1 --sensors industrial --out $(OUT)/scenario1_industrial --allow-failures

test-cpp: cpp
	ctest --test-dir $(BUILD) --output-on-failure --no-tests=error -j $(JOBS)

# The library and tests again with EIGEN_RUNTIME_NO_MALLOC and assertions on.
cpp-nomalloc: deps
	cmake -S . -B build/nomalloc -G Ninja -DCMAKE_BUILD_TYPE=Release -DANTISWAY_BUILD_TESTS=ON -DANTISWAY_EIGEN_NO_MALLOC=ON
	cmake --build build/nomalloc -j $(JOBS)

test-nomalloc: cpp-nomalloc
	ctest --test-dir build/nomalloc --output-on-failure --no-tests=error -R EigenNoMalloc

# The C++ tests with AddressSanitizer and UndefinedBehaviorSanitizer. -Og -g1 instead of
# RelWithDebInfo's -O2 -g: UBSan's checks inlined through Eigen made this the slowest build of
# .ci/run (13 of its 38 minutes); test_tde_lqr.cpp compiles in 173 s at -Og -g1 against 422 s at
# -O2 -g on the same loaded machine; the slowest tests run no slower (43 s against 51 s for the
# Riccati budget, the million-sample guard, the golden logs and TDE-LQR's Scenario 1, back to back),
# and -g1 keeps the line tables a sanitizer report needs.
SANITIZE_OPT ?= -Og -g1 -DNDEBUG
test-sanitize: deps
	cmake -S . -B build/sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DANTISWAY_BUILD_TESTS=ON -DANTISWAY_SANITIZE=ON \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$(SANITIZE_OPT)"
	cmake --build build/sanitize -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir build/sanitize --output-on-failure --no-tests=error -j $(JOBS)

# The threaded C++ tests (SpscMailbox, RealtimeLoop) with ThreadSanitizer; only their files are
# compiled (tests/cpp/CMakeLists.txt, ANTISWAY_TEST_FILES).
TSAN_TEST_FILES ?= test_mailbox.cpp;test_realtime_loop.cpp
# No setarch needed here (vm.mmap_rnd_bits = 28); if TSan aborts with "unexpected memory mapping"
# (more ASLR bits), run the ctest line under `setarch $(uname -m) -R`.
test-tsan: deps
	cmake -S . -B build/tsan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DANTISWAY_BUILD_TESTS=ON -DANTISWAY_TSAN=ON \
	  -DANTISWAY_TEST_FILES="$(TSAN_TEST_FILES)"
	cmake --build build/tsan -j $(JOBS)
	TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
	  ctest --test-dir build/tsan --output-on-failure --no-tests=error -R 'Mailbox|RealtimeLoop'

# libFuzzer (clang) on Controller::update() for FUZZ_SECONDS, then atheris on the TOML scenario
# loader, the campaign loader and the CLI argument parser.
FUZZ_SECONDS ?= 60
fuzz: deps install cpp
	@command -v clang++ >/dev/null || (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq clang libclang-rt-14-dev)
	mkdir -p build/fuzz/corpus_update build/fuzz/corpus_toml
	clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -I/usr/include/eigen3 -Icpp/include -I$(BUILD)/cpp/include \
	  $$(find cpp/src -name '*.cpp' | sort) fuzz/fuzz_update.cpp -o build/fuzz/fuzz_update
	./build/fuzz/fuzz_update -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 build/fuzz/corpus_update
	$(VPY) -m pip install -q atheris
	$(VPY) fuzz/fuzz_toml.py -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 build/fuzz/corpus_toml
	mkdir -p build/fuzz/corpus_campaign build/fuzz/corpus_cli
	$(VPY) fuzz/fuzz_campaign.py -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 build/fuzz/corpus_campaign
	$(VPY) fuzz/fuzz_cli.py -max_total_time=$(FUZZ_SECONDS) -print_final_stats=1 build/fuzz/corpus_cli

# CI: the three Python fuzzers (scenario loader, campaign loader, CLI argument parser) for
# FUZZ_CI_SECONDS each, seeded with the repository's own files (.ci/run calls it).
FUZZ_CI_SECONDS ?= 10
fuzz-ci: install
	$(VPY) -m pip install -q atheris
	mkdir -p build/fuzz/corpus_toml build/fuzz/corpus_campaign build/fuzz/corpus_cli
	cp docs/scenarios/*.toml build/fuzz/corpus_toml/ && cp docs/campaigns/*.toml build/fuzz/corpus_campaign/
	for f in toml campaign cli; do \
	  $(VPY) fuzz/fuzz_$$f.py -max_total_time=$(FUZZ_CI_SECONDS) -print_final_stats=1 build/fuzz/corpus_$$f || exit 1; \
	done

# Install the library to a temporary prefix and build examples/rt_host against it.
test-install: deps
	bash .ci/check_install.sh

test-python: install
	cd tests/python && ../../$(VPY) -m pytest -c ../../pyproject.toml --rootdir ../.. -q .

# No function in cpp/src, bindings/, fmu/ or python/antisway longer than 60 lines, except the
# ones listed in .ci/long_functions.txt, a list that can only shrink (docs/function_length.md).
check-length: venv
	$(VPY) .ci/check_function_length.py

test: check-length test-cpp test-nomalloc test-install test-python

# Mutation testing (docs/mutation.md); slow, not part of `make test`. mull is not packaged for
# Debian 12: the C++ mutants are a seeded sample of one-token mutations of cpp/src
# (tests/mutation/cpp_mutants.py), each rebuilt in build/mutation. The defaults are the sample
# measured last, seed 8484 on 22 Dec 2026 (docs/mutation.md); a ctest timeout of 60 s per test,
# about 30 times the slowest test (the Riccati budget's, 1.6-1.9 s in the mutant build), bounds
# a mutant that makes the RT loop hang.
CPP_MUTANTS ?= 240
MUTATION_SEED ?= 8484
mutation: mutation-py mutation-cpp
	@$(VPY) tests/mutation/summary.py $(OUT)/mutation

# Python: a seeded draw of PY_MUTANTS mutants from every module of python/antisway, all in one
# scratch (--together), each run against the tests of the drawn modules' files that call its
# function (tests/mutation/py_mutants.py --list shows each module's files).
PY_MUTANTS ?= 300
PY_MUTATION_SEED ?= 5151
mutation-py: install
	$(VPY) -m pip install -q -r requirements-mutation.txt
	$(VPY) tests/mutation/py_mutants.py --out $(OUT)/mutation --sample $(PY_MUTANTS) --seed $(PY_MUTATION_SEED) --together

# Two stages on the same sources: every mutant against the bounds-checked build, then the
# survivors again against AddressSanitizer + UBSan (as make test-sanitize runs the suite in CI).
# ASan makes each of the ~280 test processes start slowly (76 s for the suite, against 4 s), so
# only the survivors pay for it. The first stage's outcomes are kept in cpp_bounds.json.
mutation-cpp: deps venv
	@# ccache turns the rebuild of the file the previous mutant changed back into a cache hit: on
	@# a sample spread over many files, that is one compile of two per mutant.
	@dpkg -s ccache >/dev/null 2>&1 || (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq ccache)
	$(VPY) tests/mutation/cpp_mutants.py --out $(OUT)/mutation --count $(CPP_MUTANTS) --seed $(MUTATION_SEED) --timeout 60 --jobs $(JOBS) --sanitize bounds
	cp $(OUT)/mutation/cpp.json $(OUT)/mutation/cpp_bounds.json
	$(VPY) tests/mutation/cpp_mutants.py --out $(OUT)/mutation --count $(CPP_MUTANTS) --seed $(MUTATION_SEED) --timeout 60 --jobs $(JOBS) --sanitize address --recheck $(OUT)/mutation/cpp_bounds.json

clean:
	rm -rf build $(VENV) $(OUT)

# ---- benchmarks (docs/performance.md): Google Benchmark, update() latency, NumPy baseline ----
BENCH_BUILD := build/bench
BENCH_OUT   := $(OUT)/bench
BENCH_REPS  ?= 10

# The package of the commit before issue 11's speed-ups, for benchmarks/before_after.py
# (built once into build/baseline/pkg; a different BASELINE_REF needs `rm -rf build/baseline`).
BASELINE_REF ?= 9e39e24
BASELINE_PKG := build/baseline/pkg

.PHONY: bench bench-baseline rt-load
bench-baseline: venv
	@if [ ! -d $(BASELINE_PKG)/antisway ]; then \
	  rm -rf build/baseline/src && mkdir -p build/baseline/src $(BASELINE_PKG) && \
	  git archive $(BASELINE_REF) | tar -x -C build/baseline/src && \
	  $(VPY) -m pip install -q --no-deps --no-build-isolation --target $(BASELINE_PKG) ./build/baseline/src && \
	  echo $(BASELINE_REF) > $(BASELINE_PKG)/REF; fi

# RealtimeLoop latency under load: 250/500 Hz x stress-ng or not x SCHED_FIFO or not, 60 s each.
RT_LOAD_SECONDS ?= 60
rt-load: deps
	cmake -S . -B $(BENCH_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DANTISWAY_BUILD_BENCHMARKS=ON -DANTISWAY_BUILD_TESTS=OFF
	cmake --build $(BENCH_BUILD) -j $(JOBS) --target antisway_rt_load
	benchmarks/rt_load.sh $(BENCH_BUILD)/benchmarks/antisway_rt_load $(RT_LOAD_SECONDS) $(BENCH_OUT)/rt_load.jsonl

bench: install bench-baseline
	cmake -S . -B $(BENCH_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DANTISWAY_BUILD_BENCHMARKS=ON -DANTISWAY_BUILD_TESTS=OFF
	cmake --build $(BENCH_BUILD) -j $(JOBS) --target antisway_bench antisway_bench_sensing antisway_latency antisway_check_accuracy
	mkdir -p $(BENCH_OUT)
	$(BENCH_BUILD)/benchmarks/antisway_check_accuracy
	$(BENCH_BUILD)/benchmarks/antisway_bench --benchmark_repetitions=$(BENCH_REPS) \
	  --benchmark_report_aggregates_only=true --benchmark_out=$(BENCH_OUT)/core.json --benchmark_out_format=json
	$(BENCH_BUILD)/benchmarks/antisway_bench_sensing --benchmark_repetitions=$(BENCH_REPS) \
	  --benchmark_report_aggregates_only=true --benchmark_out=$(BENCH_OUT)/sensing.json --benchmark_out_format=json
	$(BENCH_BUILD)/benchmarks/antisway_latency --calls 1000000 --json $(BENCH_OUT)/latency.json
	$(VPY) benchmarks/compare_numpy.py --json $(BENCH_OUT)/numpy.json
	$(VPY) benchmarks/plant_step_accuracy.py --json $(BENCH_OUT)/plant_step.json
	$(VPY) benchmarks/batch_throughput.py --json $(BENCH_OUT)/batch.json
	$(VPY) benchmarks/before_after.py --baseline $(BASELINE_PKG) --json $(BENCH_OUT)/before_after.json
	@echo
	@$(VPY) benchmarks/summary.py $(BENCH_OUT)

# ---- generated files: the _core stub and docs/configuration.md (tests/python/test_generated.py) ----
# The module is built in its own tree and put alone into a scratch package: the stub and the
# page describe the _core of these sources, whatever is installed in the venv.
BIND_BUILD := build/bind
BIND_PKG   := $(BIND_BUILD)/pkg

.PHONY: bind-module stubs docs-config
bind-module: venv
	cmake -S . -B $(BIND_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release -DANTISWAY_BUILD_PYTHON=ON -DANTISWAY_BUILD_TESTS=OFF \
	  -DPython_EXECUTABLE=$(abspath $(VPY)) -Dpybind11_DIR=$$($(VPY) -m pybind11 --cmakedir)
	cmake --build $(BIND_BUILD) -j $(JOBS) --target _core
	rm -rf $(BIND_PKG) && mkdir -p $(BIND_PKG)/antisway
	cp $(BIND_BUILD)/bindings/_core*.so $(BIND_PKG)/antisway/ && touch $(BIND_PKG)/antisway/__init__.py

# pybind11-stubgen's output is used as it is (no post-processing is needed): the typed keyword
# signatures of the configuration classes come from their docstrings' first line.
stubs: bind-module
	rm -rf $(BIND_BUILD)/stubs
	PYTHONPATH=$(BIND_PKG) $(VENV)/bin/pybind11-stubgen antisway._core --exit-code -o $(BIND_BUILD)/stubs
	cp $(BIND_BUILD)/stubs/antisway/_core.pyi python/antisway/_core.pyi

docs-config: bind-module
	PYTHONPATH=$(BIND_PKG) $(VPY) docs/gen_configuration.py --out docs/configuration.md

# docs/fmu_variables.md from the FMU models (the same definitions the FMU binaries run on).
docs-fmu: venv
	cmake -S . -B build/fmu -G Ninja -DCMAKE_BUILD_TYPE=Release -DANTISWAY_BUILD_FMU=ON -DPython3_EXECUTABLE=$(abspath $(VPY))
	cmake --build build/fmu -j $(JOBS) --target antisway_fmu_describe
	build/fmu/fmu/antisway_fmu_describe markdown docs/fmu_variables.md

# ---- ARM cross-builds under qemu-user and Debian packages (docs/platforms.md) ----
# Debian's cross toolchains, qemu-user and GoogleTest's sources, built per target with the cross
# compiler (cmake/toolchains/). make test-cross: the whole ctest suite on aarch64; on armhf the
# subsets CROSS_ARMHF_TESTS (no allocation, Eigen no-malloc, flush-to-zero, C ABI) plus the
# golden logs on every target (CI time: docs/platforms.md); c_host's output identical to x86-64.
CROSS_DEB_PKGS    := crossbuild-essential-arm64 crossbuild-essential-armhf qemu-user-static googletest libeigen3-dev file
CROSS_TRIPLES     := aarch64-linux-gnu arm-linux-gnueabihf
CROSS_ARMHF_TESTS ?= NoAlloc|EigenNoMalloc|FlushToZero|CApi
# The files that hold those tests: the armhf build compiles only them (the aarch64 one every file);
# .ci/cross_test.sh fails if the native suite has a test of the subset in another file.
CROSS_TEST_FILES_arm-linux-gnueabihf ?= test_no_alloc.cpp;test_eigen_no_malloc.cpp;test_fp_mode.cpp;test_c_api.cpp;test_sensing.cpp;test_motion_blocks.cpp;test_c_api_hoist.cpp;test_rope_schedule.cpp;test_operator_no_alloc.cpp;test_operator_reference.cpp;test_c_api_operator.cpp;test_hoist_loop.cpp

.PHONY: cross-deps cross-build test-cross golden-cases deb test-deb
cross-deps: deps
	@missing=""; for p in $(CROSS_DEB_PKGS); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages:$$missing"; \
	  apt-get -o DPkg::Lock::Timeout=900 update -qq && \
	  DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=900 install -y -qq $$missing; \
	fi

# GoogleTest for one target, from Debian's sources, installed into build/cross/<triple>/gtest-prefix.
build/cross/%/gtest-prefix/.done: | cross-deps
	cmake -S /usr/src/googletest -B build/cross/$*/gtest -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_GMOCK=OFF \
	  -DCMAKE_TOOLCHAIN_FILE=$(CURDIR)/cmake/toolchains/$*.cmake -DCMAKE_INSTALL_PREFIX=$(CURDIR)/build/cross/$*/gtest-prefix
	cmake --build build/cross/$*/gtest -j $(JOBS)
	cmake --install build/cross/$*/gtest
	touch $@

# The library, the C ABI, the examples and the tests for one target; then the no-malloc build.
cross-build-%: build/cross/%/gtest-prefix/.done
	cmake -S . -B build/cross/$*/main -G Ninja -DCMAKE_BUILD_TYPE=Release -DANTISWAY_BUILD_TESTS=ON -DANTISWAY_BUILD_EXAMPLES=ON \
	  -DANTISWAY_GOLDEN_REFERENCE=$(CURDIR)/$(BUILD)/tests/cpp/golden_out -DANTISWAY_TEST_FILES="$(CROSS_TEST_FILES_$*)" \
	  -DCMAKE_TOOLCHAIN_FILE=$(CURDIR)/cmake/toolchains/$*.cmake -DGTest_DIR=$(CURDIR)/build/cross/$*/gtest-prefix/lib/cmake/GTest
	cmake --build build/cross/$*/main -j $(JOBS)
	cmake -S . -B build/cross/$*/nomalloc -G Ninja -DCMAKE_BUILD_TYPE=Release -DANTISWAY_BUILD_TESTS=ON -DANTISWAY_EIGEN_NO_MALLOC=ON \
	  -DCMAKE_TOOLCHAIN_FILE=$(CURDIR)/cmake/toolchains/$*.cmake -DGTest_DIR=$(CURDIR)/build/cross/$*/gtest-prefix/lib/cmake/GTest
	cmake --build build/cross/$*/nomalloc -j $(JOBS) --target antisway_nomalloc_tests

cross-build: $(addprefix cross-build-,$(CROSS_TRIPLES))

# The golden cases of the C++ golden-log program from the Python presets, and the industrial
# chain's x86-64 digests (tests/cpp/golden/export_cases.py; tests/python/test_golden.py checks them).
golden-cases: install
	$(VPY) tests/cpp/golden/export_cases.py

# x86-64 first (the reference: the golden logs and c_host's committed output), then each target.
test-cross: cpp cross-build
	ctest --test-dir $(BUILD) --output-on-failure --no-tests=error -R 'GoldenLog|FlushToZero'
	gcc -std=c99 -O2 examples/c_host/main.c -Icpp/include -I$(BUILD)/cpp/include -DANTISWAY_STATIC_DEFINE \
	  $(BUILD)/cpp/libantisway.a -lstdc++ -lm -pthread -o $(BUILD)/c_host_native
	$(BUILD)/c_host_native asmc_tde 40 | diff -u tests/cpp/golden/c_host_asmc_tde_40.txt -
	$(BUILD)/c_host_native tde_lqr 20 | diff -u tests/cpp/golden/c_host_tde_lqr_20.txt -
	.ci/cross_test.sh aarch64-linux-gnu /usr/bin/qemu-aarch64-static all
	.ci/cross_test.sh arm-linux-gnueabihf /usr/bin/qemu-arm-static '$(CROSS_ARMHF_TESTS)'
	@cat build/cross/*/main/sizes.txt

# Debian packages by CPack for amd64, arm64 and armhf (cmake/packaging.cmake) into $(DEB_OUT).
# GNUInstallDirs picks the multiarch libdir (lib/<triple>) for the prefix /usr natively but not
# when cross-compiling, so the cross builds name it. make test-deb checks the packages
# (.ci/check_deb.sh: SONAME, Depends, file lists, and c_host built against the extracted amd64
# packages with pkg-config and with find_package).
DEB_OUT := build/deb/packages
deb_cmake = cmake -S . -B build/deb/$(1) -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_SHARED_LIBS=ON -DANTISWAY_PACKAGE=ON -DCMAKE_INSTALL_PREFIX=/usr \
	  -DANTISWAY_BUILD_TESTS=OFF $(if $(2),-DCMAKE_TOOLCHAIN_FILE=$(CURDIR)/cmake/toolchains/$(2).cmake -DCMAKE_INSTALL_LIBDIR=lib/$(2)) && \
	cmake --build build/deb/$(1) -j $(JOBS) && (cd build/deb/$(1) && cpack -G DEB -B $(CURDIR)/$(DEB_OUT) >/dev/null)
DEB_ARCHES ?= amd64 arm64 armhf
deb_triple_amd64 :=
deb_triple_arm64 := aarch64-linux-gnu
deb_triple_armhf := arm-linux-gnueabihf
deb: cross-deps
	@dpkg -s dpkg-dev >/dev/null 2>&1 || (apt-get -o DPkg::Lock::Timeout=900 update -qq && DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=900 install -y -qq dpkg-dev)
	rm -rf $(DEB_OUT) && mkdir -p $(DEB_OUT)
	$(foreach a,$(DEB_ARCHES),$(call deb_cmake,$(a),$(deb_triple_$(a))) && ) true
	rm -rf $(DEB_OUT)/_CPack_Packages
	ls -l $(DEB_OUT)/*.deb

test-deb: deb
	bash .ci/check_deb.sh $(DEB_OUT) $(DEB_ARCHES)
