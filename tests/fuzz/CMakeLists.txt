# Fuzzing of mrpt_rpv's parsers (see README.md).
#
# Two uses of this folder:
# - from tests/CMakeLists.txt (the normal suite): fuzz_regressions_test
#   replays every committed crash input (regressions/<target>/) and every
#   seed (corpus/<target>/) through the harnesses, with any compiler;
# - as its own CMake project, with clang, the libFuzzer targets:
#     cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++
#     cmake --build build-fuzz --target fuzz_all
#   (share/scripts/fuzz.sh does that and runs each target). The whole
#   project is then built with -fsanitize=fuzzer-no-link,address,undefined,
#   the targets linked with -fsanitize=fuzzer.
set(RPV_FUZZ_TARGETS ros_yaml gridmap simplemap rawlog image ini_options csv geojson segmentmap)

if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  cmake_minimum_required(VERSION 3.16)
  project(mrpt_rpv_fuzz LANGUAGES CXX)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "libFuzzer needs clang: -DCMAKE_CXX_COMPILER=clang++ (Debian: apt-get install clang libclang-rt-14-dev)")
  endif()
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
  endif()
  set(RPV_BUILD_TESTS OFF CACHE BOOL "" FORCE)
  set(RPV_BUILD_BENCH OFF CACHE BOOL "" FORCE)
  set(RPV_BUILD_APPS OFF CACHE BOOL "" FORCE)
  set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_compile_options(${sanitizers} -fsanitize=fuzzer-no-link)
  add_link_options(${sanitizers})
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../.. mrpt_rpv)
  add_library(rpv_fuzz_harness STATIC harness.cpp)
  target_link_libraries(rpv_fuzz_harness PUBLIC mrpt_rpv::io)
  add_custom_target(fuzz_all)
  foreach(t ${RPV_FUZZ_TARGETS})
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE rpv_fuzz_harness)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_all fuzz_${t})
  endforeach()
  return()
endif()

# --- the normal suite: replay the corpora and the regressions ---------------
add_executable(fuzz_regressions_test regressions_test.cpp harness.cpp)
target_link_libraries(fuzz_regressions_test PRIVATE mrpt_rpv::io GTest::gtest_main)
string(REPLACE ";" "," rpv_fuzz_target_list "${RPV_FUZZ_TARGETS}")  # a ';' would split the definition
target_compile_definitions(fuzz_regressions_test PRIVATE
  RPV_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  RPV_FUZZ_TARGETS="${rpv_fuzz_target_list}")
rpv_set_warnings(fuzz_regressions_test)
gtest_discover_tests(fuzz_regressions_test TEST_PREFIX "fuzz." DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 300)
