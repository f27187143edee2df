#!/usr/bin/env bash
# The camera options of render, stages and animate (src/cli/camera_arguments.hpp). Turning the
# model a quarter turn about +Y with --orient must give the same picture, byte for byte, as
# turning the camera the other way with --camera-azimuth -90 (Lambert under the default
# lights, which are fixed to the camera; a 90° turn keeps the bounds axis-aligned, so both are
# framed alike), and a different one from neither; every option's bad value exits 2 naming the
# option, with no output written; stages and animate take the options.
# usage: camera_options.sh RASTERPIPE SOURCE_DIR
set -u
rasterpipe=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { failures=$((failures + 1)); echo "FAIL $1"; }
model=$source_dir/scenes/gltf/blender_like.glb
look=(--lights default --shader lambert --width 160 --height 120 --up +Y -q)

render() {  # render NAME OPTIONS...
  local name=$1
  shift
  "$rasterpipe" render "$model" -o "$work/$name.png" "${look[@]}" "$@" > "$work/$name.out" 2>&1 ||
    fail "render $*: exit $?: $(cat "$work/$name.out")"
}
render plain
render oriented --orient axis-angle:90,0,1,0
render azimuth --camera-azimuth -90
render ortho --camera-orthographic --camera-elevation 30
render every --camera-focal-point 0,0,0 --camera-position 3,2,4 --camera-view-up 0,1,0 --camera-view-angle 50 \
  --camera-zoom 1.5 --camera-elevation 10 --camera-azimuth 20 --up +Z
cmp -s "$work/oriented.png" "$work/azimuth.png" || fail "--orient axis-angle:90,0,1,0 and --camera-azimuth -90 differ"
cmp -s "$work/plain.png" "$work/oriented.png" && fail "--orient changed nothing"
cmp -s "$work/plain.png" "$work/ortho.png" && fail "--camera-orthographic changed nothing"
cmp -s "$work/plain.png" "$work/every.png" && fail "the full set of camera options changed nothing"

# Bad values: exit 2, the option named, no file.
bad() {  # bad MESSAGE OPTIONS...
  local message=$1
  shift
  rm -f "$work/bad.png"
  "$rasterpipe" render "$model" -o "$work/bad.png" "$@" > "$work/bad.out" 2>&1
  local rc=$?
  [ $rc -eq 2 ] || fail "render $*: exit $rc (expected 2)"
  grep -qF -- "$message" "$work/bad.out" || fail "render $*: message lacks '$message': $(cat "$work/bad.out")"
  [ ! -e "$work/bad.png" ] || fail "render $*: an output was written"
}
bad "--camera-position: expected three numbers X,Y,Z, got '1,2'" --camera-position 1,2
bad "--camera-focal-point: expected a finite number, got 'x'" --camera-focal-point 1,x,3
bad "--camera-view-up: is parallel to the view direction" --camera-position 0,0,5 --camera-focal-point 0,0,0 --camera-view-up 0,0,2
bad "--camera-view-angle: must be more than 0 and less than 180 degrees" --camera-view-angle 180
bad "--camera-azimuth: expected a finite number, got 'nan'" --camera-azimuth nan
bad "--camera-elevation: expected a finite number, got 'up'" --camera-elevation up
bad "--camera-zoom: must be a finite number greater than 0" --camera-zoom 0
bad "--camera-position: is the focal point" --camera-position 1,2,3 --camera-focal-point 1,2,3
bad "--up: expected +Y, -Y, +Z, -Z, +X or -X, got 'Y'" --up Y
bad "--orient: unknown axis order 'xxz'" --orient euler-xxz:1,2,3

# stages and animate take them.
"$rasterpipe" stages "$model" -o "$work/stages" --camera-azimuth 30 --orient euler-zyx:30,0,0 -q > "$work/stages.out" 2>&1 ||
  fail "stages with camera options: $(cat "$work/stages.out")"
[ -n "$(ls "$work/stages" 2>/dev/null)" ] || fail "stages wrote nothing"
mkdir -p "$work/frames"
"$rasterpipe" animate "$source_dir/scenes/animation/axes.gltf" -o "$work/frames/%02d.png" --frames 0:1 \
  --camera-elevation 20 --up +Y -q > "$work/animate.out" 2>&1 || fail "animate with camera options: $(cat "$work/animate.out")"
[ -f "$work/frames/00.png" ] && [ -f "$work/frames/01.png" ] || fail "animate did not write frames 0 and 1"

[ "$failures" -eq 0 ] && echo "camera_options: all checks passed"
[ "$failures" -eq 0 ]
