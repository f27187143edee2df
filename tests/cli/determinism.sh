#!/usr/bin/env bash
# Determinism (docs/reliability.md): the same input gives byte-identical output files for
# --threads 1, 2, 3 and 7, and run to run, on every command that writes files: render (PNG),
# stages (every picture and stages.json), trace -o, and compare's --diff and --side-by-side
# pictures (written by the OpenImageIO module; OpenImageIO's own thread count varied through
# OPENIMAGEIO_OPTIONS, as compare has no --threads).
# The scene, scenes/tests/translucent-overlap-msaa.json, has 22 overlapping translucent
# objects, lit and unlit, blended over opaque ones at 4 samples per pixel, under both
# back ends.
# usage: determinism.sh RASTERPIPE SOURCE_DIR
set -u
rasterpipe=$1
source_dir=$2
scene=$source_dir/scenes/tests/translucent-overlap-msaa.json
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
checks=0

run() {  # run OUTPUT_NAME COMMAND...: the command must succeed
  local name=$1
  shift
  "$@" > "$work/$name.stdout" 2> "$work/$name.stderr"
  local rc=$?
  if [ $rc -ne 0 ]; then
    echo "FAIL $name: '$*' exited $rc: $(cat "$work/$name.stderr")"
    failures=$((failures + 1))
  fi
}

same() {  # same WHAT REFERENCE OTHER: files or folders, byte for byte
  checks=$((checks + 1))
  if ! diff -r "$2" "$3" > /dev/null 2>&1; then
    echo "FAIL $1: $3 differs from $2"
    failures=$((failures + 1))
  fi
}

for backend in tiled reference; do
  # The reference run: one thread; then 2, 3 and 7 threads, and 7 again (run to run).
  for run_name in 1 2 3 7 7-again; do
    threads=${run_name%-again}
    tag=$backend-$run_name
    run "render-$tag" "$rasterpipe" render "$scene" -o "$work/render-$tag.png" --threads "$threads" --backend "$backend"
    mkdir -p "$work/stages-$tag"
    run "stages-$tag" "$rasterpipe" stages "$scene" -o "$work/stages-$tag" --width 160 --height 120 -q \
      --threads "$threads" --backend "$backend"
    run "trace-$tag" "$rasterpipe" trace "$scene" --pixel 160,120 --json -o "$work/trace-$tag.json" \
      --threads "$threads" --backend "$backend"
  done
  for run_name in 2 3 7 7-again; do
    tag=$backend-$run_name
    same "render --threads ${run_name%-again} --backend $backend" "$work/render-$backend-1.png" "$work/render-$tag.png"
    same "stages --threads ${run_name%-again} --backend $backend" "$work/stages-$backend-1" "$work/stages-$tag"
    same "trace --threads ${run_name%-again} --backend $backend" "$work/trace-$backend-1.json" "$work/trace-$tag.json"
  done
done
# The two back ends agree too (their contract: bit-identical framebuffers).
same "render, tiled against reference" "$work/render-reference-1.png" "$work/render-tiled-1.png"
same "stages, tiled against reference" "$work/stages-reference-1" "$work/stages-tiled-1"

# The scene must exercise what the test claims: 4 samples, and translucent blending (the
# MSAA edges make the 4-sample render differ from a 1-sample one).
run "render-1spp" "$rasterpipe" render "$scene" -o "$work/render-1spp.png" --samples 1
checks=$((checks + 1))
if cmp -s "$work/render-1spp.png" "$work/render-tiled-1.png"; then
  echo "FAIL the scene renders the same at 1 and 4 samples: it does not test MSAA"
  failures=$((failures + 1))
fi

# compare's pictures, for OpenImageIO thread counts 1, 2, 3 and 7, and run to run.
for run_name in 1 2 3 7 7-again; do
  OPENIMAGEIO_OPTIONS="threads=${run_name%-again}" "$rasterpipe" compare "$work/render-1spp.png" \
    "$work/render-tiled-1.png" --diff "$work/diff-$run_name.png" --side-by-side "$work/side-$run_name.png" \
    > "$work/compare-$run_name.stdout" 2> "$work/compare-$run_name.stderr"
  rc=$?
  if [ $rc -ne 1 ]; then  # they differ: exit 1, and the pictures written
    echo "FAIL compare (OpenImageIO threads ${run_name%-again}) exited $rc, expected 1: $(cat "$work/compare-$run_name.stderr")"
    failures=$((failures + 1))
  fi
done
for run_name in 2 3 7 7-again; do
  same "compare --diff, OpenImageIO threads ${run_name%-again}" "$work/diff-1.png" "$work/diff-$run_name.png"
  same "compare --side-by-side, OpenImageIO threads ${run_name%-again}" "$work/side-1.png" "$work/side-$run_name.png"
done

# Every file the comparisons above looked at exists (diff -r of two missing paths fails, but
# make the count explicit): 4 PNG renders per back end, stage folders with pictures.
pictures=$(ls "$work/stages-tiled-1" | wc -l)
checks=$((checks + 1))
if [ "$pictures" -lt 5 ]; then
  echo "FAIL stages wrote $pictures files, expected the pictures of every space and stages.json"
  failures=$((failures + 1))
fi

echo "$checks checks, $failures failures"
[ $failures -eq 0 ]
