#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Checks the Debian packages of one build and runs them in a clean root.
#
#   bash tests/install/check_deb.sh DIR ARCH      (ARCH: amd64 or arm64)
#
# DIR holds glidetrack_<v>_<arch>.deb and glidetrack-dev_<v>_<arch>.deb, or is a build
# folder (with CPackConfig.cmake), whose packages are then made first with cpack.
#  1. Control fields and contents: the runtime package has the CLI, the configs, the
#     scripts and the docs and no headers; the -dev package the library, headers, CMake
#     package and pkg-config file, and depends on the runtime package of its version; the
#     python3-glidetrack package (required with GLIDETRACK_EXPECT_PYTHON_DEB=1) the module,
#     which imports from the unpacked packages and runs the paper study (amd64).
#  2. Dependencies: every shared library the executable needs (readelf NEEDED) is found in
#     the root built from the packages the runtime package depends on (and their own
#     dependencies, as installed on this machine) - and nowhere else. For amd64 the declared
#     versions are also checked against what dpkg-shlibdeps computes.
#  3. The clean root: the package unpacked (dpkg -x) into a folder that holds nothing but
#     those dependencies' files. amd64: `chroot ROOT glidetrack study paper_simulation`
#     (the paper study, by its shipped name, with no /proc, no Python: --no-plots).
#     arm64: the executable under qemu-user with ROOT as its only library root
#     (qemu-aarch64 -L ROOT): --version, simulate and feasibility.
set -euo pipefail
dir="$(cd "$1" && pwd)"
arch="$2"
work="$(mktemp -d "${TMPDIR:-/tmp}/glidetrack_deb.XXXXXX")"
trap 'rm -rf "$work"' EXIT
case "$arch" in
  amd64) triplet=x86_64-linux-gnu ;;
  arm64) triplet=aarch64-linux-gnu ;;
  *) echo "check_deb: unknown architecture $arch" >&2; exit 2 ;;
esac
fail() { echo "FAIL: $*" >&2; exit 1; }
if [ -f "$dir/CPackConfig.cmake" ]; then
  cpack --config "$dir/CPackConfig.cmake" -B "$work/packages" >"$work/cpack.log" 2>&1 \
    || { cat "$work/cpack.log" >&2; fail "cpack failed"; }
  dir="$work/packages"
