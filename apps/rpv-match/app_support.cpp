#include "app_support.h"

#include <mrpt/config/CConfigFile.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/img/CImage.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservationOdometry.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3DPDF.h>
#include <mrpt/system/datetime.h>
#include <mrpt/system/filesystem.h>
#include <mrpt/version.h>
#include <mrpt_rpv/io/atomic_file.h>
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/options_io.h>
#include <mrpt_rpv/io/segments_io.h>
#include <mrpt_rpv/vectorize.h>
#include <mrpt_rpv/version.h>

#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace rpv_apps
{
namespace io = mrpt_rpv::io;
using io::InputError;
using io::OutputError;
using nlohmann::json;

// --- command line -------------------------------------------------------------

void CliOutput::usage(TCLAP::CmdLineInterface& c)
{
	TCLAP::StdOutput::usage(c);
	std::cout << m_epilogue << std::endl;
}

void CliOutput::failure(TCLAP::CmdLineInterface&, TCLAP::ArgException& e)
{
	failed = true;
	std::cerr << m_tool << ": " << e.error() << (e.argId().empty() ? "" : " (" + e.argId() + ")") << "\nTry '"
			  << m_tool << " --help'." << std::endl;
}

std::string versionText() { return std::string(MRPT_RPV_VERSION_STRING) + " (MRPT " + MRPT_version_str + ")"; }

TPose2D parsePose(const std::string& text, const std::string& flag)
{
	double v[3];
	std::stringstream ss(text);
	std::string f;
	int n = 0;
	while (std::getline(ss, f, ','))
	{
		const auto b = f.find_first_not_of(" \t"), e = f.find_last_not_of(" \t");
		if (n == 3 || b == std::string::npos) throw InputError(flag, "'" + text + "' is not X,Y,PHI (metres, metres, degrees)");
		f = f.substr(b, e - b + 1);
		const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v[n]);
		if (ec != std::errc() || ptr != f.data() + f.size() || !std::isfinite(v[n]))
			throw InputError(flag, "'" + text + "' is not X,Y,PHI (metres, metres, degrees)");
		n++;
	}
	if (n != 3) throw InputError(flag, "'" + text + "' is not X,Y,PHI (metres, metres, degrees)");
	return {v[0], v[1], mrpt::DEG2RAD(v[2])};
}

bool endsWith(const std::string& path, const std::string& ending)
{
	if (path.size() < ending.size()) return false;
	for (size_t i = 0; i < ending.size(); i++)
		if (std::tolower(static_cast<unsigned char>(path[path.size() - ending.size() + i])) != ending[i]) return false;
	return true;
}

// --- options -------------------------------------------------------------------

void loadConfig(
	const std::string& path, mrpt_rpv::Options* rpv, mrpt_rpv::MatchOptions* match, mrpt_rpv::MergeOptions* merge,
	std::vector<std::string>* warnings)
{
	if (!mrpt::system::fileExists(path)) throw InputError(path, "no such config file");
	if (rpv)
	{
		std::vector<std::string> w;
		io::loadOptionsFile(path, *rpv, &w);
		(void)w;  // no [RPV] section is fine: the apps' configs are shared
	}
	std::vector<std::string> sections;
	try
	{
		mrpt::config::CConfigFile ini(path);
		ini.getAllSections(sections);
		if (match) match->loadFromConfigFile(ini, "MATCH");
		if (merge)
		{
			merge->loadFromConfigFile(ini, "MERGE");
			merge->refine.loadFromConfigFile(ini, "MERGE_MATCH");
		}
		if (match) match->validate();
		if (merge) merge->validate();
	}
	catch (const std::invalid_argument& e)
	{
		throw InputError(path, e.what());
	}
	catch (const std::exception& e)
	{
		// MRPT's syntax errors (e.g. an unclosed "$env{"): std::runtime_error.
		std::string why = e.what();
		why.erase(std::min(why.find('\n'), why.size()));
		throw InputError(path, why);
	}
	auto has = [&](const char* s) { return std::find(sections.begin(), sections.end(), s) != sections.end(); };
	if (warnings && !has("RPV") && !has("MATCH") && !has("MERGE"))
		warnings->push_back(path + ": no [RPV], [MATCH] or [MERGE] section: defaults used");
}

