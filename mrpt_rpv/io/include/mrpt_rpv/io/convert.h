// mrpt_rpv::io: map file(s) in, vector maps out -- what rpv-convert does,
// as library calls (the app only parses arguments and reports).
#pragma once

#include <mrpt_rpv/io/export_options.h>
#include <mrpt_rpv/io/frame.h>
#include <mrpt_rpv/io/map_loader.h>
#include <mrpt_rpv/metrics.h>
#include <mrpt_rpv/structure/structure.h>
#include <mrpt_rpv/vectorize.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace mrpt_rpv::io
{
/** The outputs of one map. */
struct ConvertJob
{
	std::string input;	//!< the map file
	std::vector<std::string> outputs;  //!< format by extension (outputFormatOf)
	std::string plot;  //!< fitness plot (.svg | .png), or empty
};

/** How outputs are named. In `outputs`, `plot` and `out_dir`, "{name}" is
 * replaced by the map's name (mapName()). */
struct OutputPlan
{
	std::vector<std::string> outputs;  //!< explicit paths (-o)
	std::string plot;  //!< --plot
	/** If set, every map also gets out_dir/{name}.EXT for each of `formats`
	 * and, with a relative `plot`, its plot inside out_dir. */
	std::string out_dir;
	/** Extensions (without dot) written into out_dir. */
	std::vector<std::string> formats = {"csv", "geojson", "svg", "json"};
	/** Files the run reads besides the maps (e.g. --config): never written. */
	std::vector<std::string> other_inputs;
};

/** The map files of `inputs`: files as given; a folder gives its ROS YAMLs
 * and gridmaps (.gridmap, .gridmap.gz), and, if `with_images`, its images
 * that no YAML of the folder names, sorted by name. Skipped files go to
 * `notes`. Throws InputError for a missing input or a folder without maps. */
std::vector<std::string> expandInputs(
	const std::vector<std::string>& inputs, bool with_images,
	std::vector<std::string>* notes = nullptr);

/** Throws InputError(what, ...) unless `ext` is a plain file extension
 * without its leading dot: letters, digits and inner dots ("csv",
 * "building.yaml"; never "../x" or a path). */
void checkExtension(const std::string& what, const std::string& ext);

/** One job per input. Throws InputError for an unknown output or plot
 * extension, a --formats entry that is no plain extension (checkExtension()),
 * no output at all, an output that is also an input (a map or
 * one of plan.other_inputs, see sameFile()), or two outputs that are one
 * file (e.g. several inputs and an -o without "{name}"). "{name}" is
 * replaced once: a map named "{name}" gives outputs named "{name}". */
std::vector<ConvertJob> planJobs(
	const std::vector<std::string>& inputs, const OutputPlan& plan);

/** Whether two paths name one file: the same path once symlinks, "." and
 * ".." are resolved (std::filesystem::weakly_canonical; the file need not
 * exist), or, for existing files, the same device and inode (hard links).
 * Paths are bytes: any file name works. */
bool sameFile(const std::string& a, const std::string& b);

/** The guard of every app: throws InputError naming both paths if an output
 * is one of `inputs` ("<output>: is the same file as the input <input>:
 * refusing to overwrite it") or if two outputs are one file ("<output>: is
 * also written as <other>: two outputs of one run are the same file"), per
 * sameFile(). Call it before anything is written. */
void checkOutputs(const std::vector<std::string>& outputs, const std::vector<std::string>& inputs);

/** Throws InputError "<output>: a route graph needs the structure stage ..."
 * for an output whose format needsStructure() when `structure` is false
 * (--no-structure). Call it before anything is written. */
void checkStructureOutputs(const std::vector<std::string>& outputs, bool structure);

/** A path as text for file contents (report, CSV and DXF headers, SVG
 * titles, GeoJSON metadata): valid UTF-8 is kept, a backslash becomes
 * "\\", control characters and bytes that are not UTF-8 become "\xHH". The
 * files themselves are named by the bytes as given. */
std::string printablePath(const std::string& path);

/** Every file a list of jobs writes. */
std::vector<std::string> allOutputs(const std::vector<ConvertJob>& jobs);

/** What convert() did. */
struct ConvertOutcome
{
	Result result;
	Quality quality;
	/** Wall-clock time of vectorize(), milliseconds. */
	double vectorize_ms = 0;
	/** The structure stage's result (if asked for) and its wall-clock time. */
	std::optional<Structure> structure;
	double structure_ms = 0;
	std::vector<std::string> written;
};

/** buildStructure() of `result`'s segments after vectorize(): cancelled (a
 * valid, partial result with stats.cancelled) when `progress` returns false
 * (e.g. on SIGINT) or, with options.max_seconds > 0, once `start` (the
 * start of vectorize()) is max_seconds + 1 s past; a warning says so. */
Structure buildStructureAfter(
	const mrpt::maps::COccupancyGridMap2D& grid, const Result& result, const Options& options,
	const StructureOptions& structure, std::chrono::steady_clock::time_point start,
	const ProgressCallback& progress = {});

/** Vectorizes `map`, builds its structure (if `structure` is not null; see
 * buildStructureAfter()) and writes the job's outputs (in `frame`; the SDF,
 * OpenRMF and Nav2 files with `exports`, the defaults if null). `tool`
 * names the writer in the files' metadata. Throws what vectorize(),
 * buildStructure() and the writers throw (std::invalid_argument,
 * OutputError). */
ConvertOutcome convert(
	const LoadedMap& map, const ConvertJob& job, const Options& options,
	OutputFrame frame, const ProgressCallback& progress = {},
	const std::string& tool = "mrpt_rpv", const StructureOptions* structure = nullptr,
	const ExportOptions* exports = nullptr);

}  // namespace mrpt_rpv::io
