#!/usr/bin/env bash
# The issue's acceptance test for the package: on a clean Debian 12, `apt-get install
# ./rasterpipe_VERSION_amd64.deb` pulls every dependency, and the installed tool works.
# "Clean" is a minimal Debian 12 root made by debootstrap (variant minbase: dpkg, apt and the
# packages of priority required, nothing of this project's build) in which apt-get installs the
# package from the Debian archive this machine's apt uses; then, inside it: rasterpipe
# --version, a render (libpng, oneTBB, tinygltf, Highway from the Depends) and a compare (the
# OpenImageIO module, so libopenimageio2.4 and its ~250 libraries), the desktop files in place.
# No container is needed: chroot in a private mount namespace (unshare) with its own /proc,
# which the module loader reads (/proc/self/exe).
#
# Runs one at a time per machine (flock on the cache's lock file).
# Cost: the minimal root is about 200 MB and took 179 s to make on the development machine
# (2 cores, loaded); installing the package into it downloads ~250 packages (139 s). Both are
# cached under RASTERPIPE_PACKAGING_CACHE (default /var/cache/rasterpipe-packaging): the root as
# a tarball, re-made after 7 days, and apt's downloaded archives; a repeated run takes ~1 min.
# What it does not prove: anything about other releases or architectures, or the -dev
# package in a clean root (tests/packaging/install_consumer.sh builds a consumer against a
# staging prefix on this machine instead). Needs root, debootstrap and the network to Debian.
# usage: deb_clean_install.sh BUILD_DIR SOURCE_DIR VERSION
set -u
build_dir=$1
source_dir=$2
version=$3
cache=${RASTERPIPE_PACKAGING_CACHE:-/var/cache/rasterpipe-packaging}
source "$(dirname "$0")/check_support.sh"
seconds() { echo $(( $(date +%s) - $1 )); }

# Skipped (ctest's SKIP_RETURN_CODE 77), saying why, where it cannot run: as a user, or
# without debootstrap (tools/bootstrap test installs it, and CI runs as root).
[ "$(id -u)" -eq 0 ] || { echo "SKIP needs root (chroot, debootstrap)"; exit 77; }
command -v debootstrap > /dev/null || { echo "SKIP debootstrap is not installed (tools/bootstrap test installs it)"; exit 77; }

# The package.
start=$(date +%s)
make_debs "$build_dir"
deb=$work/out/rasterpipe_${version}_amd64.deb
[ -f "$deb" ] || { echo "FAIL cpack made no $(basename "$deb")"; exit 1; }
ok "cpack made $(basename "$deb") ($(seconds "$start") s)"

# The Debian archive this machine's apt uses (deb822 sources or sources.list).
mirror=$(awk '/^URIs:/ {print $2; exit}' /etc/apt/sources.list.d/*.sources 2>/dev/null)
[ -n "$mirror" ] || mirror=$(awk '$1 == "deb" {print $2; exit}' /etc/apt/sources.list 2>/dev/null)
[ -n "$mirror" ] || { echo "FAIL no Debian archive in /etc/apt/sources.list{,.d}"; exit 1; }

# One run at a time on a machine (several checkouts may run their suites at once): the cache,
# and apt's lock in its archive folder, are shared. A second run waits here.
mkdir -p "$cache/archives/partial"
exec 9> "$cache/lock"
start=$(date +%s)
flock 9
[ "$(seconds "$start")" -lt 2 ] || ok "waited $(seconds "$start") s for another run to finish with the cache"

# The clean root, from the cache when it is younger than a week.
tarball=$cache/bookworm-minbase.tar
root=$work/root
start=$(date +%s)
if [ -f "$tarball" ] && [ -n "$(find "$tarball" -mtime -7)" ]; then
  mkdir "$root" && tar -xf "$tarball" -C "$root"
  ok "clean Debian 12 root from the cache ($(seconds "$start") s)"
else
  if ! debootstrap --variant=minbase bookworm "$root" "$mirror" > "$work/debootstrap.log" 2>&1; then
    tail -20 "$work/debootstrap.log"
    echo "FAIL debootstrap --variant=minbase bookworm"
    exit 1
  fi
  tar -cf "$tarball.new" -C "$root" . && mv "$tarball.new" "$tarball"
  ok "clean Debian 12 root made by debootstrap ($(seconds "$start") s)"
fi
# Nothing of the project's dependencies is in it.
for p in libopenimageio2.4 libtbb12 libtinygltf2d libpng16-16 libhwy1; do
  if chroot "$root" dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    fail "the clean root already has $p"
  fi
done

cp "$deb" "$root/tmp/"
cp "$source_dir/scenes/startup/cube.json" "$root/tmp/"
cp /etc/resolv.conf "$root/etc/resolv.conf" 2>/dev/null
cat > "$root/tmp/inside.sh" <<INSIDE
set -u
export DEBIAN_FRONTEND=noninteractive PATH=/usr/sbin:/usr/bin:/sbin:/bin
apt-get update -qq || exit 10
apt-get install -y -qq --no-install-recommends ./$(basename "$deb") > /tmp/apt.log 2>&1 || { tail -30 /tmp/apt.log; exit 11; }
echo "installed packages: \$(grep -c '^Setting up' /tmp/apt.log)"
dpkg-query -W -f='\${Status}\n' rasterpipe | grep -q "install ok installed" || exit 12
rasterpipe --version || exit 13
rasterpipe render /tmp/cube.json -o /tmp/cube.png || exit 14
rasterpipe compare /tmp/cube.png /tmp/cube.png || exit 15
test -f /usr/share/thumbnailers/rasterpipe.thumbnailer || exit 16
test -f /usr/share/mime/packages/rasterpipe.xml || exit 17
INSIDE
start=$(date +%s)
# A private mount namespace: /proc and apt's archive cache are mounted for this run only.
unshare --mount --fork sh -c "
  mount -t proc proc '$root/proc' &&
  mount --bind '$cache/archives' '$root/var/cache/apt/archives' &&
  chroot '$root' /bin/sh -c 'cd /tmp && sh /tmp/inside.sh'" > "$work/inside.log" 2>&1
rc=$?
sed 's/^/     /' "$work/inside.log"
case $rc in
  0) ok "apt-get install ./$(basename "$deb") in the clean root pulled its dependencies; --version, render and compare ran ($(seconds "$start") s)" ;;
  10) fail "apt-get update in the clean root" ;;
  11) fail "apt-get install ./$(basename "$deb") in the clean root" ;;
  12) fail "rasterpipe is not installed after apt-get install" ;;
  13 | 14 | 15) fail "the installed rasterpipe failed (step $rc: 13 --version, 14 render, 15 compare)" ;;
  16 | 17) fail "the installed package lacks its desktop files" ;;
  *) fail "the clean-root run failed (exit $rc)" ;;
esac

finish deb_clean_install
