// rpv-bench-quality: the vectorizer against OpenCV HoughLinesP and LSD on
// given maps, all scored with mrpt_rpv::evaluateQuality (and against the
// ground truth of synthetic maps), printed as a markdown table; or a sweep
// of one option drawn as the F1 / segments trade-off curve. See README.md.
#include <mrpt/3rdparty/tclap/CmdLine.h>
#include <mrpt/config/CConfigFile.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/core/exceptions.h>
#include <mrpt/system/filesystem.h>
#include <mrpt_rpv/metrics.h>
#include <mrpt_rpv/vectorize.h>
#include <mrpt_rpv/version.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

#include "gt_metrics.h"
#include "map_io.h"
#include "peers.h"
#include "plot.h"

namespace rpv_bench
{
namespace
{
using mrpt::maps::COccupancyGridMap2D;
using mrpt::math::TSegment2D;
using Clock = std::chrono::steady_clock;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/** A map to measure on, with its ground truth if NAME.gt.csv exists. */
struct MapCase
{
	std::string path, name;
	COccupancyGridMap2D grid;
	std::vector<TSegment2D> gt;
	bool has_gt = false;
};

/** The output of one method on one map. */
struct Run
{
	std::string method;
	std::vector<TSegment2D> segments;
	double seconds = 0;
	std::string note;  //!< vectorizer: stop reason and generations
};

/** One row of the table. */
struct Row
{
	std::string map, method, note;
	mrpt_rpv::Quality q;
	rpv_synth::GtQuality g;
	bool has_gt = false;
	double seconds = 0, x_hough = kNaN;
};

/** What to run, from the command line. */
struct Settings
{
	std::vector<std::string> maps;
	mrpt_rpv::Options options;
	std::vector<std::string> modes;	 //!< one vectorizer run per mode
	std::vector<std::string> peers;	 //!< hough, lsd, lsd-render
	std::string sweep_key;
	std::vector<std::string> sweep_values;
	std::string out_dir, table_file, tsv_file, plot_file;
	bool plot_per_map = false, quiet = false;
	/** Fixed points for the trade-off picture (e.g. PEERS.md's methods):
	 * label, mean F1, mean segments. */
	struct Reference
	{
		std::string label;
		double f1 = 0, segments = 0;
	};
	std::vector<Reference> references;
};

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::vector<std::string> splitList(const std::string& s)
{
	std::vector<std::string> out;
	std::stringstream ss(s);
	for (std::string item; std::getline(ss, item, ',');)
		if (!item.empty()) out.push_back(item);
	return out;
}

/** Sets one [RPV] key through the options' own INI parser (which names a
 * bad key or value). */
void setOption(mrpt_rpv::Options& o, const std::string& key, const std::string& value)
{
	mrpt::config::CConfigFileMemory ini("[RPV]\n" + key + " = " + value + "\n");
	o.loadFromConfigFile(ini, "RPV");
}

MapCase loadCase(const std::string& path)
{
	MapCase c;
	c.path = path;
	c.name = rpv_synth::mapName(path);
	c.grid = rpv_synth::loadGridMap(path);
	const std::string gt = rpv_synth::mapStem(path) + ".gt.csv";
	if (mrpt::system::fileExists(gt))
	{
		c.gt = rpv_synth::readSegmentsCsv(gt);
		c.has_gt = true;
	}
	return c;
}

Run runVectorizer(const MapCase& m, const mrpt_rpv::Options& o, const std::string& label, bool quiet)
{
	if (!quiet) std::fprintf(stderr, "  %-24s %-18s ...", m.name.c_str(), label.c_str());
	const auto t0 = Clock::now();
	const mrpt_rpv::Result r = mrpt_rpv::vectorize(m.grid, o);
	Run run{label, r.segments, secondsSince(t0), ""};
	run.note = toString(r.stop_reason) + ", " + std::to_string(r.generations) + " gen";
	if (!quiet) std::fprintf(stderr, " %5zu segments, %.1f s (%s)\n", r.segments.size(), run.seconds, run.note.c_str());
	return run;
}

std::vector<Run> runPeers(const MapCase& m, const std::vector<std::string>& peers)
{
	std::vector<Run> out;
	for (const std::string& p : peers)
	{
		PeerResult r;
		if (p == "hough") r = houghPeer(m.grid);
		else if (p == "lsd") r = lsdPeer(m.grid, LsdImage::Mask);
		else if (p == "lsd-render") r = lsdPeer(m.grid, LsdImage::Render);
		else throw std::invalid_argument("unknown peer '" + p + "' (hough|lsd|lsd-render)");
		out.push_back({p, r.segments, r.elapsed_s, ""});
	}
	return out;
}

Row score(const MapCase& m, const Run& run)
{
	Row r;
	r.map = m.name;
	r.method = run.method;
	r.note = run.note;
	r.seconds = run.seconds;
	r.q = mrpt_rpv::evaluateQuality(m.grid, run.segments);
	r.has_gt = m.has_gt;
	if (m.has_gt) r.g = rpv_synth::evaluateGroundTruth(m.grid, run.segments, m.gt);
	return r;
}

/** Scores the runs of one map, with their time against Hough's. */
std::vector<Row> scoreMap(const MapCase& m, const std::vector<Run>& runs, const std::string& out_dir)
{
	std::vector<Row> rows;
	double hough_s = kNaN;
	for (const Run& run : runs)
	{
		rows.push_back(score(m, run));
		if (run.method == "hough") hough_s = run.seconds;
		if (!out_dir.empty())
		{
			const auto dir = std::filesystem::path(out_dir) / m.name;
			std::filesystem::create_directories(dir);
			rpv_synth::writeSegmentsCsv(run.segments, (dir / (run.method + ".csv")).string());
		}
	}
	for (Row& r : rows) r.x_hough = r.seconds / hough_s;
	return rows;
}

// --- tables ------------------------------------------------------------------

std::string fmt(double v, int prec = 3)
{
	if (!std::isfinite(v)) return "-";
	char b[64];
	std::snprintf(b, sizeof b, "%.*f", prec, v);
	return b;
}

std::string fmtCount(double v)
{
	if (!std::isfinite(v)) return "-";
	char b[64];
	std::snprintf(b, sizeof b, v == std::floor(v) ? "%.0f" : "%.1f", v);
	return b;
}

void printRows(std::ostream& o, const std::vector<Row>& rows)
{
	o << "| map | method | segments | recall | precision | F1 | free_viol | GT recall | seg/GT | time ms | x Hough | "
		 "notes |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
	for (const Row& r : rows)
		o << "| " << r.map << " | " << r.method << " | " << r.q.n_segments << " | " << fmt(r.q.recall) << " | "
		  << fmt(r.q.precision) << " | " << fmt(r.q.f1) << " | " << fmt(r.q.free_violation) << " | "
		  << (r.has_gt ? fmt(r.g.length_recall) : "-") << " | " << (r.has_gt ? fmt(r.g.segments_per_gt, 2) : "-")
		  << " | " << fmt(1000 * r.seconds, r.seconds < 0.01 ? 1 : 0) << " | " << fmt(r.x_hough, 1) << " | " << r.note << " |\n";
}

/** Means per method (in order of first appearance) over the maps. */
struct Mean
{
	std::string method;
	size_t maps = 0, gt_maps = 0;
	double segments = 0, recall = 0, precision = 0, f1 = 0, free_violation = 0, gt_recall = 0, seg_per_gt = 0;
	double ms = 0, log_x_hough = 0;
	size_t n_x = 0;
};

std::vector<Mean> means(const std::vector<Row>& rows)
{
	std::vector<Mean> out;
	std::map<std::string, size_t> index;
	for (const Row& r : rows)
	{
		auto [it, added] = index.emplace(r.method, out.size());
		if (added) out.push_back(Mean{r.method});
		Mean& m = out[it->second];
		m.maps++;
		m.segments += double(r.q.n_segments);
		m.recall += r.q.recall, m.precision += r.q.precision, m.f1 += r.q.f1;
		m.free_violation += r.q.free_violation;
		m.ms += 1000 * r.seconds;
		if (std::isfinite(r.x_hough) && r.x_hough > 0) m.log_x_hough += std::log(r.x_hough), m.n_x++;
		if (r.has_gt && std::isfinite(r.g.length_recall))
		{
			m.gt_maps++;
			m.gt_recall += r.g.length_recall;
			m.seg_per_gt += r.g.segments_per_gt;
		}
	}
	for (Mean& m : out)
	{
		const double n = double(m.maps), g = double(m.gt_maps);
		m.segments /= n, m.recall /= n, m.precision /= n, m.f1 /= n, m.free_violation /= n, m.ms /= n;
		m.gt_recall = g > 0 ? m.gt_recall / g : kNaN;
		m.seg_per_gt = g > 0 ? m.seg_per_gt / g : kNaN;
		m.log_x_hough = m.n_x ? std::exp(m.log_x_hough / double(m.n_x)) : kNaN;	 // geometric mean
	}
	return out;
}

void printMeans(std::ostream& o, const std::vector<Mean>& ms)
{
	o << "| method | maps | mean segments | mean recall | mean precision | mean F1 | mean free_viol | mean GT recall | "
		 "mean seg/GT | mean time ms | x Hough (geomean) |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
	for (const Mean& m : ms)
		o << "| " << m.method << " | " << m.maps << " | " << fmtCount(std::round(m.segments * 10) / 10) << " | "
		  << fmt(m.recall) << " | " << fmt(m.precision) << " | " << fmt(m.f1) << " | " << fmt(m.free_violation)
		  << " | " << (m.gt_maps ? fmt(m.gt_recall) + " (" + std::to_string(m.gt_maps) + ")" : "-") << " | "
		  << fmt(m.seg_per_gt, 2) << " | " << fmt(m.ms, 0) << " | " << fmt(m.log_x_hough, 1) << " |\n";
}

void writeTsv(const std::string& path, const std::vector<Row>& rows)
{
	std::ostringstream o;
	o << "map\tmethod\tn_segments\trecall\tprecision\tf1\tfree_violation\tpaper_D\tgt_length_recall\t"
		 "gt_length_recall_any_angle\tsegments_per_gt\tseconds\tx_hough\tnote\n";
	o.precision(6);
	for (const Row& r : rows)
		o << r.map << '\t' << r.method << '\t' << r.q.n_segments << '\t' << r.q.recall << '\t' << r.q.precision << '\t'
		  << r.q.f1 << '\t' << r.q.free_violation << '\t' << r.q.paper_D << '\t'
		  << (r.has_gt ? r.g.length_recall : kNaN) << '\t' << (r.has_gt ? r.g.length_recall_any_angle : kNaN) << '\t'
		  << (r.has_gt ? r.g.segments_per_gt : kNaN) << '\t' << r.seconds << '\t' << r.x_hough << '\t' << r.note
		  << '\n';
	rpv_synth::writeFileAtomically(path, o.str());
}

// --- the trade-off picture ---------------------------------------------------

/** The panels of one trade-off picture: the sweep's curve and each peer. */
std::vector<PlotPanel> tradeoffPanels(const std::vector<Mean>& ms, const std::string& sweep_prefix,
	const std::string& key, bool with_gt, const std::vector<Settings::Reference>& refs)
{
	PlotPanel f1{"F1 against number of segments", "segments", "F1", true, {}};
	PlotPanel gt{"ground truth: length recall against segments per true wall", "segments per ground-truth segment",
				 "GT length recall (2 cells, 5 deg)", true, {}};
	PlotSeries curve{"vectorizer, " + key + " swept", "#1f77b4", {}, {}, {}, true, PlotSeries::Marker::Circle};
	PlotSeries curve_gt = curve;
	const char* colours[] = {"#d62728", "#2ca02c", "#9467bd", "#8c564b"};
	const PlotSeries::Marker markers[] = {PlotSeries::Marker::Square, PlotSeries::Marker::Triangle,
										  PlotSeries::Marker::Diamond, PlotSeries::Marker::Square};
	size_t k = 0;
	for (const Mean& m : ms)
	{
		if (m.method.rfind(sweep_prefix, 0) == 0)
		{
			const std::string tag = m.method.substr(sweep_prefix.size());
			curve.x.push_back(m.segments), curve.y.push_back(m.f1), curve.tags.push_back(tag);
			curve_gt.x.push_back(m.seg_per_gt), curve_gt.y.push_back(m.gt_recall), curve_gt.tags.push_back(tag);
			continue;
		}
		PlotSeries p{m.method, colours[k % 4], {m.segments}, {m.f1}, {}, false, markers[k % 4]};
		PlotSeries pg = p;
		pg.x = {m.seg_per_gt}, pg.y = {m.gt_recall};
		f1.series.push_back(p), gt.series.push_back(pg);
		k++;
	}
	if (!refs.empty())
	{
		PlotSeries fixed{"fixed points (--reference)", "#7f7f7f", {}, {}, {}, false, PlotSeries::Marker::Diamond};
		for (const auto& r : refs) fixed.x.push_back(r.segments), fixed.y.push_back(r.f1), fixed.tags.push_back(r.label);
		f1.series.push_back(fixed);
	}
	f1.series.insert(f1.series.begin(), curve);
	gt.series.insert(gt.series.begin(), curve_gt);
	if (with_gt) return {f1, gt};
	return {f1};
}

void writePlot(
	const std::string& path, const std::vector<Row>& rows, const Settings& s, const std::string& title)
{
	bool all_gt = !rows.empty();
	for (const Row& r : rows) all_gt = all_gt && r.has_gt;
	const auto panels = tradeoffPanels(means(rows), "rpv " + s.sweep_key + "=", s.sweep_key, all_gt, s.references);
	rpv_synth::writeFileAtomically(path, svgPlot(panels, title));
}

// --- the command line ----------------------------------------------------------

bool askedForHelp(int argc, char** argv)
{
	for (int i = 1; i < argc; i++)
	{
		const std::string a = argv[i];
		if (a == "-h" || a == "--help" || a == "--version") return true;
	}
	return false;
}

/** Parses the command line into `s`; returns an exit code >= 0 to stop. */
int parseArgs(int argc, char** argv, Settings& s)
{
	TCLAP::CmdLine cmd(
		"rpv-bench-quality: the vectorizer against HoughLinesP and LSD, scored by evaluateQuality", ' ',
		MRPT_RPV_VERSION_STRING);
	TCLAP::UnlabeledMultiArg<std::string> maps("maps", "Maps: ROS .yaml, .gridmap(.gz); NAME.gt.csv next to a map is its ground truth", true, "MAP", cmd);
	TCLAP::ValueArg<std::string> config("c", "config", "INI file with an [RPV] section", false, "", "FILE.ini", cmd);
	TCLAP::ValueArg<std::string> mode("", "mode", "Vectorizer mode (overrides the INI)", false, "", "paper|weighted|enhanced", cmd);
	TCLAP::ValueArg<std::string> modes("", "modes", "Run the vectorizer once per mode, e.g. paper,weighted, or none (default: the one mode of the options)", false, "", "LIST", cmd);
	TCLAP::ValueArg<double> line_penalty("", "line-penalty", "Cost per line of the paper/weighted fitness", false, 0, "X", cmd);
	TCLAP::ValueArg<uint64_t> seed("", "seed", "Seed of the vectorizer", false, 1, "N", cmd);
	TCLAP::ValueArg<double> max_seconds("", "max-seconds", "Time budget per vectorizer run", false, 0, "S", cmd);
	TCLAP::MultiArg<std::string> set("", "set", "Any [RPV] option, KEY=VALUE (repeatable)", false, "KEY=VALUE", cmd);
	TCLAP::ValueArg<std::string> peers("", "peers", "Classical methods: hough,lsd,lsd-render or none", false, "hough,lsd", "LIST", cmd);
	TCLAP::ValueArg<std::string> sweep("", "sweep", "Sweep one option, e.g. line_penalty=1,2,5,10: the trade-off curve", false, "", "KEY=V1,V2,...", cmd);
	TCLAP::ValueArg<std::string> plot("", "plot", "Sweep: write the trade-off picture (SVG; mean over the maps)", false, "", "FILE.svg", cmd);
	TCLAP::SwitchArg plot_per_map("", "plot-per-map", "Sweep: also FILE-MAP.svg for every map", cmd, false);
	TCLAP::MultiArg<std::string> reference("", "reference", "Sweep picture: a fixed point LABEL=F1/SEGMENTS, e.g. a method of PEERS.md (repeatable)", false, "LABEL=F1/SEGS", cmd);
	TCLAP::ValueArg<std::string> out_dir("o", "out-dir", "Write every method's segments to DIR/MAP/METHOD.csv", false, "", "DIR", cmd);
	TCLAP::ValueArg<std::string> table("", "table", "Also write the markdown table to this file", false, "", "FILE.md", cmd);
	TCLAP::ValueArg<std::string> tsv("", "tsv", "Also write every row as TSV", false, "", "FILE.tsv", cmd);
	TCLAP::SwitchArg quiet("q", "quiet", "No progress on stderr", cmd, false);
	if (!cmd.parse(argc, argv)) return askedForHelp(argc, argv) ? 0 : 2;

	s.maps = maps.getValue();
	if (config.isSet())
	{
		if (!mrpt::system::fileExists(config.getValue()))
			throw std::invalid_argument(config.getValue() + ": no such file");
		s.options.loadFromConfigFile(mrpt::config::CConfigFile(config.getValue()), "RPV");
	}
	for (const std::string& kv : set.getValue())
	{
		const auto eq = kv.find('=');
		if (eq == std::string::npos) throw std::invalid_argument("--set " + kv + ": expected KEY=VALUE");
		setOption(s.options, kv.substr(0, eq), kv.substr(eq + 1));
	}
	if (mode.isSet()) setOption(s.options, "mode", mode.getValue());
	if (line_penalty.isSet()) s.options.line_penalty = line_penalty.getValue();
	if (seed.isSet()) s.options.seed = seed.getValue();
	if (max_seconds.isSet()) s.options.max_seconds = max_seconds.getValue();
	s.options.validate();
	s.modes = modes.isSet() ? splitList(modes.getValue()) : std::vector<std::string>{toString(s.options.mode)};
	if (modes.getValue() == "none") s.modes.clear();
	for (const std::string& m : s.modes) mrpt_rpv::modeFromString(m);	 // throws on a bad one
	s.peers = peers.getValue() == "none" ? std::vector<std::string>{} : splitList(peers.getValue());
	if (sweep.isSet())
	{
		const auto eq = sweep.getValue().find('=');
		if (eq == std::string::npos) throw std::invalid_argument("--sweep: expected KEY=V1,V2,...");
		s.sweep_key = sweep.getValue().substr(0, eq);
		s.sweep_values = splitList(sweep.getValue().substr(eq + 1));
		for (const std::string& v : s.sweep_values)
		{
			mrpt_rpv::Options probe = s.options;
			setOption(probe, s.sweep_key, v);
			probe.validate();
		}
	}
	s.plot_file = plot.getValue();
	s.plot_per_map = plot_per_map.getValue();
	for (const std::string& ref : reference.getValue())
	{
		const auto eq = ref.rfind('='), slash = ref.rfind('/');
		Settings::Reference r;
		try
		{
			if (eq == std::string::npos || slash == std::string::npos || slash < eq) throw std::invalid_argument("");
			r = {ref.substr(0, eq), std::stod(ref.substr(eq + 1, slash - eq - 1)), std::stod(ref.substr(slash + 1))};
		}
		catch (const std::exception&)
		{
			throw std::invalid_argument("--reference '" + ref + "': expected LABEL=F1/SEGMENTS");
		}
		s.references.push_back(r);
	}
	s.out_dir = out_dir.getValue();
	s.table_file = table.getValue();
	s.tsv_file = tsv.getValue();
	s.quiet = quiet.getValue();
	return -1;
}

/** The runs of one map: peers, then the vectorizer per mode or per sweep
 * value. */
std::vector<Run> runAll(const MapCase& m, const Settings& s)
{
	std::vector<Run> runs = runPeers(m, s.peers);
	if (!s.sweep_key.empty())
		for (const std::string& v : s.sweep_values)
		{
			mrpt_rpv::Options o = s.options;
			setOption(o, s.sweep_key, v);
			runs.push_back(runVectorizer(m, o, "rpv " + s.sweep_key + "=" + v, s.quiet));
		}
	else
		for (const std::string& mode : s.modes)
		{
			mrpt_rpv::Options o = s.options;
			o.mode = mrpt_rpv::modeFromString(mode);
			runs.push_back(runVectorizer(m, o, "rpv-" + mode, s.quiet));
		}
	return runs;
}

/** FILE.svg -> FILE-MAP.svg */
std::string perMapPlotPath(const std::string& plot, const std::string& map)
{
	const bool svg = plot.size() >= 4 && plot.compare(plot.size() - 4, 4, ".svg") == 0;
	return (svg ? plot.substr(0, plot.size() - 4) : plot) + "-" + map + ".svg";
}

std::string settingsLine(const Settings& s)
{
	std::ostringstream o;
	std::string modes;
	for (const std::string& m : s.modes) modes += (modes.empty() ? "" : ",") + m;
	o << "vectorizer: mode " << (s.sweep_key.empty() ? modes : toString(s.options.mode)) << ", seed " << s.options.seed << ", max_seconds " << s.options.max_seconds << ", line_penalty "
	  << s.options.line_penalty << ", line_cost " << s.options.line_cost << ", threads " << s.options.threads
	  << (s.sweep_key.empty() ? "" : "; sweep " + s.sweep_key) << "; mrpt_rpv " << MRPT_RPV_VERSION_STRING;
	return o.str();
}

int run(int argc, char** argv)
{
	Settings s;
	try
	{
		if (const int rc = parseArgs(argc, argv, s); rc >= 0) return rc;
	}
	catch (const std::invalid_argument& e)
	{
		std::cerr << "rpv-bench-quality: " << e.what() << "\n";
		return 2;
	}
	std::vector<Row> rows;
	for (const std::string& path : s.maps)
	{
		MapCase m;
		try
		{
			m = loadCase(path);
		}
		catch (const std::runtime_error& e)
		{
			std::cerr << "rpv-bench-quality: " << e.what() << "\n";
			return 2;
		}
		const std::vector<Row> map_rows = scoreMap(m, runAll(m, s), s.out_dir);
		rows.insert(rows.end(), map_rows.begin(), map_rows.end());
		if (s.plot_per_map && !s.plot_file.empty() && !s.sweep_key.empty())
			writePlot(perMapPlotPath(s.plot_file, m.name),
					  map_rows, s, m.name + ", mode " + toString(s.options.mode));
	}
	std::ostringstream md;
	md << "_" << settingsLine(s) << "_\n\n### Per map\n\n";
	printRows(md, rows);
	md << "\n### Means over the maps\n\n";
	printMeans(md, means(rows));
	std::cout << md.str();
	if (!s.table_file.empty()) rpv_synth::writeFileAtomically(s.table_file, md.str());
	if (!s.tsv_file.empty()) writeTsv(s.tsv_file, rows);
	if (!s.plot_file.empty() && !s.sweep_key.empty())
		writePlot(s.plot_file, rows, s,
				  "mode " + toString(s.options.mode) + ", " + fmt(s.options.max_seconds, 0) + " s per run: trade-off over " +
					  std::to_string(s.maps.size()) + " maps (means)");
	return 0;
}
}  // namespace
}  // namespace rpv_bench

int main(int argc, char** argv)
{
	try
	{
		return rpv_bench::run(argc, argv);
	}
	catch (const std::exception& e)
	{
		std::cerr << "rpv-bench-quality: " << mrpt::exception_to_str(e) << "\n";
		return 1;
	}
}
