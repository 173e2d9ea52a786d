#!/usr/bin/env bash
# The example scene files (examples/, installed in
# /usr/share/doc/sphtube/examples) run as their comments say:
#   check_examples.sh BINARY EXAMPLES_DIR
# Each "#   sphtube ..." line of a file's comments is run, in order, in a
# scratch directory holding a copy of the file, with sphtube on PATH; every
# file must have at least one, and each must load with `init --print-scene`.
set -uo pipefail
binary=$(readlink -f "$1")
examples=$(cd "$2" && pwd)
failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir "$work/bin"
ln -s "$binary" "$work/bin/sphtube"
count=0
for file in "$examples"/*.ini; do
  name=$(basename "$file")
  dir=$work/${name%.ini}
  mkdir "$dir"
  cp "$file" "$dir/"
  count=$((count + 1))
  (cd "$dir" && "$binary" init --print-scene "$name" >/dev/null) || fail "$name: does not load"
  commands=$(sed -n 's/^#   \(sphtube .*\)$/\1/p' "$file")
  [ -n "$commands" ] || fail "$name: no '#   sphtube ...' command in its comments"
  while IFS= read -r command; do
    [ -n "$command" ] || continue
    (cd "$dir" && PATH="$work/bin:$PATH" bash -euo pipefail -c "$command") >"$dir/.out" 2>"$dir/.err" ||
      fail "$name: '$command' failed: $(tail -n 3 "$dir/.err")"
  done <<<"$commands"
done
[ "$count" -gt 0 ] || fail "no example scene in $examples"
[ "$failures" -eq 0 ] || { echo "$failures failure(s)" >&2; exit 1; }
echo "examples: $count scene files ran"