std::string iniText(const std::vector<std::pair<const mrpt::config::CLoadableOptions*, std::string>>& sections)
{
	mrpt::config::CConfigFileMemory ini;
	for (const auto& [o, name] : sections) o->saveToConfigFile(ini, name);
	return ini.getContent();
}

// --- inputs --------------------------------------------------------------------

bool isVectorFile(const std::string& path)
{
	return endsWith(path, ".csv") || endsWith(path, ".geojson") || endsWith(path, ".json");
}

VectorMap loadVectorMap(const std::string& path, const mrpt_rpv::Options& rpv, const io::LoadOptions& lo)
{
	if (!mrpt::system::fileExists(path)) throw InputError(path, "no such file");
	VectorMap m;
	m.path = path;
	if (isVectorFile(path))
	{
		m.kind = endsWith(path, ".csv") ? "csv" : "geojson";
		m.segments = io::readSegments(path).segments;
		if (m.segments.empty()) throw InputError(path, "the vector map holds no segments");
		return m;
	}
	if (io::detectMapFormat(path) == io::MapFormat::Image && lo.resolution <= 0)
		throw InputError(path, "a plain image needs --resolution M (metres per pixel)");
	m.grid = std::make_shared<io::LoadedMap>(io::loadMap(path, lo));
	m.kind = io::toString(m.grid->info.format);
	m.result = mrpt_rpv::vectorize(m.grid->grid, rpv);
	m.segments = m.result->segments;
	if (m.segments.empty())
		throw InputError(path, "the grid map vectorized to no segments (" + toString(m.result->stop_reason) + ")");
	return m;
}

KeyframeSource keyframeSourceOf(const std::string& path)
{
	if (endsWith(path, ".simplemap") || endsWith(path, ".simplemap.gz")) return KeyframeSource::SimpleMap;
	if (endsWith(path, ".rawlog") || endsWith(path, ".rawlog.gz")) return KeyframeSource::Rawlog;
	throw InputError(path, "unknown input kind (expected .simplemap, .simplemap.gz, .rawlog or .rawlog.gz)");
}

namespace
{
/** Resident memory of process `pid`, bytes (0 if unknown). */
uint64_t residentBytes(pid_t pid)
{
	std::ifstream f("/proc/" + std::to_string(pid) + "/statm");
	uint64_t size = 0, resident = 0;
	f >> size >> resident;
	return resident * uint64_t(sysconf(_SC_PAGESIZE));
}

/** MRPT's deserializers trust the lengths in a file: a corrupt length makes
 * them allocate and fill up to 4 GiB per string or vector before they notice
 * that the file ends (found by fuzzing), and a corrupt object may crash
 * them. So `read` runs first in a child process, killed if it needs more
 * than `max_bytes` of memory or `max_seconds`. Returns why the file must not be read
 * in-process, or "" (read it: the child succeeded or threw, and the
 * in-process read then throws the same error with its message). A
 * sanitizer or libFuzzer report in the child (e.g. libFuzzer's
 * -malloc_limit_mb) ends it with another exit code: the file is rejected. */
std::string probeInChild(const std::function<void()>& read, uint64_t max_bytes, double max_seconds)
{
	const auto start = std::chrono::steady_clock::now();
	const uint64_t base = residentBytes(getpid());
	const pid_t pid = fork();
	if (pid < 0) return "";	 // cannot fork: read in-process, unprotected
	if (pid == 0)
	{
		prctl(PR_SET_PDEATHSIG, SIGKILL);  // dies with its parent
		int code = 0;
		try
		{
			read();
		}
		catch (...)
		{
			code = 3;
		}
		_exit(code);
	}
	for (int ms = 1;; ms = std::min(2 * ms, 10))
	{
		int status = 0;
		const pid_t r = waitpid(pid, &status, WNOHANG);
		if (r == pid)
		{
			if (WIFEXITED(status) && (WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 3)) return "";
			if (WIFSIGNALED(status))
				return "corrupt MRPT data (reading it crashes MRPT: signal " + std::to_string(WTERMSIG(status)) + ")";
			return "corrupt MRPT data (reading it fails: exit code " + std::to_string(WEXITSTATUS(status)) + ")";
		}
		if (r < 0) return "";  // not our child any more (SIGCHLD ignored?)
		const bool too_big = residentBytes(pid) > base + max_bytes;
		if (too_big || std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > max_seconds)
		{
			kill(pid, SIGKILL);
			waitpid(pid, &status, 0);
			return "corrupt MRPT data: reading it takes more than " +
				   (too_big ? std::to_string(max_bytes >> 20) + " MiB of memory"
							: std::to_string(int(max_seconds)) + " s") +
				   " (a corrupt length?)";
		}
		std::this_thread::sleep_for(std::chrono::milliseconds(ms));
	}
}
}  // namespace

