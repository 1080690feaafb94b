# mrpt_rpv: vectorization of MRPT occupancy grid maps by an evolutionary algorithm.
cmake_minimum_required(VERSION 3.19)
project(mrpt_rpv VERSION 0.1.0 LANGUAGES CXX)

option(RPV_BUILD_APPS "Build the command-line apps (rpv-convert, ...)" ON)
option(RPV_BUILD_TESTS "Build the GoogleTest suite" ON)
option(RPV_BUILD_BENCH "Build the benchmarks (Google Benchmark, quality bench)" OFF)
# The sanitizer builds turn these two off (share/scripts/sanitize.sh): the
# hostile suite cannot run under ASan, and tests/bench tests the benchmarks'
# ground-truth generators, not the product.
option(RPV_BUILD_HOSTILE_TESTS "Build tests/hostile (the apps under an address-space cap)" ON)
option(RPV_BUILD_GT_TESTS "Build tests/bench's synthetic maps and structure ground truth, and their tests" ON)
option(RPV_WERROR "Treat compiler warnings as errors" OFF)
# Shared libraries with their SOVERSION, as MRPT's own: MRPT programs that
# load plugins (mrpt::system::loadPluginModule("libmrpt_rpv.so"), e.g.
# RawLogViewer, SceneViewer3D) then get mrpt_rpv::CSegmentMap registered.
# OFF builds static libraries (call mrpt_rpv::registerSegmentMapClasses()
# before reading a segment map by class name).
option(BUILD_SHARED_LIBS "Build mrpt_rpv and mrpt_rpv_io as shared libraries" ON)
# Sanitizer build (share/scripts/sanitize.sh): e.g. address,undefined or thread.
set(RPV_SANITIZE "" CACHE STRING "Sanitizers for every target: -fsanitize=<this> (empty: none)")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Installed apps find the installed libraries next to them (bin/../lib).
include(GNUInstallDirs)
if(NOT DEFINED CMAKE_INSTALL_RPATH)
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()

option(RPV_PCH "Precompile the system headers most sources include (MRPT's map headers, nlohmann-json, GoogleTest): a faster build of the same code" ON)

# One place for the warning flags of every target of ours (and for its
# precompiled header, chosen once the target's links are known).
function(rpv_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(RPV_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(RPV_PCH)
    # (EVAL: a deferred call's arguments are read when it runs, in another scope)
    cmake_language(EVAL CODE
      "cmake_language(DEFER DIRECTORY [[${PROJECT_SOURCE_DIR}]] CALL rpv_use_pch [[${target}]])")
  endif()
endfunction()

# Precompiled headers (RPV_PCH): one per kind of target, since a header
# precompiled with -fPIC does not serve an -fPIE object and the tests want
# GoogleTest in theirs. Every target of ours reuses the one of its kind; the
# headers are in mrpt_rpv/cmake/pch/.
function(rpv_add_pch_target name kind)
  if(kind STREQUAL "lib")
    add_library(${name} OBJECT ${PROJECT_SOURCE_DIR}/mrpt_rpv/cmake/pch/pch_main.cpp)
  else()
    add_executable(${name} ${PROJECT_SOURCE_DIR}/mrpt_rpv/cmake/pch/pch_main.cpp)
  endif()
  target_link_libraries(${name} PRIVATE mrpt::maps)
  set(header rpv_pch.h)
  if(kind STREQUAL "test")
    target_link_libraries(${name} PRIVATE GTest::gtest)
    set(header rpv_pch_test.h)
  endif()
  target_precompile_headers(${name} PRIVATE ${PROJECT_SOURCE_DIR}/mrpt_rpv/cmake/pch/${header})
  # The same flags as the targets that reuse it (-Wpedantic changes the
  # predefined macros, and GCC then ignores the header).
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
endfunction()

function(rpv_use_pch target)
  get_target_property(type ${target} TYPE)
  get_target_property(libs ${target} LINK_LIBRARIES)
  if(type STREQUAL "EXECUTABLE")
    if(TARGET rpv_pch_test AND "${libs}" MATCHES "GTest::")
      set(pch rpv_pch_test)
    else()
      set(pch rpv_pch_exe)
    endif()
  elseif(type MATCHES "LIBRARY")
    set(pch rpv_pch_lib)
  else()
    return()
  endif()
  target_precompile_headers(${target} REUSE_FROM ${pch})
endfunction()

if(RPV_SANITIZE)
  add_compile_options(-fsanitize=${RPV_SANITIZE} -fno-omit-frame-pointer)
  if(RPV_SANITIZE MATCHES "undefined")
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
  add_link_options(-fsanitize=${RPV_SANITIZE})
endif()

find_package(mrpt-maps 2.5 REQUIRED)
find_package(mrpt-slam 2.5 REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Threads REQUIRED)

if(RPV_PCH)
  find_package(nlohmann_json 3 REQUIRED)
  rpv_add_pch_target(rpv_pch_lib lib)
  rpv_add_pch_target(rpv_pch_exe exe)
  if(RPV_BUILD_TESTS OR RPV_BUILD_BENCH)
    find_package(GTest REQUIRED)
    rpv_add_pch_target(rpv_pch_test test)
  endif()
endif()

add_subdirectory(mrpt_rpv)
if(RPV_BUILD_APPS)
  add_subdirectory(apps)
endif()
if(RPV_BUILD_TESTS OR RPV_BUILD_BENCH)
  enable_testing()
  add_subdirectory(tests)
endif()
