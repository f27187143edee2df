#!/usr/bin/env bash
# `rasterpipe thumbnail INPUT OUTPUT --size S` (src/cli/command_thumbnail.cpp): the contract of
# packaging/rasterpipe.thumbnailer's Exec line, checked on the pixels (tests/cli/png_pixels.py,
# its own PNG reader): an SxS RGBA PNG whatever OUTPUT's name, transparent around the model,
# the model framed (inside the 5% margin, filling most of the picture) whatever its size or
# position (a cube of 1e7 units far off the origin and one of 1e-4 units cover the same
# pixels as a unit cube), '-' for standard output, exit 2 and no file for bad input.
# usage: thumbnail_command.sh RASTERPIPE SOURCE_DIR
set -u
rasterpipe=$1 source_dir=$2
pixels() { python3 "$source_dir/tests/cli/png_pixels.py" "$@"; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { failures=$((failures + 1)); echo "FAIL $1"; }

# The thumbnailer entry's Exec line is the command this test runs.
grep -qx 'Exec=rasterpipe thumbnail %i %o --size %s' "$source_dir/packaging/rasterpipe.thumbnailer" ||
  fail "packaging/rasterpipe.thumbnailer's Exec line is not 'rasterpipe thumbnail %i %o --size %s'"

model=$source_dir/scenes/gltf/blender_like.glb
"$rasterpipe" thumbnail "$model" "$work/t.png" --size 256 > "$work/out" 2>&1 || fail "thumbnail exited $?: $(cat "$work/out")"
[ "$(pixels "$work/t.png" size)" = "256 256 4" ] || fail "not a 256x256 RGBA PNG: $(pixels "$work/t.png" size)"
[ "$(pixels "$work/t.png" pixel 0 0)" = "0 0 0 0" ] || fail "the corner is not transparent: $(pixels "$work/t.png" pixel 0 0)"
read -r x0 y0 x1 y1 count <<< "$(pixels "$work/t.png" alpha-box)"
# Framing: every corner of the bounds at least 5% of the half width (6.4 px) from the edge.
[ "$x0" -ge 6 ] && [ "$y0" -ge 6 ] && [ "$x1" -le 249 ] && [ "$y1" -le 249 ] || fail "the model reaches the margin: $x0 $y0 $x1 $y1"
# … and the model fills the picture in one direction at least (its box's tightest corner is at
# the margin; the mesh lies inside the box, so allow half of it).
[ $((x1 - x0)) -ge 128 ] || [ $((y1 - y0)) -ge 128 ] || fail "the model is small in the picture: $x0 $y0 $x1 $y1"

# Another size; an OUTPUT name without .png (file managers choose it) is still a PNG.
"$rasterpipe" thumbnail "$model" "$work/thumbnail-output" -s 64 || fail "--size 64 exited $?"
[ "$(pixels "$work/thumbnail-output" size)" = "64 64 4" ] || fail "--size 64: $(pixels "$work/thumbnail-output" size)"

# Standard output: the same bytes as the file.
"$rasterpipe" thumbnail "$model" - --size 64 > "$work/stdout.png" || fail "OUTPUT - exited $?"
cmp -s "$work/stdout.png" "$work/thumbnail-output" || fail "OUTPUT - is not the PNG the file gets"

# Automatic framing whatever the scale and the position: the same cube at 1, 1e7 units (1e8 off
# the origin) and 1e-4 units covers the same pixels, up to edge pixels (a 1e7 scale leaves
# round-off of a few 1e-9 of the picture, below a pixel).
cube() {  # NAME SCALE OFFSET
  cat > "$work/$1.json" <<SCENE
{"objects": [{"primitive": "cube", "transform": {"translate": [$3, $3, $3], "orientation": {"fixed-xyz": [10, 20, 0]}, "scale": $2}}]}
SCENE
  "$rasterpipe" thumbnail "$work/$1.json" "$work/$1.png" --size 128 > "$work/$1.out" 2>&1 || fail "$1: exited $?: $(cat "$work/$1.out")"
}
cube unit 1 0
cube huge 1e7 1e8
cube tiny 1e-4 0.5
unit=$(pixels "$work/unit.png" alpha-box)
read -r _ _ _ _ n <<< "$unit"
[ "$n" -gt 2000 ] 2>/dev/null || fail "the unit cube covers few pixels: $unit"
for c in huge tiny; do
  other=$(pixels "$work/$c.png" alpha-box)
  read -r a0 b0 a1 b1 n <<< "$unit"
  read -r c0 d0 c1 d1 m <<< "$other"
  for pair in "$a0 $c0" "$b0 $d0" "$a1 $c1" "$b1 $d1"; do
    set -- $pair
    [ $(( $1 > $2 ? $1 - $2 : $2 - $1 )) -le 1 ] || fail "$c cube's box $other differs from the unit cube's $unit"
  done
  [ $(( (n > m ? n - m : m - n) * 100 )) -le "$n" ] || fail "$c cube covers $m pixels, the unit cube $n"
done

# Bad input: exit 2, nothing written.
expect_bad() {  # NAME ARGS...
  local name=$1; shift
  "$rasterpipe" thumbnail "$@" > "$work/bad.out" 2>&1; local rc=$?
  [ $rc -eq 2 ] || fail "$name exited $rc, not 2: $(cat "$work/bad.out")"
  grep -q "rasterpipe thumbnail: " "$work/bad.out" || fail "$name: no message"
}
expect_bad "a missing input" "$work/none.glb" "$work/bad1.png" --size 64
expect_bad "a truncated .glb" "$source_dir/scenes/gltf/bad/truncated.glb" "$work/bad2.png" --size 64
expect_bad "size 0" "$model" "$work/bad3.png" --size 0
expect_bad "size abc" "$model" "$work/bad4.png" --size abc
expect_bad "a missing output folder" "$model" "$work/nowhere/bad5.png" --size 64
expect_bad "no output" "$model"
for f in bad1 bad2 bad3 bad4; do [ ! -e "$work/$f.png" ] || fail "$f.png was written"; done
[ -z "$(ls -A "$work" | grep '^\.')" ] || fail "temporary files left: $(ls -A "$work")"

[ $failures -eq 0 ] && echo "thumbnail_command: all passed"
exit $failures
