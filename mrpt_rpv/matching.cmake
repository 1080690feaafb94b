# Scan matching and map merging against segments (issue 6): part of the core
# library, no file I/O. Included by mrpt_rpv/CMakeLists.txt.
target_sources(mrpt_rpv PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}/src/matching.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/matching_index.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/matching_options.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/merging.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/merging_options.cpp
)
