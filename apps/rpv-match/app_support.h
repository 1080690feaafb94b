// What rpv-match, rpv-merge and rpv-slam-post share: vector maps from vector
// files or vectorized grid maps, simplemaps and rawlogs with clear errors,
// overlay pictures (PNG, SVG), JSON files, the command line's conventions.
// Everything reading or writing files throws mrpt_rpv::io::InputError /
// OutputError ("<file>: <problem>"). (Candidates for mrpt_rpv::io.)
#pragma once

#include <mrpt/3rdparty/tclap/CmdLine.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/math/TPose2D.h>
#include <mrpt/math/TSegment2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CRawlog.h>
#include <mrpt_rpv/io/map_loader.h>
#include <mrpt_rpv/matching.h>
#include <mrpt_rpv/merging.h>
#include <mrpt_rpv/options.h>
#include <mrpt_rpv/result.h>
#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rpv_apps
{
using mrpt::math::TPoint2D;
using mrpt::math::TPose2D;
using mrpt::math::TSegment2D;

/** Exit codes of the apps. */
constexpr int kOk = 0, kFailure = 1, kBadInput = 2, kNoOverlap = 3;

// --- command line -------------------------------------------------------------

/** TCLAP output: --help on stdout with an epilogue; a short error on stderr
 * (the app then exits with kBadInput). */
class CliOutput : public TCLAP::StdOutput
{
   public:
	CliOutput(std::string tool, std::string epilogue)
		: m_tool(std::move(tool)), m_epilogue(std::move(epilogue))
	{
	}
	bool failed = false;
	void usage(TCLAP::CmdLineInterface& c) override;
	void failure(TCLAP::CmdLineInterface& c, TCLAP::ArgException& e) override;

   private:
	std::string m_tool, m_epilogue;
};

/** "<ours> (<MRPT version>)". */
std::string versionText();

/** Parses "X,Y,PHI" (metres, metres, degrees) as given to `flag`; throws
 * InputError naming the flag. */
TPose2D parsePose(const std::string& text, const std::string& flag);

/** Lower-case check of a path's ending. */
bool endsWith(const std::string& path, const std::string& ending);

// --- options -------------------------------------------------------------------

/** The sections of one INI file: [RPV] (vectorizer), [MATCH] (matcher),
 * [MERGE] (merging; its refinement reads [MERGE_MATCH]). Each pointer may be
 * null (section not used). Unknown keys or bad values throw InputError naming
 * the file; a missing section keeps the defaults. */
void loadConfig(
	const std::string& path, mrpt_rpv::Options* rpv, mrpt_rpv::MatchOptions* match,
	mrpt_rpv::MergeOptions* merge, std::vector<std::string>* warnings = nullptr);

/** A complete INI text of the given options, one [section] each. */
std::string iniText(const std::vector<std::pair<const mrpt::config::CLoadableOptions*, std::string>>& sections);

// --- inputs --------------------------------------------------------------------

/** A map as rpv-match and rpv-merge take it: a vector file (CSV or GeoJSON as
 * rpv-convert writes them) or a grid map file vectorized first. */
struct VectorMap
{
	std::string path;
	std::string kind;  //!< "csv", "geojson" or the grid's format (e.g. "ros-yaml")
	std::vector<TSegment2D> segments;
	/** Grid inputs: the grid and what vectorize() returned. */
	std::shared_ptr<mrpt_rpv::io::LoadedMap> grid;
	std::optional<mrpt_rpv::Result> result;
};

/** .csv / .geojson / .json by extension. */
bool isVectorFile(const std::string& path);

/** Loads a vector file or a grid map (vectorized with `rpv`; plain images
 * need lo.resolution). Throws InputError: missing, unreadable or corrupt
 * file, no segments. */
VectorMap loadVectorMap(
	const std::string& path, const mrpt_rpv::Options& rpv, const mrpt_rpv::io::LoadOptions& lo = {});

/** .simplemap / .simplemap.gz / .rawlog / .rawlog.gz by name. */
enum class KeyframeSource
{
	SimpleMap,
	Rawlog,
};
/** Throws InputError naming the file and the expected extensions. */
KeyframeSource keyframeSourceOf(const std::string& path);

/** A simplemap; InputError for a missing, corrupt or empty one. */
mrpt::maps::CSimpleMap loadSimpleMap(const std::string& path);

/** A rawlog; InputError for a missing, corrupt or empty one. */
mrpt::obs::CRawlog loadRawlog(const std::string& path);

/** One keyframe or rawlog scan: where it was taken (simplemaps) or the
 * odometry since the previous one (rawlogs). */
struct ScanRecord
{
	size_t index = 0;  //!< keyframe index / rawlog entry
	mrpt::obs::CObservation2DRangeScan::Ptr scan;
	TPose2D pose{0, 0, 0};	//!< simplemap: the stored pose
	TPose2D odometry{0, 0, 0};	//!< rawlog: odometry increment since the last scan
	double timestamp = 0;  //!< seconds (MRPT time as double), 0 if none
};

/** The first 2D scan of every keyframe that has one. */
std::vector<ScanRecord> simpleMapScans(const mrpt::maps::CSimpleMap& sm);
/** Every 2D scan of a rawlog (either format) with the odometry (actions or
 * CObservationOdometry) accumulated since the previous scan. */
std::vector<ScanRecord> rawlogScans(const mrpt::obs::CRawlog& rl);

/** Keyframe poses of a simplemap (mean, 2D). */
std::vector<TPose2D> keyframePath(const mrpt::maps::CSimpleMap& sm);

// --- outputs -------------------------------------------------------------------

/** Drawable things, in the map frame (metres). */
struct Overlay
{
	struct Lines
	{
		std::vector<TSegment2D> segments;
		std::string color = "#e62828";	//!< "#rrggbb"
		double width_px = 1.5;
		std::string label;
	};
	struct Path
	{
		std::vector<TPoint2D> points;
		std::string color = "#1f5fd0";
		double width_px = 1.5;
		bool markers = true;  //!< a dot at every point
		std::string label;
	};
	struct Dots
	{
		std::vector<TPoint2D> points;
		std::string color = "#00a000";
		double radius_px = 1;
	};
	/** Drawn under everything (optional). */
	const mrpt::maps::COccupancyGridMap2D* grid = nullptr;
	std::vector<Lines> lines;
	std::vector<Path> paths;
	std::vector<Dots> dots;
	std::string title;
};

/** Writes `overlay` as PNG (.png) or SVG (.svg, without the grid), by
 * extension, atomically. */
void writeOverlay(const std::string& path, const Overlay& overlay);
/** Throws InputError unless `path` ends in .png or .svg. */
void checkPicturePath(const std::string& path);

/** Writes JSON (indented), atomically. */
void writeJson(const std::string& path, const nlohmann::json& j);

/** Vector outputs by extension: .csv / .geojson (io's writers, atomic) or
 * .svg (an Overlay of the segments). */
void writeVectorMap(
	const std::string& path, const std::vector<TSegment2D>& segments,
	const std::map<std::string, std::string>& meta, const Overlay* svg_overlay = nullptr);
/** Throws InputError unless `path` ends in .csv, .geojson or .svg. */
void checkVectorPath(const std::string& path);

/** A pose as JSON {x, y, phi} (phi in radians) and phi_deg. */
nlohmann::json poseJson(const TPose2D& p);
/** The statistics of a MatchResult as JSON. */
nlohmann::json matchJson(const mrpt_rpv::MatchResult& r);
/** Every key of a CLoadableOptions as JSON (numbers as numbers). */
nlohmann::json optionsJson(const mrpt::config::CLoadableOptions& o, const std::string& section);

}  // namespace rpv_apps