mrpt::maps::CSimpleMap loadSimpleMap(const std::string& path)
{
	if (!mrpt::system::fileExists(path)) throw InputError(path, "no such file");
	// 64 bytes of memory per byte of (compressed) file and 1 s per MiB are
	// far more than any real simplemap needs (MRPT reads tens of MiB/s).
	std::error_code ec;
	const uint64_t file_bytes = std::filesystem::file_size(path, ec);
	const uint64_t max_bytes = std::max<uint64_t>(uint64_t(256) << 20, 64 * (ec ? 0 : file_bytes));
	const double max_seconds = 5.0 + double(ec ? 0 : file_bytes) / double(1 << 20);
	const std::string unsafe = probeInChild(
		[&] {
			mrpt::maps::CSimpleMap probe;
			if (!probe.loadFromFile(path)) throw std::runtime_error("");
		},
		max_bytes, max_seconds);
	if (!unsafe.empty()) throw InputError(path, "not a readable MRPT simplemap (CSimpleMap): " + unsafe);
	mrpt::maps::CSimpleMap sm;
	bool ok = false;
	try
	{
		ok = sm.loadFromFile(path);
	}
	catch (const std::exception& e)
	{
		throw InputError(path, std::string("not a readable MRPT simplemap (CSimpleMap): ") + e.what());
	}
	if (!ok) throw InputError(path, "not a readable MRPT simplemap (CSimpleMap): corrupt, truncated or another class");
	if (sm.empty()) throw InputError(path, "the simplemap holds no keyframes");
	return sm;
}

mrpt::obs::CRawlog loadRawlog(const std::string& path)
{
	if (!mrpt::system::fileExists(path)) throw InputError(path, "no such file");
	mrpt::obs::CRawlog rl;
	bool ok = false;
	try
	{
		ok = rl.loadFromRawLogFile(path);
	}
	catch (const std::exception& e)
	{
		throw InputError(path, std::string("not a readable MRPT rawlog: ") + e.what());
	}
	if (!ok) throw InputError(path, "not a readable MRPT rawlog: corrupt or truncated");
	if (rl.empty()) throw InputError(path, "the rawlog holds no actions or observations");
	return rl;
}

namespace
{
TPose2D toTPose(const mrpt::poses::CPose2D& p) { return {p.x(), p.y(), p.phi()}; }

double timestampOf(const mrpt::obs::CObservation& o)
{
	return o.timestamp == mrpt::Clock::time_point() ? 0.0 : mrpt::Clock::toDouble(o.timestamp);
}
}  // namespace

std::vector<ScanRecord> simpleMapScans(const mrpt::maps::CSimpleMap& sm)
{
	std::vector<ScanRecord> out;
	for (size_t i = 0; i < sm.size(); i++)
	{
		const auto [pdf, sf] = sm.get(i);
		if (!sf || !pdf) continue;
		auto scan = sf->getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
		if (!scan) continue;
		const auto p = pdf->getMeanVal();
		out.push_back({i, scan, {p.x(), p.y(), p.yaw()}, {0, 0, 0}, timestampOf(*scan)});
	}
	return out;
}

