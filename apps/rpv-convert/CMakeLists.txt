# rpv-convert: map files -> vector maps (see README.md).
find_package(mrpt-tclap REQUIRED)
add_executable(rpv-convert main.cpp)
target_link_libraries(rpv-convert PRIVATE mrpt_rpv::io mrpt::tclap)
rpv_set_warnings(rpv-convert)
install(TARGETS rpv-convert RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
