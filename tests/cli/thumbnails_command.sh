#!/usr/bin/env bash
# `rasterpipe thumbnails DIR_OR_FILES… -o OUTDIR` (src/cli/command_thumbnails.cpp): every
# .gltf/.glb found recursively (any case; other files left alone) and each file named, with
# output names mirroring the input's relative path; each picture byte for byte what
# `rasterpipe thumbnail` makes; a broken file reported with its reason while the others are
# written (exit 1); plain progress lines off a terminal and a bar on one (script(1)); the
# summary; bad usage exits 2 before anything is rendered.
# usage: thumbnails_command.sh RASTERPIPE SOURCE_DIR
set -u
rasterpipe=$1 source_dir=$2
pixels() { python3 "$source_dir/tests/cli/png_pixels.py" "$@"; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { failures=$((failures + 1)); echo "FAIL $1"; }

models=$work/models
mkdir -p "$models/sub/deeper"
cp "$source_dir/scenes/gltf/blender_like.glb" "$models/a.glb"
cp "$source_dir/scenes/gltf/hierarchy.gltf" "$models/sub/b.gltf"
cp "$source_dir/scenes/gltf/lit/lit_spheres.gltf" "$models/sub/deeper/c.GLTF"
cp "$source_dir/scenes/gltf/bad/invalid_json.gltf" "$models/sub/broken.gltf"
echo "not a model" > "$models/notes.txt"
echo '{"objects": [{"primitive": "cube"}]}' > "$work/extra.json"

"$rasterpipe" thumbnails "$models" "$work/extra.json" -o "$work/out" --size 48 --jobs 2 > "$work/run.out" 2> "$work/run.err"; rc=$?
[ $rc -eq 1 ] || fail "a batch with a broken file exited $rc, not 1: $(cat "$work/run.err")"
for picture in a.png sub/b.png sub/deeper/c.png extra.png; do
  if [ -f "$work/out/$picture" ]; then
    [ "$(pixels "$work/out/$picture" size)" = "48 48 4" ] || fail "$picture is not 48x48 RGBA: $(pixels "$work/out/$picture" size)"
  else
    fail "$picture was not written"
  fi
done
[ ! -e "$work/out/sub/broken.png" ] || fail "the broken file has a picture"
[ ! -e "$work/out/notes.png" ] || fail "notes.txt was rendered"
[ "$(find "$work/out" -type f | wc -l)" -eq 4 ] || fail "unexpected files: $(find "$work/out" -type f)"
# The same pictures as the single-file command (what the desktop thumbnailer runs).
"$rasterpipe" thumbnail "$models/sub/b.gltf" "$work/b.png" --size 48 || fail "thumbnail b.gltf exited $?"
cmp -s "$work/b.png" "$work/out/sub/b.png" || fail "sub/b.png differs from 'rasterpipe thumbnail' of the same file"
# Off a terminal: a line per file, then the failure with its reason, then the summary.
[ "$(grep -c '^rasterpipe thumbnails: ([0-9]/5) written: ' "$work/run.err")" -eq 4 ] || fail "not 4 'written' lines: $(cat "$work/run.err")"
grep -q "^rasterpipe thumbnails: (./5) failed: $models/sub/broken.gltf: " "$work/run.err" || fail "no progress line for the failure"
grep -q "^rasterpipe thumbnails: failed: $models/sub/broken.gltf: tinygltf rejects the file: .*(exit code 2)$" "$work/run.err" ||
  fail "the failure's reason is not in the summary: $(cat "$work/run.err")"
grep -qE "^rasterpipe thumbnails: 4 rendered, 1 failed in [0-9]+\.[0-9]+ s \(2 jobs" "$work/run.err" ||
  fail "no summary line: $(cat "$work/run.err")"

# Only good files: exit 0. On a terminal (script(1) gives one): a bar redrawn with \r.
rm -f "$models/sub/broken.gltf"
script -qec "'$rasterpipe' thumbnails '$models' -o '$work/tty' --size 32" /dev/null > "$work/tty.out" 2>&1; rc=$?
[ $rc -eq 0 ] || fail "a batch of good files on a terminal exited $rc: $(cat "$work/tty.out")"
grep -q $'\r\[#*\.*\] 3/3 thumbnails' "$work/tty.out" || fail "no progress bar on a terminal: $(cat -A "$work/tty.out" | head -5)"
grep -q "written: " "$work/tty.out" && fail "a terminal got plain progress lines"
[ -f "$work/tty/sub/deeper/c.png" ] || fail "the terminal run did not write sub/deeper/c.png"

# Bad usage: exit 2, nothing rendered.
expect_usage() {  # NAME WORD ARGS...
  local name=$1 word=$2; shift 2
  "$rasterpipe" thumbnails "$@" > "$work/u.out" 2>&1; local rc=$?
  [ $rc -eq 2 ] || fail "$name exited $rc, not 2: $(cat "$work/u.out")"
  grep -q -- "$word" "$work/u.out" || fail "$name: the message does not say $word: $(cat "$work/u.out")"
}
expect_usage "no -o" "-o OUTDIR" "$models"
expect_usage "no input" "no input" -o "$work/none1"
expect_usage "a missing input" "no such file or folder" "$work/missing" -o "$work/none2"
expect_usage "--jobs 0" "--jobs" "$models" -o "$work/none3" --jobs 0
mkdir "$work/other"; cp "$models/a.glb" "$work/other/a.glb"   # both give OUTDIR/a.png
expect_usage "two inputs for one picture" "would write the same picture" "$models" "$work/other" -o "$work/none4"
# a.gltf beside a.glb: both keep their extension.
cp "$source_dir/scenes/gltf/unlit.gltf" "$models/a.gltf"
"$rasterpipe" thumbnails "$models" -o "$work/both" --size 16 -q > "$work/both.out" 2>&1 || fail "a.gltf beside a.glb exited $?: $(cat "$work/both.out")"
[ -f "$work/both/a.glb.png" ] && [ -f "$work/both/a.gltf.png" ] && [ ! -e "$work/both/a.png" ] ||
  fail "a.gltf beside a.glb: $(ls "$work/both")"
[ -f "$work/both/sub/b.png" ] || fail "a.gltf beside a.glb: sub/b.png is not named as usual"
for d in none1 none2 none3 none4; do [ ! -e "$work/$d" ] || fail "bad usage created $d"; done

[ $failures -eq 0 ] && echo "thumbnails_command: all passed"
exit $failures
