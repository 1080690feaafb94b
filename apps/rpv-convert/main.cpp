// rpv-convert: occupancy grid map files in, vector maps out. A thin shell
// over mrpt_rpv::io: parse arguments, load, convert, report, exit code.
#include <mrpt/3rdparty/tclap/CmdLine.h>
#include <mrpt/version.h>
#include "app_run.h"
#include "cli.h"
#include <mrpt_rpv/io/atomic_file.h>
#include <mrpt_rpv/io/convert.h>
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/options_io.h>
#include <mrpt_rpv/io/progress_printer.h>
#include <mrpt_rpv/version.h>
#include <unistd.h>

#include <cmath>
#include <iostream>
#include <sstream>

namespace io = mrpt_rpv::io;

namespace
{
using rpv_apps::kBadInput;
using rpv_apps::kOk;
const char* kTool = "rpv-convert";

const char* kEpilogue = R"(
INPUTS (detected by content and extension)
   NAME.gridmap, NAME.gridmap.gz   serialized MRPT COccupancyGridMap2D
   NAME.yaml / NAME.yml            ROS map_server YAML + its PGM/PNG image
   NAME.png .pgm .bmp .jpg         plain image; needs --resolution
                                   (and --origin, default 0,0)
   FOLDER                          its YAMLs and gridmaps (and plain images
                                   when --resolution is given)

OUTPUTS (by the extension of each -o, repeatable)
   .csv       x1,y1,x2,y2 in metres, header comments (source, frame, options)
   .geojson   FeatureCollection (metres, map frame): walls as LineStrings on
              shared vertices, doors, rooms and free space as Polygons
              (properties.kind wall | door | room | free_space)
   .svg       the grid as a picture with rooms, walls and doors (metres)
   .png       the same overlay as a raster picture, north up
   .dxf       AutoCAD R12 in metres: layers WALLS, DOORS (LINE), ROOMS
              (closed POLYLINE), ROOM_LABELS (TEXT) (LibreCAD, QCAD)
   .3Dscene   MRPT scene (grid + CSetOfLines) for SceneViewer3D
   .json      report: input, options, quality, generations, time, trace,
              the structure (graph, doors, rooms with their neighbours)
   .sdf .world      Gazebo world (SDFormat 1.6): ground plane, sun, one
                    static box per straight wall (doors open) [EXPORT]
   .building.yaml   OpenRMF traffic-editor building: vertices, walls, doors,
                    floors (rooms), lanes, a measurement for the scale
   .nav2.yaml       Nav2 Vector Object Server parameters: rooms, walls,
                    doors, obstacles as polygons (nav2_kinds in [EXPORT])
   .route.geojson   Nav2 Route Server graph: rooms and doors as nodes,
                    edges through the doors (needs the structure stage)
   .segmentmap.gz   mrpt_rpv::CSegmentMap, an MRPT CMetricMap (CICP, particle
                    filters, CMultiMetricMap): segments, wall graph, doors
   With --no-structure every format holds the segments only (LINEs,
   LineStrings, one box per segment). The CSV is always the vectorizer's
   segments.
   In -o, --out-dir and --plot, {name} is the map's name.
   No output may be an input (a map, the image a YAML names, --config), and
   no two outputs may be one file.

EXIT CODES
   0 ok, 1 failure (e.g. an output folder that cannot be written),
   2 usage error or bad input (an unknown option, a value out of range, an
   output that is an input, ...: nothing is written), 130 interrupted by
   SIGINT (Ctrl-C), 143 by SIGTERM: the best result so far is written.
   Map names that start with '-' go after "--": rpv-convert -o a.csv -- -a.png
)";

/** The command line, parsed. */
struct Cli
{
	std::vector<std::string> inputs, outputs;
	std::string out_dir, formats, plot, config, origin, image_mode, scale, frame;
	/** Option overrides: flag (for messages), INI key, value. */
	struct Override
	{
		std::string flag, key, value;
	};
	std::vector<Override> overrides;
	double resolution = 0;
	bool negate = false, dump_config = false, quiet = false, structure = true;
	uint64_t max_cells = io::kDefaultMaxCells;
};

