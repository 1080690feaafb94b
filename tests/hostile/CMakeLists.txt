# Issue 12: the apps against a hostile but realistic user (crafted rawlogs,
# simplemaps, gridmaps, YAML, images, INI, CSV/GeoJSON, odd paths, signals),
# black-box: each app runs as a child process with a memory cap and a
# timeout, on inputs the tests generate. See README.md.
if(NOT (TARGET rpv-convert AND TARGET rpv-slam-post AND TARGET rpv-match AND TARGET rpv-merge AND TARGET rpv-localize))
  return()
endif()
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(mrpt-obs 2.5 REQUIRED)
find_package(mrpt-maps 2.5 REQUIRED)

# Input generators and the child-process harness: MRPT, OpenCV and zlib
# only, no mrpt_rpv header (the suite sees the apps as a user does).
add_library(rpv_hostile_support STATIC hostile_util.cpp hostile_inputs.cpp)
target_link_libraries(rpv_hostile_support PUBLIC mrpt::maps mrpt::obs ${OpenCV_LIBS} ZLIB::ZLIB
  nlohmann_json::nlohmann_json GTest::gtest Threads::Threads)
target_include_directories(rpv_hostile_support SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(rpv_hostile_support PRIVATE
  RPV_CONVERT_EXE="$<TARGET_FILE:rpv-convert>"
  RPV_SLAM_POST_EXE="$<TARGET_FILE:rpv-slam-post>"
  RPV_MATCH_EXE="$<TARGET_FILE:rpv-match>"
  RPV_MERGE_EXE="$<TARGET_FILE:rpv-merge>"
  RPV_LOCALIZE_EXE="$<TARGET_FILE:rpv-localize>")
rpv_set_warnings(rpv_hostile_support)

add_executable(hostile_test hostile_test.cpp hostile_class_test.cpp)
target_link_libraries(hostile_test PRIVATE rpv_hostile_support GTest::gtest_main)
add_dependencies(hostile_test rpv-convert rpv-slam-post rpv-match rpv-merge rpv-localize)
rpv_set_warnings(hostile_test)
gtest_discover_tests(hostile_test DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS hostile TIMEOUT 120)

# Writes the crafted inputs into a folder, to reproduce a case by hand.
add_executable(rpv-hostile-gen hostile_gen.cpp)
target_link_libraries(rpv-hostile-gen PRIVATE rpv_hostile_support)
rpv_set_warnings(rpv-hostile-gen)
