#!/usr/bin/env bash
# `rasterpipe drift`: the CSV has every strategy at every step count, and shows what the notes
# say: incremental updates drift (the error grows with the step count), rebuilding the RM
# from the angle does not; the chart is a PNG of the documented size. Bad input: exit 2.
set -euo pipefail
rasterpipe=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$rasterpipe" drift --csv "$work/d.csv" --chart "$work/d.png" --steps 10000 -q
# Ten step counts per decade (rounded, the repeated small ones once) × 6 strategies + header.
counts=$(awk -F, 'NR > 1 && $2 == "update-angle" && $3 == 0' "$work/d.csv" | wc -l)
[ "$counts" -ge 30 ] || fail "only $counts step counts"
rows=$(($(wc -l < "$work/d.csv") - 1))
[ "$rows" = $((counts * 6)) ] || fail "$rows rows for $counts step counts and 6 strategies"
error() { awk -F, -v s="$1" -v o="$2" -v n="$3" 'NR > 1 && $1 == n && $2 == s && $3 == o {print $5}' "$work/d.csv"; }
for strategy in transform-data update-matrix; do
  awk -v a="$(error "$strategy" 0 10)" -v b="$(error "$strategy" 0 10000)" 'BEGIN {exit !(b > 100 * a)}' ||
    fail "$strategy: the error does not grow (10 steps: $(error "$strategy" 0 10), 10000: $(error "$strategy" 0 10000))"
done
awk -v b="$(error update-angle 0 10000)" 'BEGIN {exit !(b < 1e-6)}' ||
  fail "update angle: the error $(error update-angle 0 10000) is not bounded"
# PNG signature and IHDR size 820 x 440.
[ "$(head -c 8 "$work/d.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "the chart is not a PNG"
[ "$(od -An -tu1 -j16 -N8 "$work/d.png" | tr -s ' ' | sed 's/^ //')" = "0 0 3 52 0 0 1 184" ] || fail "the chart is not 820x440"
set +e
"$rasterpipe" drift --csv "$work/x.csv" --chart "$work/x.png" --steps 0 2> /dev/null
[ $? = 2 ] || fail "--steps 0 did not exit 2"
set -e
[ ! -e "$work/x.csv" ] || fail "bad input wrote a file"
echo "drift command: all checks passed"
