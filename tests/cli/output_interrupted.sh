#!/usr/bin/env bash
# Nothing lost (docs/reliability.md): SIGINT or SIGTERM sent to a running rasterpipe stops it
# with exit code 130 or 143; the output in flight is not left half-written (its temporary
# file is removed), an existing output survives, and the outputs finished before the signal
# are complete. The signal is real: sent to the running process while a temporary file it
# writes exists — a large PNG through libpng, an OpenEXR through the OpenImageIO module
# (whose own copy of the registry of temporary files chains its handler in front of the
# executable's), the pictures of `stages` one after another — and also during a render,
# before any file exists.
# usage: output_interrupted.sh RASTERPIPE SOURCE_DIR
set -u
set -m  # background jobs in their own process group: otherwise bash starts them with SIGINT ignored
rasterpipe=$1
source_dir=$2
scene=$source_dir/scenes/showcase.json
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
cases=0
big=(--width 2000 --height 2000 --samples 1)  # long enough to encode, so the signal finds the write

temporaries() { find "$1" -name '.*.tmp*'; }

# interrupt_in_flight NAME SIGNAL EXPECTED_CODE DIR PATTERN COMMAND...: runs COMMAND in the
# background, waits until a temporary file matching DIR/PATTERN exists, sends SIGNAL, and
# checks the exit code and that no temporary file remains. Sets $stderr_file.
interrupt_in_flight() {
  local name=$1 signal=$2 expected=$3 dir=$4 pattern=$5
  shift 5
  cases=$((cases + 1))
  stderr_file=$work/$name.stderr
  "$@" > /dev/null 2> "$stderr_file" &
  local pid=$! seen=""
  for _ in $(seq 1 6000); do  # up to a minute (a sanitizer build renders slowly)
    if compgen -G "$dir/$pattern" > /dev/null; then
      seen=yes
      kill -s "$signal" $pid
      break
    fi
    kill -0 $pid 2> /dev/null || break
    sleep 0.01
  done
  wait $pid
  local rc=$?
  problems=""
  [ -n "$seen" ] || problems+=" never saw a temporary file $pattern (the command ended first, exit $rc);"
  [ $rc -eq "$expected" ] || problems+=" exit code $rc (expected $expected);"
  grep -q "interrupted by SIG$signal" "$stderr_file" || problems+=" no message naming $signal;"
  if temporaries "$dir" | grep -q .; then problems+=" left $(temporaries "$dir" | tr '\n' ' ');"; fi
}

report() {
  if [ -n "$problems" ]; then
    failures=$((failures + 1))
    echo "FAIL $1:$problems"
    echo "    stderr: $(cat "$stderr_file")"
  else
    echo "ok   $1: $(cat "$stderr_file")"
  fi
}

# A PNG through libpng, SIGINT while it is written: no partial file.
mkdir -p "$work/png"
interrupt_in_flight png-sigint INT 130 "$work/png" '.big.tmp*.png' \
  "$rasterpipe" render "$scene" -o "$work/png/big.png" "${big[@]}"
[ ! -e "$work/png/big.png" ] || problems+=" a partial big.png was left;"
report "render to PNG, SIGINT while writing"

# The same over an existing file, SIGTERM: the old file survives.
printf 'precious' > "$work/png/big.png"
interrupt_in_flight png-sigterm TERM 143 "$work/png" '.big.tmp*.png' \
  "$rasterpipe" render "$scene" -o "$work/png/big.png" "${big[@]}"
[ "$(cat "$work/png/big.png")" = "precious" ] || problems+=" the existing big.png was changed;"
report "render over an existing PNG, SIGTERM while writing"

# compare --diff: the difference picture is encoded and written by the OpenImageIO module,
# whose handler removes its own temporary file before the executable's handler exits.
mkdir -p "$work/compare"
"$rasterpipe" render "$scene" -o "$work/compare/a.png" "${big[@]}" > /dev/null 2>&1
"$rasterpipe" render "$scene" -o "$work/compare/b.png" "${big[@]}" --background '#ffffff' > /dev/null 2>&1
interrupt_in_flight compare-sigint INT 130 "$work/compare" '.diff.tmp*.png' \
  "$rasterpipe" compare "$work/compare/a.png" "$work/compare/b.png" --diff "$work/compare/diff.png"
[ ! -e "$work/compare/diff.png" ] || problems+=" a partial diff.png was left;"
report "compare --diff (OpenImageIO module), SIGINT while writing"

# During the render itself, before any file: SIGTERM as soon as the process runs.
cases=$((cases + 1))
mkdir -p "$work/early"
stderr_file=$work/early.stderr
"$rasterpipe" render "$scene" -o "$work/early/big.png" "${big[@]}" > /dev/null 2> "$stderr_file" &
pid=$!
sleep 0.3
kill -s TERM $pid
wait $pid
rc=$?
problems=""
[ $rc -eq 143 ] || problems+=" exit code $rc (expected 143);"
[ -z "$(ls -A "$work/early")" ] || problems+=" left $(ls -A "$work/early");"
report "render, SIGTERM before any output"

# stages: SIGINT while its third file or later is written. The files finished before the signal
# are complete: byte for byte those of an uninterrupted run (rendering is deterministic).
mkdir -p "$work/stages-whole" "$work/stages"
"$rasterpipe" stages "$scene" -o "$work/stages-whole" "${big[@]}" -q > /dev/null 2>&1
interrupt_in_flight stages-sigint INT 130 "$work/stages" '.[34]-*.tmp*' \
  "$rasterpipe" stages "$scene" -o "$work/stages" "${big[@]}" -q
finished=0
for file in "$work/stages"/*; do
  [ -e "$file" ] || continue
  finished=$((finished + 1))
  cmp -s "$file" "$work/stages-whole/$(basename "$file")" || problems+=" $(basename "$file") is not complete;"
done
[ $finished -ge 2 ] || problems+=" only $finished files were finished before the signal (expected the first two);"
[ $finished -lt "$(ls "$work/stages-whole" | wc -l)" ] || problems+=" every file was written: the signal came too late;"
report "stages, SIGINT part-way ($finished files finished)"

echo "$cases cases, $failures failures"
[ $failures -eq 0 ]
