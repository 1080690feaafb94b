# rpv-bench-matching: the scan-matching and map-merging benchmark of issue 6
# (our matcher vs MRPT's CICP, our aligner vs CGridMapAligner, same run).
# Built only with RPV_BUILD_BENCH; never run as a test.
find_package(mrpt-tclap REQUIRED)
add_executable(rpv-bench-matching
  main.cpp
  bench_util.cpp
  scan_bench.cpp
  merge_bench.cpp
)
target_link_libraries(rpv-bench-matching PRIVATE mrpt_rpv::io mrpt::slam mrpt::tclap)
target_compile_definitions(rpv-bench-matching PRIVATE
  RPV_SHARE_DIR="${PROJECT_SOURCE_DIR}/share")
rpv_set_warnings(rpv-bench-matching)
