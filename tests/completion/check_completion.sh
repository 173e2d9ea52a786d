#!/usr/bin/env bash
# The bash completion (cmd/sphtube.bash-completion) sourced in bash and asked
# to complete command lines as bash would, against the real binary:
#   check_completion.sh BINARY COMPLETION
# A failure prints the line, what was offered and what was wanted; exits 1.
set -uo pipefail
binary=$(readlink -f "$1")
completion=$(readlink -f "$2")
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/bin" "$work/files"
ln -s "$binary" "$work/bin/sphtube"
touch "$work/files/tube.ini" "$work/files/run.csv"
export PATH="$work/bin:$PATH"
cd "$work/files"

# shellcheck source=/dev/null
source "$completion"
complete -p sphtube | grep -q -- '-F _sphtube' || fail "'complete -p sphtube' does not name _sphtube"

# The words bash offers for LINE, the cursor at its end, one a line. Words
# are split at blanks and, as bash does by default, around "=".
offered() {
  local line=$1
  local spaced=${line//=/ = }
  read -r -a COMP_WORDS <<<"$spaced"
  [[ $line == *" " || $line == *= ]] && COMP_WORDS+=("")
  COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
  COMP_LINE=$line
  COMP_POINT=${#line}
  COMPREPLY=()
  _sphtube
  printf '%s\n' "${COMPREPLY[@]}"
}

# expect LINE WORD...: each WORD is offered for LINE.
expect() {
  local line=$1 word got
  shift
  got=$(offered "$line")
  for word in "$@"; do
    grep -qxF -- "$word" <<<"$got" || fail "'$line<TAB>' does not offer '$word'; offers: $(tr '\n' ' ' <<<"$got")"
  done
}

# refuse LINE WORD...: no WORD is offered for LINE.
refuse() {
  local line=$1 word got
  shift
  got=$(offered "$line")
  for word in "$@"; do
    grep -qxF -- "$word" <<<"$got" && fail "'$line<TAB>' offers '$word'"
  done
}

# Subcommands, from the binary's command table.
expect "sphtube " init run compare convert help
expect "sphtube co" compare convert
refuse "sphtube co" init
expect "sphtube -q " init run
expect "sphtube --" --version --help --progress
# Each command's options, from its --help, and the global ones after it.
expect "sphtube run --" --t-end --every --set --threads --output --format --deflate --snapshot --time --no-history
expect "sphtube init -" --scene --set --list --print-scene --output -o -s -n -q -v --verbose --progress
expect "sphtube compare --m" --max-l1
refuse "sphtube compare --" --t-end
for command in $(sphtube --help | awk '/^Commands:/ {on = 1; next} on && /^$/ {exit} on {print $1}'); do
  [ "$command" = help ] && continue
  # shellcheck disable=SC2046
  expect "sphtube $command --" $(sphtube "$command" --help | grep -E '^  +-' | grep -oE -- '--[a-z0-9][a-z0-9-]*' | sort -u)
done
# Scene names from `init --list`, and files.
expect "sphtube init --scene " sod worksheet toro-2 sound-wave tube.ini
expect "sphtube init -s to" toro-1 toro-5
expect "sphtube init --print-scene shu" shu-osher
# --set keys from `init --help`, with the "=" to type the value after.
expect "sphtube init --set visc" viscosity.alpha= viscosity.switch=
expect "sphtube run --set sph.k" sph.kernel=
refuse "sphtube init --set visc" sod
expect "sphtube init --set viscosity.alpha=" # a value: nothing offered, nothing fails
# Files where a file goes; nothing where a number goes.
expect "sphtube run " run.csv tube.ini
expect "sphtube compare run.csv --against " run.csv
expect "sphtube run -o " run.csv
refuse "sphtube run --threads " run.csv
refuse "sphtube init -n " run.csv
# Formats: the plugins for a snapshot writer, compare's own for compare.
expect "sphtube init --format " csv
expect "sphtube compare --format " table csv run
# help's topics.
expect "sphtube help " run scene plugin

[ "$failures" -eq 0 ] || { echo "$failures failure(s)" >&2; exit 1; }
echo "completion: ok"
