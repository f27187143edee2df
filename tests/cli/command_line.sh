#!/usr/bin/env bash
# The command line itself (src/cli/command_line.hpp, CLI11): --help on the program and on
# every command (a description, the usage, an example), --version with the versions of
# OpenImageIO and tinygltf given by CMake at configure time (not by the header the binary
# was compiled with), --quiet and --verbose on every command, and the messages and exit code 2
# of a bad command line.
# usage: command_line.sh RASTERPIPE SOURCE_DIR VERSION OIIO_VERSION TINYGLTF_VERSION
set -u
rasterpipe=$1 source_dir=$2 version=$3 oiio_version=$4 tinygltf_version=$5
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
cases=0
fail() { failures=$((failures + 1)); echo "FAIL $1"; }
pass() { echo "ok   $1"; }
check() {  # check NAME CONDITION-EXIT-CODE
  cases=$((cases + 1))
  if [ "$2" -eq 0 ]; then pass "$1"; else fail "$1"; fi
}

# The commands of README.md's usage section, listed here by hand.
commands=(render orient compare trace stages bench animate thumbnail thumbnails turntable drift)

"$rasterpipe" --help > "$work/help" 2>&1; rc=$?
check "program --help exits 0" $rc
for c in "${commands[@]}"; do
  grep -qE "^  $c( |$)" "$work/help"; check "program --help lists $c" $?
done

for c in "${commands[@]}"; do
  "$rasterpipe" "$c" --help > "$work/$c.help" 2> "$work/$c.err"; rc=$?
  problems=""
  [ $rc -eq 0 ] || problems+=" exit code $rc;"
  grep -q "^Usage: rasterpipe $c " "$work/$c.help" || problems+=" no usage line;"
  grep -q "^Examples:" "$work/$c.help" || problems+=" no examples;"
  grep -q "^  rasterpipe $c " "$work/$c.help" || problems+=" no example of $c;"
  grep -q -- "-q,--quiet" "$work/$c.help" || problems+=" no --quiet;"
  grep -q -- "-v,--verbose" "$work/$c.help" || problems+=" no --verbose;"
  [ -s "$work/$c.err" ] && problems+=" wrote to stderr;"
  cases=$((cases + 1))
  if [ -z "$problems" ]; then pass "$c --help"; else fail "$c --help:$problems"; fi
done
# --help wins over a bad option anywhere on the line.
"$rasterpipe" render --width abc --help > /dev/null 2>&1; check "--help wins over a bad value" $?

"$rasterpipe" --version > "$work/version"; rc=$?
cases=$((cases + 1))
if [ $rc -eq 0 ] && [ "$(sed -n 1p "$work/version")" = "rasterpipe $version" ] &&
   grep -qF "OpenImageIO $oiio_version" "$work/version" && grep -qF "tinygltf $tinygltf_version" "$work/version"; then
  pass "--version"
else
  fail "--version (rc=$rc, expected rasterpipe $version, OpenImageIO $oiio_version, tinygltf $tinygltf_version): $(cat "$work/version")"
fi

scene=$source_dir/scenes/debug/two-triangles.json
# --quiet: nothing on stdout for render, no notes for orient (fixed-xyz:0,90,0 is at gimbal
# lock for several Euler orders, which orient notes without --quiet).
"$rasterpipe" render "$scene" -o "$work/q.png" --width 32 --height 24 --quiet > "$work/q.out" 2> "$work/q.err"; rc=$?
cases=$((cases + 1))
if [ $rc -eq 0 ] && [ -s "$work/q.png" ] && [ ! -s "$work/q.out" ] && [ ! -s "$work/q.err" ]; then pass "render --quiet"; else fail "render --quiet: rc=$rc"; fi
"$rasterpipe" orient fixed-xyz:0,90,0 > /dev/null 2> "$work/orient.err"
grep -q "note:" "$work/orient.err"; check "orient notes gimbal lock without --quiet" $?
"$rasterpipe" orient fixed-xyz:0,90,0 -q > "$work/orient-q.out" 2> "$work/orient-q.err"; rc=$?
cases=$((cases + 1))
if [ $rc -eq 0 ] && [ ! -s "$work/orient-q.err" ] && grep -q "^quat" "$work/orient-q.out"; then pass "orient --quiet"; else fail "orient --quiet: rc=$rc $(cat "$work/orient-q.err")"; fi
"$rasterpipe" drift --csv "$work/d.csv" --chart "$work/d.png" --steps 10 -q > "$work/drift.out"; rc=$?
cases=$((cases + 1))
if [ $rc -eq 0 ] && [ ! -s "$work/drift.out" ] && [ -s "$work/d.csv" ]; then pass "drift -q"; else fail "drift -q: rc=$rc"; fi

