#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Checks the Debian packages of one build and runs them in a clean root.
#
#   bash tests/install/check_deb.sh DIR ARCH      (ARCH: amd64 or arm64)
#
# DIR holds glidetrack_<v>_<arch>.deb and glidetrack-dev_<v>_<arch>.deb, or is a build
# folder (with CPackConfig.cmake), whose packages are then made first with cpack.
#  1. Control fields and contents: the runtime package has the CLI, the configs, the
#     scripts, the docs, the bash completion and (required with GLIDETRACK_EXPECT_MAN_PAGES=1)
#     a manual page for the command and each of its commands, and no headers; the -dev
#     package the library, headers, CMake package and pkg-config file, and depends on the
#     runtime package of its version; the python3-glidetrack package (required with
#     GLIDETRACK_EXPECT_PYTHON_DEB=1) the module in /usr/lib/python3/dist-packages, which
#     imports from the unpacked packages and runs the paper study (amd64). Each package has
#     its maintainer's address, a DEP-5 copyright file (with uPlot's licence where the
#     library embeds it) and a changelog.gz, and no file of the tests.
#     lintian (where installed) reports no error and no warning on any of them.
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
pys=("$dir"/python3-glidetrack_*_"$arch".deb)
all_debs=("$deb" "$dev" "${pys[@]}")
for d in "${all_debs[@]}"; do
  p="$(dpkg-deb -f "$d" Package)"
  dpkg-deb -f "$d" Maintainer | grep -q '<[^ @]*@[^ @]*>$' || fail "$d: the Maintainer has no e-mail address"
  [ "$(dpkg-deb -f "$d" Description | sed -n '2,$p' | wc -l)" -ge 5 ] || fail "$d: the long Description is too short"
  dpkg-deb -c "$d" | awk '{print $NF}' >"$work/$p.list"
  for f in "./usr/share/doc/$p/copyright" "./usr/share/doc/$p/changelog.gz"; do
    grep -qxF "$f" "$work/$p.list" || fail "$d has no $f"
  done
  if grep -E '(^|/)tests?/|nagle_robot_server' "$work/$p.list"; then fail "$d holds files of the tests (above)"; fi
  mkdir -p "$work/unpacked/$p"
  dpkg-deb -x "$d" "$work/unpacked/$p"
  copyright="$work/unpacked/$p/usr/share/doc/$p/copyright"
  head -1 "$copyright" | grep -qxF "Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/" \
    || fail "$d: the copyright file is not in the DEP-5 format"
  grep -qx "License: BSD-3-Clause" "$copyright" || fail "$d: the copyright file has no BSD-3-Clause licence"
  gzip -dc "$work/unpacked/$p/usr/share/doc/$p/changelog.gz" | head -1 | grep -q "^$p ($(dpkg-deb -f "$d" Version))" \
    || fail "$d: changelog.gz does not start with $p ($(dpkg-deb -f "$d" Version))"
done
# uPlot, in a package whose binary embeds it (the live page, when the npm packages were
# installed), is named with its licence, and only there.
for d in "${all_debs[@]}"; do
  p="$(dpkg-deb -f "$d" Package)"
  if grep -rlq "leeoniya/uPlot" "$work/unpacked/$p/usr/bin" "$work/unpacked/$p/usr/lib" 2>/dev/null; then
    grep -qx "License: Expat" "$work/unpacked/$p/usr/share/doc/$p/copyright" || fail "$d embeds uPlot; its copyright file lacks uPlot's licence"
    echo "ok: $p embeds uPlot, and its copyright file has uPlot's licence"
  elif grep -q "uplot" "$work/unpacked/$p/usr/share/doc/$p/copyright"; then
    fail "$d does not embed uPlot, yet its copyright file names it"
  fi
done
echo "ok: ${#all_debs[@]} packages with a maintainer's address, a DEP-5 copyright file and a changelog, and no file of the tests"
if command -v lintian >/dev/null; then
  # Errors and warnings fail; the info and pedantic tags are shown, with the overrides the
  # packages ship (usr/share/lintian/overrides) and their reasons.
  rc=0
  lintian --display-info --pedantic --show-overrides --tag-display-limit 0 "${all_debs[@]}" >"$work/lintian.txt" 2>&1 || rc=$?
  grep -v '^running with root privileges' "$work/lintian.txt" || true
  [ "$rc" -le 1 ] || fail "lintian did not run (exit $rc)"
  if grep -q '^[EW]: ' "$work/lintian.txt"; then fail "lintian reports errors or warnings (above)"; fi
  echo "ok: lintian $(lintian --version | awk '{print $2}'): no errors and no warnings on ${#all_debs[@]} packages"