/** The flags, as TCLAP parses them. */
struct Args
{
	using S = TCLAP::ValueArg<std::string>;
	TCLAP::CmdLine cmd{"Turns occupancy grid map files into wall segments (vector maps) with the "
					   "evolutionary algorithm of Delchev & Birk.", ' ', rpv_apps::versionText()};
	rpv_apps::CliOutput out{kTool, kEpilogue};
	TCLAP::MultiArg<std::string> o{"o", "output", "Output file; the format is chosen by its extension (see OUTPUTS). Repeatable.", false, "FILE", cmd};
	S out_dir{"", "out-dir", "Write DIR/{name}.EXT for every input map and every extension of --formats.", false, "", "DIR", cmd};
	S formats{"", "formats", "Extensions written by --out-dir (default: csv,geojson,svg,json).", false, "csv,geojson,svg,json", "LIST", cmd};
	S plot{"", "plot", "Plot best and mean fitness over generations (.svg or .png).", false, "", "FILE", cmd};
	S config{"", "config", "INI file with the options in sections [RPV], [STRUCTURE] and [EXPORT] (see --dump-config).", false, "", "FILE.ini", cmd};
	S mode{"", "mode", "Override option mode: enhanced (default) | paper | weighted.", false, "", "MODE", cmd};
	S seed{"", "seed", "Override option seed (same seed = same result).", false, "", "N", cmd};
	S max_s{"", "max-seconds", "Override option max_seconds (0: no time limit).", false, "", "S", cmd};
	S max_g{"", "max-generations", "Override option max_generations (0: no limit).", false, "", "N", cmd};
	S penalty{"", "line-penalty", "Override option line_penalty (paper/weighted modes: fitness cost per line).", false, "", "X", cmd};
	S cost{"", "line-cost", "Override option line_cost (enhanced mode: metres of wall a line must explain; larger = fewer segments).", false, "", "M", cmd};
	TCLAP::SwitchArg dump{"", "dump-config", "Print the effective options as a complete INI file and exit.", cmd, false};
	TCLAP::SwitchArg no_structure{"", "no-structure", "Segments only: no wall graph, doors, rooms or free space (the options of [STRUCTURE] are then not used).", cmd, false};
	S res{"", "resolution", "Plain images: metres per pixel (> 0).", false, "", "M", cmd};
	S origin{"", "origin", "Plain images: metres of the lower-left corner, as in a ROS YAML (default 0,0).", false, "0,0", "X,Y", cmd};
	S image_mode{"", "image-mode", "Plain images: trinary | scale | raw, as ROS map_server's mode (default trinary).", false, "trinary", "MODE", cmd};
	TCLAP::SwitchArg negate{"", "negate", "Plain images: black is free, white occupied.", cmd, false};
	S scale{"", "scale-semantics", "Meaning of 'mode: scale': mrpt (p_free = grey/255, as MRPT's loader) or ros (map_server: linear between the thresholds). Default mrpt.", false, "mrpt", "mrpt|ros", cmd};
	S frame{"", "frame", "Frame of the outputs: mrpt (the COccupancyGridMap2D's; default) or yaml (exact YAML origin and yaw).", false, "mrpt", "mrpt|yaml", cmd};
	S max_cells{"", "max-cells", "Largest map accepted, cells (width x height; default 100000000): larger maps, images and gridmap headers are rejected as bad input before they are allocated.", false, "", "N", cmd};
	TCLAP::SwitchArg verbose{"", "verbose", "On errors, also print MRPT's whole message (call stack).", cmd, false};
	TCLAP::SwitchArg quiet{"q", "quiet", "No progress or summary; errors, warnings and the elapsed_ms line remain.", cmd, false};
	TCLAP::UnlabeledMultiArg<std::string> inputs{"maps", "Map files or folders (see INPUTS); after \"--\" names may start with '-'.", false, "MAP", cmd};
};

