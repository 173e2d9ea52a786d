#!/usr/bin/env bash
# Installed use (issue 4): builds the .debs, installs them with apt-get,
# then runs the installed binary with no environment variables set, from a
# directory outside the source tree: the Sod pipeline, a netCDF snapshot
# written and read through the installed plugin, `sphtube plugins`, `man
# sphtube-run`; then removes sphtube-netcdf alone and checks that sphtube
# still works and names the missing plugin; then purges both. Run as root,
# on a machine where the packages may be installed and removed.
#   scripts/test-installed.sh [--debs DIR]   (DIR: use .debs built already)
set -euo pipefail
top=$(cd "$(dirname "$0")/.." && pwd)
start=$SECONDS
debs=
if [ "${1:-}" = "--debs" ]; then
  debs=$(cd "$2" && pwd)
else
  debs=$(mktemp -d)
  bash "$top/scripts/build-deb.sh" "$debs"
fi
core=$(ls "$debs"/sphtube_*.deb)
netcdf=$(ls "$debs"/sphtube-netcdf_*.deb 2>/dev/null || true)

work=$(mktemp -d /tmp/sphtube-installed-XXXXXX)
cleanup() {
  apt-get purge -y -q sphtube sphtube-netcdf >/dev/null 2>&1 || true
  rm -rf "$work"
}
trap cleanup EXIT
export DEBIAN_FRONTEND=noninteractive
apt-get install -y -q "$core" ${netcdf:+"$netcdf"}

# The installed binary as a user would meet it: nothing of ours in the
# environment, PATH as a login shell has it, in an empty directory.
clean() { (cd "$work" && env -i PATH=/usr/bin:/bin HOME="$work" "$@"); }
check() { echo "installed: $*"; }
has_plugins() { clean sphtube --help | grep -q '^  plugins '; }

[ "$(clean sh -c 'command -v sphtube')" = /usr/bin/sphtube ]
clean sphtube --version
clean sh -c 'sphtube init --scene sod | sphtube run | sphtube compare --max-l1 rho=4e-3'
check "Sod pipeline ok"

if [ -z "$netcdf" ]; then
  check "SKIP netCDF: no sphtube-netcdf package was built"
elif ! has_plugins; then
  check "SKIP netCDF and 'sphtube plugins': this sphtube has no plugin commands yet"
else
  clean sphtube plugins | tee "$work/plugins.txt"
  grep -qE '/usr/lib/[^ ]*/sphtube/plugins/csv\.so' "$work/plugins.txt"
  grep -qE '/usr/lib/[^ ]*/sphtube/plugins/netcdf\.so' "$work/plugins.txt"
  check "sphtube plugins lists csv.so and netcdf.so under /usr/lib"
  clean sphtube -q init --scene sod -o sod.nc
  clean sphtube -q run sod.nc -o end.nc
  clean sphtube compare end.nc --max-l1 rho=4e-3
  clean sphtube convert end.nc -o end.csv
  clean sphtube compare end.csv --against end.nc --format csv
  check "netCDF snapshot written and read through the installed plugin"
fi

clean man sphtube-run | grep -q 'sphtube-run - evolve a snapshot'
clean sphtube help run | grep -q 'sphtube-run - evolve a snapshot'
check "man sphtube-run and sphtube help run render the installed page"
# The bash completion where bash-completion loads it by the command's name,
# completing against the installed binary.
completion=/usr/share/bash-completion/completions/sphtube
[ -f "$completion" ]
clean bash -c "source $completion; COMP_WORDS=(sphtube init --scene so); COMP_CWORD=3; _sphtube; printf '%s\\n' \"\${COMPREPLY[@]}\"" |
  grep -x sod >/dev/null
check "bash completion installed at $completion, completing scene names"
# The example scenes, each loading from where the package puts them.
examples=(/usr/share/doc/sphtube/examples/*.ini)
[ -f "${examples[0]}" ]
for example in "${examples[@]}"; do clean sphtube init --print-scene "$example" >/dev/null; done
check "${#examples[@]} example scenes in /usr/share/doc/sphtube/examples load"
echo "installed files:"
dpkg -L sphtube ${netcdf:+sphtube-netcdf} | sort -u | while read -r f; do [ -z "$f" ] || [ -d "$f" ] || echo "  $f"; done

if [ -n "$netcdf" ]; then
  apt-get remove -y -q sphtube-netcdf
  clean sh -c 'sphtube init | sphtube -q run | sphtube compare --max-l1 rho=4e-3'
  check "sphtube-netcdf removed: the Sod pipeline still works"
  if has_plugins; then
    status=0
    clean sphtube init -o gone.nc 2>"$work/err.txt" || status=$?
    cat "$work/err.txt"
    [ "$status" -eq 1 ] || { echo "expected exit 1 without the netCDF plugin, got $status" >&2; exit 1; }
    grep -q 'netcdf' "$work/err.txt" && grep -q 'sphtube-netcdf' "$work/err.txt"
    [ ! -e "$work/gone.nc" ]
    check "without sphtube-netcdf: exit 1, and the message names the plugin and its package"
  fi
fi

apt-get purge -y -q sphtube sphtube-netcdf
[ ! -e /usr/bin/sphtube ]
check "purged; total $((SECONDS - start)) s"
