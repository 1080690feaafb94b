# Issue 7: the library API under misuse, and faults (full disk, vanishing
# output folder, signals, kill -9) during runs of the apps. See README.md.
add_executable(misuse_test misuse_test.cpp)
target_link_libraries(misuse_test PRIVATE mrpt_rpv::mrpt_rpv GTest::gtest_main Threads::Threads)
target_include_directories(misuse_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(misuse_test PRIVATE RPV_SHARE_DIR="${PROJECT_SOURCE_DIR}/share")
rpv_set_warnings(misuse_test)
gtest_discover_tests(misuse_test TEST_PREFIX "misuse." DISCOVERY_TIMEOUT 60)

# The apps as subprocesses (only when they are built).
if(NOT (TARGET rpv-convert AND TARGET rpv-slam-post AND TARGET rpv-merge))
  return()
endif()
find_package(nlohmann_json 3 REQUIRED)
# fsync() failing with EIO, preloaded into an app (LD_PRELOAD).
add_library(rpv_fsync_eio MODULE fsync_eio.cpp)
add_executable(faults_test faults_test.cpp)
target_link_libraries(faults_test PRIVATE mrpt_rpv::io nlohmann_json::nlohmann_json
  ${OpenCV_LIBS} GTest::gtest_main Threads::Threads)
target_include_directories(faults_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_include_directories(faults_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(faults_test PRIVATE
  RPV_SHARE_DIR="${PROJECT_SOURCE_DIR}/share"
  RPV_CONVERT_EXE="$<TARGET_FILE:rpv-convert>"
  RPV_SLAM_POST_EXE="$<TARGET_FILE:rpv-slam-post>"
  RPV_MERGE_EXE="$<TARGET_FILE:rpv-merge>"
  RPV_FSYNC_EIO="$<TARGET_FILE:rpv_fsync_eio>")
add_dependencies(faults_test rpv-convert rpv-slam-post rpv-merge rpv_fsync_eio)
rpv_set_warnings(faults_test)
gtest_discover_tests(faults_test TEST_PREFIX "faults." DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120)
