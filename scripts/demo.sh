#!/usr/bin/env bash
# The main job end to end on the built-in default scene: build what the demo
# needs (the sphtube binary and its format plugins, not the test suite),
# then init | run | compare on Sod, printing the error table, the time taken
# and where the binary is.
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
bash "$top/scripts/install-deps.sh"
cmake -S "$top" -B "$top/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
# sphtube depends on the CSV plugin; netCDF is the one other format.
cmake --build "$top/build" -j"$(nproc)" --target sphtube sphtube_plugin_netcdf
sphtube="$top/build/bin/sphtube"
TIMEFORMAT='pipeline wall time: %R s'
time ("$sphtube" init --scene sod | "$sphtube" run | "$sphtube" compare)
echo
echo "The binary is $sphtube; to type 'sphtube' as the examples do:"
echo "  export PATH=\"$top/build/bin:\$PATH\""