std::vector<ScanRecord> rawlogScans(const mrpt::obs::CRawlog& rl)
{
	std::vector<ScanRecord> out;
	mrpt::poses::CPose2D odo_since;	 // accumulated since the last scan
	std::optional<mrpt::poses::CPose2D> last_odo;  // last absolute odometry reading
	auto addScan = [&](size_t i, const mrpt::obs::CObservation2DRangeScan::Ptr& s) {
		out.push_back({i, s, {0, 0, 0}, toTPose(odo_since), timestampOf(*s)});
		odo_since = mrpt::poses::CPose2D();
	};
	for (size_t i = 0; i < rl.size(); i++)
		switch (rl.getType(i))
		{
			case mrpt::obs::CRawlog::etActionCollection:
				if (const auto mv = rl.getAsAction(i)->getBestMovementEstimation())
					odo_since = odo_since + mv->poseChange->getMeanVal();
				break;
			case mrpt::obs::CRawlog::etSensoryFrame:
				if (auto s = rl.getAsObservations(i)->getObservationByClass<mrpt::obs::CObservation2DRangeScan>())
					addScan(i, s);
				break;
			case mrpt::obs::CRawlog::etObservation:
			{
				const auto obs = rl.getAsObservation(i);
				if (auto odo = std::dynamic_pointer_cast<mrpt::obs::CObservationOdometry>(obs))
				{
					if (last_odo) odo_since = odo_since + (odo->odometry - *last_odo);
					last_odo = odo->odometry;
				}
				else if (auto s = std::dynamic_pointer_cast<mrpt::obs::CObservation2DRangeScan>(obs))
					addScan(i, s);
				break;
			}
			default: break;
		}
	return out;
}

std::vector<TPose2D> keyframePath(const mrpt::maps::CSimpleMap& sm)
{
	std::vector<TPose2D> out;
	for (size_t i = 0; i < sm.size(); i++)
	{
		const auto [pdf, sf] = sm.get(i);
		if (!pdf) continue;
		const auto p = pdf->getMeanVal();
		out.push_back({p.x(), p.y(), p.yaw()});
	}
	return out;
}

// --- outputs -------------------------------------------------------------------

