#!/usr/bin/env bash
# The main job from a clean clone: dependencies, Release build, then the main scenario through
# the master. README.md's first command. Results go to results/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash packaging/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
mkdir -p results
# Until the Puma, the pilot and the sensors land (issues 3-6), the main scenario is the frigate
# alone: ShipMotion.fmu in sea state 4, stepped by the master and checked against its reference.
# The build packs the scenario and its FMU into build/scenarios/ship_only.ssp.
build/bin/rotorsim-master run build/scenarios/ship_only.ssp --output results/ship_only.csv \
  --expect scenarios/reference/ship_only.csv --rtol 1e-9 --atol 1e-9
echo "results: results/ship_only.csv"