else
  echo "note: lintian is not installed, the packages are not checked with it (scripts/setup.sh installs it)"
fi
[ "$(dpkg-deb -f "$deb" Architecture)" = "$arch" ] || fail "$deb: Architecture is not $arch"
[ "$(dpkg-deb -f "$dev" Architecture)" = "$arch" ] || fail "$dev: Architecture is not $arch"
depends="$(dpkg-deb -f "$deb" Depends)"
dpkg-deb -f "$dev" Depends | grep -qF "glidetrack (= $version)" || fail "$dev does not depend on glidetrack (= $version)"
cp "$work/glidetrack.list" "$work/runtime.list"
cp "$work/glidetrack-dev.list" "$work/dev.list"
for f in ./usr/bin/glidetrack ./usr/share/glidetrack/config/studies/paper_simulation.yaml \
         ./usr/share/glidetrack/config/robot/run_eq21.yaml ./usr/share/glidetrack/scripts/plot_study.py ./usr/share/glidetrack/scripts/plot.py \
         ./usr/share/doc/glidetrack/docs/robot.md ./usr/share/bash-completion/completions/glidetrack; do
  grep -qxF "$f" "$work/runtime.list" || fail "$deb has no $f"
done
# A manual page for the command and one for each of its commands (the packaged executable's
# --help, on this machine or under qemu).
if grep -q '^./usr/share/man/man1/' "$work/runtime.list" || [ "${GLIDETRACK_EXPECT_MAN_PAGES:-0}" = 1 ]; then
  if [ "$arch" = amd64 ]; then help_of() { "$work/unpacked/glidetrack/usr/bin/glidetrack" --help; }
  else help_of() { "$(command -v qemu-aarch64 || command -v qemu-aarch64-static)" -L / "$work/unpacked/glidetrack/usr/bin/glidetrack" --help; }; fi
  pages=(glidetrack $(help_of | awk 'done { next } $0 == "Subcommands:" { on = 1; next } on && $0 == "" { done = 1; next } on && /^  [a-z]/ { print "glidetrack-" $1 }'))
  [ ${#pages[@]} -gt 10 ] || fail "the packaged glidetrack --help lists no commands"
  for page in "${pages[@]}"; do
    grep -qxF "./usr/share/man/man1/$page.1.gz" "$work/runtime.list" || fail "$deb has no manual page $page.1.gz"
  done
  echo "ok: $deb has the manual pages ${pages[*]}"
fi
# The library in Debian's multiarch folder, /usr/lib/<triplet>.
for f in ./usr/include/glidetrack/version.h ./usr/include/glidetrack/io/json.h ./usr/lib/$triplet/libglidetrack.a \
         ./usr/lib/$triplet/cmake/glidetrack/glidetrackConfig.cmake ./usr/lib/$triplet/pkgconfig/glidetrack.pc; do
  grep -qxF "$f" "$work/dev.list" || fail "$dev has no $f"
done
if grep -q "^./usr/include/" "$work/runtime.list"; then fail "$deb holds headers"; fi
echo "ok: glidetrack $version ($arch): $(grep -c . "$work/runtime.list") runtime and $(grep -c . "$work/dev.list") development entries; Depends: $depends"
if [ ${#pys[@]} = 1 ]; then
  # The Python module: its files, its dependency on the runtime package, and its import from
  # the unpacked package (with this machine's python3 and numpy, the data of the runtime package).
  py="${pys[0]}"
  dpkg-deb -f "$py" Depends | grep -qF "glidetrack (= $version)" || fail "$py does not depend on glidetrack (= $version)"
  dpkg-deb -c "$py" | awk '{print $NF}' >"$work/python.list"
  pydir=./usr/lib/python3/dist-packages/glidetrack/
  grep -qxF "$pydir" "$work/python.list" || fail "$py has no $pydir"
  if grep '^./usr/lib/python3\.' "$work/python.list"; then fail "$py has files in a versioned lib/python3.X (above)"; fi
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
