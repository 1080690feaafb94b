// The headers most of mrpt_rpv's sources include, precompiled once per kind
// of target (libraries, executables, tests: see rpv_use_pch() in the top
// CMakeLists.txt). Parsing MRPT's map headers and nlohmann-json costs 4-8 s
// per translation unit; a precompiled header loads in a fraction of that.
// Build-time only: never installed, never included by a source. Each source
// still includes what it uses (the RPV_PCH=OFF build and the consumer test
// check that).
#pragma once
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt/math/TSegment2D.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/serialization/CArchive.h>
#include <nlohmann/json.hpp>
