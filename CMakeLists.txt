# SPDX-License-Identifier: BSD-3-Clause
cmake_minimum_required(VERSION 3.22)
project(glidetrack VERSION 0.1.0 LANGUAGES CXX
  DESCRIPTION "Trajectory tracking for underwater gliding robots")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GLIDETRACK_WERROR "Treat compiler warnings as errors" OFF)
option(GLIDETRACK_BUILD_TESTS "Build the unit tests" ON)
option(GLIDETRACK_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)
option(GLIDETRACK_BUILD_EXAMPLES "Build the self-checking examples" ON)
option(GLIDETRACK_BUILD_PYTHON "Build the Python module (pybind11, for /usr/bin/python3)" ON)
option(GLIDETRACK_SANITIZE
  "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer, float-cast-overflow included (scripts/sanitize.sh)"
  OFF)

# Sanitizers apply to every target below: library, CLI, tests and examples. GCC's `undefined`
# leaves float-cast-overflow out (a double too large for its integer type; clang's includes it),
# so it is named; any report ends the process, so a test that triggers one fails. Line tables
# are enough for the reports' stack traces and compile faster than full debug information.
if(GLIDETRACK_SANITIZE)
  set(GLIDETRACK_SANITIZER_FLAGS -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
      -fno-omit-frame-pointer)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options(${GLIDETRACK_SANITIZER_FLAGS} -gline-tables-only)
  else()
    add_compile_options(${GLIDETRACK_SANITIZER_FLAGS} -g1)
  endif()
  add_link_options(${GLIDETRACK_SANITIZER_FLAGS})
endif()

