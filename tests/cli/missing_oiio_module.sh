#!/usr/bin/env bash
# The `rasterpipe` executable without its OpenImageIO module (librasterpipe_oiio.so): the
# commands that need the module exit 4 with a message that names it and what needed it,
# write no output file, and everything else still works. Also a module that is not a
# loadable library, and the installed tree (bin/ and lib/rasterpipe/) finding its module.
# usage: missing_oiio_module.sh RASTERPIPE SOURCE_DIR BUILD_DIR
set -u
rasterpipe=$1
source_dir=$2
build_dir=$3
source "$(dirname "$0")/oiio_module_support.sh"

# expect EXIT_CODE MESSAGE_FRAGMENT NAME COMMAND...
expect() {
  local code=$1 fragment=$2 name=$3
  shift 3
  "$@" > "$work/stdout" 2> "$work/stderr"
  local rc=$?
  local problems=""
  [ $rc -eq "$code" ] || problems+=" exit code $rc (expected $code);"
  grep -qF -- "$fragment" "$work/stderr" "$work/stdout" || problems+=" output lacks '$fragment';"
  if [ -n "$problems" ]; then
    fail "$name:$problems"
    echo "  stderr: $(cat "$work/stderr")"
  else
    echo "ok   $name: $(head -c 300 "$work/stderr")"
  fi
}

# A copy of the executable alone in a directory: no module beside it, none in ../lib/rasterpipe.
mkdir -p "$work/alone/bin"
cp "$rasterpipe" "$work/alone/bin/rasterpipe"
alone="$work/alone/bin/rasterpipe"
"$rasterpipe" render "$source_dir/scenes/startup/cube.json" -o "$work/cube.png" -q || fail "rendering the test image"

expect 0 "rasterpipe" version "$alone" --version
expect 0 "wrote" render-png "$alone" render "$source_dir/scenes/startup/cube.json" -o "$work/alone-cube.png"
cmp -s "$work/cube.png" "$work/alone-cube.png" || fail "render-png: the PNG differs from the one rendered beside the module"
expect 4 "librasterpipe_oiio.so, which rasterpipe needs to compare images" compare-missing \
  "$alone" compare "$work/cube.png" "$work/cube.png"
expect 4 "neither $work/alone/bin/librasterpipe_oiio.so nor" compare-missing-names-paths \
  "$alone" compare "$work/cube.png" "$work/cube.png"
# PNG textures are decoded by libpng; a BMP texture needs OpenImageIO.
expect 0 "wrote" png-textured-gltf "$alone" render "$source_dir/scenes/gltf/sampler_wrap.gltf" -o "$work/png-textured.png"
make_bmp_textured_scene "$source_dir" "$work/bmp"
expect 4 "which rasterpipe needs to decode the scene's images that are not PNGs" bmp-textured-gltf-missing \
  "$alone" render "$work/bmp/scene.gltf" -o "$work/textured.png"
[ ! -e "$work/textured.png" ] || fail "bmp-textured-gltf-missing: an output file was written"
# Bad input is still reported as such (exit 2), before anything needs the module.
expect 2 "expected two arguments" compare-bad-command-line "$alone" compare "$work/cube.png"

# Something that is not a loadable library where the module should be: dlopen's reason.
head -c 4096 /dev/zero | tr '\0' 'x' > "$work/alone/bin/librasterpipe_oiio.so"
expect 4 "librasterpipe_oiio.so" compare-broken-module "$alone" compare "$work/cube.png" "$work/cube.png"
expect 4 "invalid ELF header" compare-broken-module-says-why "$alone" compare "$work/cube.png" "$work/cube.png"

# The install tree: bin/rasterpipe finds lib…/rasterpipe/librasterpipe_oiio.so.
if cmake --install "$build_dir" --prefix "$work/installed" > "$work/install.log" 2>&1; then
  installed="$work/installed/bin/rasterpipe"
  expect 0 "PASS" installed-compare "$installed" compare "$work/cube.png" "$work/cube.png"
  expect 0 "wrote" installed-bmp-textured-gltf "$installed" render "$work/bmp/scene.gltf" -o "$work/installed-textured.png"
else
  fail "cmake --install: $(cat "$work/install.log")"
fi

finish
