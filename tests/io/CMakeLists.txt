# Tests of the I/O library: every loader and writer, outputs parsed back.
find_package(nlohmann_json 3 REQUIRED)

set(RPV_IO_TESTS
  atomic_file_test
  convert_test
  file_checks_test
  keyframes_test
  limits_test
  map_loader_test
  outputs_test
  ros_yaml_test
  segment_map_file_test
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

# The files of other tools, read back by the readers of those tools:
# SDFormat (libsdformat-dev) and yaml-cpp (libyaml-cpp-dev), both installed
# by share/scripts/setup.sh.
find_package(sdformat12 REQUIRED)
find_package(yaml-cpp REQUIRED)
add_executable(io_exports_test exports_test.cpp)
target_link_libraries(io_exports_test PRIVATE mrpt_rpv::io nlohmann_json::nlohmann_json
  sdformat12::sdformat12 yaml-cpp GTest::gtest_main Threads::Threads)
target_include_directories(io_exports_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(io_exports_test PRIVATE RPV_SHARE_DIR="${PROJECT_SOURCE_DIR}/share")
rpv_set_warnings(io_exports_test)
gtest_discover_tests(io_exports_test TEST_PREFIX "io." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# find_package(mrpt_rpv) from the build tree gives mrpt_rpv::io too.
add_test(NAME io.consumer_build_tree
  COMMAND sh -c "rm -rf \"$1\" && cmake -S \"$2\" -B \"$1\" -DCMAKE_BUILD_TYPE=Release -Dmrpt_rpv_DIR=\"$3\" >/dev/null && cmake --build \"$1\" >/dev/null && \"$1/io_consumer\" \"$4\" \"$1/x.csv\""
    sh ${CMAKE_CURRENT_BINARY_DIR}/consumer ${CMAKE_CURRENT_SOURCE_DIR}/consumer ${PROJECT_BINARY_DIR}
    ${PROJECT_SOURCE_DIR}/share/maps/lse_arena.yaml)
set_tests_properties(io.consumer_build_tree PROPERTIES TIMEOUT 300)
