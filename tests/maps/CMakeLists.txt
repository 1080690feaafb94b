# Tests of CSegmentMap (issue 15): the vector map as an MRPT CMetricMap.
add_executable(segment_map_test segment_map_test.cpp)
target_link_libraries(segment_map_test PRIVATE mrpt_rpv::mrpt_rpv GTest::gtest_main Threads::Threads)
rpv_set_warnings(segment_map_test)
gtest_discover_tests(segment_map_test TEST_PREFIX "maps." DISCOVERY_TIMEOUT 60)
