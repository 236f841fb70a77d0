#!/usr/bin/env bash
# The whole test suite from a clean clone: dependencies, a Release build with every test, then
# the same suite under AddressSanitizer + UndefinedBehaviorSanitizer. README.md's test command.
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/install-deps.sh
jobs=$(nproc)

cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs" --timeout 600

# -O1 -g1 for the sanitizer build: line tables are enough for ASan/UBSan reports, and -O2 -g of the
# Eigen-heavy files under the sanitizers costs minutes each (measured: 233 s against 74 s for one).
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DROTORSIM_SANITIZE=ON -DROTORSIM_BUILD_BENCH=OFF \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG"
cmake --build build-asan -j"$jobs"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 1200

# Fuzzing: libFuzzer targets of every parser of untrusted input (clang-14, ASan + UBSan, build-fuzz/),
# each committed corpus replayed once, then each target fuzzed briefly; any finding fails the run.
bash tests/fuzz/run_fuzz.sh
