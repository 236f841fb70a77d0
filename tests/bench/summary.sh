#!/bin/sh
# The benchmark summary table (issue 17) from the benchmarks' own output, as Markdown on stdout:
# per vehicle of tests/bench/bench_vehicles.hpp the derivative evaluation (bench_vehicle_eval,
# along the trimmed flight), the real-time factor natively and through the FMU's C ABI and their
# ratio (bench_vehicle_fmu), then the ship landing (bench_ship_landing) and, with --sweep, the
# 100-landing sweep --jobs 2 against --jobs 1 (bench_sweep, about 5 minutes).
# Usage: tests/bench/summary.sh [--sweep] [BUILD_DIR]   (BUILD_DIR defaults to ./build)
# Build first: cmake --build BUILD_DIR --target bench_vehicle_eval bench_vehicle_fmu bench_ship_landing [bench_sweep]
set -eu
sweep=0
build=build
for a in "$@"; do
  case "$a" in
    --sweep) sweep=1 ;;
    -*) echo "summary.sh: unknown option '$a' (--sweep, BUILD_DIR)" >&2; exit 1 ;;
    *) build=$a ;;
  esac
done
bench=$build/tests/bench
for b in bench_vehicle_eval bench_vehicle_fmu bench_ship_landing; do
  [ -x "$bench/$b" ] || { echo "summary.sh: $bench/$b is not built (cmake --build $build --target $b)" >&2; exit 1; }
done
if [ "$sweep" = 1 ] && [ ! -x "$bench/bench_sweep" ]; then
  echo "summary.sh: $bench/bench_sweep is not built (cmake --build $build --target bench_sweep)" >&2; exit 1
fi
load_before=$(cut -d' ' -f1-3 /proc/loadavg)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The benchmarks write their scratch files in the working directory: run them in the bench folder.
(cd "$bench" && ./bench_vehicle_eval --benchmark_format=csv --benchmark_min_time=0.5 2> "$tmp/eval.err") > "$tmp/eval.csv"
(cd "$bench" && ./bench_vehicle_fmu --tsv) > "$tmp/fmu.tsv"
(cd "$bench" && ./bench_ship_landing) > "$tmp/ship.txt"
[ "$sweep" = 1 ] && (cd "$bench" && ./bench_sweep) > "$tmp/sweep.txt"

echo "Measured $(date -u '+%Y-%m-%d %H:%M UTC') on $(nproc) cores, load average $load_before before and $(cut -d' ' -f1-3 /proc/loadavg) after (wall-clock figures: best of 3 runs each)."
echo
echo "| vehicle | integration (default) | us/eval | x real time native | x real time FMU | FMU/native |"
echo "|---|---|---|---|---|---|"
# eval.csv rows: "BM_Derivatives/<label>",iterations,real_time,cpu_time,time_unit,...
awk -F'\t' -v evalcsv="$tmp/eval.csv" '
  BEGIN { while ((getline line < evalcsv) > 0) if (line ~ /^"BM_Derivatives\//) {
            split(line, f, ","); name = f[1]; gsub(/"|BM_Derivatives\//, "", name); us[name] = f[4] } }
  { e = ($1 in us) ? sprintf("%.2f", us[$1]) : "-"
    if ($2 == "-") printf "| %s | %s | - | - | - | - |\n", $1, $5
    else printf "| %s | %s | %s | %s | %s | %s |\n", $1, $5, e, $3, $2, $4 }' "$tmp/fmu.tsv"
echo
sed 's/^/- /' "$tmp/ship.txt"
if [ "$sweep" = 1 ]; then sed 's/^/- /' "$tmp/sweep.txt"; else echo "- 100-run sweep: not run (summary.sh --sweep)"; fi
