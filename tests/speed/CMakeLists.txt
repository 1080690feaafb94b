# Speed benchmarks (issue "Speed"): Google Benchmark micro-benchmarks and a
# whole-run bench app. Built with -DRPV_BUILD_BENCH=ON, never run as tests.
if(NOT RPV_BUILD_BENCH)
  return()
endif()
find_package(benchmark REQUIRED)

add_library(rpv_speed_common STATIC speed_common.cpp)
target_link_libraries(rpv_speed_common PUBLIC mrpt_rpv::io ${OpenCV_LIBS})
target_include_directories(rpv_speed_common SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(rpv_speed_common PUBLIC RPV_SHARE_DIR="${PROJECT_SOURCE_DIR}/share"
  RPV_DEV_MAPS_DIR="${PROJECT_SOURCE_DIR}/../shared/maps")
rpv_set_warnings(rpv_speed_common)

add_executable(rpv-bench-micro bench_micro.cpp)
target_link_libraries(rpv-bench-micro PRIVATE rpv_speed_common benchmark::benchmark)
rpv_set_warnings(rpv-bench-micro)

add_executable(rpv-bench-speed bench_speed.cpp)
target_link_libraries(rpv-bench-speed PRIVATE rpv_speed_common Threads::Threads)
rpv_set_warnings(rpv-bench-speed)
