#!/usr/bin/env bash
# The whole test suite from a clean clone: dependencies, a Release build with every test, then
# the same suite under AddressSanitizer + UndefinedBehaviorSanitizer, then the fuzz stage.
# README.md's test command. Each stage prints its wall-clock and CPU time (issue 17: CI time).
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/install-deps.sh
jobs=$(nproc)
# Ninja: no recursive make, and one scheduler over every target (measured in issue 17). A build
# directory that exists already keeps the generator it was made with (CMake refuses to switch).
generator_for() { [ -f "$1/CMakeCache.txt" ] || echo "-GNinja"; }
stage() {  # stage <name> <command...>: run it, then print its wall-clock and CPU (user+sys) time
  local name=$1
  shift
  local TIMEFORMAT="stage $name: %R s wall, %U+%S s CPU"
  time "$@"
}

# Release: the product's flags for everything that ships and that the tests test (librotorsim,
# the FMUs, rotorsim-master, the CLI); the test programs' own files at -O1 (tests/CMakeLists.txt,
# ROTORSIM_TEST_OPTIMIZATION: what they check does not depend on it, their compile time does).
stage release-configure cmake -S . -B build $(generator_for build) -DCMAKE_BUILD_TYPE=Release -DROTORSIM_TEST_OPTIMIZATION=-O1
stage release-build cmake --build build -j"$jobs"
stage release-ctest ctest --test-dir build --output-on-failure -j"$jobs" --timeout 600

# The sanitizer stage is built by clang-14 (issue 17: CI time), one build for the sanitizer tests
# and the libFuzzer targets (ROTORSIM_SANITIZE_FUZZ_TARGETS, top-level CMakeLists.txt): the parsers
# are compiled once, with libFuzzer's coverage instrumentation, for both; and clang compiles the
# Eigen-heavy files under ASan a third faster than gcc (measured: src/math/linear_algebra.cpp 21.2
# against 31.0 s, src/pilot/sycos.cpp 12.7 against 16.2 s). lld links (lld-14).
# -O1 -g1: line tables are enough for ASan/UBSan reports, and -O2 -g of the Eigen-heavy files under
# the sanitizers costs minutes each (measured: 233 s against 74 s for one). NDEBUG as in Release:
# the product code has no assert(), and with Eigen's own index assertions on (and the coverage
# counters in the physics) this stage's tests took 2.2x as long (measured in issue 17); an index
# out of range is ASan's finding here.
# Everything but the rotorsim CLI (ROTORSIM_BUILD_CLI=OFF; issue 17: "the sanitizer build limited
# to what the sanitizers can find"): the CLI's own code parses its command line (CLI11, the user's
# own arguments) and prints tables and plots; what it reads from files and what it computes is
# librotorsim's (the vehicle data reader, trim, linearise, modes, uncertainty), which this stage
# runs under the sanitizers through the unit and validation tests, and the fuzz stage fuzzes the
# vehicle data reader. The Release stage runs the CLI's tests.
lld=-fuse-ld=lld
# A build-asan/ that an earlier gcc sanitizer stage left: for a new compiler CMake deletes the cache
# and reconfigures without the options given below (a plain build would pass for the sanitizer
# stage), so such a directory is started afresh.
if [ -f build-asan/CMakeCache.txt ] && ! grep -q '^CMAKE_CXX_COMPILER:[A-Z]*=.*clang++-14$' build-asan/CMakeCache.txt; then
  echo "tests/run.sh: build-asan/ was configured with another compiler; starting it afresh" >&2
  rm -rf build-asan
fi
stage sanitize-configure cmake -S . -B build-asan $(generator_for build-asan) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 \
  -DCMAKE_EXE_LINKER_FLAGS=$lld -DCMAKE_SHARED_LINKER_FLAGS=$lld -DCMAKE_MODULE_LINKER_FLAGS=$lld \
  -DROTORSIM_SANITIZE=ON -DROTORSIM_BUILD_BENCH=OFF -DROTORSIM_BUILD_CLI=OFF \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG"
stage sanitize-build cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  stage sanitize-ctest ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 1200

# Fuzzing: libFuzzer targets of every parser of untrusted input (built above in build-asan/), each
# committed corpus replayed once, then each target fuzzed briefly; any finding fails the run.
ROTORSIM_FUZZ_BUILD_DIR=build-asan stage fuzz bash tests/fuzz/run_fuzz.sh
