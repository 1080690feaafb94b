# Tests of scan matching and map merging (issue 6): the library on synthetic
# maps, and the apps rpv-slam-post, rpv-match, rpv-merge and rpv-localize as
# subprocesses.
foreach(t matching_test merging_test)
  add_executable(${t} ${t}.cpp)
  # mrpt::slam: matching_test compares with MRPT's CICP.
  target_link_libraries(${t} PRIVATE mrpt_rpv::mrpt_rpv mrpt::slam GTest::gtest_main Threads::Threads)
  rpv_set_warnings(${t})
  gtest_discover_tests(${t} TEST_PREFIX "matching." DISCOVERY_TIMEOUT 60)
endforeach()

# The apps as subprocesses (only when they are built).
if(TARGET rpv-slam-post AND TARGET rpv-match AND TARGET rpv-merge AND TARGET rpv-localize)
  find_package(nlohmann_json 3 REQUIRED)
  add_executable(matching_apps_test apps_test.cpp)
  target_link_libraries(matching_apps_test PRIVATE mrpt_rpv::io mrpt_rpv::localization nlohmann_json::nlohmann_json
    GTest::gtest_main Threads::Threads)
  target_compile_definitions(matching_apps_test PRIVATE
    RPV_SHARE_DIR="${PROJECT_SOURCE_DIR}/share"
    RPV_SLAM_POST_EXE="$<TARGET_FILE:rpv-slam-post>"
    RPV_MATCH_EXE="$<TARGET_FILE:rpv-match>"
    RPV_MERGE_EXE="$<TARGET_FILE:rpv-merge>"
    RPV_LOCALIZE_EXE="$<TARGET_FILE:rpv-localize>")
  add_dependencies(matching_apps_test rpv-slam-post rpv-match rpv-merge rpv-localize)
  rpv_set_warnings(matching_apps_test)
  gtest_discover_tests(matching_apps_test TEST_PREFIX "matching.apps." DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 120)
endif()

if(RPV_BUILD_BENCH)
  add_subdirectory(bench)
endif()
