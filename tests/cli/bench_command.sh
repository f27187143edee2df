#!/usr/bin/env bash
# `rasterpipe bench`: the one line scripts parse (keys in order, values that parse, the
# options honoured, the triangle count of a scene whose count is known by construction), and
# bad input exiting 2 with a message and nothing on standard output. Times are printed, never
# judged: performance is measured in bench/, not asserted here.
# usage: bench_command.sh RASTERPIPE
set -u
rasterpipe=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
cases=0

fail() { failures=$((failures + 1)); echo "FAIL $1"; }

# Two cubes (docs/scene-format.md: 6 faces of 2 triangles each) and a plane of 3 × 3 squares
# (2 triangles each): 2 · 12 + 18 = 42 triangles submitted per frame.
cat > "$work/scene.json" <<'SCENE'
{"camera": {"position": [0, 1, 6], "look_at": [0, 0, 0]},
 "objects": [{"primitive": "cube", "transform": {"translate": [-1, 0, 0]}},
             {"primitive": "cube", "transform": {"translate": [1, 0, 0]}},
             {"primitive": "plane", "subdivisions": 3, "transform": {"scale": [6, 1, 6], "translate": [0, -0.5, 0]}}]}
SCENE

number='[0-9]+(\.[0-9]+)?'
line_pattern="^frames=[0-9]+ ms_per_frame_median=$number ms_per_frame_min=$number triangles=[0-9]+ pixels=[0-9]+x[0-9]+ threads=[0-9]+ backend=[a-z]+ load_ms=$number\$"

# check_line NAME EXPECTED_FRAMES EXPECTED_PIXELS EXPECTED_THREADS EXPECTED_BACKEND -- ARGS...
check_line() {
  local name=$1 frames=$2 pixels=$3 threads=$4 backend=$5
  shift 6
  cases=$((cases + 1))
  "$rasterpipe" bench "$work/scene.json" "$@" > "$work/stdout" 2> "$work/stderr"
  local rc=$? problems=""
  [ $rc -eq 0 ] || problems+=" exit code $rc;"
  [ "$(wc -l < "$work/stdout")" -eq 1 ] || problems+=" not exactly one line;"
  local line
  line=$(cat "$work/stdout")
  [[ $line =~ $line_pattern ]] || problems+=" the line does not match the format;"
  value() { printf '%s\n' "$line" | tr ' ' '\n' | sed -n "s/^$1=//p"; }
  [ "$(value frames)" = "$frames" ] || problems+=" frames=$(value frames), expected $frames;"
  [ "$(value triangles)" = "42" ] || problems+=" triangles=$(value triangles), expected 42;"
  [ "$(value pixels)" = "$pixels" ] || problems+=" pixels=$(value pixels), expected $pixels;"
  [ -z "$threads" ] || [ "$(value threads)" = "$threads" ] || problems+=" threads=$(value threads), expected $threads;"
  [ "$(value threads)" -ge 1 ] 2>/dev/null || problems+=" threads is not a positive count;"
  [ "$(value backend)" = "$backend" ] || problems+=" backend=$(value backend), expected $backend;"
  # The minimum of the frame times cannot exceed their median.
  awk -v m="$(value ms_per_frame_median)" -v n="$(value ms_per_frame_min)" 'BEGIN { exit !(n <= m) }' ||
    problems+=" min > median;"
  if [ -n "$problems" ]; then fail "$name:$problems"; echo "  stdout: $line"; echo "  stderr: $(cat "$work/stderr")"
  else echo "ok   $name: $line"; fi
}

check_line frames-3-reference 3 64x36 1 reference -- --frames 3 --width 64 --height 36 --threads 1 --backend reference
check_line frames-1-tiled 1 64x36 2 tiled -- --frames 1 --width 64 --height 36 --threads 2 --backend tiled
# Without options: 10 frames, the scene's own size (JSON default 640 × 480), every core, tiled.
check_line defaults 10 640x480 "" tiled --
# Only a height keeps the scene's aspect ratio (4:3), as for render.
check_line height-only 2 48x36 "" tiled -- --height 36 --frames 2
check_line samples-4 2 32x24 "" reference -- --width 32 --height 24 --samples 4 --frames 2 --backend reference

# expect_bad NAME EXPECTED_MESSAGE_FRAGMENT ARGS...
expect_bad() {
  local name=$1 fragment=$2
  shift 2
  cases=$((cases + 1))
  "$rasterpipe" bench "$@" > "$work/stdout" 2> "$work/stderr"
  local rc=$? problems=""
  [ $rc -eq 2 ] || problems+=" exit code $rc (expected 2);"
  grep -qF -- "$fragment" "$work/stderr" || problems+=" message lacks '$fragment';"
  [ ! -s "$work/stdout" ] || problems+=" something was printed on standard output;"
  if [ -n "$problems" ]; then fail "$name:$problems"; echo "  stderr: $(cat "$work/stderr")"
  else echo "ok   $name: $(cat "$work/stderr")"; fi
}

scene="$work/scene.json"
expect_bad no-scene "no scene given"
expect_bad missing-file "no-such.json: no such file" "$work/no-such.json"
expect_bad two-scenes "only one scene" "$scene" "$scene"
expect_bad zero-frames "--frames: expected a positive integer, got '0'" "$scene" --frames 0
expect_bad word-frames "--frames: expected a positive integer, got 'ten'" "$scene" --frames ten
expect_bad frames-without-value "--frames: expects a value" "$scene" --frames
expect_bad bad-backend "--backend: expected reference or tiled, got 'gpu'" "$scene" --backend gpu
expect_bad zero-threads "--threads: expected a positive integer, got '0'" "$scene" --threads 0
expect_bad too-many-threads "--threads: must be at most 1024" "$scene" --threads 5000
expect_bad bad-samples "--samples: must be 1, 2, 4, 8 or 16" "$scene" --samples 3
expect_bad bad-width "--width: expected a positive integer, got '-4'" "$scene" --width -4
expect_bad unknown-option "--fast: unknown option" "$scene" --fast
expect_bad camera-on-json "--scene and --camera are for glTF files" "$scene" --camera 0

# --help explains the line.
cases=$((cases + 1))
if "$rasterpipe" bench --help | grep -q "ms_per_frame_median"; then echo "ok   help"; else fail "help does not describe the line"; fi

# --stats: the line alone on standard output; the last frame's stages and counts on standard
# error, with the scene's 42 triangles in.
cases=$((cases + 1))
"$rasterpipe" bench "$work/scene.json" --frames 2 --stats > "$work/stats.out" 2> "$work/stats.err"
if [ "$(wc -l < "$work/stats.out")" -eq 1 ] && [[ $(cat "$work/stats.out") =~ $line_pattern ]] &&
   grep -q "^stages (ms): vertex " "$work/stats.err" && grep -q "^triangles: 42 in," "$work/stats.err" &&
   grep -q "^fragments: [0-9]* shaded" "$work/stats.err"; then
  echo "ok   stats"
else
  fail "stats: stdout $(cat "$work/stats.out") / stderr $(cat "$work/stats.err")"
fi

echo "$((cases - failures)) passed, $failures failed"
[ $failures -eq 0 ]
