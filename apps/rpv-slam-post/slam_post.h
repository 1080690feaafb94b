// rpv-slam-post as library calls: keyframes (a simplemap, or a rawlog run
// through MRPT's CMetricMapBuilderICP) -> occupancy grid -> vector map ->
// every output of one map. The app only parses arguments and reports.
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt_rpv/options.h>
#include <mrpt_rpv/vectorize.h>

#include <string>
#include <vector>

namespace rpv_slam_post
{
/** How grids are built and vectorized. From --config: [GRID] resolution,
 * [GRID_INSERTION] (MRPT's COccupancyGridMap2D::TInsertionOptions keys), [RPV]
 * (the vectorizer); --icp-config: MRPT's icp-slam INI ([MappingApplication],
 * [ICP]) for rawlogs. */
struct Config
{
	/** Metres per cell. Default 0.05. */
	double resolution = 0.05;
	mrpt::maps::COccupancyGridMap2D::TInsertionOptions insertion;
	mrpt_rpv::Options rpv;
	/** "" = the built-in icp-slam configuration (MRPT's
	 * icp-slam_demo_classic.ini values). */
	std::string icp_config;
};

/** Reads [GRID] and [GRID_INSERTION] (strictly: unknown keys and values that
 * do not parse are InputErrors naming the file) and [RPV] of `path`. */
void loadConfig(const std::string& path, Config& c);
/** The keys of [GRID_INSERTION]. */
const std::vector<std::string>& insertionKeys();

/** One input, read and checked. */
struct Keyframes
{
	std::string path, name;
	std::string kind;  //!< "simplemap" | "rawlog"
	mrpt::maps::CSimpleMap map;
	/** Rawlogs: entries read and the SLAM's wall-clock time. */
	size_t rawlog_entries = 0;
	double slam_ms = 0;
};

/** A simplemap as is, or a rawlog through CMetricMapBuilderICP. Throws
 * InputError for a missing, corrupt or empty input, or a rawlog the SLAM
 * makes no keyframe of. */
Keyframes readKeyframes(const std::string& path, const Config& c);

/** The grid of the keyframes' observations at their poses. */
mrpt::maps::COccupancyGridMap2D buildGrid(const mrpt::maps::CSimpleMap& sm, const Config& c);

/** What process() wrote and found. */
struct Outcome
{
	mrpt_rpv::Result result;
	double build_ms = 0, vectorize_ms = 0;
	size_t grid_width = 0, grid_height = 0;
	std::vector<std::string> written;
};

/** The files of one map in out_dir. */
std::vector<std::string> outputsOf(const std::string& out_dir, const std::string& name);

/** Builds the grid, vectorizes it and writes every output of `kf` into
 * out_dir (atomically): NAME.gridmap.gz, NAME.yaml + NAME.pgm, NAME.csv,
 * NAME.geojson, NAME.svg (with the keyframe path), NAME_path.csv, NAME.png
 * and NAME.json. */
Outcome process(
	const Keyframes& kf, const Config& c, const std::string& out_dir,
	const mrpt_rpv::ProgressCallback& progress = {});

}  // namespace rpv_slam_post