fi
shopt -s nullglob
debs=("$dir"/glidetrack_*_"$arch".deb)
devs=("$dir"/glidetrack-dev_*_"$arch".deb)
[ ${#debs[@]} = 1 ] || fail "expected one glidetrack_*_$arch.deb in $dir, found ${#debs[@]}"
[ ${#devs[@]} = 1 ] || fail "expected one glidetrack-dev_*_$arch.deb in $dir, found ${#devs[@]}"
deb="${debs[0]}"
dev="${devs[0]}"

# 1. Control fields and contents.
version="$(dpkg-deb -f "$deb" Version)"
[ "$(dpkg-deb -f "$deb" Package)" = glidetrack ] || fail "$deb: Package is not glidetrack"
[ "$(dpkg-deb -f "$deb" Architecture)" = "$arch" ] || fail "$deb: Architecture is not $arch"
[ "$(dpkg-deb -f "$dev" Architecture)" = "$arch" ] || fail "$dev: Architecture is not $arch"
depends="$(dpkg-deb -f "$deb" Depends)"
dpkg-deb -f "$dev" Depends | grep -qF "glidetrack (= $version)" || fail "$dev does not depend on glidetrack (= $version)"
dpkg-deb -c "$deb" | awk '{print $NF}' >"$work/runtime.list"
dpkg-deb -c "$dev" | awk '{print $NF}' >"$work/dev.list"
for f in ./usr/bin/glidetrack ./usr/share/glidetrack/config/studies/paper_simulation.yaml \
         ./usr/share/glidetrack/config/robot/run_eq21.yaml ./usr/share/glidetrack/scripts/plot_study.py ./usr/share/glidetrack/scripts/plot.py \
         ./usr/share/doc/glidetrack/LICENSE ./usr/share/doc/glidetrack/docs/robot.md; do
  grep -qxF "$f" "$work/runtime.list" || fail "$deb has no $f"
done
# The library in Debian's multiarch folder, /usr/lib/<triplet>.
for f in ./usr/include/glidetrack/version.h ./usr/include/glidetrack/io/json.h ./usr/lib/$triplet/libglidetrack.a \
         ./usr/lib/$triplet/cmake/glidetrack/glidetrackConfig.cmake ./usr/lib/$triplet/pkgconfig/glidetrack.pc; do
  grep -qxF "$f" "$work/dev.list" || fail "$dev has no $f"
done
if grep -q "^./usr/include/" "$work/runtime.list"; then fail "$deb holds headers"; fi
echo "ok: glidetrack $version ($arch): $(grep -c . "$work/runtime.list") runtime and $(grep -c . "$work/dev.list") development entries; Depends: $depends"
pys=("$dir"/python3-glidetrack_*_"$arch".deb)
if [ ${#pys[@]} = 1 ]; then
  # The Python module: its files, its dependency on the runtime package, and its import from
  # the unpacked package (with this machine's python3 and numpy, the data of the runtime package).
  py="${pys[0]}"
  dpkg-deb -f "$py" Depends | grep -qF "glidetrack (= $version)" || fail "$py does not depend on glidetrack (= $version)"
  dpkg-deb -c "$py" | awk '{print $NF}' >"$work/python.list"
  pydir="$(grep -o '^./usr/lib/python3[.0-9]*/dist-packages/glidetrack/$' "$work/python.list" || true)"
  [ -n "$pydir" ] || fail "$py has no usr/lib/python3.X/dist-packages/glidetrack/"
  grep -q "^${pydir}_glidetrack\..*\.so$" "$work/python.list" || fail "$py has no extension module"
  grep -qxF "${pydir}__init__.py" "$work/python.list" || fail "$py has no __init__.py"
  if [ "$arch" = amd64 ]; then
    mkdir -p "$work/pyroot"
    dpkg-deb -x "$deb" "$work/pyroot"
    dpkg-deb -x "$py" "$work/pyroot"
    PYTHONPATH="$work/pyroot/${pydir#./}.." /usr/bin/python3 -c "
import glidetrack as gt
assert gt.data_dir() == '$work/pyroot/usr/share/glidetrack', gt.data_dir()
r = gt.study('paper_simulation', threads=2)
assert r['linear']['proposed']['completed']
" || fail "the module of $py does not import and run the paper study from the unpacked packages"
    echo "ok: $(basename "$py"): the module imports from the unpacked packages and runs the paper study"
  fi
elif [ "${GLIDETRACK_EXPECT_PYTHON_DEB:-0}" = 1 ]; then
  fail "expected one python3-glidetrack_*_$arch.deb in $dir, found ${#pys[@]}"
fi

# 2. The root: the declared dependencies, and what they depend on, as installed here.
root="$work/root"
mkdir -p "$root/usr/bin" "$root/usr/lib" "$root/usr/lib64" "$root/usr/sbin" "$root/study"
for d in bin lib lib64 sbin; do ln -s "usr/$d" "$root/$d"; done
names() { tr ',|' '\n\n' | sed 's/(.*)//; s/:any//; s/[[:space:]]//g' | grep -v '^$' || true; }
queue="$(echo "$depends" | names)"
seen=" "
while [ -n "$queue" ]; do
  next=""
  for p in $queue; do
    case "$seen" in *" $p "*) continue ;; esac
    seen="$seen$p "
    q="$p:$arch"
    dpkg-query -W -f='${Status}' "$q" 2>/dev/null | grep -q "install ok installed" || q="$p"
    dpkg-query -W -f='${Status}' "$q" 2>/dev/null | grep -q "install ok installed" \
      || fail "the dependency $p ($arch) is not installed on this machine"
    next="$next $(dpkg-query -W -f='${Pre-Depends},${Depends}' "$q" | names)"
    while IFS= read -r f; do
      [ -f "$f" ] || [ -L "$f" ] || continue
      [ -d "$f" ] && [ ! -L "$f" ] && continue
      dest="$root$(readlink -f "$(dirname "$f")")"
      mkdir -p "$dest"
      cp -a "$f" "$dest/"
    done < <(dpkg -L "$q")
  done
  queue="$next"
done
echo "ok: root of the dependencies:$seen($(du -sh "$root" | cut -f1))"
dpkg-deb -x "$deb" "$root"
exe="$root/usr/bin/glidetrack"
readelf=readelf
[ "$arch" = arm64 ] && readelf=aarch64-linux-gnu-readelf
needed="$("$readelf" -d "$exe" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p')"
for lib in $needed; do
  found=""
  for d in "$root/usr/lib/$triplet" "$root/usr/lib"; do
    if [ -e "$d/$lib" ]; then found="$d/$lib"; fi
  done
  [ -n "$found" ] || fail "$lib, needed by glidetrack, comes from no package in Depends: $depends"
done
echo "ok: every library glidetrack needs is in the declared dependencies: $(echo $needed)"

if [ "$arch" = amd64 ] && command -v dpkg-shlibdeps >/dev/null; then
  mkdir -p "$work/shlibs/debian"
  printf 'Source: glidetrack\n\nPackage: glidetrack\nArchitecture: any\n' >"$work/shlibs/debian/control"
  computed="$(cd "$work/shlibs" && dpkg-shlibdeps -O "$exe" 2>/dev/null | sed -n 's/^shlibs:Depends=//p')"
  IFS=',' read -r -a wants <<<"$computed"
  for w in "${wants[@]}"; do
    pkg="$(echo "$w" | sed 's/(.*//; s/[[:space:]]//g')"
    min="$(echo "$w" | sed -n 's/.*(>= *\([^)]*\)).*/\1/p')"
    have="$(echo "$depends" | tr ',' '\n' | awk -v p="$pkg" '{ n = $1; if (n == p) print }')"
    [ -n "$have" ] || fail "dpkg-shlibdeps asks for $pkg, which Depends lacks"
    if [ -n "$min" ]; then
      declared="$(echo "$have" | sed -n 's/.*(>= *\([^)]*\)).*/\1/p')"
      [ -n "$declared" ] && dpkg --compare-versions "$declared" ge "$min" \
        || fail "Depends has '$have', dpkg-shlibdeps asks for $pkg (>= $min)"
    fi
  done
  echo "ok: Depends covers what dpkg-shlibdeps computes: $computed"
fi

# 3. Run it from the clean root.
if [ "$arch" = amd64 ]; then
  if chroot "$root" /usr/bin/glidetrack --version >"$work/version.txt" 2>&1; then
    run() { chroot "$root" /usr/bin/glidetrack "$@"; }
    out=/study
    how="chroot $root"
  else
    # No privilege to chroot: the root's own loader and libraries, and its data folder.
    cat "$work/version.txt" >&2
    echo "note: chroot is not permitted here; using the root's loader and libraries instead"
    run() { GLIDETRACK_DATA_DIR="$root/usr/share/glidetrack" "$root/lib64/ld-linux-x86-64.so.2" \
              --library-path "$root/usr/lib/$triplet" "$root/usr/bin/glidetrack" "$@"; }
    out="$root/study"
    how="$root/lib64/ld-linux-x86-64.so.2 --library-path $root/usr/lib/$triplet"
  fi
  run --version | grep -q "glidetrack $version" || fail "--version in the clean root"
  run study paper_simulation --out "$out" --no-plots --threads 2 >"$work/study.txt" 2>&1 \
    || { cat "$work/study.txt" >&2; fail "the paper study in the clean root"; }
  [ -s "$root/study/table.md" ] && [ -s "$root/study/rms.json" ] || fail "the study in the clean root wrote no table"
  grep -q "^## linear" "$root/study/table.md" || fail "the study table has no linear glide"
  echo "ok: the paper study ran in the clean root ($how): $(grep -c 'log.csv' <(find "$root/study" -name log.csv)) logs"
else
  qemu="$(command -v qemu-aarch64 || command -v qemu-aarch64-static || true)"
  [ -n "$qemu" ] || fail "no qemu-aarch64 to run the arm64 package"
  run() { "$qemu" -L "$root" "$exe" "$@"; }
  run --version | grep -q "glidetrack $version" || fail "--version of the arm64 package under qemu"
  (cd "$work" && run simulate straight_glide --out "$work/sim" >"$work/sim.txt" 2>&1) \
    || { cat "$work/sim.txt" >&2; fail "simulate of the arm64 package under qemu"; }
  [ "$(wc -l <"$work/sim/log.csv")" = 6002 ] || fail "the arm64 simulate log has $(wc -l <"$work/sim/log.csv") lines, not 6002"
  run feasibility --reference linear_glide --duration 60 >"$work/feas.txt" || { cat "$work/feas.txt" >&2; fail "feasibility under qemu"; }
  echo "ok: the arm64 package runs under $qemu -L ROOT: --version, simulate straight_glide (6001 rows), feasibility"
fi
