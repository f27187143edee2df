#!/usr/bin/env bash
# `rasterpipe animate`: the frames of --shard I/N, of a Slurm array's environment, of a
# Kubernetes indexed job's, and of GNU-parallel-style command lines together equal the
# single-process sequence bit for bit; --skip-existing leaves existing frames alone; bad
# patterns are rejected with exit 2 and write nothing.
set -euo pipefail
rasterpipe=$1
root=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scene=$root/scenes/animation/skin.gltf
common=(--fps 4 --width 96 --height 72 -q)
fail() { echo "FAIL: $*"; exit 1; }

mkdir "$work/one"
"$rasterpipe" animate "$scene" -o "$work/one/f%03d.png" "${common[@]}"
count=$(ls "$work/one" | wc -l)
[ "$count" = 13 ] || fail "expected frames 0..12 (3 s at 4 fps), got $count files"

# Frame f is what `render --time f/fps` writes (here frame 5 at 4 fps: 1.25 s).
"$rasterpipe" render "$scene" -o "$work/render5.png" --time 1.25 --width 96 --height 72 -q
cmp -s "$work/render5.png" "$work/one/f005.png" || fail "animate's frame 5 differs from render --time 1.25"

check_same() {  # DIR: every frame equals the single-process one
  [ "$(ls "$1" | wc -l)" = "$count" ] || fail "$1 has $(ls "$1" | wc -l) frames, expected $count"
  for f in "$work"/one/*.png; do cmp -s "$f" "$1/$(basename "$f")" || fail "$1/$(basename "$f") differs"; done
}

mkdir "$work/shard"
for i in 0 1 2; do "$rasterpipe" animate "$scene" -o "$work/shard/f%03d.png" "${common[@]}" --shard $i/3; done
check_same "$work/shard"

mkdir "$work/slurm"
for id in 10 11 12 13; do
  env SLURM_ARRAY_TASK_ID=$id SLURM_ARRAY_TASK_MIN=10 SLURM_ARRAY_TASK_MAX=13 \
    "$rasterpipe" animate "$scene" -o "$work/slurm/f%03d.png" "${common[@]}"
done
check_same "$work/slurm"

mkdir "$work/k8s"
for index in 0 1; do
  env JOB_COMPLETION_INDEX=$index "$rasterpipe" animate "$scene" -o "$work/k8s/f%03d.png" "${common[@]}" --shards 2
done
check_same "$work/k8s"

# A shard renders only its frames: shard 1/4 of 0..12 is 1, 5, 9.
mkdir "$work/part"
"$rasterpipe" animate "$scene" -o "$work/part/f%03d.png" "${common[@]}" --shard 1/4
[ "$(ls "$work/part" | tr '\n' ' ')" = "f001.png f005.png f009.png " ] || fail "shard 1/4 wrote $(ls "$work/part")"

# --skip-existing: a frame already there is not rewritten (its content here is a marker).
echo marker > "$work/part/f005.png"
"$rasterpipe" animate "$scene" -o "$work/part/f%03d.png" "${common[@]}" --skip-existing
[ "$(cat "$work/part/f005.png")" = marker ] || fail "--skip-existing rewrote an existing frame"
cmp -s "$work/part/f004.png" "$work/one/f004.png" || fail "--skip-existing did not render a missing frame"

# Bad input: exit 2, nothing written.
mkdir "$work/bad"
for pattern in "$work/bad/f.png" "$work/bad/f%d%d.png" "$work/bad/f%s.png"; do
  set +e
  "$rasterpipe" animate "$scene" -o "$pattern" "${common[@]}" 2> "$work/err"
  status=$?
  set -e
  [ $status = 2 ] || fail "pattern $pattern: exit $status, expected 2"
done
set +e
"$rasterpipe" animate "$scene" -o "$work/bad/f%03d.png" "${common[@]}" --shard 4/4 2> "$work/err"
status=$?
set -e
[ $status = 2 ] || fail "--shard 4/4: exit $status"
[ -z "$(ls "$work/bad")" ] || fail "bad input wrote $(ls "$work/bad")"
# -o out.gif: one animated GIF with every frame, at the frame rate, through OpenImageIO
# (oiiotool, of openimageio-tools, reads it back); its first frame is the PNG's frame 0
# within GIF's 256-colour quantization.
"$rasterpipe" animate "$scene" -o "$work/anim.gif" "${common[@]}"
info=$(oiiotool --info -v "$work/anim.gif")
grep -q "13 subimages: 96x72" <<< "$info" || fail "the GIF does not hold 13 frames of 96x72: $info"
grep -q "FramesPerSecond: 100/25" <<< "$info" || fail "the GIF's frame rate is not 4 fps: $info"
oiiotool "$work/anim.gif" --subimage 0 --ch R,G,B -o "$work/gif0.png"
"$rasterpipe" compare "$work/gif0.png" "$work/one/f000.png" --fail 0.06 > /dev/null || fail "GIF frame 0 differs from the PNG frame 0"
set +e
"$rasterpipe" animate "$scene" -o "$work/bad/anim.gif" "${common[@]}" --shard 0/2 2> /dev/null
status=$?
set -e
[ $status = 2 ] || fail "a sharded GIF: exit $status"
# SIGTERM (a scheduler pre-empting the task): the frame in flight is finished, nothing more is
# written, exit 143, no temporary file is left, and every frame on disk is complete.
mkdir "$work/stop"
fly=$root/scenes/animation/flythrough.json
"$rasterpipe" animate "$fly" -o "$work/stop/%04d.png" --fps 60 --width 64 --height 36 --samples 1 -q &
pid=$!
for _ in $(seq 200); do [ -e "$work/stop/0002.png" ] && break; sleep 0.05; done
kill -TERM $pid
set +e
wait $pid
status=$?
set -e
[ $status = 143 ] || fail "SIGTERM: exit $status, expected 143"
written=$(ls "$work/stop" | wc -l)
[ "$written" -ge 3 ] && [ "$written" -lt 301 ] || fail "SIGTERM: $written frames written"
[ -z "$(ls -A "$work/stop" | grep -v '^[0-9]*\.png$' || true)" ] || fail "SIGTERM left $(ls -A "$work/stop" | grep -v '^[0-9]*\.png$')"
last=$(ls "$work/stop" | tail -1)
mkdir "$work/again"
"$rasterpipe" animate "$fly" -o "$work/again/%04d.png" --fps 60 --width 64 --height 36 --samples 1 -q --frames "$((10#${last%.png})):$((10#${last%.png}))"
cmp -s "$work/stop/$last" "$work/again/$last" || fail "the last frame before SIGTERM ($last) is not complete"
echo "animate shards: all checks passed"
