# Shared by the start-up CLI tests (startup_libraries.sh, missing_oiio_module.sh); sourced.
# Sets `work` (a scratch directory removed on exit) and `failures`, and provides:
#   fail MESSAGE                       count a failure and print it
#   make_bmp_textured_scene SOURCE_DIR DIR
#       writes DIR/scene.gltf: scenes/gltf/external_files.gltf with its PNG texture converted
#       to BMP (lossless: the same 8-bit values), a texture only OpenImageIO decodes
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0

fail() {
  failures=$((failures + 1))
  echo "FAIL $1"
}

make_bmp_textured_scene() {
  local source_dir=$1 dir=$2
  mkdir -p "$dir"
  cp "$source_dir/scenes/gltf/external_files.bin" "$dir/"
  sed 's/external_checker\.png/external_checker.bmp/' "$source_dir/scenes/gltf/external_files.gltf" > "$dir/scene.gltf"
  oiiotool "$source_dir/scenes/gltf/external_checker.png" -o "$dir/external_checker.bmp"
}

# Exit status of the test script.
finish() {
  if [ "$failures" -ne 0 ]; then
    echo "$failures case(s) failed"
    exit 1
  fi
}
