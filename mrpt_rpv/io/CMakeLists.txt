# The I/O library mrpt_rpv_io (alias mrpt_rpv::io): map loaders (MRPT
# gridmaps, ROS map_server YAML, images), vector-map writers and readers
# (CSV, GeoJSON, SVG, PNG, DXF, .3Dscene, JSON report, fitness plot; Gazebo
# SDF worlds, OpenRMF buildings, Nav2 zones and route graphs), atomic
# writes. The core library mrpt_rpv stays free of file I/O.
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)

add_library(mrpt_rpv_io)
rpv_add_subsystem(mrpt_rpv_io SOURCES
  src/atomic_file.cpp
  src/child_probe.cpp
  src/convert.cpp
  src/dxf.cpp
  src/errors.cpp
  src/export_options.cpp
  src/file_bytes.cpp
  src/file_checks.cpp
  src/frame.cpp
  src/image_maps.cpp
  src/keyframe_checks.cpp
  src/keyframes.cpp
  src/map_loader.cpp
  src/mrpt_objects.cpp
  src/nav2.cpp
  src/options_io.cpp
  src/outputs.cpp
  src/overlay.cpp
  src/picture.cpp
  src/plot.cpp
  src/progress_printer.cpp
  src/report.cpp
  src/rmf_building.cpp
  src/scene.cpp
  src/sdf_world.cpp
  src/segment_map_file.cpp
  src/segments_io.cpp
  src/structure_out.cpp
  src/yaml_scan.cpp
)
add_library(mrpt_rpv::io ALIAS mrpt_rpv_io)
set_target_properties(mrpt_rpv_io PROPERTIES
  EXPORT_NAME io
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_compile_features(mrpt_rpv_io PUBLIC cxx_std_17)
target_link_libraries(mrpt_rpv_io
  PUBLIC mrpt_rpv::mrpt_rpv
  PRIVATE ${OpenCV_LIBS} ${ZLIB_LIBRARIES})
# nlohmann-json is header-only and stays out of the public headers: take its
# include path only, so that the link interface (exported for static builds,
# from the build tree and the install) does not name its target and
# consumers need not find it.
target_include_directories(mrpt_rpv_io SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS} ${ZLIB_INCLUDE_DIRS}
  $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>)
# The strict INI helpers of the option structs (private to the libraries).
target_include_directories(mrpt_rpv_io PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../core/src)
rpv_set_warnings(mrpt_rpv_io)

install(TARGETS mrpt_rpv_io EXPORT mrpt_rpv-targets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