/** The parsed flags into `cli`; throws InputError for a bad number. */
void toCli(Args& a, const std::vector<std::string>& names, Cli& cli)
{
	cli = {names, a.o.getValue(), a.out_dir.getValue(), a.formats.getValue(), a.plot.getValue(), a.config.getValue(),
		a.origin.getValue(), a.image_mode.getValue(), a.scale.getValue(), a.frame.getValue(), {}};
	for (auto [arg, key] : {std::pair{&a.mode, "mode"}, {&a.seed, "seed"}, {&a.max_s, "max_seconds"},
			 {&a.max_g, "max_generations"}, {&a.penalty, "line_penalty"}, {&a.cost, "line_cost"}})
		if (arg->isSet()) cli.overrides.push_back({"--" + arg->getName(), key, arg->getValue()});
	if (a.res.isSet()) cli.resolution = rpv_apps::parseResolution("--resolution", a.res.getValue());
	if (a.max_cells.isSet()) cli.max_cells = rpv_apps::parseMaxCells(a.max_cells.getValue());
	cli.negate = a.negate.getValue(), cli.dump_config = a.dump.getValue(), cli.quiet = a.quiet.getValue();
	cli.structure = !a.no_structure.getValue();
	rpv_apps::setVerbose(a.verbose.getValue());
}

/** Parses argv; returns -1 to go on, else the exit code. */
int parseCli(int argc, char** argv, Cli& cli)
{
	Args a;
	a.cmd.setOutput(&a.out);
	std::vector<std::string> names;
	if (const int code = rpv_apps::parseCommandLine(a.cmd, a.out, argc, argv, names); code >= 0) return code;
	toCli(a, names, cli);
	return -1;
}

void warn(const std::string& s) { std::cerr << kTool << ": warning: " << s << "\n"; }

void applyOverrides(const Cli& cli, mrpt_rpv::Options& opts)
{
	for (const auto& o : cli.overrides)
	{
		try
		{
			io::setOption(opts, o.key, o.value);
		}
		catch (const std::invalid_argument& e)
		{
			throw io::InputError(o.flag, e.what());
		}
	}
}

void validate(const Cli& cli, const mrpt_rpv::Options& opts)
{
	try
	{
		opts.validate();
	}
	catch (const std::invalid_argument& e)
	{
		throw io::InputError(std::string("options") + (cli.config.empty() ? "" : " (" + cli.config + ")"), e.what());
	}
}

/** Defaults <- --config <- flags, validated. Throws InputError. */
mrpt_rpv::Options effectiveOptions(const Cli& cli)
{
	mrpt_rpv::Options opts;
	std::vector<std::string> warnings;
	if (!cli.config.empty()) io::loadOptionsFile(cli.config, opts, &warnings);  // a regular file, no key twice
	for (const auto& w : warnings) warn(w);
	applyOverrides(cli, opts);
	validate(cli, opts);
	return opts;
}

/** Defaults <- [STRUCTURE] of --config, validated. Throws InputError. */
mrpt_rpv::StructureOptions structureOptions(const Cli& cli)
{
	mrpt_rpv::StructureOptions s;
	if (!cli.config.empty()) io::loadStructureOptionsFile(cli.config, s);
	try
	{
		s.validate();
	}
	catch (const std::invalid_argument& e)
	{
		throw io::InputError(std::string("options") + (cli.config.empty() ? "" : " (" + cli.config + ")"),
							 std::string("[STRUCTURE] ") + e.what());
	}
	return s;
}

/** Defaults <- [EXPORT] of --config, validated. Throws InputError. */
io::ExportOptions exportOptions(const Cli& cli)
{
	io::ExportOptions e;
	if (!cli.config.empty()) io::loadExportOptionsFile(cli.config, e);
	return e;
}

std::vector<std::string> splitList(const std::string& s)
{
	std::vector<std::string> out;
	std::stringstream ss(s);
	for (std::string f; std::getline(ss, f, ',');)
		if (!f.empty()) out.push_back(f[0] == '.' ? f.substr(1) : f);
	return out;
}

