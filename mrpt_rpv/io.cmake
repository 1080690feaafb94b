# The I/O library mrpt_rpv_io (alias mrpt_rpv::io): map loaders (MRPT
# gridmaps, ROS map_server YAML, images), vector-map writers and readers
# (CSV, GeoJSON, SVG, PNG, DXF, .3Dscene, JSON report, fitness plot), atomic
# writes. The core library mrpt_rpv stays free of file I/O.
find_package(nlohmann_json 3 REQUIRED)

add_library(mrpt_rpv_io
  src/io/app_run.cpp
  src/io/atomic_file.cpp
  src/io/convert.cpp
  src/io/dxf.cpp
  src/io/frame.cpp
  src/io/image_maps.cpp
  src/io/map_loader.cpp
  src/io/options_io.cpp
  src/io/outputs.cpp
  src/io/picture.cpp
  src/io/plot.cpp
  src/io/progress_printer.cpp
  src/io/report.cpp
  src/io/scene.cpp
  src/io/segments_io.cpp
)
add_library(mrpt_rpv::io ALIAS mrpt_rpv_io)
set_target_properties(mrpt_rpv_io PROPERTIES
  EXPORT_NAME io
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_compile_features(mrpt_rpv_io PUBLIC cxx_std_17)
target_link_libraries(mrpt_rpv_io
  PUBLIC mrpt_rpv::mrpt_rpv
  PRIVATE ${OpenCV_LIBS})
# nlohmann-json is header-only and stays out of the public headers: take its
# include path only, so that the link interface (exported for static builds,
# from the build tree and the install) does not name its target and
# consumers need not find it.
target_include_directories(mrpt_rpv_io SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS}
  $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>)
rpv_set_warnings(mrpt_rpv_io)

install(TARGETS mrpt_rpv_io EXPORT mrpt_rpv-targets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
