#!/usr/bin/env bash
# The repository is self-contained (issue 8): no file cites a document or a
# path outside it.
#   check_self_contained.sh SOURCE_DIR
# Fails when a file
#   - names a Markdown document (NAME.md) that is not one of the
#     repository's own (README.md, docs/*.md),
#   - names a relative path that climbs above the repository (more "../"
#     than the file is deep),
#   - cites a docs/*.md file that does not exist, or a section
#     "(docs/X.md, Section)" that X.md has no "## Section" heading for.
# It names no outside document itself: what it knows is the repository's.
# The files checked are those git knows (tracked, or new and not ignored);
# outside git (a source package), every file but build output.
# A failure prints file:line and what, and exits 1.
set -euo pipefail

top=${1:?usage: check_self_contained.sh SOURCE_DIR}
cd "$top"
self=tests/docs/check_self_contained.sh

files=()
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  while IFS= read -r -d '' f; do
    [ -f "$f" ] && files+=("$f")
  done < <(git ls-files -z --cached --others --exclude-standard)
else
  while IFS= read -r -d '' f; do
    files+=("${f#./}")
  done < <(find . \( -name .git -o -name 'build*' -o -name 'obj-*' -o -path ./debian/tmp \
                    -o -path ./debian/.debhelper -o -path ./debian/sphtube -o -path ./debian/sphtube-netcdf \) \
                  -prune -o -type f -print0)
fi

checked=()
for f in "${files[@]}"; do [ "$f" = "$self" ] || checked+=("$f"); done
[ ${#checked[@]} -gt 0 ] || { echo "FAIL: no files found under $top" >&2; exit 1; }

# One grep for every line that may matter (-I skips binary files such as the
# figures, -H names the file even for one), then one awk pass that judges
# each: forks are what makes a shell check slow.
status=0
{ grep -HnIE '[A-Za-z0-9_-]\.md|\.\./' -- "${checked[@]}" || true; } |
  awk -v own="$(printf '%s\n' "${files[@]}" | grep -E '(^|/)[^/]+\.md$' | sed 's|.*/||' | sort -u | tr '\n' ' ')" '
    function fail(what) { print "FAIL: " where ": " what > "/dev/stderr"; failures++ }
    function exists(path,   line, ok) {
      if (!(path in known)) {
        ok = (getline line < path) >= 0
        known[path] = ok
        if (ok) {
          # The "## " headings of a document, for its cited sections.
          do { if (index(line, "## ") == 1) headings[path] = headings[path] "\n" substr(line, 4) }
          while ((getline line < path) > 0)
          close(path)
        }
      }
      return known[path]
    }
    function has_heading(path, section) {
      return index(headings[path] "\n", "\n" section) > 0
    }
    {
      # file:line:text
      colon = index($0, ":"); file = substr($0, 1, colon - 1); rest = substr($0, colon + 1)
      colon = index(rest, ":"); where = file ":" substr(rest, 1, colon - 1); text = substr(rest, colon + 1)

      # Markdown documents: only the repository'"'"'s own (a name built from a
      # shell variable, as "$out/X.md", is an output, not a citation).
      t = text
      while (match(t, /[$A-Za-z0-9_.\/-]*[A-Za-z0-9_-]\.md/)) {
        name = substr(t, RSTART, RLENGTH); t = substr(t, RSTART + RLENGTH)
        if (index(name, "$")) continue
        sub(/.*\//, "", name)
        if (index(" " own, " " name " ") == 0) fail("names " name ", which is not a document of the repository")
      }
      # Relative paths that climb above the repository.
      depth = gsub(/\//, "/", file)
      t = text
      while (match(t, /(\.\.\/)+/)) {
        if (RLENGTH / 3 > depth) fail("names a path above the repository: " text)
        t = substr(t, RSTART + RLENGTH)
      }
      # Cited docs exist, and so do the sections cited in them.
      t = text
      while (match(t, /docs\/[A-Za-z0-9_-]+\.md(, [A-Za-z][A-Za-z0-9 -]*[A-Za-z0-9])?/)) {
        cite = substr(t, RSTART, RLENGTH); t = substr(t, RSTART + RLENGTH)
        comma = index(cite, ", ")
        doc = comma ? substr(cite, 1, comma - 1) : cite
        if (!exists(doc)) { fail("cites " doc ", which does not exist"); continue }
        if (comma && !has_heading(doc, substr(cite, comma + 2)))
          fail("cites section \"" substr(cite, comma + 2) "\" of " doc ", which has no such heading")
      }
    }
    END { if (failures) { print failures " failure(s): cite docs/ in the repository instead (see docs/CODING.md, Comments)" > "/dev/stderr"; exit 1 } }
  ' || status=$?
[ "$status" -eq 0 ] || exit 1
echo "self-contained: ${#checked[@]} files, no citation outside the repository"
