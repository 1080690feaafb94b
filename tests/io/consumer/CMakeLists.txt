# A user project of the I/O library: find_package(mrpt_rpv) + mrpt_rpv::io.
cmake_minimum_required(VERSION 3.16)
project(rpv_io_consumer CXX)
find_package(mrpt_rpv 0.1 REQUIRED)
add_executable(io_consumer main.cpp)
target_link_libraries(io_consumer PRIVATE mrpt_rpv::io)