namespace
{
mrpt::img::TColor parseColor(const std::string& c)
{
	const unsigned v = unsigned(std::stoul(c.substr(1), nullptr, 16));
	return mrpt::img::TColor(uint8_t(v >> 16), uint8_t(v >> 8), uint8_t(v));
}

struct Box
{
	double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
	void add(const TPoint2D& p)
	{
		x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
	}
	bool empty() const { return x0 > x1; }
};

Box boxOf(const Overlay& o)
{
	Box b;
	if (o.grid)
	{
		b.add({o.grid->getXMin(), o.grid->getYMin()});
		b.add({o.grid->getXMax(), o.grid->getYMax()});
	}
	for (const auto& l : o.lines)
		for (const auto& s : l.segments) b.add(s.point1), b.add(s.point2);
	for (const auto& p : o.paths)
		for (const auto& q : p.points) b.add(q);
	for (const auto& d : o.dots)
		for (const auto& q : d.points) b.add(q);
	if (b.empty()) b.add({0, 0}), b.add({1, 1});
	return b;
}

/** World -> pixel mapping of a picture. */
struct Frame
{
	double x0 = 0, y1 = 0, k = 1;  //!< left, top (metres), pixels per metre
	int W = 1, H = 1;
	int u(double x) const { return int(std::lround((x - x0) * k)); }
	int v(double y) const { return int(std::lround((y1 - y) * k)); }
};

mrpt::img::CImage pngCanvas(const Overlay& o, Frame& f)
{
	const Box b = boxOf(o);
	const double margin = 0.5;
	const double w = b.x1 - b.x0 + 2 * margin, h = b.y1 - b.y0 + 2 * margin;
	f.k = std::clamp(1400.0 / std::max(w, h), 5.0, 200.0);
	if (o.grid) f.k = std::max(f.k, 1.0 / o.grid->getResolution());
	f.k = std::min(f.k, 4000.0 / std::max(w, h));
	f.x0 = b.x0 - margin, f.y1 = b.y1 + margin;
	f.W = int(std::ceil(w * f.k)) + 1, f.H = int(std::ceil(h * f.k)) + 1;
	mrpt::img::CImage im(f.W, f.H, mrpt::img::CH_RGB);
	im.filledRectangle(0, 0, f.W - 1, f.H - 1, mrpt::img::TColor(255, 255, 255));
	if (!o.grid) return im;
	const auto& g = *o.grid;
	for (int v = 0; v < f.H; v++)
		for (int u = 0; u < f.W; u++)
		{
			const double x = f.x0 + (u + 0.5) / f.k, y = f.y1 - (v + 0.5) / f.k;
			if (x < g.getXMin() || x >= g.getXMax() || y < g.getYMin() || y >= g.getYMax()) continue;
			const auto c = uint8_t(std::lround(80 + 175 * g.getPos(float(x), float(y))));
			im.setPixel(u, v, mrpt::img::TColor(c, c, c));
		}
	return im;
}

void writePng(const std::string& path, const Overlay& o)
{
	Frame f;
	mrpt::img::CImage im = pngCanvas(o, f);
	for (const auto& d : o.dots)
	{
		const int r = int(std::max(0.0, std::round(d.radius_px)));
		for (const auto& q : d.points)
			im.filledRectangle(f.u(q.x) - r, f.v(q.y) - r, f.u(q.x) + r, f.v(q.y) + r, parseColor(d.color));
	}
	for (const auto& l : o.lines)
		for (const auto& s : l.segments)
			im.line(f.u(s.point1.x), f.v(s.point1.y), f.u(s.point2.x), f.v(s.point2.y), parseColor(l.color),
				unsigned(std::max(1.0, std::round(l.width_px))));
	for (const auto& p : o.paths)
	{
		const auto c = parseColor(p.color);
		for (size_t i = 1; i < p.points.size(); i++)
			im.line(f.u(p.points[i - 1].x), f.v(p.points[i - 1].y), f.u(p.points[i].x), f.v(p.points[i].y), c,
				unsigned(std::max(1.0, std::round(p.width_px))));
		if (p.markers)
			for (const auto& q : p.points) im.drawCircle(f.u(q.x), f.v(q.y), 3, c, 1);
	}
	if (!o.title.empty()) im.textOut(4, 4, o.title, mrpt::img::TColor(0, 0, 0));
	io::writeImageAtomically(path, im);  // CImage::saveToFile() misses a full disk
}

std::string num(double v)
{
	std::ostringstream s;
	s << std::setprecision(10) << io::roundNano(v);
	return s.str();
}

std::string xmlEscape(const std::string& s)
{
	std::string out;
	for (char c : s)
		switch (c)
		{
			case '&': out += "&amp;"; break;
			case '<': out += "&lt;"; break;
			case '>': out += "&gt;"; break;
			case '"': out += "&quot;"; break;
			default: out += c;
		}
	return out;
}

void writeSvg(const std::string& path, const Overlay& o)
{
	const Box b = boxOf(o);
	const double margin = 0.5, w = b.x1 - b.x0 + 2 * margin, h = b.y1 - b.y0 + 2 * margin;
	const double px_per_m = std::clamp(1200.0 / std::max(w, h), 1.0, 400.0), m_per_px = 1.0 / px_per_m;
	io::writeTextAtomically(path, [&](std::ostream& s) {
		s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
		  << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << std::lround(w * px_per_m)
		  << "\" height=\"" << std::lround(h * px_per_m) << "\" viewBox=\"" << num(b.x0 - margin) << ' '
		  << num(-(b.y1 + margin)) << ' ' << num(w) << ' ' << num(h) << "\">\n"
		  << " <title>" << xmlEscape(o.title) << "</title>\n"
		  << " <desc>User units are metres, map frame; the group below flips SVG's y axis.</desc>\n"
		  << " <rect x=\"" << num(b.x0 - margin) << "\" y=\"" << num(-(b.y1 + margin)) << "\" width=\"" << num(w)
		  << "\" height=\"" << num(h) << "\" fill=\"white\"/>\n"
		  << " <g transform=\"scale(1,-1)\">\n";
		for (const auto& l : o.lines)
		{
			s << "  <g id=\"" << xmlEscape(l.label) << "\" stroke=\"" << l.color << "\" stroke-width=\""
			  << num(l.width_px * m_per_px) << "\" stroke-linecap=\"round\" fill=\"none\">\n";
			for (const auto& q : l.segments)
				s << "   <line x1=\"" << num(q.point1.x) << "\" y1=\"" << num(q.point1.y) << "\" x2=\"" << num(q.point2.x)
				  << "\" y2=\"" << num(q.point2.y) << "\"/>\n";
			s << "  </g>\n";
		}
		for (const auto& d : o.dots)
		{
			s << "  <g fill=\"" << d.color << "\">\n";
			for (const auto& q : d.points)
				s << "   <circle cx=\"" << num(q.x) << "\" cy=\"" << num(q.y) << "\" r=\""
				  << num(std::max(0.5, d.radius_px) * m_per_px) << "\"/>\n";
			s << "  </g>\n";
		}
		for (const auto& p : o.paths)
		{
			s << "  <polyline id=\"" << xmlEscape(p.label) << "\" fill=\"none\" stroke=\"" << p.color
			  << "\" stroke-width=\"" << num(p.width_px * m_per_px) << "\" points=\"";
			for (const auto& q : p.points) s << num(q.x) << ',' << num(q.y) << ' ';
			s << "\"/>\n";
		}
		s << " </g>\n</svg>\n";
	});
}
}  // namespace

