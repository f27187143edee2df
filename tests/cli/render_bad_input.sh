#!/usr/bin/env bash
# Bad input to `rasterpipe render`: every case must exit 2, print a message that names the
# file and the place, create no output file, and leave an existing output file untouched.
# usage: render_bad_input.sh RASTERPIPE
set -u
rasterpipe=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
cases=0

# expect_bad NAME EXPECTED_MESSAGE_FRAGMENT SCENE_TEXT [EXTRA ARGS...]
# SCENE_TEXT "-" means: do not create the scene file.
expect_bad() {
  local name=$1 fragment=$2 text=$3
  shift 3
  cases=$((cases + 1))
  local scene="$work/$name.json"
  [ "$text" = "-" ] || printf '%s' "$text" > "$scene"
  local out="$work/$name.png"
  local kept="$work/$name-existing.png"
  printf 'precious' > "$kept"
  "$rasterpipe" render "$scene" -o "$out" "$@" > "$work/stdout" 2> "$work/stderr"
  local rc=$?
  "$rasterpipe" render "$scene" -o "$kept" "$@" > /dev/null 2>&1
  local problems=""
  [ $rc -eq 2 ] || problems+=" exit code $rc (expected 2);"
  grep -qF -- "$fragment" "$work/stderr" || problems+=" message lacks '$fragment';"
  [ ! -e "$out" ] || problems+=" an output file was created;"
  [ "$(cat "$kept")" = "precious" ] || problems+=" an existing output file was changed;"
  if ls -A "$work" | grep -q '\.tmp'; then problems+=" a temporary file was left behind;"; fi
  if [ -n "$problems" ]; then
    failures=$((failures + 1))
    echo "FAIL $name:$problems"
    echo "  stderr: $(cat "$work/stderr")"
  else
    echo "ok   $name: $(cat "$work/stderr")"
  fi
}

good_camera='"camera": {"position": [0, 0, 5], "look_at": [0, 0, 0]}'

expect_bad missing-file "missing-file.json: no such file" "-"
expect_bad malformed-json "malformed-json.json: line 3, column" $'{\n  "image": {"width": 10},\n  "objects": [,]\n}'
expect_bad unknown-key "objects[0].colour: unknown key" '{"objects": [{"primitive": "cube", "colour": "#ff0000"}]}'
expect_bad unknown-top-key "backgroud: unknown key" '{"backgroud": "#000000"}'
expect_bad wrong-type "image.width: expected an integer" '{"image": {"width": "640"}}'
expect_bad negative-size "image.height: must be an integer from 1 to 16384, got -5" '{"image": {"height": -5}}'
expect_bad near-beyond-far "camera.far: far must be greater than near" '{"camera": {"near": 10, "far": 5}}'
expect_bad near-equals-far "camera.far: far must be greater than near" '{"camera": {"near": 5, "far": 5}}'
expect_bad zero-fov "camera.fov_y: must be in (0, 180), got 0" '{"camera": {"fov_y": 0}}'
expect_bad negative-near "camera.near: must be > 0, got -1" '{"camera": {"near": -1}}'
expect_bad bad-colour "objects[0].color: expected a colour" '{"objects": [{"primitive": "cube", "color": "red"}]}'
expect_bad unknown-primitive "objects[0].primitive: expected \"cube\"" '{"objects": [{"primitive": "teapot"}]}'
expect_bad zero-scale "objects[1].transform.scale: scale factors must not be zero" '{"objects": [{"primitive": "cube"}, {"primitive": "cube", "transform": {"scale": [1, 0, 1]}}]}'
expect_bad bad-orientation "objects[0].transform.orientation.euler-xqz" '{"objects": [{"primitive": "cube", "transform": {"orientation": {"euler-xqz": [1, 2, 3]}}}]}'
expect_bad look-at-self "camera.look_at: the camera cannot look at its own position" '{"camera": {"position": [1, 2, 3], "look_at": [1, 2, 3]}}'
expect_bad not-an-object "expected an object" '[1, 2, 3]'
expect_bad number-overflow "number-overflow.json: invalid JSON: number overflow" '{"image": {"width": 1e999}}'
expect_bad absurd-sphere "objects[0].segments: must be an integer from 3 to 1024, got 4096" '{"objects": [{"primitive": "sphere", "segments": 4096}]}'
expect_bad bad-samples-option "--samples: must be 1, 2, 4, 8 or 16" "{$good_camera}" --samples 3
expect_bad bad-width-option "--width: expected a positive integer, got '-4'" "{$good_camera}" --width -4
expect_bad huge-width-option "--width: must be at most 16384, got 20000" "{$good_camera}" --width 20000
expect_bad bad-background-option "--background: expected #RRGGBB" "{$good_camera}" --background blue
expect_bad bad-texture-lod-option "--texture-lod: expected pixel, quad or llvmpipe, got 'gpu'" "{$good_camera}" --texture-lod gpu

# A directory where the scene should be.
cases=$((cases + 1))
mkdir -p "$work/a-directory.json"
"$rasterpipe" render "$work/a-directory.json" -o "$work/dir.png" 2> "$work/stderr"
rc=$?
if [ $rc -ne 2 ] || ! grep -q "is a directory" "$work/stderr" || [ -e "$work/dir.png" ]; then
  failures=$((failures + 1)); echo "FAIL directory-as-scene: rc=$rc $(cat "$work/stderr")"
else
  echo "ok   directory-as-scene: $(cat "$work/stderr")"
fi

# An output directory that does not exist.
cases=$((cases + 1))
printf '{%s}' "$good_camera" > "$work/good.json"
"$rasterpipe" render "$work/good.json" -o "$work/no/such/dir/out.png" 2> "$work/stderr"
rc=$?
if [ $rc -ne 2 ] || ! grep -q "output directory does not exist" "$work/stderr"; then
  failures=$((failures + 1)); echo "FAIL missing-output-dir: rc=$rc $(cat "$work/stderr")"
else
  echo "ok   missing-output-dir: $(cat "$work/stderr")"
fi

# And the good scene does render (so the cases above fail for their own reason).
cases=$((cases + 1))
if "$rasterpipe" render "$work/good.json" -o "$work/good.png" -q && [ -s "$work/good.png" ] &&
   "$rasterpipe" render "$work/good.json" -o "$work/good-lod.png" -q --texture-lod pixel && [ -s "$work/good-lod.png" ]; then
  echo "ok   good-scene renders"
else
  failures=$((failures + 1)); echo "FAIL good-scene did not render"
fi

echo "$((cases - failures)) passed, $failures failed"
[ $failures -eq 0 ]
