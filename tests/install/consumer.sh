#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Another project uses the installed library. Installs the build to a prefix and builds the
# README's example (examples/track_linear_glide.cpp) against it twice:
#   1. CMake: find_package(glidetrack 0.1) from a project that asks for gnu++14; the exported
#      cxx_std_17 requirement must raise it (a static_assert on __cplusplus checks), and the
#      program must print what the build tree's copy prints;
#   2. pkg-config: g++ $(pkg-config --cflags --libs glidetrack), with no -std of its own.
# It also checks the version rule: 0.1 and 0.1.0 are accepted, 0.0 and 0.2 refused; and that
# Boost, which the library uses only inside, is none of the consumer's business: the consumer
# is configured with find_package(Boost) disabled, the exported target names Boost in none of
# its INTERFACE properties, and the installed headers include no Boost header.
#
#   bash tests/install/consumer.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build="$(cd "$1" && pwd)"
src="$(cd "$2" && pwd)"
work="$(mktemp -d "${TMPDIR:-/tmp}/glidetrack_consumer.XXXXXX")"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$work/prefix" >/dev/null
mkdir -p "$work/consumer"
cp "$src/examples/track_linear_glide.cpp" "$work/consumer/main.cpp"
echo 'static_assert(__cplusplus >= 201703L, "the glidetrack headers need C++17");' >>"$work/consumer/main.cpp"
cat >"$work/consumer/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.22)
project(consumer CXX)
set(CMAKE_CXX_STANDARD 14)
set(CMAKE_CXX_EXTENSIONS ON)
if(NOT WANT)
  set(WANT 0.1)
endif()
find_package(glidetrack ${WANT} REQUIRED)
foreach(property INTERFACE_LINK_LIBRARIES INTERFACE_INCLUDE_DIRECTORIES INTERFACE_COMPILE_DEFINITIONS
                 INTERFACE_COMPILE_OPTIONS INTERFACE_LINK_OPTIONS)
  get_target_property(value glidetrack::glidetrack ${property})
  if(value MATCHES "[Bb]oost")
    message(FATAL_ERROR "glidetrack::glidetrack names Boost in ${property}: ${value}")
  endif()
endforeach()
if(DEFINED ONLY_FIND)
  return()
endif()
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE glidetrack::glidetrack)
CMAKE

configure() {  # configure BUILD_SUBDIR EXTRA_ARGS...
  local dir="$1"; shift
  cmake -S "$work/consumer" -B "$work/$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_DISABLE_FIND_PACKAGE_Boost=ON "$@" >"$work/$dir.log" 2>&1
}
for want in 0.1 0.1.0; do
  configure "find_$want" -DWANT="$want" -DONLY_FIND=1 || { cat "$work/find_$want.log"; fail "find_package(glidetrack $want) failed"; }
done
for want in 0.0 0.2 1.0; do
  if configure "find_$want" -DWANT="$want" -DONLY_FIND=1; then fail "find_package(glidetrack $want) accepted 0.1.x"; fi
  grep -q "not compatible\|version" "$work/find_$want.log" || { cat "$work/find_$want.log"; fail "no version message for $want"; }
done
echo "ok: find_package accepts 0.1 and 0.1.0, refuses 0.0, 0.2 and 1.0"
# lib, or lib/<multiarch triplet> (CMakeLists.txt, GLIDETRACK_MULTIARCH_LIBDIR).
pc="$(find "$work/prefix/lib" -name glidetrack.pc)"
cmakedir="$(dirname "$(find "$work/prefix/lib" -name glidetrackConfig.cmake)")"
[ -f "$pc" ] && [ -d "$cmakedir" ] || fail "the install has no glidetrack.pc or glidetrackConfig.cmake under lib/"
if grep -il boost "$cmakedir/"*.cmake "$pc"; then
  fail "the installed CMake package or pkg-config file names Boost"
fi

configure cmake_build || { cat "$work/cmake_build.log"; fail "configure of the consumer failed"; }
cmake --build "$work/cmake_build" -- -v >"$work/cmake_compile.log" 2>&1 || { cat "$work/cmake_compile.log"; fail "the consumer does not build"; }
# The compiler's default may already be C++17, in which case CMake passes no -std at all; the
# static_assert above then proves C++17, and no C++14 flag may be left.
if grep -q -- "-std=\(gnu\|c\)++14" "$work/cmake_compile.log"; then cat "$work/cmake_compile.log"; fail "the consumer was built as C++14"; fi
"$work/cmake_build/consumer" >"$work/cmake_run.txt" || { cat "$work/cmake_run.txt"; fail "the CMake consumer's checks failed"; }
"$build/example_track_linear_glide" >"$work/tree_run.txt"
cmp "$work/cmake_run.txt" "$work/tree_run.txt" || fail "the installed library gives another result than the build tree"
echo "ok: CMake consumer asked for gnu++14 and was built as C++17, without Boost: $(head -1 "$work/cmake_run.txt")"

PKG_CONFIG_PATH="$(dirname "$pc")"
export PKG_CONFIG_PATH
[ "$(pkg-config --modversion glidetrack)" = "$(sed -n 's/^#define GLIDETRACK_VERSION_STRING "\(.*\)"/\1/p' "$work/prefix/include/glidetrack/version.h")" ] \
  || fail "pkg-config and version.h disagree on the version"
# shellcheck disable=SC2046
g++ -O2 "$work/consumer/main.cpp" -o "$work/pkg_consumer" $(pkg-config --cflags --libs glidetrack) \
  || fail "the pkg-config consumer does not build"
# Every header of the install, included by a program: none pulls in a Boost header.
(cd "$work/prefix/include" && find glidetrack -name '*.h' | sort | sed 's/.*/#include "&"/') >"$work/all_headers.cpp"
# shellcheck disable=SC2046
g++ -M "$work/all_headers.cpp" $(pkg-config --cflags glidetrack) >"$work/all_headers.d" || fail "the installed headers do not compile"
if grep -q "/boost/" "$work/all_headers.d"; then fail "an installed header includes Boost: $(grep -o '[^ ]*/boost/[^ ]*' "$work/all_headers.d" | head -3)"; fi
echo "ok: the $(grep -c . <(find "$work/prefix/include/glidetrack" -name '*.h')) installed headers include no Boost header"
"$work/pkg_consumer" >"$work/pkg_run.txt" || fail "the pkg-config consumer's checks failed"
cmp "$work/pkg_run.txt" "$work/tree_run.txt" || fail "the pkg-config consumer gives another result"
echo "ok: pkg-config consumer: $(head -1 "$work/pkg_run.txt")"
