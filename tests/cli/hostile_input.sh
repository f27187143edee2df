#!/usr/bin/env bash
# Hostile input (docs/reliability.md): the confinement rule for every URI kind, data: URIs,
# versions, limits checked before allocating, warnings, non-finite numbers, stages' output
# folder. The files are made by make_hostile_files.py in a fresh folder.
# usage: hostile_input.sh RASTERPIPE SOURCE_DIR
set -u
rasterpipe=$1
source_dir=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 "$source_dir/tests/cli/make_hostile_files.py" "$work" || { echo "FAIL: cannot make the test files"; exit 1; }
s="$work/scenes"
failures=0
cases=0
prefix=""  # a command to run rasterpipe under (prlimit)

pass() { echo "ok   $1"; }
fail() { failures=$((failures + 1)); echo "FAIL $1"; }

# refused NAME FRAGMENT... -- COMMAND ARGS: exit 2, every fragment on stderr, no output file.
# The output is $work/out/NAME.png (a folder for stages).
refused() {
  local name=$1; shift
  local fragments=()
  while [ "$1" != "--" ]; do fragments+=("$1"); shift; done
  shift
  cases=$((cases + 1))
  local out="$work/out/$name.png"
  mkdir -p "$work/out"
  $prefix "$rasterpipe" "$@" -o "$out" > "$work/stdout" 2> "$work/stderr"
  local rc=$? problems=""
  [ $rc -eq 2 ] || problems+=" exit code $rc (expected 2);"
  for f in "${fragments[@]}"; do grep -qF -- "$f" "$work/stderr" || problems+=" message lacks '$f';"; done
  [ ! -e "$out" ] || problems+=" an output was written;"
  if [ -n "$problems" ]; then fail "$name:$problems"; echo "  stderr: $(cat "$work/stderr")"; else pass "$name: $(head -c 200 "$work/stderr")"; fi
}

# renders NAME WARNING_FRAGMENT -- COMMAND ARGS: exit 0, the output written, the warning
# (when not empty) on stderr exactly once.
renders() {
  local name=$1 warning=$2; shift 3
  cases=$((cases + 1))
  local out="$work/out/$name.png"
  mkdir -p "$work/out"
  "$rasterpipe" "$@" -o "$out" -q > "$work/stdout" 2> "$work/stderr"
  local rc=$? problems=""
  [ $rc -eq 0 ] || problems+=" exit code $rc (expected 0);"
  [ -s "$out" ] || problems+=" no output;"
  if [ -n "$warning" ]; then
    local n; n=$(grep -cF -- "$warning" "$work/stderr")
    [ "$n" -eq 1 ] || problems+=" warning '$warning' printed $n times;"
    grep -qF "warning:" "$work/stderr" || problems+=" not said as a warning;"
  fi
  if [ -n "$problems" ]; then fail "$name:$problems"; echo "  stderr: $(cat "$work/stderr")"; else pass "$name"; fi
}

# same NAME A B: the two outputs are the same file, byte for byte (rendering is deterministic).
same() {
  cases=$((cases + 1))
  if cmp -s "$work/out/$2.png" "$work/out/$3.png"; then pass "$1"; else fail "$1: $2.png and $3.png differ"; fi
}
differ() {
  cases=$((cases + 1))
  if cmp -s "$work/out/$2.png" "$work/out/$3.png"; then fail "$1: $2.png and $3.png are the same"; else pass "$1"; fi
}

