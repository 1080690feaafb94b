# The library mrpt_rpv (target mrpt_rpv::mrpt_rpv).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

configure_file(cmake/version.h.in
  ${CMAKE_CURRENT_BINARY_DIR}/include/mrpt_rpv/version.h @ONLY)

add_library(mrpt_rpv
  src/coverage.cpp
  src/distance.cpp
  src/enhanced.cpp
  src/enhanced_ops.cpp
  src/evolution.cpp
  src/geometry.cpp
  src/metrics.cpp
  src/operators.cpp
  src/options.cpp
  src/raster.cpp
  src/result.cpp
  src/selection.cpp
  src/target.cpp
  src/vectorize.cpp
)
add_library(mrpt_rpv::mrpt_rpv ALIAS mrpt_rpv)
target_include_directories(mrpt_rpv PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(mrpt_rpv PUBLIC cxx_std_17)
target_link_libraries(mrpt_rpv
  PUBLIC mrpt::maps mrpt::slam
  PRIVATE Threads::Threads ${OpenCV_LIBS})
target_include_directories(mrpt_rpv SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
set_target_properties(mrpt_rpv PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
rpv_set_warnings(mrpt_rpv)

# Scan matching and map merging against segments: part of the core
# library (no file I/O), in their own files.
include(${CMAKE_CURRENT_SOURCE_DIR}/matching.cmake OPTIONAL)

# The I/O library (map loaders, vector-map readers and writers), kept out of
# the core: target mrpt_rpv_io, alias mrpt_rpv::io.
include(${CMAKE_CURRENT_SOURCE_DIR}/io.cmake OPTIONAL)

# --- install + package config (find_package(mrpt_rpv)) ---------------------
install(TARGETS mrpt_rpv EXPORT mrpt_rpv-targets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/mrpt_rpv ${CMAKE_CURRENT_BINARY_DIR}/include/mrpt_rpv
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(RPV_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mrpt_rpv)
install(EXPORT mrpt_rpv-targets NAMESPACE mrpt_rpv:: DESTINATION ${RPV_CMAKE_DIR})
configure_package_config_file(cmake/mrpt_rpv-config.cmake.in
  ${PROJECT_BINARY_DIR}/mrpt_rpv-config.cmake
  INSTALL_DESTINATION ${RPV_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mrpt_rpv-config-version.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/mrpt_rpv-config.cmake
  ${PROJECT_BINARY_DIR}/mrpt_rpv-config-version.cmake
  DESTINATION ${RPV_CMAKE_DIR})
# Build-tree use: -Dmrpt_rpv_DIR=<build dir>.
export(EXPORT mrpt_rpv-targets NAMESPACE mrpt_rpv::
  FILE ${PROJECT_BINARY_DIR}/mrpt_rpv-targets.cmake)
