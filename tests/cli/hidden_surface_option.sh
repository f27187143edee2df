#!/usr/bin/env bash
# `--hidden-surface-removal on|off` (render, bench): the same picture, byte for byte, either
# way; with it on, `render --stats` reports fragments hidden before shading (two overlapping
# opaque cubes hide some) and shades fewer; off, none are hidden; a bad value exits 2.
# usage: hidden_surface_option.sh RASTERPIPE
set -u
rasterpipe=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { failures=$((failures + 1)); echo "FAIL $1"; }

cat > "$work/scene.json" <<'SCENE'
{"camera": {"position": [0, 1, 6], "look_at": [0, 0, 0]},
 "objects": [{"primitive": "cube", "transform": {"translate": [0, 0, -1]}},
             {"primitive": "cube", "transform": {"translate": [0.4, 0, 0.5]}}]}
SCENE

for mode in on off; do
  if ! "$rasterpipe" render "$work/scene.json" --width 160 --height 120 --hidden-surface-removal $mode \
      --stats -o "$work/$mode.png" > "$work/$mode.out" 2>&1; then
    fail "render --hidden-surface-removal $mode exited non-zero: $(cat "$work/$mode.out")"
  fi
done
cmp -s "$work/on.png" "$work/off.png" || fail "the pictures differ between on and off"
hidden() { sed -n 's/.* \([0-9][0-9]*\) hidden before shading.*/\1/p' "$1" | head -1; }
shaded() { sed -n 's/^fragments: \([0-9][0-9]*\) shaded.*/\1/p' "$1" | head -1; }
[ -n "$(hidden "$work/on.out")" ] && [ "$(hidden "$work/on.out")" -gt 0 ] || fail "on: no fragment hidden: $(grep fragments "$work/on.out")"
[ "$(hidden "$work/off.out")" = 0 ] || fail "off: fragments hidden: $(grep fragments "$work/off.out")"
[ "$(shaded "$work/on.out")" -lt "$(shaded "$work/off.out")" ] || fail "on does not shade fewer fragments"
# Hidden and shaded together are the fragments shaded with it off.
total=$(( $(shaded "$work/on.out") + $(hidden "$work/on.out") ))
[ "$total" = "$(shaded "$work/off.out")" ] || fail "on: shaded + hidden = $total, off shaded $(shaded "$work/off.out")"

"$rasterpipe" bench "$work/scene.json" --frames 1 --hidden-surface-removal off > "$work/bench.out" 2>&1 ||
  fail "bench --hidden-surface-removal off: $(cat "$work/bench.out")"
"$rasterpipe" render "$work/scene.json" --hidden-surface-removal maybe -o "$work/bad.png" > "$work/bad.out" 2>&1
rc=$?
[ $rc -eq 2 ] || fail "a bad value exited $rc, not 2"
grep -q -- "--hidden-surface-removal" "$work/bad.out" || fail "the message does not name the option: $(cat "$work/bad.out")"
[ ! -e "$work/bad.png" ] || fail "a bad value wrote an output"

[ $failures -eq 0 ] && echo "hidden_surface_option: all passed"
exit $failures