rule="the confinement rule"
# --- Confinement: every URI kind, every way out -------------------------------------------
renders texture-inside "" -- render "$s/texture_inside.gltf"
refused texture-dotdot "texture_dotdot.gltf: images[0].uri: '../secret.png' is refused" "outside $s" "$rule" "--allow-outside" -- render "$s/texture_dotdot.gltf"
refused texture-absolute "images[0].uri: '$work/secret.png' is refused: it is an absolute path" "$rule" -- render "$s/texture_absolute.gltf"
refused texture-file-uri "images[0].uri: 'file://$work/secret.png' is refused: the scheme 'file:'" -- render "$s/texture_file_uri.gltf"
refused texture-http "images[0].uri: 'http://example.com/secret.png' is refused: the scheme 'http:'" -- render "$s/texture_http.gltf"
refused texture-symlink "images[0].uri: 'escape/secret.png' is refused: it resolves to $work/secret.png" "symbolic links followed" -- render "$s/texture_symlink.gltf"
refused texture-percent "images[0].uri: '%2e%2e/secret.png' is refused: it resolves to $work/secret.png" -- render "$s/texture_percent.gltf"
refused buffer-dotdot "buffers[0].uri: '../outside.bin' is refused" "$rule" -- render "$s/buffer_dotdot.gltf"
refused glb-texture-dotdot "glb_texture_dotdot.glb: images[0].uri: '../secret.png' is refused" -- render "$s/glb_texture_dotdot.glb"
refused include-dotdot "include_dotdot.json: objects[0].gltf: '../outside.gltf' is refused" "$rule" -- render "$s/include_dotdot.json"
refused include-texture-dotdot "objects[0].gltf: $s/texture_dotdot.gltf: images[0].uri: '../secret.png' is refused" -- render "$s/include_texture_dotdot.json"
refused include-http "objects[0].gltf: 'http://example.com/a.gltf' is refused" -- render "$s/include_http.json"
# Every command that loads scenes applies the rule, and --allow-outside on each.
refused trace-dotdot "images[0].uri: '../secret.png' is refused" -- trace "$s/texture_dotdot.gltf" --pixel 1,1
refused stages-dotdot "images[0].uri: '../secret.png' is refused" -- stages "$s/texture_dotdot.gltf"
cases=$((cases + 1))
"$rasterpipe" bench "$s/texture_dotdot.gltf" --frames 1 > /dev/null 2> "$work/stderr"
rc=$?
if [ $rc -eq 2 ] && grep -qF "'../secret.png' is refused" "$work/stderr"; then pass "bench-dotdot"; else fail "bench-dotdot: rc=$rc $(cat "$work/stderr")"; fi
# --allow-outside makes the ../ case work, and renders what the same picture inside renders.
renders allow-outside-folder "" -- render "$s/texture_dotdot.gltf" --allow-outside "$work"
renders allow-outside-file "" -- render "$s/texture_dotdot.gltf" --allow-outside "$work/secret.png"
same allow-outside-renders-the-texture allow-outside-folder texture-inside
renders allow-outside-include "" -- render "$s/include_dotdot.json" --allow-outside "$work/outside.gltf"
refused allow-outside-other-file "'../secret.png' is refused" -- render "$s/texture_dotdot.gltf" --allow-outside "$work/outside.bin"
refused allow-outside-missing "--allow-outside: no such file or folder" -- render "$s/texture_dotdot.gltf" --allow-outside "$work/no-such"
refused allow-outside-no-scheme "the scheme 'http:'" -- render "$s/texture_http.gltf" --allow-outside /
cases=$((cases + 1))
if "$rasterpipe" trace "$s/texture_dotdot.gltf" --pixel 1,1 --allow-outside "$work" > /dev/null 2>&1 &&
   "$rasterpipe" bench "$s/texture_dotdot.gltf" --frames 1 --allow-outside "$work" > /dev/null 2>&1; then
  pass "allow-outside-trace-bench"
else fail "allow-outside-trace-bench"; fi
# data: URIs: decoded when valid, refused with the reason otherwise.
renders texture-data-uri "" -- render "$s/texture_data_uri.gltf"
same data-uri-renders-the-texture texture-data-uri texture-inside
refused texture-bad-base64 "images[0].uri: 'data:image/png;base64,…': the base64 data holds '!' at offset 11" -- render "$s/texture_bad_base64.gltf"
refused buffer-bad-base64 "buffers[0].uri:" "holds '@' at offset 4" -- render "$s/buffer_bad_base64.gltf"
refused texture-wrong-mime "images[0].uri: the data: URI's media type is 'image/gif'; here it must be image/png or image/jpeg" -- render "$s/texture_wrong_mime.gltf"
refused texture-mislabelled "the data: URI says image/jpeg, but its bytes are a PNG image" -- render "$s/texture_mislabelled.gltf"