# The hardening of Debian's build flags (dpkg-buildflags), for every build that is not
# sanitized: fortified libc calls where the code is optimised (-U first, for compilers that
# predefine it), and relocations made read-only at load (-z relro -z now).
option(GLIDETRACK_HARDENING "Build with _FORTIFY_SOURCE=2 and the linker's -z relro -z now" ON)
if(GLIDETRACK_HARDENING AND NOT GLIDETRACK_SANITIZE AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  add_compile_options($<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-U_FORTIFY_SOURCE>
                      $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-D_FORTIFY_SOURCE=2>)
  add_link_options(LINKER:-z,relro LINKER:-z,now)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Odeint for the Dormand-Prince integrator

set(GLIDETRACK_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(GLIDETRACK_WERROR)
  list(APPEND GLIDETRACK_WARNINGS -Werror)
endif()

# Every source under src/ except the CLI belongs to the library.
file(GLOB_RECURSE GLIDETRACK_LIB_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
list(FILTER GLIDETRACK_LIB_SOURCES EXCLUDE REGEX "/src/app/")
add_library(glidetrack ${GLIDETRACK_LIB_SOURCES})
add_library(glidetrack::glidetrack ALIAS glidetrack)
# include/glidetrack/version.h is generated; the git commit is read at every build
# (cmake/git_commit.cmake) into a file that only src/version.cpp includes.
set(GLIDETRACK_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
configure_file(cmake/version.h.in ${GLIDETRACK_GENERATED_DIR}/include/glidetrack/version.h @ONLY)
add_custom_target(glidetrack_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${GLIDETRACK_GENERATED_DIR}/git_commit.inc
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${GLIDETRACK_GENERATED_DIR}/git_commit.inc
  COMMENT "Reading the git commit")
add_dependencies(glidetrack glidetrack_git_commit)
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/version.cpp PROPERTIES COMPILE_DEFINITIONS
  "GLIDETRACK_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";GLIDETRACK_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} (${CMAKE_SYSTEM_PROCESSOR})\"")
target_include_directories(glidetrack PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${GLIDETRACK_GENERATED_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(glidetrack PRIVATE ${GLIDETRACK_GENERATED_DIR})
# A sanitized clang build also builds the fuzzers (fuzz/CMakeLists.txt) on this library, so the
# library carries libFuzzer's coverage instrumentation there; the sanitizer runtime answers
# the coverage hooks in every other executable. One instrumented build of the library serves
# both the sanitized tests and the fuzzers.
if(GLIDETRACK_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer)
  set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer)
  check_cxx_source_compiles(
    "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }"
    GLIDETRACK_LIBFUZZER_LINKS)
  unset(CMAKE_REQUIRED_FLAGS)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  if(GLIDETRACK_LIBFUZZER_LINKS)
    target_compile_options(glidetrack PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endif()
# The built-in telemetry page (docs/robot.md, "Live view"): web/ and uPlot from npm
# (web/package-lock.json, installed into the build tree), embedded in the library at build time.
include(cmake/npm_packages.cmake)
glidetrack_npm_ci(web ${PROJECT_SOURCE_DIR}/web web_npm_stamp)
set(GLIDETRACK_UPLOT_DIR ${PROJECT_BINARY_DIR}/node/web/node_modules/uplot/dist)
set(telemetry_page_files
  "/index.html=text/html=${PROJECT_SOURCE_DIR}/web/index.html"
  "/live.js=text/javascript=${PROJECT_SOURCE_DIR}/web/live.js"
  "/live.css=text/css=${PROJECT_SOURCE_DIR}/web/live.css"
  "/uPlot.iife.min.js=text/javascript=${GLIDETRACK_UPLOT_DIR}/uPlot.iife.min.js"
  "/uPlot.min.css=text/css=${GLIDETRACK_UPLOT_DIR}/uPlot.min.css")
set(telemetry_page_inc ${GLIDETRACK_GENERATED_DIR}/telemetry_page.inc)
set(telemetry_page_depends ${web_npm_stamp})
add_custom_command(OUTPUT ${telemetry_page_inc}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${telemetry_page_inc} "-DFILES=${telemetry_page_files}"
          "-DMISSING_TEXT=/* uPlot was not bundled in this build: run npm ci in web/ (scripts/setup.sh) */"
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake ${PROJECT_SOURCE_DIR}/web/index.html
          ${PROJECT_SOURCE_DIR}/web/live.js ${PROJECT_SOURCE_DIR}/web/live.css ${telemetry_page_depends}
  COMMENT "Embedding the telemetry page"
  VERBATIM)
target_sources(glidetrack PRIVATE ${telemetry_page_inc})
# Boost (Odeint, Asio, Beast) is header-only and used in src/ only, never in include/: it is
# left out of the installed package's interface, so find_package(glidetrack) does not need it.
target_link_libraries(glidetrack PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp $<BUILD_INTERFACE:Boost::headers> Threads::Threads)
# The headers need C++17; a consumer building with an older standard is raised to it.
target_compile_features(glidetrack PUBLIC cxx_std_17)
target_compile_options(glidetrack PRIVATE ${GLIDETRACK_WARNINGS})
set_target_properties(glidetrack PROPERTIES POSITION_INDEPENDENT_CODE ON)

file(GLOB_RECURSE GLIDETRACK_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/app/*.cpp)
add_executable(glidetrack_cli ${GLIDETRACK_APP_SOURCES})
set_target_properties(glidetrack_cli PROPERTIES OUTPUT_NAME glidetrack)
target_link_libraries(glidetrack_cli PRIVATE glidetrack::glidetrack CLI11::CLI11 yaml-cpp Boost::headers Threads::Threads)
target_compile_options(glidetrack_cli PRIVATE ${GLIDETRACK_WARNINGS})
# The CLI finds config/ and scripts/ relative to its executable (src/app/data_dir.h): in an
# install under <prefix>/share/glidetrack, in the build tree under share/glidetrack, which
# links to the sources. No path of this machine is compiled in.
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/glidetrack)
foreach(data config scripts)
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${data} ${PROJECT_BINARY_DIR}/share/glidetrack/${data} SYMBOLIC)
endforeach()

include(GNUInstallDirs)
# On a multiarch system (Debian and its derivatives) the library, its CMake package and its
# pkg-config file go to lib/<triplet>, under any prefix: pkg-config and find_package search it
# under /usr and /usr/local alike, and it is where a Debian -dev package has them (also for
# cross builds). GNUInstallDirs itself picks it only for the prefix /usr.
option(GLIDETRACK_MULTIARCH_LIBDIR "Install the library to lib/<multiarch triplet> where the system has one" ON)
if(GLIDETRACK_MULTIARCH_LIBDIR AND CMAKE_INSTALL_LIBDIR STREQUAL "lib" AND CMAKE_LIBRARY_ARCHITECTURE)
  set(CMAKE_INSTALL_LIBDIR lib/${CMAKE_LIBRARY_ARCHITECTURE})
endif()
include(cmake/packaging.cmake)

# The manual pages, glidetrack(1) and glidetrack-<command>(1), made by help2man from the
# command's --help (cmake/man_pages.cmake), where help2man is found and the command can run
# here (natively, or under the cross build's emulator).
find_program(GLIDETRACK_HELP2MAN help2man)
find_program(GLIDETRACK_GZIP gzip)
if(GLIDETRACK_HELP2MAN AND GLIDETRACK_GZIP AND (NOT CMAKE_CROSSCOMPILING OR CMAKE_CROSSCOMPILING_EMULATOR))
  set(GLIDETRACK_MAN_DIR ${PROJECT_BINARY_DIR}/man/man1)
  file(MAKE_DIRECTORY ${GLIDETRACK_MAN_DIR})
  add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/man/commands.txt
    COMMAND ${CMAKE_COMMAND} -DGLIDETRACK=$<TARGET_FILE:glidetrack_cli> "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}"
            -DHELP2MAN=${GLIDETRACK_HELP2MAN} -DGZIP=${GLIDETRACK_GZIP} -DVERSION=${PROJECT_VERSION}
            -DINCLUDE=${PROJECT_SOURCE_DIR}/cmake/glidetrack.h2m -DOUT_DIR=${GLIDETRACK_MAN_DIR}
            -DSTAMP=${PROJECT_BINARY_DIR}/man/commands.txt -P ${PROJECT_SOURCE_DIR}/cmake/man_pages.cmake
    DEPENDS glidetrack_cli ${PROJECT_SOURCE_DIR}/cmake/man_pages.cmake ${PROJECT_SOURCE_DIR}/cmake/glidetrack.h2m
    COMMENT "Writing the manual pages (help2man)"
    VERBATIM)
  add_custom_target(glidetrack_man_pages ALL DEPENDS ${PROJECT_BINARY_DIR}/man/commands.txt)
  install(DIRECTORY ${GLIDETRACK_MAN_DIR}/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime
    FILES_MATCHING PATTERN "*.1.gz")
else()
  message(STATUS "No manual pages: help2man or gzip not found, or the command cannot run here")
endif()

if(GLIDETRACK_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # One test executable per folder under tests/, so each area builds and runs on its own.
  # The tests' own code is compiled at -O1 in the optimized native builds: gtest's and Eigen's
  # templates then take about a fifth less compile time than at -O3 (docs/performance.md,
  # "Build"), and what the tests check (the library, the CLI) is built as it ships. On x86-64 the numbers are the same at any level (no
  # reassociation, and no fused multiply-add to contract into). The aarch64 build keeps one
  # level throughout: there -O2 and above contract a*b+c into an FMA and -O1 does not.
  set(GLIDETRACK_TEST_OPTIMIZATION "")
  if(NOT CMAKE_CROSSCOMPILING AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
    set(GLIDETRACK_TEST_OPTIMIZATION $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)
  endif()
  file(GLOB GLIDETRACK_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/*)
  foreach(dir ${GLIDETRACK_TEST_DIRS})
    if(IS_DIRECTORY ${dir})
      get_filename_component(area ${dir} NAME)
      file(GLOB area_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
      if(area_sources)
        add_executable(test_${area} ${area_sources})
        target_include_directories(test_${area} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
        target_link_libraries(test_${area} PRIVATE glidetrack::glidetrack yaml-cpp Boost::headers GTest::gtest GTest::gtest_main Threads::Threads)
        target_compile_options(test_${area} PRIVATE ${GLIDETRACK_WARNINGS} ${GLIDETRACK_TEST_OPTIMIZATION})
        target_compile_definitions(test_${area} PRIVATE
          GLIDETRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
          GLIDETRACK_CLI="$<TARGET_FILE:glidetrack_cli>")
        add_dependencies(test_${area} glidetrack_cli)
        gtest_discover_tests(test_${area} TEST_PREFIX "${area}." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
      endif()
    endif()
  endforeach()
  # The robot-protocol fuzzer (libFuzzer, ASan, UBSan) as a bounded-time CTest test.
  add_subdirectory(fuzz)
  # A sanitized build checks that its instrumentation is on: each deliberate defect is reported
  # by the sanitizer meant to catch it.
  if(GLIDETRACK_SANITIZE)
    add_executable(sanitizer_probe cmake/sanitizer_probe.cpp)
    add_test(NAME sanitize.ProbeWithoutDefectExits0 COMMAND sanitizer_probe none)
    set(report_float-cast-overflow "runtime error: .* is outside the range of representable values")
    set(report_signed-overflow "runtime error: signed integer overflow")
    set(report_heap-buffer-overflow "ERROR: AddressSanitizer: heap-buffer-overflow")
    set(report_leak "ERROR: LeakSanitizer: detected memory leaks")
    foreach(defect float-cast-overflow signed-overflow heap-buffer-overflow leak)
      add_test(NAME sanitize.ProbeIsReported.${defect} COMMAND sanitizer_probe ${defect})
      set_tests_properties(sanitize.ProbeIsReported.${defect} PROPERTIES PASS_REGULAR_EXPRESSION "${report_${defect}}")
    endforeach()
  endif()
  if(NOT CMAKE_CROSSCOMPILING AND NOT GLIDETRACK_SANITIZE)
    # The bytes of every shipped study, the benchmark's test split, the synthetic identification
    # and a stepped robot run, against tests/data/golden/manifest.txt: a change to the loop that
    # moves a number fails here. The manifest is this build's (Release, the native compiler).
    add_test(NAME golden.ShippedRunsKeepTheirBytes
      COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/golden/check_outputs.py --glidetrack $<TARGET_FILE:glidetrack_cli>)
    set_tests_properties(golden.ShippedRunsKeepTheirBytes PROPERTIES TIMEOUT 1800)
  endif()
  if(NOT CMAKE_CROSSCOMPILING)
    # Live telemetry against clients nobody here wrote (tests/telemetry, its npm packages in the
    # build tree): Foxglove's ws-protocol client, and the live page in Chromium.
    add_test(NAME telemetry.FoxgloveClientsReadEveryMessageOfARobotRunAndOfTheTruth
      COMMAND bash ${PROJECT_SOURCE_DIR}/tests/telemetry/run_node_test.sh client $<TARGET_FILE:glidetrack_cli>
              ${PROJECT_BINARY_DIR}/node/telemetry/node_modules ${PROJECT_BINARY_DIR}/telemetry/client)
    add_test(NAME telemetry.TheLivePageShowsTheRunInChromium
      COMMAND bash ${PROJECT_SOURCE_DIR}/tests/telemetry/run_node_test.sh page $<TARGET_FILE:glidetrack_cli>
              ${PROJECT_BINARY_DIR}/node/telemetry/node_modules ${PROJECT_BINARY_DIR}/telemetry/page)
    set_tests_properties(telemetry.FoxgloveClientsReadEveryMessageOfARobotRunAndOfTheTruth
      telemetry.TheLivePageShowsTheRunInChromium PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
    # glidetrack export's MCAP files, read by a reader nobody here wrote: @mcap/core under Node
    # (tests/mcap); without node or the packages (cmake/npm_packages.cmake) the test reports
    # itself skipped.
    glidetrack_npm_ci(mcap ${PROJECT_SOURCE_DIR}/tests/mcap mcap_npm_stamp)
    glidetrack_npm_ci(telemetry ${PROJECT_SOURCE_DIR}/tests/telemetry telemetry_npm_stamp)
    if(mcap_npm_stamp)
      add_custom_target(glidetrack_node_modules ALL DEPENDS ${mcap_npm_stamp} ${telemetry_npm_stamp})
    endif()
    set(GLIDETRACK_NODE_DIR ${PROJECT_BINARY_DIR}/node/mcap)
    add_test(NAME mcap.ExportedFilesReadWithMcapCore
      COMMAND bash ${PROJECT_SOURCE_DIR}/tests/mcap/run_test.sh $<TARGET_FILE:glidetrack_cli>
              ${GLIDETRACK_NODE_DIR}/node_modules ${PROJECT_BINARY_DIR}/mcap_check ${PROJECT_SOURCE_DIR})
    set_tests_properties(mcap.ExportedFilesReadWithMcapCore PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900)
    # docs/benchmark.md's Slurm job array and merge, taken from the markdown, on a one-node
    # cluster the script starts and stops (root, slurm-wlm and munge; skipped otherwise). Serial:
    # its jobs are timed against the node's CPUs. Not in the sanitized build: it runs the
    # benchmark and the merge that the sanitized CLI tests run, and would hold the whole
    # machine for minutes there.
    if(NOT GLIDETRACK_SANITIZE)
      add_test(NAME slurm.TheDocumentedArrayAndMergeMatchASerialRun
        COMMAND bash ${PROJECT_SOURCE_DIR}/tests/slurm/run_slurm_test.sh $<TARGET_FILE:glidetrack_cli>
                ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/slurm_check)
      set_tests_properties(slurm.TheDocumentedArrayAndMergeMatchASerialRun PROPERTIES
        SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)
    endif()
    # The install runs from anywhere, with the sources and the build out of sight.
    add_test(NAME install.RelocatedPrefixRunsEveryCommand
      COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install/relocatable.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
    set_tests_properties(install.RelocatedPrefixRunsEveryCommand PROPERTIES TIMEOUT 900)
    # The bash completion offers every command of --help and every option of each command.
    add_test(NAME install.BashCompletionOffersEveryCommandAndOption
      COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install/completion.sh $<TARGET_FILE:glidetrack_cli>
              ${PROJECT_SOURCE_DIR}/share/bash-completion/glidetrack)
    set_tests_properties(install.BashCompletionOffersEveryCommandAndOption PROPERTIES TIMEOUT 300)
    # The Debian packages: contents, lintian, dependencies, and the paper study in a clean root.
    add_test(NAME package.DebRunsThePaperStudyInACleanRoot
      COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install/check_deb.sh ${PROJECT_BINARY_DIR} ${GLIDETRACK_DEB_ARCH})
    set_tests_properties(package.DebRunsThePaperStudyInACleanRoot PROPERTIES TIMEOUT 900)
    # What this build makes must be in the packages: python3-glidetrack, the manual pages.
    set(deb_expect "")
    if(GLIDETRACK_BUILD_PYTHON AND NOT GLIDETRACK_SANITIZE)
      list(APPEND deb_expect GLIDETRACK_EXPECT_PYTHON_DEB=1)
    endif()
    if(GLIDETRACK_MAN_DIR)
      list(APPEND deb_expect GLIDETRACK_EXPECT_MAN_PAGES=1)
    endif()
    if(deb_expect)
      set_tests_properties(package.DebRunsThePaperStudyInACleanRoot PROPERTIES ENVIRONMENT "${deb_expect}")
    endif()
    if(GLIDETRACK_BUILD_EXAMPLES)
      # Another project builds the README's example against the install (CMake and pkg-config).
      add_test(NAME install.ConsumerBuildsWithCMakeAndPkgConfig
        COMMAND bash ${PROJECT_SOURCE_DIR}/tests/install/consumer.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
      set_tests_properties(install.ConsumerBuildsWithCMakeAndPkgConfig PROPERTIES TIMEOUT 900)
    endif()
  endif()
endif()

if(GLIDETRACK_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB GLIDETRACK_BENCH_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/benchmarks/*.cpp)
  if(GLIDETRACK_BENCH_SOURCES)
    add_executable(glidetrack_bench ${GLIDETRACK_BENCH_SOURCES})
    target_link_libraries(glidetrack_bench PRIVATE glidetrack::glidetrack benchmark::benchmark Threads::Threads)
    target_compile_definitions(glidetrack_bench PRIVATE GLIDETRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endif()

# The Python module `glidetrack` (python/CMakeLists.txt), for the build machine's own Python.
# Not in a sanitized build: an instrumented module cannot load into the uninstrumented interpreter.
if(GLIDETRACK_BUILD_PYTHON AND NOT CMAKE_CROSSCOMPILING AND NOT GLIDETRACK_SANITIZE)
  add_subdirectory(python)
endif()

if(GLIDETRACK_BUILD_EXAMPLES)
  file(GLOB GLIDETRACK_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/*.cpp)
  foreach(example ${GLIDETRACK_EXAMPLE_SOURCES})
    get_filename_component(name ${example} NAME_WE)
    add_executable(example_${name} ${example})
    target_link_libraries(example_${name} PRIVATE glidetrack::glidetrack)
    target_compile_options(example_${name} PRIVATE ${GLIDETRACK_WARNINGS})
    target_compile_definitions(example_${name} PRIVATE GLIDETRACK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    if(GLIDETRACK_BUILD_TESTS)
      add_test(NAME example.${name} COMMAND example_${name})
    endif()
  endforeach()
endif()

include(CMakePackageConfigHelpers)
# Two install components, which are also the two Debian packages (cmake/packaging.cmake):
# runtime (glidetrack: the CLI, config/, the figure scripts, the docs) and development
# (glidetrack-dev: the library, headers, CMake package and pkg-config file).
install(TARGETS glidetrack EXPORT glidetrackTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
install(TARGETS glidetrack_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)
install(DIRECTORY config DESTINATION ${CMAKE_INSTALL_DATADIR}/glidetrack COMPONENT runtime)
# The figure scripts and trial_stats.py; not nagle_robot_server.py, a stand-in robot server for
# a measurement in docs/robot.md that is run from the sources.
install(DIRECTORY scripts/ DESTINATION ${CMAKE_INSTALL_DATADIR}/glidetrack/scripts COMPONENT runtime
  FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE PATTERN "nagle_robot_server.py" EXCLUDE)
# bash completion of the commands and their options, read from the command's --help.
install(FILES share/bash-completion/glidetrack DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
  COMPONENT runtime)
install(DIRECTORY docs DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime FILES_MATCHING PATTERN "*.md" PATTERN "*.png")
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
install(DIRECTORY include/glidetrack ${GLIDETRACK_GENERATED_DIR}/include/glidetrack
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT development)
install(EXPORT glidetrackTargets NAMESPACE glidetrack:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/glidetrack
  COMPONENT development)
configure_package_config_file(cmake/glidetrackConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/glidetrackConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/glidetrack)
# Before 1.0 a minor version may break the API: find_package(glidetrack 0.1) takes 0.1.x only.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/glidetrackConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/glidetrackConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/glidetrackConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/glidetrack COMPONENT development)
# pkg-config, relative to where the .pc file lies, so the install can move.
file(RELATIVE_PATH GLIDETRACK_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
configure_file(cmake/glidetrack.pc.in ${CMAKE_CURRENT_BINARY_DIR}/glidetrack.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/glidetrack.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig
  COMPONENT development)
install(FILES LICENSE CITATION.cff CHANGELOG.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
