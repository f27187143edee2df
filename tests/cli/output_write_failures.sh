#!/usr/bin/env bash
# Nothing lost (docs/reliability.md): a write that fails part-way — here a full disk,
# simulated by a file-size limit (prlimit --fsize, RLIMIT_FSIZE: a write beyond it fails with
# EFBIG, as one fails with ENOSPC on a full disk) — leaves no partial file and no temporary
# file, leaves an existing output untouched, and exits 2 naming the file. Every writer:
# render (PNG through libpng), trace -o, stages -o, compare --diff and --side-by-side and
# compare --dir --report (through the OpenImageIO module). The module's writer of other
# formats, which no command reaches yet, is tested in tests/image/test_image_write_failures.cpp.
# rasterpipe ignores SIGXFSZ itself (io/interrupt.hpp), so the limit is an error it reports,
# not a signal that kills it mid-write: the test leaves SIGXFSZ at its default to prove it.
# usage: output_write_failures.sh RASTERPIPE SOURCE_DIR
set -u
rasterpipe=$1
source_dir=$2
scene=$source_dir/scenes/tests/translucent-overlap.json
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
cases=0
limit=2048  # bytes: every output below is larger (checked: each is first written unlimited)

fail() {
  failures=$((failures + 1))
  echo "FAIL $1"
}

no_temporaries() {  # no_temporaries DIR: no .NAME.tmpNNNNNN.EXT file left
  if find "$1" -name '.*.tmp*' | grep -q .; then
    echo "    left behind: $(find "$1" -name '.*.tmp*' | tr '\n' ' ')"
    return 1
  fi
}

# expect_write_failure NAME OUTPUT COMMAND...: OUTPUT is the file the command writes. First
# unlimited (it must succeed and write more than the limit), then limited into a fresh
# folder (no output may appear), then limited over an existing file (it must survive).
expect_write_failure() {
  local name=$1 output=$2
  shift 2
  cases=$((cases + 1))
  local dir=$work/$name
  mkdir -p "$dir/free" "$dir/limited" "$dir/existing"
  local problems=""
  "${@//OUT/$dir/free/$output}" > "$dir/free.stdout" 2> "$dir/free.stderr"
  local rc=$?
  if [ $rc -gt 1 ] || [ ! -s "$dir/free/$output" ]; then
    fail "$name: the unlimited run failed (exit $rc): $(cat "$dir/free.stderr")"
    return
  fi
  [ "$(stat -c %s "$dir/free/$output")" -gt $limit ] || problems+=" the output is too small to test the limit;"

  prlimit --fsize=$limit "${@//OUT/$dir/limited/$output}" > "$dir/limited.stdout" 2> "$dir/limited.stderr"
  rc=$?
  [ $rc -eq 2 ] || problems+=" exit code $rc (expected 2);"
  grep -qF "$output" "$dir/limited.stderr" || problems+=" the message does not name $output;"
  grep -qi "too large" "$dir/limited.stderr" || problems+=" the message does not give the reason;"
  [ ! -e "$dir/limited/$output" ] || problems+=" a partial output file was left;"
  no_temporaries "$dir/limited" || problems+=" a temporary file was left;"

  printf 'precious' > "$dir/existing/$output"
  prlimit --fsize=$limit "${@//OUT/$dir/existing/$output}" > /dev/null 2>&1
  [ "$(cat "$dir/existing/$output")" = "precious" ] || problems+=" the existing output file was changed;"
  no_temporaries "$dir/existing" || problems+=" a temporary file was left over the existing file;"

  if [ -n "$problems" ]; then
    fail "$name:$problems"
    echo "    stderr: $(cat "$dir/limited.stderr")"
  else
    echo "ok   $name: $(head -c 300 "$dir/limited.stderr")"
  fi
}

expect_write_failure render out.png "$rasterpipe" render "$scene" -o OUT --width 160 --height 120
expect_write_failure trace trace.txt "$rasterpipe" trace "$scene" --pixel 320,240 -o OUT

# compare: two renders that differ, so that there is a difference to picture.
"$rasterpipe" render "$scene" -o "$work/a.png" --width 160 --height 120 > /dev/null 2>&1
"$rasterpipe" render "$scene" -o "$work/b.png" --width 160 --height 120 --background '#ffffff' > /dev/null 2>&1
expect_write_failure compare-diff diff.png "$rasterpipe" compare "$work/a.png" "$work/b.png" --diff OUT
expect_write_failure compare-side-by-side side.png "$rasterpipe" compare "$work/a.png" "$work/b.png" --side-by-side OUT
mkdir -p "$work/actual" "$work/expected"
cp "$work/a.png" "$work/actual/x.png"
cp "$work/b.png" "$work/expected/x.png"
expect_write_failure compare-report report.html "$rasterpipe" compare --dir "$work/actual" "$work/expected" --report OUT

# stages writes several files: the ones under the limit may be written, each complete (the same
# bytes as the unlimited run's); the first over it fails the command; nothing partial remains.
cases=$((cases + 1))
mkdir -p "$work/stages-free" "$work/stages-limited"
"$rasterpipe" stages "$scene" -o "$work/stages-free" --width 160 --height 120 -q > /dev/null 2>&1
prlimit --fsize=$limit "$rasterpipe" stages "$scene" -o "$work/stages-limited" --width 160 --height 120 -q \
  > /dev/null 2> "$work/stages.stderr"
rc=$?
problems=""
[ $rc -eq 2 ] || problems+=" exit code $rc (expected 2);"
[ "$(ls "$work/stages-free" | wc -l)" -ge 5 ] || problems+=" the unlimited run wrote too few files;"
for file in "$work/stages-limited"/*; do
  [ -e "$file" ] || continue
  cmp -s "$file" "$work/stages-free/$(basename "$file")" || problems+=" $(basename "$file") is not complete;"
done
no_temporaries "$work/stages-limited" || problems+=" a temporary file was left;"
if [ -n "$problems" ]; then fail "stages:$problems"; else echo "ok   stages: $(head -c 300 "$work/stages.stderr")"; fi

echo "$cases cases, $failures failures"
[ $failures -eq 0 ]
