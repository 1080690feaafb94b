# rpv-localize: MRPT's particle filter on a vector map (see README.md).
add_executable(rpv-localize main.cpp)
target_link_libraries(rpv-localize PRIVATE rpv_app_common mrpt_rpv::localization)
rpv_set_warnings(rpv-localize)
install(TARGETS rpv-localize RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