void checkPicturePath(const std::string& path)
{
	if (!endsWith(path, ".png") && !endsWith(path, ".svg"))
		throw InputError(path, "unknown picture extension (supported: .png, .svg)");
}

void writeOverlay(const std::string& path, const Overlay& overlay)
{
	checkPicturePath(path);
	if (endsWith(path, ".png"))
		writePng(path, overlay);
	else
		writeSvg(path, overlay);
}

void writeJson(const std::string& path, const json& j)
{
	io::writeTextAtomically(path, [&](std::ostream& out) { out << j.dump(1) << "\n"; });
}

void checkVectorPath(const std::string& path)
{
	if (!endsWith(path, ".csv") && !endsWith(path, ".geojson") && !endsWith(path, ".svg"))
		throw InputError(path, "unknown output extension (supported: .csv, .geojson, .svg)");
}

void writeVectorMap(
	const std::string& path, const std::vector<TSegment2D>& segments, const std::map<std::string, std::string>& meta,
	const Overlay* svg_overlay)
{
	checkVectorPath(path);
	const io::SegmentFile f{segments, meta};
	if (endsWith(path, ".csv"))
		io::writeSegmentsCsv(path, f);
	else if (endsWith(path, ".geojson"))
		io::writeSegmentsGeoJson(path, f);
	else if (svg_overlay)
		writeOverlay(path, *svg_overlay);
	else
	{
		Overlay o;
		o.lines.push_back({segments, "#e62828", 1.5, "segments"});
		writeOverlay(path, o);
	}
}

json poseJson(const TPose2D& p)
{
	return {{"x", p.x}, {"y", p.y}, {"phi", p.phi}, {"phi_deg", mrpt::RAD2DEG(p.phi)}};
}

json matchJson(const mrpt_rpv::MatchResult& r)
{
	json cov = json::array();
	for (int i = 0; i < 3; i++) cov.push_back({r.covariance(i, 0), r.covariance(i, 1), r.covariance(i, 2)});
	return {{"pose", poseJson(r.pose)}, {"ok", r.ok()}, {"converged", r.converged},
		{"degenerate", r.degeneracy.degenerate},
		{"eigenvalues", {r.degeneracy.eigenvalues[0], r.degeneracy.eigenvalues[1], r.degeneracy.eigenvalues[2]}},
		{"weakest_direction",
			{r.degeneracy.weakest_direction[0], r.degeneracy.weakest_direction[1], r.degeneracy.weakest_direction[2]}},
		{"n_points", r.n_points}, {"n_inliers", r.n_inliers}, {"inlier_ratio", r.inlier_ratio}, {"rms", r.rms},
		{"iterations", r.iterations}, {"stages", r.stages}, {"covariance", cov}};
}

json optionsJson(const mrpt::config::CLoadableOptions& o, const std::string& section)
{
	mrpt::config::CConfigFileMemory ini;
	o.saveToConfigFile(ini, section);
	std::vector<std::string> keys;
	ini.getAllKeys(section, keys);
	json j = json::object();
	for (const auto& raw : keys)
	{
		std::string k = raw;
		k.erase(k.find_last_not_of(" \t") + 1);
		std::string v = ini.read_string(section, raw, "");
		for (const char* c : {"//", ";"})
			if (const auto pos = v.find(c); pos != std::string::npos) v.erase(pos);
		v.erase(v.find_last_not_of(" \t") + 1);
		double d = 0;
		const auto [ptr, ec] = std::from_chars(v.data(), v.data() + v.size(), d);
		if (!v.empty() && ec == std::errc() && ptr == v.data() + v.size())
			j[k] = d;
		else
			j[k] = v;
	}
	return j;
}

}  // namespace rpv_apps
