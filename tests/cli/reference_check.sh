#!/usr/bin/env bash
# `render --reference REF.png` (src/cli/reference_check.hpp): the first run writes REF and
# exits 0; a matching render exits 0 and leaves nothing else; a different one exits 1 and
# writes REF.actual.png (the render, byte for byte what -o writes) and REF.diff.png (same size)
# beside REF; compare's thresholds under --reference-* decide; --reference-update replaces
# REF; a reference of another size, a bad reference name or threshold exit 2 with nothing left.
# usage: reference_check.sh RASTERPIPE
set -u
rasterpipe=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { failures=$((failures + 1)); echo "FAIL $1"; }

cat > "$work/scene.json" <<'SCENE'
{"camera": {"position": [0, 1, 6], "look_at": [0, 0, 0]},
 "objects": [{"primitive": "cube"}]}
SCENE
mkdir "$work/golden"
ref=$work/golden/cube.png
render() { "$rasterpipe" render "$work/scene.json" --width 64 --height 48 "$@"; }

# 1. No reference yet: written, said on stderr, exit 0.
render --reference "$ref" > "$work/1.out" 2> "$work/1.err"; rc=$?
[ $rc -eq 0 ] || fail "first run exited $rc: $(cat "$work/1.err")"
[ -f "$ref" ] || fail "the reference was not written"
grep -q "no reference yet: wrote $ref" "$work/1.err" || fail "the first run does not say it wrote the reference: $(cat "$work/1.err")"
render -o "$work/plain.png" > /dev/null || fail "render -o failed"
cmp -s "$ref" "$work/plain.png" || fail "the reference is not what render -o writes"

# 2. The same render: exit 0, the reference untouched, nothing beside it.
render --reference "$ref" > "$work/2.out" 2>&1; rc=$?
[ $rc -eq 0 ] || fail "a matching render exited $rc: $(cat "$work/2.out")"
cmp -s "$ref" "$work/plain.png" || fail "a matching run changed the reference"
[ "$(ls "$work/golden")" = "cube.png" ] || fail "a matching run left files: $(ls "$work/golden")"

# 3. A different render (another background): exit 1, the render and the diff beside REF.
render --background '#ff0000' -o "$work/red.png" > /dev/null || fail "render --background failed"
render --background '#ff0000' --reference "$ref" > "$work/3.out" 2> "$work/3.err"; rc=$?
[ $rc -eq 1 ] || fail "a different render exited $rc, not 1: $(cat "$work/3.err")"
cmp -s "$work/golden/cube.actual.png" "$work/red.png" || fail "cube.actual.png is not the render"
info=$(oiiotool --info "$work/golden/cube.diff.png" 2>&1)
echo "$info" | grep -q "64 x  *48" || fail "cube.diff.png is not a 64x48 image: $info"
cmp -s "$ref" "$work/plain.png" || fail "a failing run changed the reference"
grep -q "cube.actual.png" "$work/3.err" || fail "the failure does not name cube.actual.png: $(cat "$work/3.err")"

# 4. compare's thresholds: every pixel may fail (--reference-failpercent 100, warn the same),
#    so it passes, and the leftovers of run 3 are removed.
render --background '#ff0000' --reference "$ref" --reference-failpercent 100 --reference-warnpercent 100 > "$work/4.out" 2>&1; rc=$?
[ $rc -eq 0 ] || fail "--reference-failpercent 100 exited $rc: $(cat "$work/4.out")"
[ "$(ls "$work/golden")" = "cube.png" ] || fail "a pass left files: $(ls "$work/golden")"
# --reference-threshold is --reference-fail: 1.0 lets every channel differ; the warn
# threshold still counts them, and a warn exits 0.
render --background '#ff0000' --reference "$ref" --reference-threshold 1 > "$work/4b.out" 2>&1; rc=$?
[ $rc -eq 0 ] || fail "--reference-threshold 1 exited $rc: $(cat "$work/4b.out")"
grep -qi "warn" "$work/4b.out" || fail "--reference-threshold 1 did not warn: $(cat "$work/4b.out")"

# 5. --reference-update replaces it on purpose.
render --background '#ff0000' --reference "$ref" --reference-update > "$work/5.out" 2> "$work/5.err"; rc=$?
[ $rc -eq 0 ] || fail "--reference-update exited $rc"
cmp -s "$ref" "$work/red.png" || fail "--reference-update did not write the render"
grep -q "replaced the reference" "$work/5.err" || fail "--reference-update does not say so: $(cat "$work/5.err")"
[ "$(ls "$work/golden")" = "cube.png" ] || fail "--reference-update left files: $(ls "$work/golden")"

# 6. Another size cannot be compared: exit 2, nothing left beside REF.
"$rasterpipe" render "$work/scene.json" --width 32 --height 48 --background '#ff0000' --reference "$ref" > "$work/6.out" 2>&1; rc=$?
[ $rc -eq 2 ] || fail "another size exited $rc, not 2: $(cat "$work/6.out")"
grep -q "differ in size" "$work/6.out" || fail "another size: no message: $(cat "$work/6.out")"
[ "$(ls "$work/golden")" = "cube.png" ] || fail "another size left files: $(ls "$work/golden")"

# 7. Bad usage: exit 2 before rendering, nothing written.
expect_usage() {  # NAME WORD-IN-MESSAGE ARGS...
  local name=$1 word=$2; shift 2
  render "$@" > "$work/u.out" 2>&1; local rc=$?
  [ $rc -eq 2 ] || fail "$name exited $rc, not 2"
  grep -q -- "$word" "$work/u.out" || fail "$name: the message does not name $word: $(cat "$work/u.out")"
}
expect_usage "a .jpg reference" "--reference" --reference "$work/golden/cube.jpg"
expect_usage "a missing folder" "folder does not exist" --reference "$work/nowhere/cube.png"
expect_usage "--reference-update alone" "--reference-update" --reference-update -o "$work/x.png"
expect_usage "a negative threshold" "--reference-fail" --reference "$ref" --reference-threshold -1
expect_usage "a bad threshold" "--reference-failpercent" --reference "$ref" --reference-failpercent abc
[ ! -e "$work/x.png" ] && [ ! -e "$work/golden/cube.jpg" ] && [ ! -e "$work/nowhere" ] || fail "bad usage wrote a file"
[ "$(ls "$work/golden")" = "cube.png" ] || fail "bad usage left files: $(ls "$work/golden")"

[ $failures -eq 0 ] && echo "reference_check: all passed"
exit $failures
