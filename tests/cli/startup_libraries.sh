#!/usr/bin/env bash
# Which commands load OpenImageIO (docs/performance.md, "Start-up"): the dynamic loader's own
# log (LD_DEBUG=libs) of every library a process loads must not name libOpenImageIO for the
# commands that do not read images through it, and must name it for those that do (so that
# the check can see it at all). A glTF scene whose texture is a BMP (through OpenImageIO)
# must render exactly as the same scene with the PNG it was converted from (through libpng).
# usage: startup_libraries.sh RASTERPIPE SOURCE_DIR
set -u
rasterpipe=$1
source_dir=$2
source "$(dirname "$0")/oiio_module_support.sh"

# loads_oiio EXPECTED(yes|no) NAME ARGS...: runs `rasterpipe ARGS`, which must succeed.
loads_oiio() {
  local expected=$1 name=$2
  shift 2
  LD_DEBUG=libs LD_DEBUG_OUTPUT="$work/ld-$name" "$rasterpipe" "$@" > "$work/stdout" 2> "$work/stderr"
  local rc=$?
  local log
  log=$(cat "$work/ld-$name".* 2>/dev/null)
  local actual=no
  if grep -q 'calling init: .*libOpenImageIO' <<< "$log"; then actual=yes; fi
  if [ $rc -ne 0 ]; then
    fail "$name: exit code $rc: $(cat "$work/stderr")"
  elif ! grep -q 'calling init: .*libstdc++' <<< "$log"; then
    fail "$name: LD_DEBUG=libs logged nothing, so this test sees nothing"
  elif [ "$actual" != "$expected" ]; then
    fail "$name: loads OpenImageIO: $actual (expected $expected)"
    grep -o 'calling init: .*' <<< "$log" | head -5 | sed 's/^/  /'
  else
    echo "ok   $name: loads OpenImageIO: $actual ($(grep -c 'calling init:' <<< "$log") libraries initialised)"
  fi
}

loads_oiio no version --version
loads_oiio no orient orient fixed-xyz:0,90,0
loads_oiio no render-cube-png render "$source_dir/scenes/startup/cube.json" -o "$work/cube.png" --width 256 --height 256
loads_oiio no render-two-triangles-png render "$source_dir/scenes/debug/two-triangles.json" -o "$work/two.png"
loads_oiio no render-untextured-gltf render "$source_dir/scenes/gltf/hierarchy.gltf" -o "$work/hierarchy.png" --width 64
mkdir -p "$work/stages"
loads_oiio no stages stages "$source_dir/scenes/debug/two-triangles.json" -o "$work/stages"
loads_oiio no trace trace "$source_dir/scenes/debug/two-triangles.json" --pixel 32,24
loads_oiio no compare-help compare --help
loads_oiio no render-png-textured-gltf render "$source_dir/scenes/gltf/sampler_wrap.gltf" -o "$work/textured.png" --width 64
loads_oiio no render-png-file-textured-gltf render "$source_dir/scenes/gltf/external_files.gltf" -o "$work/png-texture.png"
# The paths that need OpenImageIO load it, through the module.
loads_oiio yes compare compare "$work/cube.png" "$work/cube.png"
make_bmp_textured_scene "$source_dir" "$work/bmp"
loads_oiio yes render-bmp-textured-gltf render "$work/bmp/scene.gltf" -o "$work/bmp-texture.png"
cmp -s "$work/png-texture.png" "$work/bmp-texture.png" || fail "the BMP-textured render differs from the PNG-textured one"

finish
