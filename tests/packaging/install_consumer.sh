#!/usr/bin/env bash
# `cmake --install` into a staging prefix, then a downstream project (consumer/) that knows
# rasterpipe only through find_package(rasterpipe CONFIG REQUIRED): it must configure, build
# and print the numbers its main.cpp computes through the public API (a quarter turn's matrix,
# the colour of an unlit triangle), here checked against values known by hand. Also: every
# public header is installed, the desktop files are, `COMPONENTS compare` works and an unknown
# component is refused, and the consumer's build names no path of the source tree.
# usage: install_consumer.sh BUILD_DIR SOURCE_DIR
set -u
build_dir=$1
source_dir=$2
source "$(dirname "$0")/check_support.sh"

prefix=$work/prefix
if ! cmake --install "$build_dir" --prefix "$prefix" > "$work/install.log" 2>&1; then
  cat "$work/install.log"
  echo "FAIL cmake --install"
  exit 1
fi

for f in bin/rasterpipe lib/rasterpipe/librasterpipe_oiio.so lib/cmake/rasterpipe/rasterpipeConfig.cmake \
  lib/cmake/rasterpipe/rasterpipeConfigVersion.cmake lib/cmake/rasterpipe/rasterpipeTargets.cmake \
  lib/librasterpipe_scene.a lib/librasterpipe_pipeline.a \
  share/man/man1/rasterpipe.1 share/bash-completion/completions/rasterpipe \
  share/thumbnailers/rasterpipe.thumbnailer share/mime/packages/rasterpipe.xml; do
  [ -e "$prefix/$f" ] && ok "installed $f" || fail "not installed: $f"
done
# Every header of include/rasterpipe, and nothing else there.
(cd "$source_dir/include" && find rasterpipe -type f | sort) > "$work/headers.source"
(cd "$prefix/include" && find rasterpipe -type f | sort) > "$work/headers.installed"
if cmp -s "$work/headers.source" "$work/headers.installed"; then
  ok "all $(wc -l < "$work/headers.source") public headers installed"
else
  fail "installed headers differ from include/rasterpipe: $(diff "$work/headers.source" "$work/headers.installed" | head -5)"
fi

configure() {  # configure BUILD_DIR EXTRA_ARGS...
  local dir=$1
  shift
  cmake -S "$source_dir/tests/packaging/consumer" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$prefix" "$@" > "$dir.log" 2>&1
}

consumer=$work/consumer
if configure "$consumer" && cmake --build "$consumer" >> "$consumer.log" 2>&1; then
  ok "consumer configured and built against $prefix"
  # Its compile and link lines name the prefix, not the source tree or the build tree.
  if grep -qF -e "$source_dir/include" -e "$build_dir/" "$consumer/build.ninja"; then
    fail "the consumer's build names the source or build tree: $(grep -oF -e "$source_dir/include" -e "$build_dir/" "$consumer/build.ninja" | head -2)"
  else
    ok "the consumer's build names only the install prefix"
  fi
  output=$("$consumer/consumer")
  echo "     consumer printed: $output"
  # axis-angle 90° about z: m[0][1] = −sin 90° = −1, m[1][0] = sin 90° = 1.
  grep -qx "m01 -1.000000 m10 1.000000" <<< "$output" && ok "quarter turn's matrix" || fail "quarter turn's matrix"
  # Unlit: the base colour factor exactly, opaque.
  grep -qx "pixel 0.2500 0.5000 0.7500 1.0000" <<< "$output" && ok "unlit triangle's colour" || fail "unlit triangle's colour"
else
  cat "$consumer.log"
  fail "consumer did not configure or build"
fi

if configure "$work/with-compare" -DCONSUMER_COMPONENTS=compare; then
  ok "find_package(rasterpipe COMPONENTS compare)"
else
  tail -20 "$work/with-compare.log"
  fail "find_package(rasterpipe COMPONENTS compare)"
fi
if configure "$work/bogus" -DCONSUMER_COMPONENTS=bogus; then
  fail "find_package(rasterpipe COMPONENTS bogus) succeeded"
elif grep -q "unknown component 'bogus'" "$work/bogus.log"; then
  ok "an unknown component is refused, by name"
else
  tail -20 "$work/bogus.log"
  fail "COMPONENTS bogus failed without saying why"
fi

finish install_consumer