# --verbose: render's stage times (as --stats), trace's and stages' load time.
"$rasterpipe" render "$scene" -o "$work/v.png" --width 32 --height 24 --verbose > "$work/v.out" 2>&1
grep -q "^stages (ms): vertex " "$work/v.out"; check "render --verbose prints stage times" $?
"$rasterpipe" trace "$scene" --pixel 1,1 --width 32 --height 24 -v > /dev/null 2> "$work/tv.err"
grep -q "^rasterpipe trace: loaded .* in [0-9.]* ms" "$work/tv.err"; check "trace --verbose prints the load time" $?
"$rasterpipe" stages "$scene" -o "$work/stages" --width 64 --height 48 -v > /dev/null 2> "$work/sv.err"
grep -q "^rasterpipe stages: loaded .* in [0-9.]* ms" "$work/sv.err"; check "stages --verbose prints the load time" $?

# bad NAME FRAGMENT ARGS...: exit 2, the fragment on stderr, nothing on stdout.
bad() {
  local name=$1 fragment=$2; shift 2
  cases=$((cases + 1))
  "$rasterpipe" "$@" > "$work/bad.out" 2> "$work/bad.err"
  local rc=$? problems=""
  [ $rc -eq 2 ] || problems+=" exit code $rc (expected 2);"
  grep -qF -- "$fragment" "$work/bad.err" || problems+=" message lacks '$fragment': $(cat "$work/bad.err");"
  [ -s "$work/bad.out" ] && problems+=" wrote to stdout;"
  if [ -z "$problems" ]; then pass "$name"; else fail "$name:$problems"; fi
}
bad no-command "Usage: rasterpipe"
bad unknown-command "unknown command 'paint'" paint
bad missing-value "rasterpipe render: --width: expects a value" render "$scene" -o "$work/x.png" --width
bad unknown-option "rasterpipe render: --widht: unknown option (see 'rasterpipe render --help')" render "$scene" --widht 3
bad bad-value "rasterpipe trace: --threads: must be at most 1024, got 5000" trace "$scene" --pixel 1,1 --threads 5000
bad two-specs "only one SPEC" orient fixed-xyz:0,0,0 quat:1,0,0,0
bad orient-unknown "--frobnicate: unknown option" orient --frobnicate
bad drift-positional "stray: unexpected argument" drift stray --csv a.csv --chart b.png
bad animate-time "animate renders many times" animate "$scene" -o "$work/f%d.png" --time 1
bad compare-idiff-spelling "--fail: expected a finite number, got 'x'" compare a.png b.png -fail x
# The value of an option may start with a dash (a negative number).
"$rasterpipe" render "$scene" -o "$work/neg.png" --width 16 --exposure -2 -q; check "a negative value is a value" $?
# --name=value works as --name value.
"$rasterpipe" render "$scene" -o "$work/eq.png" --width=16 -q && "$rasterpipe" render "$scene" -o "$work/sp.png" --width 16 -q &&
  cmp -s "$work/eq.png" "$work/sp.png"; check "--width=16 is --width 16" $?

echo "$cases cases, $failures failed"
[ $failures -eq 0 ]
