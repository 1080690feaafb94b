// rpv-localize: MRPT's particle filter (CMonteCarloLocalization2D, MRPT's
// odometry motion model) localizing the scans of a rawlog on a vector map
// (mrpt_rpv::CSegmentMap), or on an occupancy grid with --grid for
// comparison. A thin shell over mrpt_rpv::ParticleLocalizer.
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/core/bits_math.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt_rpv/io/atomic_file.h>
#include <mrpt_rpv/io/convert.h>
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/keyframes.h>
#include <mrpt_rpv/io/map_loader.h>
#include <mrpt_rpv/io/options_io.h>
#include <mrpt_rpv/io/segment_map_file.h>
#include <mrpt_rpv/maps/CSegmentMap.h>
#include <mrpt_rpv/maps/localization.h>
#include <mrpt_rpv/version.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>

#include "app_run.h"
#include "cli.h"
#include "config.h"
#include "files.h"
#include "keyframe_input.h"
#include "vector_map.h"

namespace io = mrpt_rpv::io;
using namespace rpv_apps;

namespace
{
const char* kTool = "rpv-localize";

const char* kEpilogue = R"(
MAP (or --grid GRID instead)
   NAME.segmentmap.gz, NAME.segmentmap   an mrpt_rpv::CSegmentMap (rpv-convert
                                         -o NAME.segmentmap.gz writes one)
   NAME.csv, NAME.geojson                segments as rpv-convert writes them
   NAME.gridmap[.gz], NAME.yaml, image   a grid map, vectorized first ([RPV])
   --grid GRID runs the same filter on the occupancy grid GRID (its likelihood
   field, the same [LIKELIHOOD] values) instead of a vector map.

RAWLOG
   NAME.rawlog[.gz]: every 2D scan in order; the odometry between two scans
   (actions or CObservationOdometry) drives MRPT's Gaussian motion model.

START (exactly one)
   --init X,Y,PHI   particles in a box around this pose (PHI in degrees; the
                    box: init_spread_xy, init_spread_phi_deg of [LOCALIZE])
   --global         particles uniform over the map's bounding box, any heading

OUTPUT
   -o PATH.csv   one line per scan: step, rawlog entry, timestamp, the mean
                 pose (x, y, phi in radians), its standard deviations, the
                 normalized effective sample size, the update time (ms)

CONFIG (--config F.ini; strict: an unknown key or a bad value is exit 2)
   [LOCALIZE]    the filter: particles, start box, motion model, resampling,
                 pow_factor, seed (see --dump-config)
   [LIKELIHOOD]  the likelihood field, keys of COccupancyGridMap2D's
                 (LF_stdHit, LF_zHit, ...): used for the vector map and, with
                 --grid, for the grid
   [RPV]         the vectorizer, for a grid MAP

EXIT CODES
   0 ok, 1 failure (e.g. an output folder that cannot be written), 2 usage
   error or bad input (nothing is written), 130 interrupted by SIGINT
   (Ctrl-C), 143 by SIGTERM: the CSV holds the steps done so far.
)";

struct Cli
{
	std::string map, rawlog, grid, output, config, init;
	bool global = false, quiet = false, dump_config = false, accept_truncated = false;
	uint64_t particles = 0;	 // 0: [LOCALIZE] particles
	double resolution = 0;
};

struct Args
{
	using S = TCLAP::ValueArg<std::string>;
	TCLAP::CmdLine cmd{"Localizes the scans of a rawlog on a vector map with MRPT's particle filter.", ' ', versionText()};
	CliOutput out{kTool, kEpilogue};
	S o{"o", "output", "The estimated path, one CSV line per scan.", false, "", "PATH.csv", cmd};
	S init{"", "init", "Start around this pose, X,Y,PHI (PHI in degrees).", false, "", "X,Y,PHI", cmd};
	TCLAP::SwitchArg global{"", "global", "Start from particles spread over the whole map (global localization).", cmd, false};
	S particles{"", "particles", "Number of particles (default: [LOCALIZE] particles).", false, "", "N", cmd};
	S grid{"", "grid", "Run the filter on this occupancy grid instead of a vector map (for comparison).", false, "", "GRID", cmd};
	S config{"", "config", "INI with sections [LOCALIZE], [LIKELIHOOD] and [RPV].", false, "", "FILE.ini", cmd};
	S res{"", "resolution", "Plain image maps: metres per pixel (> 0).", false, "", "M", cmd};
	TCLAP::SwitchArg truncated{"", "accept-truncated", "Read a damaged or cut rawlog up to its last complete entry (and say how much was read) instead of rejecting it.", cmd, false};
	TCLAP::SwitchArg verbose{"", "verbose", "On errors, also print MRPT's whole message (call stack).", cmd, false};
	TCLAP::SwitchArg quiet{"q", "quiet", "No progress or summary on stderr (errors remain).", cmd, false};
	TCLAP::SwitchArg dump{"", "dump-config", "Print the effective [LOCALIZE], [LIKELIHOOD] and [RPV] options as an INI file and exit.", cmd, false};
	TCLAP::UnlabeledMultiArg<std::string> inputs{"inputs", "MAP and RAWLOG (with --grid: RAWLOG only); after \"--\" names may start with '-'.", false, "MAP RAWLOG", cmd};
};

