# shellcheck shell=bash
# Sourced by the report scripts (accuracy-report.sh, scheme-choice.sh):
# what they read from sweep's tables and the scenes. Needs $sphtube.

# columns "NAME ..." [SEP [EMPTY]] < TABLE: the named columns of a CSV table
# with a header line (sweep's), one line per row, the header left out,
# SEP-separated (default ","); EMPTY (default nothing) for an empty field
# or a column the table does not have.
columns() {
  awk -F, -v want="$1" -v sep="${2:-,}" -v empty="${3:-}" '
    NR == 1 { n = split(want, w, " "); for (i = 1; i <= NF; ++i) col[$i] = i; next }
    { for (k = 1; k <= n; ++k) {
        v = (w[k] in col) ? $col[w[k]] : ""
        printf "%s%s", (k > 1 ? sep : ""), (v == "" ? empty : v)
      }
      print "" }'
}

# scene_n SCENE: the scene's particles.n (450, the key's default, where the
# scene sets none); fails with init when SCENE is no scene
scene_n() {
  local n
  # shellcheck disable=SC2154  # $sphtube: the sourcing script's
  n=$("$sphtube" init --print-scene "$1" | awk -F' *= *' '$1 == "n" {print $2}') || return
  echo "${n:-450}"
}
