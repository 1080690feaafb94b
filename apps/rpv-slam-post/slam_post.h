// rpv-slam-post as library calls: keyframes (a simplemap, or a rawlog run
// through MRPT's CMetricMapBuilderICP) -> occupancy grid -> vector map ->
// every output of one map. The app only parses arguments and reports.
//
// Every stage checks the stop flag (rpv_apps::stopRequested()): the ICP-SLAM
// over a rawlog, the grid insertion and the vectorization end early and the
// best result so far goes on to the outputs.
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt_rpv/io/export_options.h>
#include <mrpt_rpv/io/map_loader.h>
#include <mrpt_rpv/options.h>
#include <mrpt_rpv/structure/structure.h>
#include <mrpt_rpv/vectorize.h>

#include <cstdint>
#include <optional>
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
	/** Where `resolution` comes from, for messages: "--resolution",
	 * "<ini> [GRID] resolution" or "the default resolution". */
	std::string resolution_source = "the default resolution";
	/** The largest grid accepted, cells (--max-cells). */
	uint64_t max_cells = mrpt_rpv::io::kDefaultMaxCells;
	mrpt::maps::COccupancyGridMap2D::TInsertionOptions insertion;
	mrpt_rpv::Options rpv;
	/** [STRUCTURE]; used unless `structure` is false (--no-structure). */
	mrpt_rpv::StructureOptions structure_options;
	bool structure = true;
	/** [EXPORT]: the SDF, OpenRMF and Nav2 writers' options. */
	mrpt_rpv::io::ExportOptions export_options;
	/** --formats: extensions written beside the standard set (no dot), e.g.
	 * "sdf", "building.yaml"; checked by checkExtraFormats(). */
	std::vector<std::string> extra_formats;
	/** "" = the built-in icp-slam configuration (MRPT's
	 * icp-slam_demo_classic.ini values). */
	std::string icp_config;
	/** The text of icp_config, read and checked once (checkIcpConfig()). */
	std::string icp_text;
	/** Rawlogs: read a damaged one up to its last complete entry. */
	bool accept_truncated = false;
};

/** Reads [GRID] and [GRID_INSERTION] (strictly: unknown keys, values that do
 * not parse or are out of range, keys given twice are InputErrors naming the
 * file and the key) and [RPV] of `path`. */
void loadConfig(const std::string& path, Config& c);
/** The keys of [GRID_INSERTION]. */
const std::vector<std::string>& insertionKeys();

/** Reads MRPT's icp-slam INI `path` into c.icp_config / c.icp_text after
 * checking it: a regular file, a [MappingApplication] section, no key twice,
 * no unclosed $env{, every value of [ICP] and [MappingApplication] a
 * number, true/false or (ICP_algorithm, ...) a name. Throws InputError
 * naming the file and the problem in one line. */
void loadIcpConfig(const std::string& path, Config& c);

/** One input, read and checked. */
struct Keyframes
{
	std::string path, name;
	std::string kind;  //!< "simplemap" | "rawlog"
	mrpt::maps::CSimpleMap map;
	/** Rawlogs: entries read and the SLAM's wall-clock time. */
	size_t rawlog_entries = 0;
	double slam_ms = 0;
	/** Rawlogs: the SLAM ended early on a stop signal. */
	bool slam_interrupted = false;
};

/** "NAME" of "dir/NAME.simplemap.gz" (the outputs' base name). */
std::string nameOf(const std::string& path);

/** A simplemap as is, or a rawlog through CMetricMapBuilderICP (which stops
 * at the first stop signal: the keyframes so far). Throws InputError for a
 * missing, corrupt or empty input, a rawlog the SLAM makes no keyframe of
 * (unless stopped), or keyframes whose grid would exceed c.max_cells. */
Keyframes readKeyframes(const std::string& path, const Config& c);

/** Whether some keyframe holds a 2D laser scan. */
bool hasScans(const mrpt::maps::CSimpleMap& sm);

/** Throws InputError ("<file>: the grid would need N cells ...") if the grid
 * of the keyframes' scans, as MRPT's insertion would grow it (scan origins
 * +- maxDistanceInsertion, its margins), exceeds c.max_cells -- before
 * anything of that size is allocated. */
void checkGridSize(const std::string& path, const mrpt::maps::CSimpleMap& sm, const Config& c);

/** The grid of the keyframes' observations at their poses; after a stop
 * signal, at most half a second more of insertion. */
mrpt::maps::COccupancyGridMap2D buildGrid(const mrpt::maps::CSimpleMap& sm, const Config& c);

/** What process() wrote and found. */
struct Outcome
{
	mrpt_rpv::Result result;
	std::optional<mrpt_rpv::Structure> structure;
	double build_ms = 0, vectorize_ms = 0, structure_ms = 0;
	size_t grid_width = 0, grid_height = 0;
	std::vector<std::string> written;
};

/** The files of one map in out_dir: the standard set, then one per extra
 * format (NAME.EXT). */
std::vector<std::string> outputsOf(
	const std::string& out_dir, const std::string& name, const std::vector<std::string>& extra_formats = {});

/** Throws InputError for an extra format that is no output format of
 * rpv-convert, one of the standard set's (written anyway), given twice, or
 * that needs the structure stage when it is off. */
void checkExtraFormats(const std::vector<std::string>& extra_formats, bool structure);

/** Builds the grid, vectorizes it and writes every output of `kf` into
 * out_dir (atomically): NAME.gridmap.gz, NAME.yaml + NAME.pgm, NAME.csv,
 * NAME.geojson, NAME.svg (with the keyframe path), NAME_path.csv, NAME.png
 * and NAME.json, then the extra formats (io::writeOutput()). */
Outcome process(
	const Keyframes& kf, const Config& c, const std::string& out_dir,
	const mrpt_rpv::ProgressCallback& progress = {});

}  // namespace rpv_slam_post
