#!/usr/bin/env bash
# Installs the Debian 12 packages sphtube needs to build, test and package.
# Does nothing when they are all present already. Run as root.
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libboost-program-options-dev libspdlog-dev catch2
  libnetcdf-dev  # the netCDF format plugin (the core does not link it)
  netcdf-bin     # ncdump and ncgen for the netCDF tests
  binutils       # readelf and nm: the tests check what the binary and plugins link and export
  gnuplot-nox  # plot-data tests render figures with it
  python3-xarray python3-netcdf4 python3-pandas python3-matplotlib  # tests/python, docs/PYTHON.md
  python3-numpy  # scripts/block-steps.py (bench.sh block-steps)
  # tests/man: man --warnings renders every page, lexgrog reads its NAME
  man-db groff-base
  parallel  # GNU parallel: the sweep tests run a plan with it (tests/cli/test_sweep.cpp)
  # scripts/fuzz.sh: clang with libFuzzer and the sanitizer runtimes
  # (libclang_rt.fuzzer is in libclang-rt-14-dev)
  clang-14 libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -q
apt-get install -y --no-install-recommends "${missing[@]}"