# --- Never silent: versions refused, what is ignored said once ----------------------------
refused version-3 "version_3.gltf: asset.version: the file is glTF 3.0" -- render "$s/version_3.gltf"
refused min-version-2-1 "asset.minVersion: the file needs at least glTF 2.1" -- render "$s/min_version_2_1.gltf"
refused version-missing "asset.version: is required" -- render "$s/version_missing.gltf"
renders version-2-1 "" -- render "$s/version_2_1.gltf"
refused glb-version-1 "glb_version_1.glb: header.version: the .glb container is version 1" -- render "$s/glb_version_1.glb"
renders glb-clean "" -- render "$s/glb_clean.glb"
renders extension-used "extension_used.gltf: extensionsUsed[0]: the extension KHR_materials_clearcoat is not implemented" -- render "$s/extension_used.gltf"
renders attribute-ignored "meshes[0].primitives[0].attributes.TEXCOORD_4: ignored" -- render "$s/attribute_ignored.gltf"
renders texture-dropped "images[0]: cannot read the image file 'missing.png'; materials[0].pbrMetallicRoughness.baseColorTexture is ignored" -- render "$s/texture_missing.gltf"
renders transform-overflow "transform_overflow.gltf: nodes[2]: its world transform overflows" -- render "$s/transform_overflow.gltf"
renders warnings-in-stages "extensionsUsed[0]: the extension KHR_materials_clearcoat" -- stages "$s/extension_used.gltf"

# --- Numbers never poison a picture --------------------------------------------------------
renders nan-clean "" -- render "$s/nan_clean.gltf"
renders nan-none "" -- render "$s/nan_none.gltf"
differ third-triangle-is-visible nan-none nan-clean
for attribute in POSITION NORMAL TEXCOORD_0 COLOR_0; do
  for kind in nan inf; do
    renders "$kind-$attribute" "1 vertex with non-finite values (NaN or infinity; the first at meshes[0].primitives[0].attributes.$attribute[5]) dropped, and with them 1 triangle" -- render "$s/${kind}_$attribute.gltf"
    same "$kind-$attribute-equals-the-scene-without-the-triangle" "$kind-$attribute" nan-clean
  done
done
renders nan-include-clean "" -- render "$s/nan_include_clean.json"
renders nan-include "nan_NORMAL.gltf: 1 vertex with non-finite values" -- render "$s/nan_include.json"
same nan-include-equals-the-scene-without-the-triangles nan-include nan-include-clean
renders overflow-clean "" -- render "$s/overflow_clean.json"
renders overflow "overflow.json: 1 triangle, line or point was not drawn: a vertex became non-finite" -- render "$s/overflow.json"
same overflow-equals-the-scene-without-the-triangle overflow overflow-clean

# --- Limits, checked before allocating -----------------------------------------------------
# Under an address-space limit of 1 GiB an allocation of the gigabytes these files claim
# would fail (std::bad_alloc, exit 3): exit 2 says the limit was checked first. Not under
# AddressSanitizer (bootstrap test's second build), which reserves terabytes of address space
# for its shadow memory and cannot start under such a limit; the release build runs them.
if ldd "$rasterpipe" 2>/dev/null | grep -q libasan; then
  echo "skip address-space-limit cases: this rasterpipe is built with AddressSanitizer"
