// rpv-slam-post: offline post-processing of SLAM output. Simplemaps (or
// rawlogs, run through MRPT's CMetricMapBuilderICP) in; per map the grid, its
// vector map, the keyframe path, a picture and a report out. A thin shell
// over slam_post.h.
#include <mrpt_rpv/io/atomic_file.h>
#include <mrpt_rpv/io/convert.h>
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/progress_printer.h>
#include <mrpt_rpv/version.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <set>
#include <sstream>

#include <mrpt_rpv/io/keyframes.h>
#include <mrpt_rpv/io/overlay.h>

#include "app_run.h"
#include "cli.h"
#include "slam_post.h"

namespace io = mrpt_rpv::io;
using namespace rpv_slam_post;

namespace
{
const char* kTool = "rpv-slam-post";


const char* kEpilogue = R"(
INPUTS (several per call)
   NAME.simplemap[.gz]   keyframes (poses + observations) of a SLAM run
   NAME.rawlog[.gz]      odometry + scans: run through MRPT's ICP map builder
                         (CMetricMapBuilderICP, --icp-config) first
   Every input is read (and every rawlog mapped) before anything is written.

OUTPUTS (in OUTDIR, for each input NAME)
   NAME.gridmap.gz          the occupancy grid (serialized COccupancyGridMap2D)
   NAME.yaml + NAME.pgm     the same as a ROS map_server pair (grey = 255 p_free,
                            mode: scale, as MRPT's loader reads it)
   NAME.csv                 the vector map's segments (metres, the grid's frame)
   NAME.geojson             walls on shared vertices, doors, rooms, free space
                            (as rpv-convert's; segments only with --no-structure)
   NAME.svg                 grid + rooms, walls, doors + keyframe path
   NAME_path.csv            keyframe poses: index,x,y,phi,timestamp
   NAME.png                 picture: grid, walls (red), path (blue)
   NAME.json                report: rpv-convert's (options, quality, run) plus
                            "slam_post" (input, keyframes, grid, path, picture)
   NAME.EXT                 for every EXT of --formats (sdf, world,
                            building.yaml, nav2.yaml, route.geojson, dxf,
                            3Dscene, segmentmap.gz): as rpv-convert writes it

CONFIG (--config, one INI)
   [GRID]            resolution = 0.05 (metres per cell)
   [GRID_INSERTION]  MRPT's COccupancyGridMap2D::TInsertionOptions keys, e.g.
                     maxDistanceInsertion = 15, maxOccupancyUpdateCertainty = 0.65
   [RPV]             the vectorizer's options (see rpv-convert --dump-config)
   [STRUCTURE]       the structure stage's options (idem)
   [EXPORT]          the SDF, OpenRMF and Nav2 writers' options (idem)
   Keys are checked (unknown, unparsable, out of range, given twice: errors);
   so is --icp-config. A grid of more than --max-cells cells (from the
   keyframes and maxDistanceInsertion) is rejected before it is allocated.

EXIT CODES
   0 ok, 1 failure (e.g. an output folder that cannot be written),
   2 usage error or bad input (missing, corrupt, damaged or empty input, an
   unknown option, a value out of range, an output that is an input):
   nothing written,
   130 interrupted by SIGINT (Ctrl-C), 143 by SIGTERM: the map being processed
   is written with the best result so far, the maps after it are not.
   Input names that start with '-' go after "--": rpv-slam-post -o out -- -a.simplemap
)";

struct Cli
{
	std::vector<std::string> inputs;
	std::string out_dir, config, icp_config, resolution, max_seconds, max_cells;
	bool quiet = false, accept_truncated = false, structure = true;
	std::string formats;
};

/** The flags, as TCLAP parses them. */
struct Args
{
	using S = TCLAP::ValueArg<std::string>;
	TCLAP::CmdLine cmd{"Post-processes SLAM output: simplemaps (or rawlogs, through MRPT's ICP map builder) to "
					   "occupancy grids, vector maps, keyframe paths, pictures and reports.", ' ', rpv_apps::versionText()};
	rpv_apps::CliOutput out{kTool, kEpilogue};
	S out_dir{"o", "out-dir", "Output folder (created if needed).", true, "", "OUTDIR", cmd};
	S config{"", "config", "INI with [GRID], [GRID_INSERTION], [RPV], [STRUCTURE] and [EXPORT] (see CONFIG).", false, "", "FILE.ini", cmd};
	S icp{"", "icp-config", "Rawlogs: MRPT icp-slam INI ([MappingApplication], [ICP]); default: icp-slam_demo_classic.ini's values.", false, "", "FILE.ini", cmd};
	S res{"", "resolution", "Override [GRID] resolution, metres per cell, in (0, 10].", false, "", "M", cmd};
	S max_s{"", "max-seconds", "Override the vectorizer's max_seconds (>= 0; 0: no limit).", false, "", "S", cmd};
	S max_cells{"", "max-cells", "Largest grid accepted, cells (width x height; default 100000000): keyframes whose grid would be larger (a fine resolution, a long maxDistanceInsertion) are bad input, rejected before the grid is allocated.", false, "", "N", cmd};
	TCLAP::SwitchArg truncated{"", "accept-truncated", "Rawlogs: read a damaged or cut rawlog up to its last complete entry (and say how much was read) instead of rejecting it.", cmd, false};
	S formats{"", "formats", "More outputs beside the standard set, by extension, comma separated: any of rpv-convert's, e.g. sdf,building.yaml,nav2.yaml,route.geojson,dxf,3Dscene,segmentmap.gz.", false, "", "LIST", cmd};
	TCLAP::SwitchArg no_structure{"", "no-structure", "Segments only: no wall graph, doors, rooms or free space in the outputs.", cmd, false};
	TCLAP::SwitchArg verbose{"", "verbose", "On errors, also print MRPT's whole message (call stack).", cmd, false};
	TCLAP::SwitchArg quiet{"q", "quiet", "No progress or summary on stderr (errors remain).", cmd, false};
	TCLAP::UnlabeledMultiArg<std::string> inputs{"inputs", "Simplemaps and rawlogs; after \"--\" names may start with '-'.", false, "INPUT", cmd};
};

/** Parses argv; returns -1 to go on, else the exit code. */
int parseCli(int argc, char** argv, Cli& cli)
{
	Args a;
	a.cmd.setOutput(&a.out);
	std::vector<std::string> names;
	if (const int code = rpv_apps::parseCommandLine(a.cmd, a.out, argc, argv, names); code >= 0) return code;
	cli = {names, a.out_dir.getValue(), a.config.getValue(), a.icp.getValue(), a.res.getValue(), a.max_s.getValue(),
		a.max_cells.getValue(), a.quiet.getValue(), a.truncated.getValue(), !a.no_structure.getValue(), a.formats.getValue()};
	rpv_apps::setVerbose(a.verbose.getValue());
	return -1;
}

/** The flags over the config files. */
void applyFlags(const Cli& cli, Config& c)
{
	if (!cli.resolution.empty())
	{
		c.resolution = rpv_apps::parseNumber("--resolution", cli.resolution);
		if (!(c.resolution > 0 && c.resolution <= 10))
			throw io::InputError("--resolution", "'" + cli.resolution + "' must be a number in (0, 10] (metres per cell)");
		c.resolution_source = "--resolution";
	}
	if (!cli.max_seconds.empty())
		c.rpv.max_seconds = rpv_apps::parseNumberIn("--max-seconds", cli.max_seconds, 0, 1e9, "seconds, 0: no limit");
	if (!cli.max_cells.empty()) c.max_cells = rpv_apps::parseMaxCells(cli.max_cells);
	c.accept_truncated = cli.accept_truncated;
	c.structure = cli.structure;
	std::stringstream list(cli.formats);
	for (std::string f; std::getline(list, f, ',');)
		if (!f.empty()) c.extra_formats.push_back(f[0] == '.' ? f.substr(1) : f);
	checkExtraFormats(c.extra_formats, c.structure);
}

void validateStructure(const mrpt_rpv::StructureOptions& s)
{
	try
	{
		s.validate();
	}
	catch (const std::invalid_argument& e)
	{
		throw std::invalid_argument(std::string("[STRUCTURE] ") + e.what());
	}
}

Config effectiveConfig(const Cli& cli)
{
	Config c;
	if (!cli.config.empty()) loadConfig(cli.config, c);
	if (!cli.icp_config.empty()) loadIcpConfig(cli.icp_config, c);
	applyFlags(cli, c);
	try
	{
		c.rpv.validate();
		if (c.structure) validateStructure(c.structure_options);
	}
	catch (const std::invalid_argument& e)
	{
		throw io::InputError("options", e.what());
	}
	return c;
}

/** No two inputs share a name, no output is an input (or a config). */
void checkOutputs(const Cli& cli, const Config& c)
{
	if (cli.inputs.empty()) throw io::InputError(kTool, "no input (see --help)");
	std::set<std::string> names;
	std::vector<std::string> outputs, inputs = cli.inputs;
	for (const auto& in : cli.inputs)
	{
		const std::string name = nameOf(in);
		if (!names.insert(name).second)
			throw io::InputError(in, "a second input named '" + name + "': its outputs would overwrite the first's");
		for (const auto& f : outputsOf(cli.out_dir, name, c.extra_formats)) outputs.push_back(f);
	}
	for (const auto& f : {cli.config, cli.icp_config})
		if (!f.empty()) inputs.push_back(f);
	io::checkOutputs(outputs, inputs);
}

void sayRead(const Cli& cli, const Keyframes& k)
{
	if (cli.quiet || k.kind != "rawlog") return;
	std::cerr << "  ICP-SLAM: " << k.rawlog_entries << " entries -> " << k.map.size() << " keyframes in "
			  << std::lround(k.slam_ms) << " ms" << (k.slam_interrupted ? " (interrupted)" : "") << "\n";
}

/** Every input read (every rawlog mapped) before anything is written; after
 * a stop signal, only the input being read (if it has keyframes). */
std::vector<Keyframes> readAll(const Cli& cli, const Config& c)
{
	std::vector<Keyframes> all;
	for (size_t i = 0; i < cli.inputs.size() && !rpv_apps::stopRequested(); i++)
	{
		if (!cli.quiet) std::cerr << "[" << i + 1 << "/" << cli.inputs.size() << "] reading " << cli.inputs[i] << "\n";
		all.push_back(readKeyframes(cli.inputs[i], c));
		sayRead(cli, all.back());
	}
	if (!rpv_apps::stopRequested()) return all;
	if (all.empty() || !hasScans(all.back().map)) return {};
	return {std::move(all.back())};
}

void sayDone(const Cli& cli, size_t i, size_t n, const Keyframes& k, const Outcome& o)
{
	if (cli.quiet) return;
	std::cerr << "[" << i + 1 << "/" << n << "] " << k.name << ": " << k.map.size() << " keyframes, grid " << o.grid_width
			  << "x" << o.grid_height << " (" << std::lround(o.build_ms) << " ms), " << o.result.summary() << "\n";
	if (o.structure)
		std::cerr << "  structure: " << o.structure->graph.walls.size() << " walls, " << o.structure->doors.size()
				  << " doors, " << o.structure->rooms.size() << " rooms (" << o.structure->stats.closed_rooms << " closed), "
				  << std::lround(o.structure_ms) << " ms\n";
	for (const auto& w : o.written) std::cerr << "  wrote " << w << "\n";
}

/** Processes the maps until done or stopped; how many were written. */
size_t processAll(const Cli& cli, const Config& c, const std::vector<Keyframes>& all)
{
	size_t done = 0;
	for (size_t i = 0; i < all.size() && (i == 0 || !rpv_apps::stopRequested()); i++, done++)
	{
		const auto& k = all[i];
		io::ProgressPrinter progress(std::cerr, io::ProgressPrinter::styleFor(STDERR_FILENO, cli.quiet),
			"[" + std::to_string(i + 1) + "/" + std::to_string(all.size()) + "] " + k.name, &rpv_apps::stopRequested());
		const Outcome o = process(k, c, cli.out_dir, std::ref(progress));
		progress.finish();
		sayDone(cli, i, all.size(), k, o);
	}
	return done;
}

int interrupted(size_t done, size_t total)
{
	std::cerr << kTool << ": interrupted (" << rpv_apps::stopSignalName() << "): outputs written for " << done << " of "
			  << total << " inputs (the last with its best result so far)\n";
	return rpv_apps::interruptedExitCode();
}

int run(const Cli& cli)
{
	const Config c = effectiveConfig(cli);
	checkOutputs(cli, c);
	const std::vector<Keyframes> all = readAll(cli, c);
	for (const auto& k : all)
		for (const auto& f : outputsOf(cli.out_dir, k.name, c.extra_formats)) io::prepareOutputFolder(f);
	const size_t done = processAll(cli, c, all);
	return rpv_apps::stopRequested() ? interrupted(done, cli.inputs.size()) : rpv_apps::kOk;
}
}  // namespace

int main(int argc, char** argv)
{
	rpv_apps::installStopSignals();
	return rpv_apps::runReportingErrors(kTool, [&] {
		Cli cli;
		const int code = parseCli(argc, argv, cli);
		return code >= 0 ? code : run(cli);
	});
}
