# A tiny project that uses mrpt_rpv as any user would: find_package + link.
cmake_minimum_required(VERSION 3.16)
project(rpv_consumer CXX)
find_package(mrpt_rpv 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE mrpt_rpv::mrpt_rpv)
