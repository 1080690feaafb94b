# The apps: apps/common (what they share, a private static library) and one
# folder per app, each with its own CMakeLists.txt and README.md.
add_subdirectory(common)
add_subdirectory(rpv-convert)
add_subdirectory(rpv-match)
add_subdirectory(rpv-localize)
add_subdirectory(rpv-merge)
add_subdirectory(rpv-slam-post)
