// rpv_synth: the map and segment files of the benchmarks. A minimal private
// loader/writer until the project's mrpt_rpv::io library exists; swap these
// calls for it then.
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TSegment2D.h>

#include <string>
#include <vector>

namespace rpv_synth
{
/** Loads a ROS map_server YAML (.yaml/.yml, MRPT's loader: MRPT frame) or a
 * serialized COccupancyGridMap2D (anything else, gzip or plain). Throws
 * std::runtime_error naming the file. */
mrpt::maps::COccupancyGridMap2D loadGridMap(const std::string& path);

/** The path without .yaml/.yml/.gridmap.gz/.gridmap/.pgm (the NAME of
 * NAME.gt.csv). */
std::string mapStem(const std::string& path);
/** The file name of mapStem(path). */
std::string mapName(const std::string& path);

/** Writes a serialized COccupancyGridMap2D, gzip-compressed. */
void saveGridmapGz(
	const mrpt::maps::COccupancyGridMap2D& grid, const std::string& path);

/** Writes YAML + PGM for ROS map_server with mode: scale: grey =
 * round(255 (1 - p_occ)), first image row = max y, negate: 0,
 * occupied_thresh: 0.65, free_thresh: 0.196, origin = (x_min, y_min, 0). The
 * PGM is named like the YAML with .pgm. */
void saveRosMap(
	const mrpt::maps::COccupancyGridMap2D& grid, const std::string& yaml_path);

/** CSV `x1,y1,x2,y2` in metres with a header line. */
void writeSegmentsCsv(
	const std::vector<mrpt::math::TSegment2D>& segments,
	const std::string& path);
/** Reads `x1,y1,x2,y2` lines (metres); blank lines, `#` lines and a
 * non-numeric first line (a header) are skipped. Throws
 * std::runtime_error("file:line: ...") on a malformed line. */
std::vector<mrpt::math::TSegment2D> readSegmentsCsv(const std::string& path);

/** Writes `content` to path + ".tmp" and renames it over `path`. */
void writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace rpv_synth