int parseCli(int argc, char** argv, Cli& cli)
{
	Args a;
	a.cmd.setOutput(&a.out);
	std::vector<std::string> names;
	if (const int code = parseCommandLine(a.cmd, a.out, argc, argv, names); code >= 0) return code;
	cli.grid = a.grid.getValue();
	const size_t want = cli.grid.empty() ? 2 : 1;
	if (names.size() > want)
	{
		std::cerr << kTool << ": too many inputs: " << names[want] << "\nTry '" << kTool << " --help'.\n";
		return kBadInput;
	}
	if (want == 2)
	{
		cli.map = names.size() > 0 ? names[0] : "";
		cli.rawlog = names.size() > 1 ? names[1] : "";
	}
	else
		cli.rawlog = names.size() > 0 ? names[0] : "";
	cli.output = a.o.getValue(), cli.config = a.config.getValue(), cli.init = a.init.getValue();
	cli.global = a.global.getValue(), cli.quiet = a.quiet.getValue(), cli.dump_config = a.dump.getValue();
	cli.accept_truncated = a.truncated.getValue();
	if (a.particles.isSet()) cli.particles = parseInteger("--particles", a.particles.getValue(), 1, 10000000, "particles");
	if (a.res.isSet()) cli.resolution = parseResolution("--resolution", a.res.getValue());
	setVerbose(a.verbose.getValue());
	return -1;
}

/** The options of every section, from --config (strict) and the flags. */
struct Config
{
	mrpt_rpv::LocalizationOptions loc;
	mrpt_rpv::SegmentMapLikelihoodOptions lik;
	bool lik_given = false;	 //!< [LIKELIHOOD] in the file: overrides a .segmentmap's own
	mrpt_rpv::Options rpv;
};

Config loadConfigOf(const Cli& cli)
{
	Config c;
	if (!cli.config.empty())
	{
		const std::string text = checkedIniFile(cli.config, {"LOCALIZE", "LIKELIHOOD"});
		loadConfigWarning(kTool, cli.config, &c.rpv, nullptr, nullptr);
		mrpt::config::CConfigFileMemory ini(text);
		try
		{
			c.loc.loadFromConfigFile(ini, "LOCALIZE");
			c.lik.loadFromConfigFile(ini, "LIKELIHOOD");
		}
		catch (const std::invalid_argument& e)
		{
			throw io::InputError(cli.config, e.what());
		}
		const auto sections = iniSections(text);
		c.lik_given = std::find(sections.begin(), sections.end(), "LIKELIHOOD") != sections.end();
	}
	if (cli.particles) c.loc.particles = uint32_t(cli.particles);
	validateOptions(&c.rpv, nullptr, nullptr);
	return c;
}

/** The map the filter runs on, its bounding box and its size. */
struct FilterMap
{
	mrpt::maps::CMetricMap::ConstPtr map;
	std::string kind;  //!< "segment map" or "occupancy grid"
	double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
	size_t bytes = 0;  //!< in memory: segments (32 B each) or cells
	std::vector<std::string> files;	 //!< read from
};

