# The libraries: mrpt_rpv (alias mrpt_rpv::mrpt_rpv, no file I/O) built from
# one folder per subsystem, and mrpt_rpv_io (alias mrpt_rpv::io, io/).
# Every subsystem folder holds include/mrpt_rpv/... (public headers), src/
# (sources and private headers) and a CMakeLists.txt that adds them to its
# library with rpv_add_subsystem(). See ARCHITECTURE.md.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

configure_file(cmake/version.h.in
  ${CMAKE_CURRENT_BINARY_DIR}/include/mrpt_rpv/version.h @ONLY)

# Adds the current folder's sources to `target`, its include/ as a public
# include directory (installed into include/), its src/ as a private one.
function(rpv_add_subsystem target)
  cmake_parse_arguments(ARG "" "" "SOURCES" ${ARGN})
  target_sources(${target} PRIVATE ${ARG_SOURCES})
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  install(DIRECTORY include/mrpt_rpv DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

add_library(mrpt_rpv)
add_library(mrpt_rpv::mrpt_rpv ALIAS mrpt_rpv)
target_include_directories(mrpt_rpv PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(mrpt_rpv PUBLIC cxx_std_17)
# mrpt::maps only: mrpt-slam pulls mrpt-vision and with it ~120 more shared
# libraries (OpenCV's highgui/videoio, Qt, ffmpeg, GStreamer), 0.25 s of
# start-up in every program. What needs it is in mrpt_rpv_localization.
target_link_libraries(mrpt_rpv
  PUBLIC mrpt::maps
  PRIVATE Threads::Threads ${OpenCV_LIBS})
target_include_directories(mrpt_rpv SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
set_target_properties(mrpt_rpv PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
rpv_set_warnings(mrpt_rpv)

# The core library, in the order of the data flow.
add_subdirectory(core)      # what every stage shares: cells, frames, evidence, rendering, tiles
add_subdirectory(paper)     # the paper's evolution: operators, selection, population
add_subdirectory(enhanced)  # beyond the paper: coverage fitness, data-driven operators, tiles, stitching
add_subdirectory(align)     # scan matching and map merging against segments
add_subdirectory(structure) # walls on shared vertices, doors, rooms, free space
add_subdirectory(maps)      # the vector map as an MRPT CMetricMap (CSegmentMap)
add_subdirectory(api)       # the one call: vectorize(), Options, Result, evaluateQuality()
# Particle-filter localization on any CMetricMap (MRPT's mrpt-slam).
add_library(mrpt_rpv_localization maps/src/localization.cpp)
add_library(mrpt_rpv::localization ALIAS mrpt_rpv_localization)
set_target_properties(mrpt_rpv_localization PROPERTIES
  EXPORT_NAME localization
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_link_libraries(mrpt_rpv_localization PUBLIC mrpt_rpv::mrpt_rpv mrpt::slam)
target_include_directories(mrpt_rpv_localization PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/core/src)
rpv_set_warnings(mrpt_rpv_localization)
# The I/O library: map loaders, vector-map readers and writers, atomic files.
add_subdirectory(io)

# --- install + package config (find_package(mrpt_rpv)) ---------------------
install(TARGETS mrpt_rpv mrpt_rpv_localization EXPORT mrpt_rpv-targets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/include/mrpt_rpv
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
