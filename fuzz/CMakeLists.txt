# SPDX-License-Identifier: BSD-3-Clause
# Fuzzing with libFuzzer under AddressSanitizer and UndefinedBehaviorSanitizer (docs/robot.md,
# "Fuzzing"; docs/reliability.md). Two targets:
#   fuzz_text_protocol   the robot protocol parser (text_protocol.h, line_buffer.h)
#   fuzz_config_readers  the YAML readers (config_reader.h and every file format on it)
# This file works two ways:
#
#  * included from the top-level CMakeLists.txt (add_subdirectory(fuzz)): registers the CTest
#    tests fuzz.text_protocol and fuzz.config_readers, which run their fuzzer for
#    GLIDETRACK_FUZZ_SECONDS (default 60). In a sanitized clang build (GLIDETRACK_SANITIZE,
#    scripts/sanitize.sh) the fuzzers are targets of the build, on its instrumented library;
#    in any other build each test first builds its fuzzer with clang in <build>/fuzz/<target>
#    (the whole library once more) -- skipped when clang or libFuzzer is missing;
#  * as its own project (what run_fuzz.sh configures): builds the fuzz targets.
#
# libFuzzer comes with clang: Debian packages clang and libclang-rt-14-dev.
cmake_minimum_required(VERSION 3.22)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(glidetrack_fuzz CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "libFuzzer needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  get_filename_component(GLIDETRACK_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
  set(sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

  add_executable(fuzz_text_protocol
    fuzz_text_protocol.cpp
    ${GLIDETRACK_ROOT}/src/robot/text_protocol.cpp
    ${GLIDETRACK_ROOT}/src/robot/line_buffer.cpp)
  target_include_directories(fuzz_text_protocol PRIVATE ${GLIDETRACK_ROOT}/include)
  target_link_libraries(fuzz_text_protocol PRIVATE Eigen3::Eigen)
  target_compile_options(fuzz_text_protocol PRIVATE -g -O1 ${sanitizers} -Wall -Wextra -Werror)
  target_link_options(fuzz_text_protocol PRIVATE ${sanitizers})

  # The readers pull in most of the library (a study reads controllers, references, the tank,
  # the sensors, the estimator): every library source is compiled under the sanitizers.
  find_package(yaml-cpp REQUIRED)
  find_package(nlohmann_json REQUIRED)
  find_package(Threads REQUIRED)
  file(GLOB_RECURSE library_sources ${GLIDETRACK_ROOT}/src/*.cpp)
  list(FILTER library_sources EXCLUDE REGEX "/src/app/")
  # The telemetry server (Boost.Beast and the embedded page) reads no config file.
  list(FILTER library_sources EXCLUDE REGEX "/src/robot/telemetry_server.cpp$")
  # The generated headers of the library's build (version.h, the git commit), for this build.
  set(PROJECT_VERSION_MAJOR 0)
  set(PROJECT_VERSION_MINOR 0)
  set(PROJECT_VERSION_PATCH 0)
  set(PROJECT_VERSION 0.0.0)
  set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated)
  configure_file(${GLIDETRACK_ROOT}/cmake/version.h.in ${generated}/include/glidetrack/version.h @ONLY)
  file(WRITE ${generated}/git_commit.inc "#define GLIDETRACK_GIT_COMMIT \"fuzz\"\n")
  add_executable(fuzz_config_readers fuzz_config_readers.cpp ${library_sources})
  target_include_directories(fuzz_config_readers PRIVATE ${GLIDETRACK_ROOT}/include ${generated}/include ${generated})
  target_link_libraries(fuzz_config_readers PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json yaml-cpp Threads::Threads)
  target_compile_definitions(fuzz_config_readers PRIVATE GLIDETRACK_ROOT="${GLIDETRACK_ROOT}"
                             GLIDETRACK_BUILD_TYPE="fuzz" GLIDETRACK_COMPILER="clang")
  target_compile_options(fuzz_config_readers PRIVATE -g -O1 ${sanitizers} -Wall -Wextra -Werror)
  target_link_options(fuzz_config_readers PRIVATE ${sanitizers})
  return()
endif()

set(GLIDETRACK_FUZZ_SECONDS 60 CACHE STRING "How long ctest runs each fuzzer [s]")
if(GLIDETRACK_LIBFUZZER_LINKS)
  # The sanitized clang build (scripts/sanitize.sh): the fuzzers link the library of this build,
  # which carries the coverage instrumentation and the same sanitizers as the tests
  # (float-cast-overflow included), and the tests run them as built.
  foreach(name text_protocol config_readers)
    add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE glidetrack::glidetrack)
    target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer -Wall -Wextra -Werror)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
  target_compile_definitions(fuzz_config_readers PRIVATE GLIDETRACK_ROOT="${PROJECT_SOURCE_DIR}")
  add_test(NAME fuzz.text_protocol
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh ${CMAKE_CURRENT_BINARY_DIR}/text_protocol
                   ${GLIDETRACK_FUZZ_SECONDS} $<TARGET_FILE:fuzz_text_protocol> ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
  add_test(NAME fuzz.config_readers
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh ${CMAKE_CURRENT_BINARY_DIR}/config_readers
                   ${GLIDETRACK_FUZZ_SECONDS} $<TARGET_FILE:fuzz_config_readers> ${CMAKE_CURRENT_SOURCE_DIR}/seeds_config)
  set_tests_properties(fuzz.text_protocol fuzz.config_readers PROPERTIES TIMEOUT 900)
  return()
elseif(GLIDETRACK_SANITIZE)
  message(STATUS "the sanitized build has no libFuzzer (clang with libclang-rt-14-dev): the fuzz tests are not registered")
  return()
endif()

find_program(GLIDETRACK_CLANGXX NAMES clang++ clang++-14)
if(GLIDETRACK_CLANGXX)
  add_test(NAME fuzz.text_protocol
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh ${CMAKE_CURRENT_BINARY_DIR}/text_protocol
                   ${GLIDETRACK_FUZZ_SECONDS} fuzz_text_protocol ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
  add_test(NAME fuzz.config_readers
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh ${CMAKE_CURRENT_BINARY_DIR}/config_readers
                   ${GLIDETRACK_FUZZ_SECONDS} fuzz_config_readers ${CMAKE_CURRENT_SOURCE_DIR}/seeds_config)
  set_tests_properties(fuzz.text_protocol fuzz.config_readers PROPERTIES TIMEOUT 1800 SKIP_RETURN_CODE 77)
  # Each builds its fuzzer before it runs (fuzz_config_readers: the whole library under the
  # sanitizers, minutes). A high cost makes a parallel ctest without timings of an earlier run
  # start them first, so the rest of the suite runs beside those builds, not after them.
  set_tests_properties(fuzz.config_readers PROPERTIES COST 1000)
  set_tests_properties(fuzz.text_protocol PROPERTIES COST 100)
else()
  message(STATUS "clang++ not found: the fuzz tests are not registered")
endif()