FilterMap gridMap(const Cli& cli, const Config& c)
{
	requireInputFile(cli.grid, "file");
	io::LoadOptions lo;
	lo.resolution = cli.resolution;
	auto loaded = io::loadMap(cli.grid, lo);
	auto g = std::make_shared<mrpt::maps::COccupancyGridMap2D>(loaded.grid);
	auto& L = g->likelihoodOptions;
	L.likelihoodMethod = mrpt::maps::COccupancyGridMap2D::lmLikelihoodField_Thrun;
	L.LF_stdHit = float(c.lik.LF_stdHit), L.LF_zHit = float(c.lik.LF_zHit), L.LF_zRandom = float(c.lik.LF_zRandom);
	L.LF_maxRange = float(c.lik.LF_maxRange), L.LF_decimation = c.lik.LF_decimation;
	L.LF_maxCorrsDistance = float(c.lik.LF_maxCorrsDistance), L.LF_useSquareDist = c.lik.LF_useSquareDist;
	L.LF_alternateAverageMethod = c.lik.LF_alternateAverageMethod;
	FilterMap f;
	f.kind = "occupancy grid";
	f.x0 = g->getXMin(), f.x1 = g->getXMax(), f.y0 = g->getYMin(), f.y1 = g->getYMax();
	f.bytes = size_t(g->getSizeX()) * g->getSizeY() * sizeof(mrpt::maps::COccupancyGridMap2D::cellType);
	f.files = {cli.grid};
	if (!loaded.info.image_path.empty()) f.files.push_back(loaded.info.image_path);
	f.map = g;
	return f;
}

FilterMap vectorMap(const Cli& cli, const Config& c)
{
	requireInputFile(cli.map, "file");
	auto m = std::make_shared<mrpt_rpv::CSegmentMap>();
	FilterMap f;
	f.files = {cli.map};
	if (endsWith(cli.map, ".segmentmap") || endsWith(cli.map, ".segmentmap.gz"))
	{
		*m = io::readSegmentMapFile(cli.map);
		if (c.lik_given) m->likelihoodOptions = c.lik;
	}
	else
	{
		io::LoadOptions lo;
		lo.resolution = cli.resolution;
		VectorMap vm = readVectorMap(cli.map, lo);
		f.files = filesOf(vm);
		vectorizeGrid(vm, c.rpv, cli.quiet);
		m->setSegments(vm.segments);
		m->likelihoodOptions = c.lik;
	}
	if (m->isEmpty()) throw io::InputError(cli.map, "the vector map holds no segments");
	f.kind = "segment map";
	f.x0 = f.y0 = std::numeric_limits<double>::infinity();
	f.x1 = f.y1 = -f.x0;
	for (const auto& s : m->segments())
		for (const auto& p : {s.point1, s.point2})
			f.x0 = std::min(f.x0, p.x), f.x1 = std::max(f.x1, p.x), f.y0 = std::min(f.y0, p.y), f.y1 = std::max(f.y1, p.y);
	f.bytes = m->size() * sizeof(mrpt::math::TSegment2D);
	f.map = m;
	return f;
}

/** One step of the filter. */
struct Step
{
	size_t entry = 0;
	double timestamp = 0, ms = 0;
	mrpt_rpv::LocalizationEstimate e;
};

void writeCsv(const std::string& path, const std::vector<Step>& steps, const FilterMap& fm)
{
	io::writeTextAtomically(path, [&](std::ostream& o) {
		o << "# rpv-localize " << MRPT_RPV_VERSION_STRING << ": MRPT's particle filter on the " << fm.kind
		  << "; poses in the map frame, metres and radians\n"
		  << "step,entry,timestamp,x,y,phi,sigma_x,sigma_y,sigma_phi,ess,update_ms\n";
		char buf[320];
		for (size_t k = 0; k < steps.size(); k++)
		{
			const auto& s = steps[k];
			const auto& c = s.e.covariance;
			std::snprintf(buf, sizeof(buf), "%zu,%zu,%.6f,%.6f,%.6f,%.6f,%.4g,%.4g,%.4g,%.4f,%.3f\n", k, s.entry,
				s.timestamp, s.e.mean.x, s.e.mean.y, s.e.mean.phi, std::sqrt(std::max(0.0, c(0, 0))),
				std::sqrt(std::max(0.0, c(1, 1))), std::sqrt(std::max(0.0, c(2, 2))), s.e.ess, s.ms);
			o << buf;
		}
	});
}

void checkRequest(const Cli& cli)
{
	if (cli.rawlog.empty() || (cli.grid.empty() && cli.map.empty()))
		throw io::InputError(kTool, "give MAP and RAWLOG, or --grid GRID and RAWLOG (see --help)");
	if (cli.output.empty()) throw io::InputError(kTool, "nothing to write: give -o PATH.csv (see --help)");
	if (!endsWith(cli.output, ".csv")) throw io::InputError(cli.output, "-o must be a .csv file");
	if (cli.init.empty() == !cli.global)
		throw io::InputError(kTool, "give exactly one start: --init X,Y,PHI or --global");
	if (!cli.init.empty()) parsePose(cli.init, "--init");
	if (io::keyframeSourceOf(cli.rawlog) != io::KeyframeSource::Rawlog)
		throw io::InputError(cli.rawlog, "not a rawlog (.rawlog or .rawlog.gz): the filter needs the odometry between scans");
}

