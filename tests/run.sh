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

# -O1 -g1 for the sanitizer build: line tables are enough for ASan/UBSan reports, and -O2 -g of the
# Eigen-heavy files under the sanitizers costs minutes each (measured: 233 s against 74 s for one).
# Everything but the rotorsim CLI (ROTORSIM_BUILD_CLI=OFF; issue 17: "the sanitizer build limited
# to what the sanitizers can find"): the CLI's own code parses its command line (CLI11, the user's
# own arguments) and prints tables and plots; what it reads from files and what it computes is
# librotorsim's (the vehicle data reader, trim, linearise, modes, uncertainty), which this stage
# runs under the sanitizers through the unit and validation tests, and the fuzz stage fuzzes the
# vehicle data reader. The Release stage runs the CLI's tests.
stage sanitize-configure cmake -S . -B build-asan $(generator_for build-asan) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DROTORSIM_SANITIZE=ON -DROTORSIM_BUILD_BENCH=OFF -DROTORSIM_BUILD_CLI=OFF \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG"
stage sanitize-build cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  stage sanitize-ctest ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 1200

# Fuzzing: libFuzzer targets of every parser of untrusted input (clang-14, ASan + UBSan, build-fuzz/),
# each committed corpus replayed once, then each target fuzzed briefly; any finding fails the run.
stage fuzz bash tests/fuzz/run_fuzz.sh
