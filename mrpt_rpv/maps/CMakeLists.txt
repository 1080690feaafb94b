# maps: the vector map as an MRPT metric map (CSegmentMap: CICP matching,
# the particle filters' likelihood field, CMultiMetricMap, serialization,
# registration with MRPT's class and map registries).
# ParticleLocalizer (src/localization.cpp, header localization.h) is built
# into mrpt_rpv_localization (mrpt_rpv/CMakeLists.txt): it needs mrpt-slam.
rpv_add_subsystem(mrpt_rpv SOURCES
  src/segment_map.cpp
  src/segment_map_options.cpp
)
