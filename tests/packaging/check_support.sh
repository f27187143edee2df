# Sourced by the packaging tests: a scratch folder `$work` removed at exit, one line per check
# ("ok   …" or "FAIL …") and a count of failures, and the packages made by cpack.
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL $*"; failures=$((failures + 1)); }
ok() { echo "ok   $*"; }
check() {  # check NAME COMMAND...: ok when COMMAND succeeds
  local name=$1
  shift
  if "$@"; then ok "$name"; else fail "$name"; fi
}
# finish NAME: the summary line, and the exit status (0 when nothing failed).
finish() {
  if [ "$failures" -eq 0 ]; then echo "$1: all checks passed"; else echo "$1: $failures failed"; fi
  [ "$failures" -eq 0 ]
}
# make_debs BUILD_DIR: `cpack -G DEB` of the build into $work/out; exits on failure.
make_debs() {
  if ! (cd "$work" && cpack -G DEB --config "$1/CPackConfig.cmake" -B "$work/out") > "$work/cpack.log" 2>&1; then
    tail -30 "$work/cpack.log"
    echo "FAIL cpack -G DEB"
    exit 1
  fi
}
