#!/usr/bin/env bash
# `cpack -G DEB` (packaging/debian_package.cmake) and what it makes, checked on this machine:
#   - the two package files, rasterpipe_VERSION_amd64.deb and rasterpipe-dev_VERSION_amd64.deb;
#   - their control fields: name, version, architecture, section, a description with a long
#     part; the tool's Depends names the Debian package of every shared library its ELF files
#     need (found here independently of dpkg-shlibdeps: readelf's NEEDED entries, resolved
#     with ldconfig, their owners with dpkg -S); the -dev package's Depends the development
#     packages that its CMake config finds;
#   - their contents: the executable, the OpenImageIO module, the man page, the bash
#     completion, the desktop files; the headers, static libraries and package config;
#   - the tool's package, unpacked (dpkg-deb -x) into an empty folder, runs from there: render
#     and compare (which loads the module from the unpacked lib/rasterpipe);
#   - apt-get install --simulate ./rasterpipe_VERSION_amd64.deb resolves its Depends against
#     this machine's package lists and would install it.
# What this does not prove: that the Depends are complete on a machine without the build's
# packages (here they are all installed). tests/packaging/deb_clean_install.sh does that, in
# a fresh Debian 12 root.
# usage: deb_package.sh BUILD_DIR SOURCE_DIR VERSION
set -u
build_dir=$1
source_dir=$2
version=$3
source "$(dirname "$0")/check_support.sh"

make_debs "$build_dir"
tool=$work/out/rasterpipe_${version}_amd64.deb
dev=$work/out/rasterpipe-dev_${version}_amd64.deb
check "cpack made $(basename "$tool")" test -f "$tool"
check "cpack made $(basename "$dev")" test -f "$dev"
[ -f "$tool" ] && [ -f "$dev" ] || exit 1

field() { dpkg-deb --field "$1" "$2"; }
for deb in "$tool" "$dev"; do
  name=$(basename "$deb" | cut -d_ -f1)
  check "$name: Package $name" test "$(field "$deb" Package)" = "$name"
  check "$name: Version $version" test "$(field "$deb" Version)" = "$version"
  check "$name: Architecture amd64" test "$(field "$deb" Architecture)" = amd64
  description=$(field "$deb" Description)
  check "$name: a description, a summary line and a long part" test "$(wc -l <<< "$description")" -ge 3
  check "$name: a maintainer" test -n "$(field "$deb" Maintainer)"
done
check "rasterpipe: Section graphics" test "$(field "$tool" Section)" = graphics
check "rasterpipe-dev: Section libdevel" test "$(field "$dev" Section)" = libdevel

# The tool's Depends against its ELF files' needs.
depends=$(field "$tool" Depends)
echo "     rasterpipe Depends: $depends"
dpkg-deb -x "$tool" "$work/root"
depends_names=$(tr ',' '\n' <<< "$depends" | sed 's/[[:space:]]*(.*//; s/^[[:space:]]*//' | sed 's/ *|.*//' | sort -u)
for elf in "$work/root/usr/bin/rasterpipe" "$work/root/usr/lib/rasterpipe/librasterpipe_oiio.so"; do
  for soname in $(readelf -d "$elf" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'); do
    path=$(ldconfig -p | awk -v s="$soname" '$1 == s && /x86-64/ {print $NF; exit}')
    if [ -z "$path" ]; then
      fail "$(basename "$elf") needs $soname, which ldconfig does not know"
      continue
    fi
    owner=$(dpkg -S "$(readlink -f "$path")" 2>/dev/null | head -1 | cut -d: -f1)
    [ -n "$owner" ] || owner=$(dpkg -S "$path" 2>/dev/null | head -1 | cut -d: -f1)
    if grep -qx "$owner" <<< "$depends_names"; then
      ok "$(basename "$elf") needs $soname: $owner is in Depends"
    else
      fail "$(basename "$elf") needs $soname (package ${owner:-unknown}), not in Depends"
    fi
  done
done
check "rasterpipe-dev: Depends on the development packages its CMake config finds" \
  test "$(field "$dev" Depends)" = "libtbb-dev, libpng-dev, libtinygltf-dev, nlohmann-json3-dev (>= 3.10), libhwy-dev"

# Contents.
dpkg-deb --contents "$tool" | awk '{print $NF}' > "$work/tool.contents"
dpkg-deb --contents "$dev" | awk '{print $NF}' > "$work/dev.contents"
for f in ./usr/bin/rasterpipe ./usr/lib/rasterpipe/librasterpipe_oiio.so \
  ./usr/share/man/man1/rasterpipe.1 ./usr/share/bash-completion/completions/rasterpipe \
  ./usr/share/thumbnailers/rasterpipe.thumbnailer ./usr/share/mime/packages/rasterpipe.xml; do
  check "rasterpipe contains $f" grep -qx -- "$f" "$work/tool.contents"
done
check "rasterpipe contains no header or static library" \
  test -z "$(grep -E '\.(hpp|a)$|/cmake/' "$work/tool.contents")"
for f in ./usr/include/rasterpipe/scene/scene.hpp ./usr/lib/librasterpipe_pipeline.a \
  ./usr/lib/cmake/rasterpipe/rasterpipeConfig.cmake ./usr/lib/cmake/rasterpipe/rasterpipeTargets.cmake; do
  check "rasterpipe-dev contains $f" grep -qx -- "$f" "$work/dev.contents"
done
check "rasterpipe-dev contains all $(find "$source_dir/include/rasterpipe" -type f | wc -l) public headers" \
  test "$(grep -c '^\./usr/include/rasterpipe/.*\.hpp$' "$work/dev.contents")" = "$(find "$source_dir/include/rasterpipe" -type f -name '*.hpp' | wc -l)"
check "rasterpipe-dev contains no executable" test -z "$(grep -E '^\./usr/bin/' "$work/dev.contents")"

# The unpacked tool runs: a PNG render, and compare through the module in its lib/rasterpipe.
unpacked=$work/root/usr/bin/rasterpipe
check "unpacked: rasterpipe --version" "$unpacked" --version
check "unpacked: render" "$unpacked" render "$source_dir/scenes/startup/cube.json" -o "$work/cube.png" -q
check "unpacked: compare loads its OpenImageIO module" "$unpacked" compare "$work/cube.png" "$work/cube.png"

# apt resolves the Depends (every name exists in Debian 12, every version is satisfiable).
if apt-get install --simulate "$tool" > "$work/apt.log" 2>&1 && grep -q "^Inst rasterpipe " "$work/apt.log"; then
  ok "apt-get install --simulate ./$(basename "$tool")"
else
  cat "$work/apt.log"
  fail "apt-get install --simulate ./$(basename "$tool")"
fi

finish deb_package
