# Fuzzing of the robot protocol parser with libFuzzer under AddressSanitizer and
# UndefinedBehaviorSanitizer (docs/robot.md, "Fuzzing"). This file works two ways:
#
#  * included from the top-level CMakeLists.txt (add_subdirectory(fuzz)): registers the CTest
#    test fuzz.text_protocol, which builds the fuzzer with clang in <build>/fuzz and runs it for
#    GLIDETRACK_FUZZ_SECONDS (default 60) -- skipped when clang or libFuzzer is missing;
#  * as its own project (what run_fuzz.sh configures): builds the fuzz_text_protocol target.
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
  add_executable(fuzz_text_protocol
    fuzz_text_protocol.cpp
    ${GLIDETRACK_ROOT}/src/robot/text_protocol.cpp
    ${GLIDETRACK_ROOT}/src/robot/line_buffer.cpp)
  target_include_directories(fuzz_text_protocol PRIVATE ${GLIDETRACK_ROOT}/include)
  target_link_libraries(fuzz_text_protocol PRIVATE Eigen3::Eigen)
  set(sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(fuzz_text_protocol PRIVATE -g -O1 ${sanitizers} -Wall -Wextra -Werror)
  target_link_options(fuzz_text_protocol PRIVATE ${sanitizers})
  return()
endif()

find_program(GLIDETRACK_CLANGXX NAMES clang++ clang++-14)
set(GLIDETRACK_FUZZ_SECONDS 60 CACHE STRING "How long ctest runs the protocol fuzzer [s]")
if(GLIDETRACK_CLANGXX)
  add_test(NAME fuzz.text_protocol
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh ${CMAKE_CURRENT_BINARY_DIR}/build ${GLIDETRACK_FUZZ_SECONDS})
  set_tests_properties(fuzz.text_protocol PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77)
else()
  message(STATUS "clang++ not found: the protocol fuzz test is not registered")
endif()
