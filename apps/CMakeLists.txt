# One folder per app, each with its own CMakeLists.txt and README.md.
file(GLOB rpv_app_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/rpv-*)
foreach(dir ${rpv_app_dirs})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