double medianOf(std::vector<double> v)
{
	if (v.empty()) return 0;
	std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
	return v[v.size() / 2];
}

std::vector<Step> runFilter(const Cli& cli, const Config& c, const FilterMap& fm, const std::vector<io::ScanRecord>& recs)
{
	mrpt_rpv::ParticleLocalizer loc(fm.map, c.loc);
	if (cli.global)
		loc.initUniform(fm.x0, fm.x1, fm.y0, fm.y1);
	else
		loc.initAround(parsePose(cli.init, "--init"));
	std::vector<Step> steps;
	size_t next_report = 0;
	for (size_t k = 0; k < recs.size() && !stopRequested(); k++)
	{
		Step s;
		s.entry = recs[k].index;
		s.timestamp = recs[k].timestamp;
		const auto t0 = std::chrono::steady_clock::now();
		s.e = loc.step(k == 0 ? mrpt::math::TPose2D{0, 0, 0} : recs[k].odometry, recs[k].scan);
		s.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
		steps.push_back(s);
		if (!cli.quiet && (k + 1 >= next_report || k + 1 == recs.size()))
		{
			std::cerr << "localized " << k + 1 << "/" << recs.size() << " scans\n";
			next_report = k + 1 + std::max<size_t>(1, recs.size() / 10);
		}
	}
	return steps;
}

void summarize(const Cli& cli, const FilterMap& fm, const Config& c, const std::vector<Step>& steps)
{
	if (cli.quiet || steps.empty()) return;
	if (const auto* sm = dynamic_cast<const mrpt_rpv::CSegmentMap*>(fm.map.get()))
		std::cerr << "segment map in memory with its likelihood index: " << sm->memoryBytes() << " bytes\n";
	std::vector<double> ms;
	for (const auto& s : steps) ms.push_back(s.ms);
	const auto& last = steps.back().e;
	std::cerr << cli.rawlog << " on the " << fm.kind << " (" << fm.bytes << " bytes): " << steps.size() << " steps, "
			  << c.loc.particles << " particles, median update " << medianOf(ms) << " ms; last pose (" << last.mean.x
			  << ", " << last.mean.y << ", " << mrpt::RAD2DEG(last.mean.phi) << " deg), sigma_xy "
			  << std::sqrt(std::max(0.0, last.covariance(0, 0) + last.covariance(1, 1))) << " m\n  wrote "
			  << cli.output << "\n";
}

int run(const Cli& cli)
{
	const Config c = loadConfigOf(cli);
	if (cli.dump_config)
	{
		std::cout << iniText({{&c.loc, "LOCALIZE"}, {&c.lik, "LIKELIHOOD"}}) << io::optionsIni(c.rpv);
		return kOk;
	}
	checkRequest(cli);
	std::vector<std::string> inputs = {cli.rawlog};
	for (const auto& p : {cli.map, cli.grid, cli.config})
		if (!p.empty()) inputs.push_back(p);
	io::checkOutputs({cli.output}, inputs);
	const auto recs = io::rawlogScans(readRawlog(kTool, cli.rawlog, cli.accept_truncated));
	if (recs.empty()) throw io::InputError(cli.rawlog, "holds no 2D laser scans (CObservation2DRangeScan)");
	if (!cli.quiet) std::cerr << "loading " << (cli.grid.empty() ? cli.map : cli.grid) << "\n";
	const FilterMap fm = cli.grid.empty() ? vectorMap(cli, c) : gridMap(cli, c);
	io::checkOutputs({cli.output}, fm.files);
	io::prepareOutputFolder(cli.output);
	const auto steps = runFilter(cli, c, fm, recs);
	writeCsv(cli.output, steps, fm);
	summarize(cli, fm, c, steps);
	if (stopRequested())
	{
		std::cerr << kTool << ": interrupted (" << stopSignalName() << "): " << steps.size() << " of " << recs.size()
				  << " scans localized; " << cli.output << " holds those\n";
		return interruptedExitCode();
	}
	return kOk;
}
}  // namespace

int main(int argc, char** argv)
{
	installStopSignals();
	return runReportingErrors(kTool, [&] {
		Cli cli;
		const int code = parseCli(argc, argv, cli);
		return code >= 0 ? code : run(cli);
	});
}
