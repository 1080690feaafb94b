# Tests of scan matching and map merging (issue 6): the library on synthetic
# maps, and the apps rpv-slam-post, rpv-match and rpv-merge as subprocesses.
foreach(t matching_test merging_test)
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE mrpt_rpv::mrpt_rpv GTest::gtest_main Threads::Threads)
  rpv_set_warnings(${t})
  gtest_discover_tests(${t} TEST_PREFIX "matching." DISCOVERY_TIMEOUT 60)
endforeach()

if(RPV_BUILD_BENCH)
  add_subdirectory(bench)
endif()
