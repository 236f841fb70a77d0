#!/usr/bin/env bash
# CI stage of tests/run.sh (README.md, "Fuzzing"): builds the libFuzzer targets (clang-14, ASan +
# UBSan; in the sanitizer build given by ROTORSIM_FUZZ_BUILD_DIR, else a standalone build-fuzz/),
# fuzzes each target for a short bounded time from a scratch copy of its corpus and replays every
# committed corpus input once. Any crash, leak, UBSan report, uncaught exception or timeout fails
# the stage (the reproducer is kept under <build>/findings/).
# ROTORSIM_FUZZ_SECONDS (default 12) sets the fuzzing time per target; the runs go $(nproc) at a
# time (each is one process on one core; every target still gets its full seconds). Dependencies
# come from packaging/install-deps.sh (run by tests/run.sh first).
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${ROTORSIM_FUZZ_SECONDS:-12}
jobs=$(nproc)
stage_start=$(date +%s)
src=tests/fuzz
# ROTORSIM_FUZZ_BUILD_DIR: a clang sanitizer build that has the targets already (tests/run.sh's
# build-asan, ROTORSIM_SANITIZE_FUZZ_TARGETS); otherwise the standalone build-fuzz/.
build=${ROTORSIM_FUZZ_BUILD_DIR:-build-fuzz}
bin=$build/tests/fuzz
findings=$build/findings

if [ -z "${ROTORSIM_FUZZ_BUILD_DIR:-}" ]; then
  # Ninja, unless build-fuzz exists already with another generator (CMake refuses to switch).
  generator=()
  [ -f build-fuzz/CMakeCache.txt ] || generator=(-G Ninja)
  cmake -S . -B build-fuzz "${generator[@]}" -DROTORSIM_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 >/dev/null
fi
cmake --build "$build" --target fuzz_all -j"$jobs"
build_end=$(date +%s)

targets=(model_description model_description_xsd ssd ssv zip csv vehicle_data events input_table)
dict_of() {
  case $1 in
    model_description*) echo "-dict=$src/model_description.dict" ;;
    ssd | ssv) echo "-dict=$src/ssp.dict" ;;
    vehicle_data) echo "-dict=$src/vehicle_data.dict" ;;
    events) echo "-dict=$src/events.dict" ;;
  esac
}
# The targets that read a path write each input to a scratch file under $TMPDIR: tmpfs when there
# is one (measured: fuzz_zip is I/O-bound on disk, 25 s of CPU in 600 s).
if [ -d /dev/shm ] && [ -w /dev/shm ]; then export TMPDIR=/dev/shm; fi
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
rm -rf "$findings"
mkdir -p "$findings"
export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
total=$((2 * ${#targets[@]}))
names=()
logs=()
# run <name> <log> <command...>: starts the run in the background, at most $jobs at a time; its
# exit status lands in <log>.status; the verdicts are printed in order once all have ended.
run() {
  local name=$1 log=$2
  shift 2
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  names+=("$name")
  logs+=("$log")
  (
    t0=$SECONDS
    status=0
    "$@" >"$log" 2>&1 || status=$?
    echo "$status $((SECONDS - t0))" >"$log.status"
  ) &
}
# The fuzz runs first: an odd number of them on two cores leaves one core free in the last
# round, which the short replays then take (issue 17: CI time).
for t in "${targets[@]}"; do
  mkdir -p "$scratch/corpus_$t"
  cp "$src"/corpus/"$t"/* "$scratch/corpus_$t/"
  # shellcheck disable=SC2046
  run "fuzz_${t} ${seconds} s" "$scratch/fuzz_$t.log" \
    "$bin/fuzz_$t" $(dict_of "$t") -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$findings/$t-" "$scratch/corpus_$t"
done
for t in "${targets[@]}"; do
  # Replay: each committed input once, as its own run (crash-free, leak-free, no UBSan report).
  run "fuzz_${t} replay ($(ls "$src/corpus/$t" | wc -l) inputs)" "$scratch/replay_$t.log" \
    "$bin/fuzz_$t" -timeout=10 "$src"/corpus/"$t"/*
done
wait
failed=()
for i in "${!names[@]}"; do
  name=${names[$i]} log=${logs[$i]}
  read -r status secs <"$log.status" || { status=1 secs=0; }
  if [ "$status" -eq 0 ]; then
    printf '%2d/%d Test: %-40s Passed  %4d s  %s\n' $((i + 1)) "$total" "$name" "$secs" \
      "$(grep -Eo 'cov: [0-9]+ ft: [0-9]+' "$log" | tail -1)"
  else
    printf '%2d/%d Test: %-40s ***Failed  %4d s\n' $((i + 1)) "$total" "$name" "$secs"
    grep -E '^(==[0-9]+==ERROR|SUMMARY|.*runtime error|.*Test unit written|.*deadly signal|.*ALARM|.*uncaught)' "$log" |
      head -20 || true
    cp "$log" "$findings/"
    failed+=("$name")
  fi
done
end=$(date +%s)
echo "fuzz stage: build $((build_end - stage_start)) s, replay + fuzzing $((end - build_end)) s, total $((end - stage_start)) s"
if [ ${#failed[@]} -ne 0 ]; then
  echo "FUZZING FAILED: ${failed[*]} (reproducers and logs in $findings/)" >&2
  exit 1
fi
echo "fuzz: $total passed, 0 failed"
