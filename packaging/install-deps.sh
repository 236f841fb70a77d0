#!/usr/bin/env bash
# Installs rotorsim's build and test dependencies from Debian 12 packages (see README.md).
# Skips apt entirely when everything is already installed, so repeated runs cost nothing.
set -euo pipefail
packages=(
  build-essential cmake pkg-config          # toolchain
  ninja-build                               # the build tool tests/run.sh uses (faster than make here)
  libeigen3-dev                             # linear algebra
  libsundials-dev                           # CVODE (static archives are linked into the FMUs)
  libsuitesparse-dev                        # KLU sparse solver
  libxml2-dev libxml2-utils                 # modelDescription / SSP parsing, xmllint schema checks
  libzip-dev                                # FMU and SSP archives
  libmatio-dev                              # rotorsim-master's MAT-file results
  libcli11-dev libfmt-dev                   # command lines, formatting
  libtomlplusplus-dev                       # vehicle data files (TOML), used header-only
  libgtest-dev libbenchmark-dev             # tests and benchmarks
  binutils                                  # nm / readelf checks of the FMU binaries
  gnuplot-nox                               # rotorsim CLI sweep plots (SVG)
  openmpi-bin libopenmpi-dev                # rotorsim-master sweep under mpirun
  clang-14 libclang-rt-14-dev lld-14        # the sanitizer + fuzz stage of tests/run.sh: clang, libFuzzer, ASan/UBSan runtimes, lld
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "installing: ${missing[*]}"
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
