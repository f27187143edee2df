#!/usr/bin/env bash
# `rasterpipe turntable MODEL -o out.gif --frames N` (src/cli/command_turntable.cpp): a looping
# GIF of N frames at the asked size and frame rate (read by tests/cli/gif_frames.py, its own
# decoder), whose frames are the turns of the camera: with a white sphere at +X beside a red
# cube, frame k looks from azimuth k*360/N about +Y (VTK's Azimuth: +90 degrees from the front
# moves the camera to +X), so the sphere is right of the cube at 0, in front at 90, left at 180
# and hidden at 270; a sphere at the centre covers the same pixels in every frame (one
# distance, orbiting the bounds' centre); PNG frames from a {frame} template; exit 2 for bad
# usage.
# usage: turntable_command.sh RASTERPIPE SOURCE_DIR
set -u
rasterpipe=$1 source_dir=$2
pixels() { python3 "$source_dir/tests/cli/png_pixels.py" "$@"; }
gif() { python3 "$source_dir/tests/cli/gif_frames.py" "$@"; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { failures=$((failures + 1)); echo "FAIL $1"; }

cat > "$work/pair.json" <<'SCENE'
{"objects": [{"primitive": "cube", "color": "#cc5533"},
             {"primitive": "sphere", "transform": {"translate": [1.5, 0, 0], "scale": 0.5}}]}
SCENE
echo '{"objects": [{"primitive": "sphere"}]}' > "$work/sphere.json"

"$rasterpipe" turntable "$work/pair.json" -o "$work/turn.gif" --frames 8 --size 48 --fps 20 > "$work/gif.out" 2>&1 ||
  fail "turntable to a GIF exited $?: $(cat "$work/gif.out")"
# 48x48, 8 frames, 5 cs each (20 fps), looping forever.
[ "$(gif "$work/turn.gif" info)" = "48 48 8 5 0" ] || fail "the GIF is not 48x48, 8 frames of 5 cs, looping: $(gif "$work/turn.gif" info)"
[ "$(gif "$work/turn.gif" differ 0 4)" -gt 50 ] || fail "frames 0 and 4 (180 degrees apart) are alike"
[ "$(gif "$work/turn.gif" differ 1 2)" -gt 0 ] || fail "frames 1 and 2 are the same"

# Where the camera is, frame by frame (PNG frames: exact pixels; no elevation, so the sphere
# hides behind the cube at 270 degrees).
mkdir "$work/frames"
"$rasterpipe" turntable "$work/pair.json" -o "$work/frames/{model}-{frame:02}.png" --frames 4 --size 64 --elevation 0 -q ||
  fail "turntable to PNG frames exited $?"
for k in 00 01 02 03; do [ -f "$work/frames/pair-$k.png" ] || fail "frame pair-$k.png was not written"; done
[ "$(ls "$work/frames" | wc -l)" -eq 4 ] || fail "not 4 frames: $(ls "$work/frames")"
bright_x() { pixels "$work/frames/pair-$1.png" bright | cut -d' ' -f2; }
bright_n() { pixels "$work/frames/pair-$1.png" bright | cut -d' ' -f1; }
awk -v x="$(bright_x 00)" 'BEGIN { exit !(x > 40) }' || fail "azimuth 0: the sphere is not right of the centre (mean x $(bright_x 00))"
awk -v x="$(bright_x 01)" 'BEGIN { exit !(x > 24 && x < 40) }' || fail "azimuth 90: the sphere is not in front (mean x $(bright_x 01))"
awk -v x="$(bright_x 02)" 'BEGIN { exit !(x < 24) }' || fail "azimuth 180: the sphere is not left of the centre (mean x $(bright_x 02))"
[ "$(bright_n 03)" = 0 ] || fail "azimuth 270: the sphere is not hidden behind the cube ($(bright_n 03) bright pixels)"

# One distance about the bounds' centre: a centred sphere covers the same pixels every frame;
# transparent PNG frames with --background #RRGGBBAA.
"$rasterpipe" turntable "$work/sphere.json" -o "$work/frames/s{frame}.png" --frames 3 --size 64 --background '#00000000' -q ||
  fail "turntable of a sphere exited $?"
first=$(pixels "$work/frames/s0.png" alpha-box)
[ "$first" != "none 0" ] || fail "the sphere is not in the picture"
for k in 1 2; do
  [ "$(pixels "$work/frames/s$k.png" alpha-box)" = "$first" ] || fail "sphere frame $k covers $(pixels "$work/frames/s$k.png" alpha-box), frame 0 $first"
done

# Bad usage: exit 2, nothing written.
expect_usage() {  # NAME WORD ARGS...
  local name=$1 word=$2; shift 2
  "$rasterpipe" turntable "$@" > "$work/u.out" 2>&1; local rc=$?
  [ $rc -eq 2 ] || fail "$name exited $rc, not 2: $(cat "$work/u.out")"
  grep -q -- "$word" "$work/u.out" || fail "$name: the message does not say $word: $(cat "$work/u.out")"
}
expect_usage "a .png without {frame}" ".gif" "$work/pair.json" -o "$work/bad.png"
expect_usage "--frames 0" "--frames" "$work/pair.json" -o "$work/bad.gif" --frames 0
expect_usage "--elevation 90" "--elevation" "$work/pair.json" -o "$work/bad.gif" --elevation 90
expect_usage "an unknown placeholder" "{nope}" "$work/pair.json" -o "$work/{nope}.gif"
expect_usage "no output" "-o" "$work/pair.json"
[ ! -e "$work/bad.gif" ] && [ ! -e "$work/bad.png" ] || fail "bad usage wrote a file"

[ $failures -eq 0 ] && echo "turntable_command: all passed"
exit $failures
