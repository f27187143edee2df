#!/usr/bin/env bash
# `--environment FILE.hdr` (docs/shading.md, "Image-based lighting"): a Radiance .hdr written
# here with oiiotool lights a PBR sphere: under a uniform environment of radiance 0.25 a
# white rough dielectric reflects about 0.25 (the white furnace: the picture's centre is
# sRGB(0.25) = 137 within a few levels), twice the radiance makes it brighter, and the render
# differs from the one without the file; a file that is not an image, and one that does not
# exist, exit 2 with a message naming the file and write no output.
# usage: environment_option.sh RASTERPIPE
set -u
rasterpipe=$1
source "$(dirname "$0")/image_test_support.sh"

cat > "$work/scene.json" <<'SCENE'
{"image": {"width": 64, "height": 64, "samples": 1},
 "camera": {"position": [0, 0, 4], "look_at": [0, 0, 0], "fov_y": 40},
 "objects": [{"primitive": "sphere", "shading": "pbr", "color": "#ffffff", "roughness": 1, "metallic": 0,
              "transform": {"scale": 2}}]}
SCENE
oiiotool --pattern constant:color=0.25,0.25,0.25 32x16 3 -d float -o "$work/grey.hdr" ||
  { echo "FAIL oiiotool cannot write .hdr"; exit 1; }
oiiotool --pattern constant:color=0.5,0.5,0.5 32x16 3 -d float -o "$work/bright.hdr"
printf 'not an image at all\n' > "$work/bad.hdr"

render() {  # render NAME ARGS...: writes $work/NAME.png, fails the test on a non-zero exit
  local name=$1; shift
  "$rasterpipe" render "$work/scene.json" -o "$work/$name.png" "$@" > "$work/$name.out" 2>&1 ||
    fail "render $name exited $?: $(cat "$work/$name.out")"
}
render none --lights default
render grey --lights default --environment "$work/grey.hdr"
render bright --lights default --environment "$work/bright.hdr"
cmp -s "$work/none.png" "$work/grey.png" && fail "the environment did not change the render"
# The centre pixel's red value in 8-bit levels.
level() { pixel "$1" 32 32 | awk '{printf "%d\n", $1 * 255 + 0.5}'; }
g=$(level "$work/grey.png")
b=$(level "$work/bright.png")
[ -n "$g" ] || fail "cannot read the centre pixel"
# 137 = round(255 · sRGB(0.25)); ±4 levels: the studio-free split sum reflects 0.99–1.0 of a
# uniform environment (docs/shading.md, deviation 3) and the centre is not exactly at N·V = 1.
if [ -n "$g" ] && { [ "$g" -lt 133 ] || [ "$g" -gt 141 ]; }; then fail "grey environment: centre $g, expected 137 ± 4"; fi
[ -n "$b" ] && [ -n "$g" ] && [ "$b" -gt $((g + 20)) ] || fail "twice the radiance is not brighter: $g → $b"

for bad in "$work/bad.hdr" "$work/missing.hdr"; do
  rm -f "$work/out.png"
  "$rasterpipe" render "$work/scene.json" -o "$work/out.png" --environment "$bad" > "$work/bad.out" 2>&1
  rc=$?
  [ $rc -eq 2 ] || fail "--environment $(basename "$bad") exited $rc, not 2: $(cat "$work/bad.out")"
  grep -q -- "$(basename "$bad")" "$work/bad.out" || fail "the message does not name $(basename "$bad"): $(cat "$work/bad.out")"
  [ ! -e "$work/out.png" ] || fail "--environment $(basename "$bad") wrote an output"
done

[ $failures -eq 0 ] && echo "environment_option: all passed"
exit $failures