/** --origin X,Y: finite, within +-1e7 m. */
mrpt::math::TPoint2D parseOrigin(const std::string& text)
{
	const auto comma = text.find(',');
	if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
		throw io::InputError("--origin", "'" + text + "' is not X,Y (metres)");
	return {rpv_apps::parseNumberIn("--origin", text.substr(0, comma), -1e7, 1e7, "metres"),
		rpv_apps::parseNumberIn("--origin", text.substr(comma + 1), -1e7, 1e7, "metres")};
}

io::LoadOptions loadOptions(const Cli& cli)
{
	io::LoadOptions lo;
	lo.resolution = cli.resolution;
	lo.max_cells = cli.max_cells;
	lo.origin = parseOrigin(cli.origin);
	lo.image.negate = cli.negate;
	try
	{
		lo.image.mode = io::imageModeFromString(cli.image_mode);
		lo.image.scale = io::scaleSemanticsFromString(cli.scale);
	}
	catch (const std::invalid_argument& e)
	{
		throw io::InputError("--image-mode/--scale-semantics", e.what());
	}
	return lo;
}

io::OutputFrame outputFrame(const Cli& cli)
{
	try
	{
		return io::outputFrameFromString(cli.frame);
	}
	catch (const std::invalid_argument& e)
	{
		throw io::InputError("--frame", e.what());
	}
}

/** Every map, loaded before anything is written, so that bad input writes
 * nothing. */
std::vector<io::LoadedMap> loadAll(const std::vector<io::ConvertJob>& jobs, const io::LoadOptions& lo)
{
	std::vector<io::LoadedMap> maps;
	for (const auto& j : jobs)
	{
		if (io::detectMapFormat(j.input) == io::MapFormat::Image && lo.resolution <= 0)
			throw io::InputError(j.input, "a plain image needs --resolution M (metres per pixel) and optionally --origin X,Y");
		maps.push_back(io::loadMap(j.input, lo));
		for (const auto& w : maps.back().info.warnings) warn(w);
	}
	return maps;
}

/** Why a map gave no segments: no walls (free cells only), or nothing known. */
std::string emptyMapNote(const io::LoadedMap& m, const mrpt_rpv::Options& opts)
{
	size_t free = 0;
	for (unsigned y = 0; y < m.grid.getSizeY(); y++)
		for (unsigned x = 0; x < m.grid.getSizeX(); x++)
			free += 1 - 2 * double(m.grid.getCell(x, y)) < -opts.unknown_band;  // getCell() is p_free
	if (free == 0) return "the map is all unknown (no occupied or free cells): 0 segments";
	return "the map has no walls (" + std::to_string(free) + " free cells, none with p_occ >= " +
		   std::to_string(opts.occupied_threshold).substr(0, 4) + "): 0 segments";
}

void report(const io::LoadedMap& m, const io::ConvertOutcome& out, const Cli& cli, const mrpt_rpv::Options& opts)
{
	// The shared evaluation scripts read this line: keep its format.
	std::cerr << "elapsed_ms: " << std::llround(out.vectorize_ms) << "\n";
	if (out.result.stop_reason == mrpt_rpv::StopReason::NothingToDo)
		std::cerr << m.info.path << ": " << emptyMapNote(m, opts) << "\n";
	if (cli.quiet) return;
	char q[160];
	std::snprintf(q, sizeof(q), ", F1 %.3f (recall %.3f, precision %.3f)", out.quality.f1, out.quality.recall, out.quality.precision);
	std::cerr << m.info.path << ": " << out.result.summary() << q << "\n";
	if (out.structure)
	{
		const auto& s = *out.structure;
		std::snprintf(q, sizeof(q), "  structure: %zu walls on %zu vertices, %zu doors, %zu rooms (%zu closed), %.0f ms",
			s.graph.walls.size(), s.graph.vertices.size(), s.doors.size(), s.rooms.size(), s.stats.closed_rooms, out.structure_ms);
		std::cerr << q << "\n";
		for (const auto& w : s.stats.warnings) warn(io::mapName(m.info.path) + ": " + w);
	}
	for (const auto& w : out.written) std::cerr << "  wrote " << w << "\n";
}

