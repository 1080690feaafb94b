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