else
prefix="prlimit --as=1073741824"
refused huge-accessor "huge_accessor.gltf: meshes[0].primitives[0].attributes.POSITION: accessors[5]" "reading 60000000 elements of 3 values needs 1.34 GiB" "--max-memory" -- render "$s/huge_accessor.gltf"
refused huge-buffer "huge_buffer.gltf: buffers[1].byteLength: the buffer needs 7.45 GiB" "--max-memory" -- render "$s/huge_buffer.gltf"
refused huge-image "showcase.json: rendering 16384 × 16384 pixels × 4 samples" "--max-memory" -- render "$source_dir/scenes/showcase.json" --width 16384 --height 16384
# The same file, told it may take 4 GiB, under the same 1 GiB address-space limit: the
# allocation fails, which shows that the limit above is what stopped it.
cases=$((cases + 1))
$prefix "$rasterpipe" render "$s/huge_accessor.gltf" -o "$work/out/huge-unchecked.png" --max-memory 4G > /dev/null 2> "$work/stderr"
rc=$?
if [ $rc -eq 3 ] && grep -qF "out of memory" "$work/stderr"; then pass "huge-accessor-unchecked-fails-to-allocate"; else fail "huge-accessor-unchecked: rc=$rc $(cat "$work/stderr")"; fi
prefix=""
fi
refused huge-image-default-limit "rendering 16384 × 16384 pixels × 4 samples" "more than the memory limit" -- render "$source_dir/scenes/showcase.json" --width 16384 --height 16384 --max-memory 16G
refused deep-nesting "deep_nesting.gltf: arrays and objects nest 100001 deep, more than the limit of 64" -- render "$s/deep_nesting.gltf"
# 16M: the showcase's textures (6.4 MiB decoded) fit, its 800 × 450 × 4 framebuffer does not.
refused max-memory-low "rendering 800 × 450 pixels × 4 samples" "more than the memory limit of 16.0 MiB" -- render "$source_dir/scenes/showcase.json" --max-memory 16M
refused max-memory-bad "--max-memory: expected a size such as 512M" -- render "$source_dir/scenes/showcase.json" --max-memory lots
renders max-memory-enough "" -- render "$source_dir/scenes/showcase.json" --max-memory 64M
cases=$((cases + 1))
"$rasterpipe" bench "$source_dir/scenes/showcase.json" --frames 1 --max-memory 1M > /dev/null 2> "$work/stderr"
rc=$?
if [ $rc -eq 2 ] && grep -qF "more than the memory limit of 1.00 MiB" "$work/stderr"; then pass "bench-max-memory"; else fail "bench-max-memory: rc=$rc $(cat "$work/stderr")"; fi

# --- stages -o DIR: created when missing; files it does not own never replaced -------------
cases=$((cases + 1))
new="$work/stages/new/deeper"
if "$rasterpipe" stages "$source_dir/scenes/debug/two-triangles.json" -o "$new" -q && [ -s "$new/1-world.png" ] && [ -s "$new/stages.json" ] &&
   "$rasterpipe" stages "$source_dir/scenes/debug/two-triangles.json" -o "$new" -q; then
  pass "stages-creates-its-folder-and-replaces-its-own-files"
else fail "stages-creates-its-folder-and-replaces-its-own-files"; fi
cases=$((cases + 1))
foreign="$work/stages/foreign"
mkdir -p "$foreign"
printf 'precious' > "$foreign/2-eye.png"
printf 'mine' > "$foreign/notes.txt"
"$rasterpipe" stages "$source_dir/scenes/debug/two-triangles.json" -o "$foreign" -q 2> "$work/stderr"
rc=$?
if [ $rc -eq 2 ] && grep -qF "$foreign/2-eye.png: exists" "$work/stderr" && grep -qF -- "--force" "$work/stderr" &&
   [ "$(cat "$foreign/2-eye.png")" = precious ] && [ ! -e "$foreign/1-world.png" ] && [ ! -e "$foreign/stages.json" ]; then
  pass "stages-refuses-a-foreign-file: $(cat "$work/stderr")"
else fail "stages-refuses-a-foreign-file: rc=$rc $(cat "$work/stderr")"; fi
cases=$((cases + 1))
if "$rasterpipe" stages "$source_dir/scenes/debug/two-triangles.json" -o "$foreign" -q --force &&
   [ "$(head -c 4 "$foreign/2-eye.png" | tail -c 3)" = PNG ] && [ "$(cat "$foreign/notes.txt")" = mine ]; then
  pass "stages-force-replaces-only-its-files"
else fail "stages-force-replaces-only-its-files"; fi
cases=$((cases + 1))
printf 'x' > "$work/stages/a-file"
"$rasterpipe" stages "$source_dir/scenes/debug/two-triangles.json" -o "$work/stages/a-file" -q 2> "$work/stderr"
rc=$?
if [ $rc -eq 2 ] && grep -qF "exists and is not a folder" "$work/stderr"; then pass "stages-output-is-a-file"; else fail "stages-output-is-a-file: rc=$rc"; fi

echo "$((cases - failures)) passed, $failures failed"
[ $failures -eq 0 ]
