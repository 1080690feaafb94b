# Tests of CSegmentMap (issue 15): the vector map as an MRPT CMetricMap.
add_executable(segment_map_test segment_map_test.cpp)
target_link_libraries(segment_map_test PRIVATE mrpt_rpv::localization GTest::gtest_main Threads::Threads)
rpv_set_warnings(segment_map_test)
gtest_discover_tests(segment_map_test TEST_PREFIX "maps." DISCOVERY_TIMEOUT 60)

# MRPT programs that load plugins: a program that links MRPT only loads
# libmrpt_rpv.so with mrpt::system::loadPluginModule() and must find
# CSegmentMap in MRPT's registries (shared builds only).
if(BUILD_SHARED_LIBS)
  add_executable(plugin_probe plugin_probe.cpp)
  target_link_libraries(plugin_probe PRIVATE mrpt::maps)
  rpv_set_warnings(plugin_probe)
  add_test(NAME maps.PluginLoadingRegistersTheSegmentMap
    COMMAND plugin_probe $<TARGET_FILE:mrpt_rpv>
            ${PROJECT_SOURCE_DIR}/tests/fuzz/corpus/segmentmap/lse_arena.segmentmap.gz)
endif()

# rpv-bench-localize: MRPT's particle filter on CSegmentMap vs on the grid
# (benchmark, never a test).
if(RPV_BUILD_BENCH)
  find_package(mrpt-tclap REQUIRED)
  add_executable(rpv-bench-localize bench/bench_localize.cpp)
  target_link_libraries(rpv-bench-localize PRIVATE rpv_synth mrpt_rpv::io mrpt_rpv::localization mrpt::tclap)
  target_compile_definitions(rpv-bench-localize PRIVATE RPV_SHARE_DIR="${PROJECT_SOURCE_DIR}/share")
  rpv_set_warnings(rpv-bench-localize)
endif()
