# Measurement tooling: synthetic maps with ground truth (always: the tests
# need them) and the quality benchmark (only with RPV_BUILD_BENCH).

# rpv_synth: floor plans, simulated mapping, ground-truth metrics, map files.
add_library(rpv_synth STATIC
  synth.cpp
  gt_metrics.cpp
  map_io.cpp
)
target_include_directories(rpv_synth PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rpv_synth PUBLIC mrpt::maps mrpt::obs mrpt::img)
rpv_set_warnings(rpv_synth)

add_executable(synth_test synth_test.cpp)
target_link_libraries(synth_test PRIVATE rpv_synth mrpt_rpv::mrpt_rpv GTest::gtest_main)
rpv_set_warnings(synth_test)
gtest_discover_tests(synth_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

if(RPV_BUILD_BENCH)
  find_package(mrpt-tclap REQUIRED)

  add_executable(rpv-synth rpv-synth.cpp)
  target_link_libraries(rpv-synth PRIVATE rpv_synth mrpt_rpv::mrpt_rpv mrpt::tclap)
  rpv_set_warnings(rpv-synth)

  add_executable(rpv-bench-quality
    bench_quality.cpp
    peers.cpp
    plot.cpp
  )
  target_link_libraries(rpv-bench-quality PRIVATE
    rpv_synth mrpt_rpv::mrpt_rpv mrpt::tclap ${OpenCV_LIBS})
  target_include_directories(rpv-bench-quality SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  rpv_set_warnings(rpv-bench-quality)
endif()

# rpv_structure: ground truth for the structure stage (wall graph, doors,
# rooms), its metrics and the morphological room segmentation baseline.
add_library(rpv_structure STATIC
  structure_gt.cpp
  structure_route.cpp
  structure_plans.cpp
  structure_io.cpp
  rmf_reader.cpp
  structure_metrics.cpp
  room_baseline.cpp
  real_rooms.cpp
)
target_include_directories(rpv_structure PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(rpv_structure SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(rpv_structure PUBLIC rpv_synth mrpt::containers ${OpenCV_LIBS})
rpv_set_warnings(rpv_structure)

add_executable(structure_gt_test structure_gt_test.cpp)
target_link_libraries(structure_gt_test PRIVATE rpv_structure GTest::gtest_main)
target_compile_definitions(structure_gt_test PRIVATE
  RPV_BENCH_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  RPV_SHARED_RMF_DIR="${PROJECT_SOURCE_DIR}/../shared/maps/rmf")
rpv_set_warnings(structure_gt_test)
gtest_discover_tests(structure_gt_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

# Our OpenRMF writer read back by the reader of rmf_demos' buildings.
add_executable(rmf_export_test rmf_export_test.cpp)
target_link_libraries(rmf_export_test PRIVATE rpv_structure mrpt_rpv::io GTest::gtest_main)
target_compile_definitions(rmf_export_test PRIVATE
  RPV_BENCH_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  RPV_SHARE_DIR="${PROJECT_SOURCE_DIR}/share")
rpv_set_warnings(rmf_export_test)
gtest_discover_tests(rmf_export_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)

if(RPV_BUILD_BENCH)
  add_executable(rpv-bench-structure bench_structure.cpp structure_picture.cpp)
  target_link_libraries(rpv-bench-structure PRIVATE rpv_structure mrpt_rpv::mrpt_rpv mrpt::tclap)
  rpv_set_warnings(rpv-bench-structure)

  add_executable(rpv-bench-exports bench_exports.cpp)
  target_link_libraries(rpv-bench-exports PRIVATE mrpt_rpv::io mrpt::tclap)
  rpv_set_warnings(rpv-bench-exports)

  add_executable(rpv-structure-data rpv-structure-data.cpp)
  target_link_libraries(rpv-structure-data PRIVATE rpv_structure mrpt_rpv::mrpt_rpv mrpt::tclap)
  rpv_set_warnings(rpv-structure-data)
endif()
