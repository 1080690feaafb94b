# rpv-match: scans aligned against a vector map (see README.md). Also builds
# rpv_app_support, the helpers rpv-merge and rpv-slam-post share with it.
find_package(mrpt-tclap REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(rpv_app_support STATIC app_support.cpp)
target_include_directories(rpv_app_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rpv_app_support PUBLIC mrpt_rpv::io mrpt::tclap nlohmann_json::nlohmann_json)
rpv_set_warnings(rpv_app_support)

add_executable(rpv-match main.cpp)
target_link_libraries(rpv-match PRIVATE rpv_app_support)
rpv_set_warnings(rpv-match)
install(TARGETS rpv-match RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
