#!/usr/bin/env bash
# The outputs of docs/shading.md, "Outputs", through the command line, each read back with
# oiiotool: a white Lambert square under an ambient light of 0.5 is linear 0.5 everywhere,
# so a 16-bit PNG holds round(sRGB(0.5) · 65535) = 48192 (0.735363; an 8-bit value widened
# would be 188 · 257 = 0.737255), an OpenEXR holds 0.5 as half (linear, not 0.7354); with
# --background transparent the corner's alpha is 0; --aov depth,normal,albedo writes
# out.depth.exr (4: the square is 4 units from the eye), out.normal.exr (+Z) and
# out.albedo.exr (1) beside out.exr; a depth the format cannot hold exits 2 naming
# --bit-depth, and an unknown AOV exits 2 naming --aov, with no file written. Tone mapping on
# trace and stages: agx changes the traced pixel's sRGB8 value and the screen-space picture.
# usage: output_formats.sh RASTERPIPE
set -u
rasterpipe=$1
source "$(dirname "$0")/image_test_support.sh"

cat > "$work/scene.json" <<'SCENE'
{"image": {"width": 32, "height": 32, "samples": 1},
 "camera": {"position": [0, 0, 4], "look_at": [0, 0, 0], "fov_y": 40},
 "lights": [{"type": "ambient", "intensity": 0.5}],
 "objects": [{"primitive": "plane", "color": "#ffffff", "transform": {"orientation": {"fixed-xyz": [90, 0, 0]}, "scale": 2}}]}
SCENE

render() {  # render NAME.EXT ARGS...
  local out=$1; shift
  "$rasterpipe" render "$work/scene.json" -o "$work/$out" "$@" > "$work/$out.log" 2>&1 ||
    fail "render -o $out $* exited $?: $(cat "$work/$out.log")"
}

render p16.png --bit-depth 16
oiiotool --info "$work/p16.png" 2>&1 | grep -q "uint16" || fail "the 16-bit PNG is not 16-bit: $(oiiotool --info "$work/p16.png" 2>&1)"
[ "$(pixel "$work/p16.png" 16 16)" = "0.735363 0.735363 0.735363" ] || fail "16-bit PNG centre: $(pixel "$work/p16.png" 16 16), expected 0.735363"
render p8.png
[ "$(pixel "$work/p8.png" 16 16)" = "0.737255 0.737255 0.737255" ] || fail "8-bit PNG centre: $(pixel "$work/p8.png" 16 16), expected 0.737255"

render out.exr --background transparent --aov depth,normal,albedo
oiiotool --info "$work/out.exr" 2>&1 | grep -q "half" || fail "the EXR is not half: $(oiiotool --info "$work/out.exr" 2>&1)"
[ "$(pixel "$work/out.exr" 16 16)" = "0.500000 0.500000 0.500000 1.000000" ] || fail "EXR centre: $(pixel "$work/out.exr" 16 16), expected linear 0.5, alpha 1"
[ "$(pixel "$work/out.exr" 0 0)" = "0.000000 0.000000 0.000000 0.000000" ] || fail "EXR corner: $(pixel "$work/out.exr" 0 0), expected alpha 0"
for aov in depth normal albedo; do [ -f "$work/out.$aov.exr" ] || fail "no out.$aov.exr"; done
[ "$(pixel "$work/out.depth.exr" 16 16)" = "4.000000 4.000000 4.000000 1.000000" ] || fail "depth AOV centre: $(pixel "$work/out.depth.exr" 16 16)"
[ "$(pixel "$work/out.normal.exr" 16 16)" = "0.000000 0.000000 1.000000 1.000000" ] || fail "normal AOV centre: $(pixel "$work/out.normal.exr" 16 16)"
[ "$(pixel "$work/out.albedo.exr" 16 16)" = "1.000000 1.000000 1.000000 1.000000" ] || fail "albedo AOV centre: $(pixel "$work/out.albedo.exr" 16 16)"
render t.png --background transparent
[ "$(pixel "$work/t.png" 0 0 | awk '{print $4}')" = "0.000000" ] || fail "transparent PNG corner alpha: $(pixel "$work/t.png" 0 0)"

refused() {  # refused OPTION ARGS...: exit 2, a message naming OPTION, nothing written
  local option=$1; shift
  rm -f "$work/bad.png" "$work/bad.exr"
  "$rasterpipe" render "$work/scene.json" "$@" > "$work/bad.log" 2>&1
  local rc=$?
  [ $rc -eq 2 ] || fail "render $* exited $rc, not 2"
  grep -q -- "$option" "$work/bad.log" || fail "render $*: the message does not name $option: $(cat "$work/bad.log")"
  [ ! -e "$work/bad.png" ] && [ ! -e "$work/bad.exr" ] || fail "render $* wrote an output"
}
refused --bit-depth -o "$work/bad.png" --bit-depth 32
refused --bit-depth -o "$work/bad.exr" --bit-depth 8
refused --aov -o "$work/bad.png" --aov depth,colour
refused --background -o "$work/bad.png" --background clear

srgb8() { "$rasterpipe" trace "$work/scene.json" --pixel 16,16 --json "$@" 2>/dev/null |
            python3 -c 'import json, sys; print(json.load(sys.stdin)["final"]["srgb8"])'; }
[ "$(srgb8)" != "$(srgb8 --tone-mapping agx)" ] || fail "trace --tone-mapping agx did not change the pixel: $(srgb8)"
"$rasterpipe" stages "$work/scene.json" -o "$work/stages-none" > /dev/null 2>&1 || fail "stages exited $?"
"$rasterpipe" stages "$work/scene.json" -o "$work/stages-agx" --tone-mapping agx > /dev/null 2>&1 || fail "stages --tone-mapping agx exited $?"
cmp -s "$work/stages-none/4-screen.png" "$work/stages-agx/4-screen.png" && fail "stages --tone-mapping agx did not change 4-screen.png"

[ $failures -eq 0 ] && echo "output_formats: all passed"
exit $failures
