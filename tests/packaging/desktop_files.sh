#!/usr/bin/env bash
# The freedesktop files that `cmake --install` puts in share/: the thumbnailer entry
# (packaging/rasterpipe.thumbnailer) and the MIME types (packaging/rasterpipe-mime.xml).
# desktop-file-validate does not know [Thumbnailer Entry] groups, so the entry is parsed here
# against the keys of the thumbnailer specification: one group, TryExec and Exec present, Exec
# runs `rasterpipe thumbnail` with the input, output and size fields (%i %o %s), MimeType a
# ';'-terminated list naming both glTF types. The MIME XML must be well-formed (xmllint) and
# compile with update-mime-database, the tool that reads it on a user's machine, into a
# database whose globs map *.gltf and *.glb and whose magic has "glTF" for model/gltf-binary.
# usage: desktop_files.sh SOURCE_DIR
set -u
source_dir=$1
thumbnailer=$source_dir/packaging/rasterpipe.thumbnailer
mime_xml=$source_dir/packaging/rasterpipe-mime.xml
source "$(dirname "$0")/check_support.sh"

# ---- The thumbnailer entry -------------------------------------------------------------
groups=$(grep -c '^\[' "$thumbnailer")
check "one group, [Thumbnailer Entry]" test "$groups" = 1 -a "$(head -1 "$thumbnailer")" = "[Thumbnailer Entry]"
# Every other line is KEY=VALUE with a key of the specification, none twice.
bad=$(tail -n +2 "$thumbnailer" | grep -vE '^(TryExec|Exec|MimeType)=.+$' || true)
check "only TryExec, Exec and MimeType lines (got: ${bad:-none other})" test -z "$bad"
keys=$(tail -n +2 "$thumbnailer" | cut -d= -f1 | sort | uniq -d)
check "no key twice (${keys:-none})" test -z "$keys"
value() { sed -n "s/^$1=//p" "$thumbnailer"; }
check "TryExec names the rasterpipe executable" test "$(value TryExec)" = rasterpipe
read -r -a exec_words <<< "$(value Exec)"
check "Exec is 'rasterpipe thumbnail %i %o --size %s'" \
  test "${exec_words[*]}" = "rasterpipe thumbnail %i %o --size %s"
mime_types=$(value MimeType)
check "MimeType ends with ';'" test "${mime_types: -1}" = ";"
IFS=';' read -r -a listed <<< "$mime_types"
check "MimeType lists model/gltf+json and model/gltf-binary" \
  test "$(printf '%s\n' "${listed[@]}" | sort | tr '\n' ' ')" = "model/gltf+json model/gltf-binary "

# ---- The MIME types ----------------------------------------------------------------------
check "xmllint: the MIME XML is well-formed" xmllint --noout "$mime_xml"
# Each type the thumbnailer names is declared.
for type in "${listed[@]}"; do
  check "the MIME XML declares $type" grep -qF "<mime-type type=\"$type\">" "$mime_xml"
done
# update-mime-database on a database holding only this file: it must accept it silently.
mkdir -p "$work/mime/packages"
cp "$mime_xml" "$work/mime/packages/rasterpipe.xml"
if XDG_DATA_HOME="$work" XDG_DATA_DIRS="$work" update-mime-database "$work/mime" > "$work/update.log" 2>&1 && [ ! -s "$work/update.log" ]; then
  echo "ok   update-mime-database compiles it without a message"
else
  fail "update-mime-database: $(cat "$work/update.log")"
fi
check "globs2: *.gltf is model/gltf+json" grep -qE '^[0-9]+:model/gltf\+json:\*\.gltf$' "$work/mime/globs2"
check "globs2: *.glb is model/gltf-binary" grep -qE '^[0-9]+:model/gltf-binary:\*\.glb$' "$work/mime/globs2"
# The compiled magic: a section "[PRIORITY:model/gltf-binary]" whose rule is ">0=" (offset 0),
# a big-endian 16-bit length 4 and the bytes "glTF" (shared-mime-info spec, "The magic files").
python3 - "$work/mime/magic" <<'PY' && echo "ok   magic: \"glTF\" at offset 0 is model/gltf-binary" || fail "magic for model/gltf-binary"
import re, sys
data = open(sys.argv[1], "rb").read()
match = re.search(rb"\[\d+:model/gltf-binary\]\n>0=\x00\x04glTF", data)
sys.exit(0 if match else 1)
PY
check "subclass: model/gltf+json is a kind of application/json" \
  grep -qx "model/gltf+json application/json" "$work/mime/subclasses"

finish desktop_files
