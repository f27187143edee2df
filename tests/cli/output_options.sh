#!/usr/bin/env bash
# The output options of issue 14: `-o -` (render, thumbnail: the PNG on standard output, the
# summary on stderr, a terminal refused), `--resolution WxH` (the size it says; beside
# --width/--height exit 2 naming both), `--max-input-size MiB` (a larger SCENE file exits 2
# naming the file, its size and the flag, on every command that loads one), and the name
# templates {model}, {camera}, {frame:0N} of render and animate (src/cli/output_template.hpp).
# usage: output_options.sh RASTERPIPE SOURCE_DIR
set -u
rasterpipe=$1 source_dir=$2
pixels() { python3 "$source_dir/tests/cli/png_pixels.py" "$@"; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { failures=$((failures + 1)); echo "FAIL $1"; }
scene=$source_dir/scenes/showcase.json
cube=$work/cube.json
echo '{"objects": [{"primitive": "cube"}]}' > "$cube"

# -o -: the same bytes as the file, nothing else on stdout; the summary on stderr.
"$rasterpipe" render "$cube" --width 40 --height 30 -o "$work/file.png" > /dev/null || fail "render -o file exited $?"
"$rasterpipe" render "$cube" --width 40 --height 30 -o - > "$work/stdout.png" 2> "$work/stdout.err" || fail "render -o - exited $?"
cmp -s "$work/file.png" "$work/stdout.png" || fail "render -o - is not the PNG -o FILE writes"
grep -q "rasterpipe render: wrote -" "$work/stdout.err" || fail "render -o -: the summary is not on stderr: $(cat "$work/stdout.err")"
script -qec "'$rasterpipe' render '$cube' --width 40 --height 30 -o -" /dev/null > "$work/tty.out" 2>&1; rc=$?
[ $rc -eq 2 ] || fail "render -o - to a terminal exited $rc, not 2"
grep -q "standard output is a terminal" "$work/tty.out" || fail "render -o - to a terminal: $(cat "$work/tty.out")"

# --resolution WxH.
"$rasterpipe" render "$cube" --resolution 72x36 -o "$work/res.png" > /dev/null || fail "--resolution exited $?"
[ "$(pixels "$work/res.png" size | cut -d' ' -f1,2)" = "72 36" ] || fail "--resolution 72x36 gave $(pixels "$work/res.png" size)"
for order in "--width 10 --resolution 20x20" "--resolution 20x20 --height 10"; do
  "$rasterpipe" render "$cube" $order -o "$work/conflict.png" > "$work/c.out" 2>&1; rc=$?
  [ $rc -eq 2 ] || fail "'$order' exited $rc, not 2"
  grep -q -- "--resolution" "$work/c.out" && grep -q -- "--width/--height" "$work/c.out" ||
    fail "'$order': the message does not name both: $(cat "$work/c.out")"
done
"$rasterpipe" render "$cube" --resolution 20by20 -o "$work/conflict.png" > "$work/c.out" 2>&1
[ $? -eq 2 ] && grep -q "expected WxH" "$work/c.out" || fail "--resolution 20by20: $(cat "$work/c.out")"
[ ! -e "$work/conflict.png" ] || fail "a refused --resolution wrote a file"

# --max-input-size: showcase.json is a few KiB; 0.001 MiB (1048 bytes) is less.
size=$(stat -c %s "$scene")
[ "$size" -gt 1100 ] || fail "scenes/showcase.json is only $size bytes: the test needs > 1100"
for c in render stages bench trace animate turntable thumbnail; do
  case $c in
    render) args=(-o "$work/m.png") ;;
    stages) args=(-o "$work/m-stages") ;;
    bench) args=(--frames 1) ;;
    trace) args=(--pixel 1,1) ;;
    animate) args=(-o "$work/m%d.png" --frames 0:0) ;;
    turntable) args=(-o "$work/m.gif" --frames 2) ;;
    thumbnail) args=("$work/m.png") ;;
  esac
  "$rasterpipe" $c "$scene" "${args[@]}" --max-input-size 0.001 > "$work/m.out" 2>&1; rc=$?
  [ $rc -eq 2 ] || fail "$c --max-input-size 0.001 exited $rc, not 2: $(cat "$work/m.out")"
  grep -q "$scene: the file is .* ($size bytes), more than --max-input-size allows" "$work/m.out" ||
    fail "$c: the message does not name the file, its size and the flag: $(cat "$work/m.out")"
done
[ -z "$(ls "$work" | grep "^m" | grep -v "^m.out$")" ] || fail "a refused input wrote: $(ls "$work")"
"$rasterpipe" render "$scene" --width 16 -o "$work/ok.png" --max-input-size 1 > /dev/null || fail "--max-input-size 1 (MiB) refused a small scene"
"$rasterpipe" render "$scene" -o "$work/x.png" --max-input-size -3 > "$work/m.out" 2>&1
[ $? -eq 2 ] || fail "--max-input-size -3 was accepted"

# Name templates.
mkdir "$work/t"
"$rasterpipe" render "$cube" --width 16 -o "$work/t/{model}-{camera}.png" > /dev/null || fail "render -o {model}-{camera} exited $?"
[ -f "$work/t/cube-default.png" ] || fail "{model}-{camera}: $(ls "$work/t")"
"$rasterpipe" render "$source_dir/scenes/gltf/cameras.gltf" --camera 1 --width 16 -o "$work/t/{model}-{camera}.png" > /dev/null ||
  fail "render --camera 1 -o {model}-{camera} exited $?"
[ -f "$work/t/cameras-1.png" ] || fail "{camera} with --camera 1: $(ls "$work/t")"
"$rasterpipe" render "$cube" --width 16 -o "$work/t/{{{model}}}.png" > /dev/null || fail "render -o {{{model}}} exited $?"
[ -f "$work/t/{cube}.png" ] || fail "{{ and }}: $(ls "$work/t")"
for bad in "{frame}" "{mdl}" "{frame:4}" "{model"; do
  "$rasterpipe" render "$cube" --width 16 -o "$work/t/$bad.png" > "$work/b.out" 2>&1; rc=$?
  [ $rc -eq 2 ] && grep -q -- "-o" "$work/b.out" || fail "render -o '$bad' exited $rc: $(cat "$work/b.out")"
done
anim=$source_dir/scenes/animation/axes.gltf
mkdir "$work/a"
"$rasterpipe" animate "$anim" -o "$work/a/{model}_{frame:03}%.png" --frames 2:3 --width 16 -q > /dev/null 2>&1 || fail "animate -o {frame:03} exited $?"
[ "$(ls "$work/a" | tr '\n' ' ')" = "axes_002%.png axes_003%.png " ] || fail "animate {model}_{frame:03}%: $(ls "$work/a")"
"$rasterpipe" animate "$anim" -o "$work/a/{frame}.gif" --frames 0:1 --width 16 > "$work/b.out" 2>&1
[ $? -eq 2 ] || fail "animate -o {frame}.gif was accepted"

[ $failures -eq 0 ] && echo "output_options: all passed"
exit $failures
