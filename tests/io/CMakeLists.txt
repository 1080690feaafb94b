# Tests of the I/O library: every loader and writer, outputs parsed back.
find_package(nlohmann_json 3 REQUIRED)

set(RPV_IO_TESTS
  atomic_file_test
  convert_test
  map_loader_test
  outputs_test
  ros_yaml_test
  segments_io_test
)
foreach(t ${RPV_IO_TESTS})
  add_executable(io_${t} ${t}.cpp)
  target_link_libraries(io_${t} PRIVATE mrpt_rpv::io nlohmann_json::nlohmann_json
    ${OpenCV_LIBS} GTest::gtest_main Threads::Threads)
  target_include_directories(io_${t} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_include_directories(io_${t} SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_compile_definitions(io_${t} PRIVATE RPV_SHARE_DIR="${PROJECT_SOURCE_DIR}/share")
  rpv_set_warnings(io_${t})
  gtest_discover_tests(io_${t} TEST_PREFIX "io." DISCOVERY_TIMEOUT 60)
endforeach()
