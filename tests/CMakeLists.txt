find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per module test file; all share test_util.h.
set(RPV_UNIT_TESTS
  coverage_test
  distance_test
  enhanced_test
  geometry_test
  lse_arena_test
  metrics_test
  operators_test
  options_test
  raster_test
  selection_test
  vectorize_test
  weighted_test
)
foreach(t ${RPV_UNIT_TESTS})
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE mrpt_rpv::mrpt_rpv GTest::gtest_main Threads::Threads)
  target_compile_definitions(${t} PRIVATE RPV_SHARE_DIR="${PROJECT_SOURCE_DIR}/share")
  rpv_set_warnings(${t})
  gtest_discover_tests(${t} DISCOVERY_TIMEOUT 60)
endforeach()

# find_package(mrpt_rpv) works from the build tree and after cmake --install.
foreach(mode build-tree install)
  add_test(NAME consumer_${mode}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.sh ${mode}
            ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/consumer-${mode})
  set_tests_properties(consumer_${mode} PROPERTIES TIMEOUT 300)
endforeach()

# Tests and tools of the other parts, each in its own folder.
foreach(sub io apps bench speed matching structure maps fuzz faults)
  if(sub STREQUAL "bench" AND NOT RPV_BUILD_GT_TESTS AND NOT RPV_BUILD_BENCH)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
if(RPV_BUILD_HOSTILE_TESTS)
  add_subdirectory(hostile)
endif()
