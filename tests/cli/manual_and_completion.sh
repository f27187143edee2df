#!/usr/bin/env bash
# The man page and the bash completion generated at build time (src/cli/manual_generator.cpp):
# the page renders with man(1) without a warning and has a section for every command
# `rasterpipe --help` lists; the completion offers the commands, a command's options and the
# values of a fixed-choice option; `cmake --install` puts both where man and bash-completion
# look.
# usage: manual_and_completion.sh RASTERPIPE MAN_PAGE COMPLETION BUILD_DIR
set -u
rasterpipe=$1 man_page=$2 completion=$3 build_dir=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
cases=0
fail() { failures=$((failures + 1)); echo "FAIL $1"; }
check() { cases=$((cases + 1)); if [ "$2" -eq 0 ]; then echo "ok   $1"; else fail "$1"; fi; }

# The commands, from the binary's own help ("Subcommands:" section), and by hand.
listed=$("$rasterpipe" --help | sed -n '/^Subcommands:/,/^$/p' | sed -n 's/^  \([a-z][a-z-]*\) .*/\1/p')
[ "$(wc -w <<< "$listed")" -ge 8 ]; check "--help lists at least the 8 commands" $?

MANWIDTH=100 man --warnings -l "$man_page" > "$work/man.txt" 2> "$work/man.err"; rc=$?
cases=$((cases + 1))
if [ $rc -eq 0 ] && [ ! -s "$work/man.err" ]; then echo "ok   man renders the page"; else fail "man: rc=$rc $(head -5 "$work/man.err")"; fi
for c in $listed render orient compare trace stages bench animate drift; do
  grep -q "^\.SS $c\$" "$man_page" && grep -q "Usage: rasterpipe $c " "$work/man.txt"; check "the man page has $c" $?
done
grep -q -- "--hidden-surface-removal" "$work/man.txt"; check "the man page shows options as typed" $?

complete_words() {  # complete_words WORD... : what <TAB> offers after them
  bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$(($# - 1)); _rasterpipe; printf "%s\n" "${COMPREPLY[@]}"' \
    _ "$completion" rasterpipe "$@"
}
bash -c "source '$completion'; complete -p rasterpipe" | grep -q -- "-F _rasterpipe rasterpipe"; check "complete -p rasterpipe" $?
[ "$(complete_words re)" = "render" ]; check "rasterpipe re<TAB> offers render" $?
[ "$(complete_words render --backe)" = "--backend" ]; check "rasterpipe render --backe<TAB> offers --backend" $?
[ "$(complete_words render --backend "" | sort | tr '\n' ' ')" = "reference tiled " ]; check "--backend <TAB> offers tiled and reference" $?
complete_words compare --fail | grep -qx -- "--failpercent"; check "compare --fail<TAB> offers --failpercent" $?
! complete_words orient --back | grep -q .; check "orient offers no --backend" $?

cmake --install "$build_dir" --prefix "$work/prefix" > /dev/null 2>&1; rc=$?
cases=$((cases + 1))
if [ $rc -eq 0 ] && cmp -s "$work/prefix/share/man/man1/rasterpipe.1" "$man_page" &&
   cmp -s "$work/prefix/share/bash-completion/completions/rasterpipe" "$completion"; then
  echo "ok   cmake --install puts the man page and the completion in place"
else
  fail "cmake --install (rc=$rc): $(cd "$work/prefix" 2>/dev/null && find . -name 'rasterpipe*' | tr '\n' ' ')"
fi

echo "$cases cases, $failures failed"
[ $failures -eq 0 ]
