# The apps run as subprocesses (only when they are built).
if(NOT TARGET rpv-convert)
  return()
endif()
find_package(nlohmann_json 3 REQUIRED)
add_executable(rpv_convert_test rpv_convert_test.cpp)
target_link_libraries(rpv_convert_test PRIVATE mrpt_rpv::io nlohmann_json::nlohmann_json
  ${OpenCV_LIBS} GTest::gtest_main Threads::Threads)
target_include_directories(rpv_convert_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_include_directories(rpv_convert_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(rpv_convert_test PRIVATE
  RPV_SHARE_DIR="${PROJECT_SOURCE_DIR}/share"
  RPV_CONVERT_EXE="$<TARGET_FILE:rpv-convert>")
add_dependencies(rpv_convert_test rpv-convert)
rpv_set_warnings(rpv_convert_test)
gtest_discover_tests(rpv_convert_test TEST_PREFIX "apps." DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 120)