/** The images the maps were read from (ROS YAMLs name one). */
std::vector<std::string> imagesOf(const std::vector<io::LoadedMap>& maps)
{
	std::vector<std::string> images;
	for (const auto& m : maps)
		if (!m.info.image_path.empty()) images.push_back(m.info.image_path);
	return images;
}

/** The jobs of the run, every map loaded and every output folder ready;
 * no output is an input (a map, the image a YAML names, --config). */
std::vector<io::ConvertJob> planAll(const Cli& cli, const io::LoadOptions& lo, std::vector<io::LoadedMap>& maps)
{
	if (cli.inputs.empty()) throw io::InputError(kTool, "no input map (see --help)");
	std::vector<std::string> notes;
	const auto inputs = io::expandInputs(cli.inputs, lo.resolution > 0, &notes);
	for (const auto& n : notes)
		if (!cli.quiet) std::cerr << n << "\n";
	const auto formats = cli.out_dir.empty() ? std::vector<std::string>{} : splitList(cli.formats);
	std::vector<std::string> others;
	if (!cli.config.empty()) others.push_back(cli.config);
	auto jobs = io::planJobs(inputs, {cli.outputs, cli.plot, cli.out_dir, formats, others});
	maps = loadAll(jobs, lo);
	io::checkOutputs(io::allOutputs(jobs), imagesOf(maps));
	io::checkStructureOutputs(io::allOutputs(jobs), cli.structure);
	for (const auto& o : io::allOutputs(jobs)) io::prepareOutputFolder(o);
	return jobs;
}

/** Converts map after map until done or stopped; how many were written. */
size_t convertAll(const Cli& cli, const std::vector<io::ConvertJob>& jobs, const std::vector<io::LoadedMap>& maps,
				  const mrpt_rpv::Options& opts, const mrpt_rpv::StructureOptions& sopts, const io::ExportOptions& eopts,
				  io::OutputFrame frame)
{
	size_t done = 0;
	for (size_t i = 0; i < jobs.size() && !rpv_apps::stopRequested(); i++, done++)
	{
		io::ProgressPrinter progress(std::cerr, io::ProgressPrinter::styleFor(STDERR_FILENO, cli.quiet),
									 io::mapName(jobs[i].input), &rpv_apps::stopRequested());
		const auto out = io::convert(maps[i], jobs[i], opts, frame, std::ref(progress),
									 std::string(kTool) + " " + MRPT_RPV_VERSION_STRING, cli.structure ? &sopts : nullptr, &eopts);
		progress.finish();
		report(maps[i], out, cli, opts);
	}
	return done;
}

int interrupted(size_t done, size_t total)
{
	std::cerr << kTool << ": interrupted (" << rpv_apps::stopSignalName() << "): "
			  << (done == 0 ? std::string("before the first map, nothing written")
							: "outputs written for " + std::to_string(done) + " of " + std::to_string(total) +
								  " maps, the last with the best result so far")
			  << "\n";
	return rpv_apps::interruptedExitCode();
}

int run(const Cli& cli)
{
	const mrpt_rpv::Options opts = effectiveOptions(cli);
	const mrpt_rpv::StructureOptions sopts = structureOptions(cli);
	const io::ExportOptions eopts = exportOptions(cli);
	if (cli.dump_config)
	{
		std::cout << io::optionsIni(opts) << "\n" << io::structureOptionsIni(sopts) << "\n" << io::exportOptionsIni(eopts);
		return kOk;
	}
	const io::LoadOptions lo = loadOptions(cli);
	const io::OutputFrame frame = outputFrame(cli);
	std::vector<io::LoadedMap> maps;
	const auto jobs = planAll(cli, lo, maps);
	const size_t done = convertAll(cli, jobs, maps, opts, sopts, eopts, frame);
	return rpv_apps::stopRequested() ? interrupted(done, jobs.size()) : kOk;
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
