#include "slam_post.h"

#include <mrpt/img/CImage.h>
#include <mrpt/io/CMemoryStream.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt_rpv/io/atomic_file.h>
#include <mrpt_rpv/io/convert.h>
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/frame.h>
#include <mrpt_rpv/io/outputs.h>
#include <mrpt_rpv/io/segments_io.h>
#include <mrpt_rpv/metrics.h>
#include <mrpt_rpv/version.h>

#include <nlohmann/json.hpp>
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <mrpt_rpv/io/keyframes.h>
#include <mrpt_rpv/io/overlay.h>

#include "app_run.h"
#include "keyframe_input.h"
#include "slam_icp.h"

namespace rpv_slam_post
{
namespace io = mrpt_rpv::io;
using io::InputError;
using io::OutputError;
using nlohmann::json;

namespace
{
const char* kTool = "rpv-slam-post";

double msSince(std::chrono::steady_clock::time_point t0)
{
	return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

/** A rawlog through the ICP-SLAM into `k`. */
void readRawlogInto(Keyframes& k, const Config& c)
{
	k.kind = "rawlog";
	const auto rl = rpv_apps::readRawlog(kTool, k.path, c.accept_truncated);
	k.rawlog_entries = rl.size();
	const auto t0 = std::chrono::steady_clock::now();
	k.map = runIcpSlam(rl, k.path, c, k.slam_interrupted);
	k.slam_ms = msSince(t0);
}

/** Inserts keyframe i's observations at its pose (as loadFromSimpleMap()). */
void insertKeyframe(mrpt::maps::COccupancyGridMap2D& g, const mrpt::maps::CSimpleMap& sm, size_t i)
{
	const auto [pose, sf] = sm.get(i);
	if (pose && sf) sf->insertObservationsInto(g, pose->getMeanVal());
}

/** After a stop signal, grid insertion goes on for this long at most (the
 * best grid of a SLAM interrupted before it, soon). */
constexpr double kInsertionGraceMs = 500;
}  // namespace

std::string nameOf(const std::string& path)
{
	std::string name = io::mapName(path);
	for (const char* ext : {".simplemap", ".rawlog"})
		if (const auto pos = name.rfind(ext); pos != std::string::npos && pos + std::string(ext).size() == name.size())
			name.erase(pos);
	return name;
}

bool hasScans(const mrpt::maps::CSimpleMap& sm)
{
	for (size_t i = 0; i < sm.size(); i++)
		if (const auto [pose, sf] = sm.get(i); sf && sf->getObservationByClass<mrpt::obs::CObservation2DRangeScan>())
			return true;
	return false;
}

Keyframes readKeyframes(const std::string& path, const Config& c)
{
	Keyframes k;
	k.path = path;
	k.name = nameOf(path);
	if (io::keyframeSourceOf(path) == io::KeyframeSource::SimpleMap)
	{
		k.kind = "simplemap";
		k.map = rpv_apps::readSimpleMap(path);
		if (!hasScans(k.map)) throw InputError(path, "no keyframe holds a 2D laser scan (CObservation2DRangeScan)");
	}
	else
		readRawlogInto(k, c);
	checkGridSize(path, k.map, c);
	return k;
}

mrpt::maps::COccupancyGridMap2D buildGrid(const mrpt::maps::CSimpleMap& sm, const Config& c)
{
	// +-10 m: the grid loadFromSimpleMap() starts from (its clear()).
	mrpt::maps::COccupancyGridMap2D g(-10, 10, -10, 10, float(c.resolution));
	g.insertionOptions = c.insertion;
	std::optional<std::chrono::steady_clock::time_point> stop_seen;
	for (size_t i = 0; i < sm.size(); i++)
	{
		if (rpv_apps::stopRequested() && !stop_seen) stop_seen = std::chrono::steady_clock::now();
		if (stop_seen && msSince(*stop_seen) > kInsertionGraceMs) break;
		insertKeyframe(g, sm, i);
	}
	return g;
}

namespace
{
const char* const kStandard[] = {".gridmap.gz", ".pgm", ".yaml", ".csv", ".geojson", ".svg", "_path.csv", ".png", ".json"};
}

std::vector<std::string> outputsOf(
	const std::string& out_dir, const std::string& name, const std::vector<std::string>& extra_formats)
{
	std::vector<std::string> out;
	for (const char* ext : kStandard) out.push_back(out_dir + "/" + name + ext);
	for (const auto& ext : extra_formats) out.push_back(out_dir + "/" + name + "." + ext);
	return out;
}

void checkExtraFormats(const std::vector<std::string>& extra_formats, bool structure)
{
	for (size_t i = 0; i < extra_formats.size(); i++)
	{
		const std::string& ext = extra_formats[i];
		io::checkExtension("--formats", ext);  // never a path: the file stays in OUTDIR
		const std::string file = "NAME." + ext;
		const io::OutputFormat f = io::outputFormatOf(file);  // InputError for an unknown extension
		std::string low = "." + ext;
		std::transform(low.begin(), low.end(), low.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
		for (const char* std_ext : kStandard)
			if (low == std_ext) throw io::InputError("--formats", "'" + ext + "' is written anyway (the standard set)");
		for (size_t j = 0; j < i; j++)
			if (extra_formats[j] == ext) throw io::InputError("--formats", "'" + ext + "' is given twice");
		if (!structure && io::needsStructure(f))
			throw io::InputError("--formats", "'" + ext + "': a route graph needs the structure stage: drop --no-structure");
	}
}

namespace
{
std::string slurp(const std::string& path)
{
	std::ifstream f(path, std::ios::binary);
	std::stringstream s;
	s << f.rdbuf();
	return s.str();
}

/** Writes `text` over the temporary file `tmp` of the output `path`;
 * a failed write (disk full) is an OutputError. */
void rewriteChecked(const std::string& tmp, const std::string& path, const std::string& text)
{
	std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
	f << text;
	f.close();
	if (!f) throw OutputError(path, "write failed (disk full?)");
}

/** `data` as one gzip member, made in memory with zlib (MRPT's
 * compress_gz_data_block() goes through a temporary file, which a full disk
 * cuts without a word). */
std::vector<uint8_t> gzipped(const uint8_t* data, size_t size, const std::string& path)
{
	z_stream z = {};
	if (deflateInit2(&z, Z_DEFAULT_COMPRESSION, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
		throw OutputError(path, "gzip compression failed");
	std::vector<uint8_t> out(deflateBound(&z, uLong(size)) + 32);
	z.next_in = const_cast<Bytef*>(data), z.avail_in = uInt(size);
	z.next_out = out.data(), z.avail_out = uInt(out.size());
	const int rc = deflate(&z, Z_FINISH);
	out.resize(z.total_out);
	deflateEnd(&z);
	if (rc != Z_STREAM_END) throw OutputError(path, "gzip compression failed");
	return out;
}

void writeGridmap(const std::string& path, const mrpt::maps::COccupancyGridMap2D& g)
{
	// Compressed in memory, every byte written checked: MRPT's gzip file
	// stream does not report a full disk, and its read-back misses a cut
	// gzip trailer.
	mrpt::io::CMemoryStream mem;
	mrpt::serialization::archiveFrom(mem) << g;
	io::writeBytesAtomically(
		path, gzipped(static_cast<const uint8_t*>(mem.getRawBufferData()), mem.getTotalBytesCount(), path));
}

/** A file name as a YAML scalar: plain if it is only letters, digits and
 * "._-/", else single-quoted (quotes doubled; other bytes as they are, so
 * that the name read back is the file's). */
std::string yamlScalar(const std::string& name)
{
	const bool plain = !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
		return std::isalnum(c) || c == '.' || c == '_' || c == '-' || c == '/';
	});
	if (plain) return name;
	std::string q = "'";
	for (char ch : name) q += ch == '\'' ? std::string("''") : std::string(1, ch);
	return q + "'";
}

/** ROS map_server pair as the development maps are exported: grey = 255 *
 * p_free (mid-grey unknown), `mode: scale` (MRPT's reading). */
void writeRosMap(const std::string& yaml, const std::string& pgm, const mrpt::maps::COccupancyGridMap2D& g)
{
	mrpt::img::CImage img;
	g.getAsImage(img);	// what saveAsBitmapFile() writes, which misses a full disk
	io::writeImageAtomically(pgm, img);
	io::writeTextAtomically(yaml, [&](std::ostream& o) {
		char buf[256];
		std::snprintf(buf, sizeof(buf), "origin: [%.9g, %.9g, 0.0]\n", double(g.getXMin()), double(g.getYMin()));
		o << "# " << kTool << " " << MRPT_RPV_VERSION_STRING << ": grey = 255 * p_free (MRPT's mode: scale)\n"
		  << "image: " << yamlScalar(std::filesystem::path(pgm).filename().string()) << "\nresolution: " << g.getResolution() << "\n"
		  << buf << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\nmode: scale\n";
	});
}

/** "i,x,y,phi,timestamp" of keyframe i, "" if it has no pose. */
std::string pathRow(const mrpt::maps::CSimpleMap& sm, size_t i)
{
	const auto [pdf, sf] = sm.get(i);
	if (!pdf) return "";
	const auto p = pdf->getMeanVal();
	double t = 0;
	if (sf && sf->size() > 0 && sf->getObservationByIndex(0)->timestamp != mrpt::Clock::time_point())
		t = mrpt::Clock::toDouble(sf->getObservationByIndex(0)->timestamp);
	char buf[200];
	std::snprintf(buf, sizeof(buf), "%zu,%.6f,%.6f,%.6f,%.6f\n", i, p.x(), p.y(), p.yaw(), t);
	return buf;
}

void writePathCsv(const std::string& path, const mrpt::maps::CSimpleMap& sm)
{
	io::writeTextAtomically(path, [&](std::ostream& o) {
		o << "# " << kTool << " " << MRPT_RPV_VERSION_STRING << ": keyframe poses (mean), metres and radians\n"
		  << "index,x,y,phi,timestamp\n";
		for (size_t i = 0; i < sm.size(); i++) o << pathRow(sm, i);
	});
}

/** io's SVG overlay with the keyframe path drawn over it. */
void writeSvgWithPath(const std::string& path, const io::ExportData& d, const std::vector<mrpt::math::TPose2D>& kf)
{
	io::writeAtomically(path, [&](const std::string& tmp) {
		io::writeSvgOverlay(tmp, d);
		std::string svg = slurp(tmp);
		const auto end = svg.rfind("</g>");
		if (end == std::string::npos) throw OutputError(path, "unexpected SVG layout (no group to draw the path in)");
		std::ostringstream p;
		const double w = 3 * d.grid->getResolution();
		p << "  <polyline id=\"keyframe_path\" fill=\"none\" stroke=\"#1f5fd0\" stroke-width=\"" << w << "\" points=\"";
		for (const auto& q : kf) p << io::roundNano(q.x) << ',' << io::roundNano(q.y) << ' ';
		p << "\"/>\n  <g id=\"keyframes\" fill=\"#1f5fd0\">\n";
		for (const auto& q : kf)
			p << "   <circle cx=\"" << io::roundNano(q.x) << "\" cy=\"" << io::roundNano(q.y) << "\" r=\"" << w << "\"/>\n";
		p << "  </g>\n ";
		svg.insert(end, p.str());
		rewriteChecked(tmp, path, svg);
	});
}

json insertionJson(const mrpt::maps::COccupancyGridMap2D::TInsertionOptions& o)
{
	return {{"maxDistanceInsertion", o.maxDistanceInsertion}, {"maxOccupancyUpdateCertainty", o.maxOccupancyUpdateCertainty},
		{"maxFreenessUpdateCertainty", o.maxFreenessUpdateCertainty},
		{"considerInvalidRangesAsFreeSpace", o.considerInvalidRangesAsFreeSpace}, {"decimation", o.decimation}};
}

json slamJson(const Keyframes& kf, const Config& c, const mrpt::maps::COccupancyGridMap2D& g, const Outcome& out,
	const std::string& out_dir)
{
	const auto printable = [](const std::string& p) { return io::printablePath(p); };
	json j = {{"input", printable(kf.path)}, {"kind", kf.kind}, {"keyframes", kf.map.size()},
		{"grid", {{"resolution", g.getResolution()}, {"width", g.getSizeX()}, {"height", g.getSizeY()},
					 {"x_min", g.getXMin()}, {"y_min", g.getYMin()}, {"build_ms", out.build_ms}}},
		{"insertion_options", insertionJson(c.insertion)}, {"vectorize_ms", out.vectorize_ms},
		{"path", printable(out_dir + "/" + kf.name + "_path.csv")}, {"picture", printable(out_dir + "/" + kf.name + ".png")}};
	if (kf.kind == "rawlog")
		j["slam"] = {{"builder", "mrpt::slam::CMetricMapBuilderICP"}, {"rawlog_entries", kf.rawlog_entries},
			{"ms", kf.slam_ms}, {"interrupted", kf.slam_interrupted},
			{"config", c.icp_config.empty() ? "built-in (icp-slam_demo_classic.ini)" : printable(c.icp_config)}};
	return j;
}
}  // namespace

namespace
{
/** What the io writers need of this keyframe set's run. */
io::ExportData exportDataOf(const mrpt::maps::COccupancyGridMap2D& grid, const io::MapInfo& info, const Config& c,
							const Outcome& out, const std::vector<std::string>& files)
{
	io::ExportData d;
	d.grid = &grid;
	d.map = &info;
	d.segments = out.result.segments;
	d.frame = io::frameTransform(info, grid, io::OutputFrame::Mrpt);
	d.options = &c.rpv;
	d.result = &out.result;
	d.quality = mrpt_rpv::evaluateQuality(grid, out.result.segments);
	if (out.structure) d.structure = &*out.structure, d.structure_options = &c.structure_options;
	d.export_options = &c.export_options;
	d.tool = std::string(kTool) + " " + MRPT_RPV_VERSION_STRING;
	for (const auto& f : files) d.outputs.push_back(io::printablePath(f));
	return d;
}

/** The picture: grid, walls of the graph (or the segments) in red, keyframe path (blue). */
io::Overlay overviewOf(const mrpt::maps::COccupancyGridMap2D& grid, const Keyframes& kf, const Outcome& out,
					   const std::vector<mrpt::math::TPose2D>& path)
{
	io::Overlay o;
	o.grid = &grid;
	o.lines.push_back({out.structure ? out.structure->graph.segments() : out.result.segments, "#e62828", 2,
		out.structure ? "walls" : "segments"});
	io::Overlay::Path p;
	for (const auto& q : path) p.points.push_back({q.x, q.y});
	o.paths.push_back(p);
	o.title = io::printablePath(kf.name) + ": " +
			  (out.structure ? std::to_string(out.structure->graph.walls.size()) + " walls (red), "
							 : std::to_string(out.result.segments.size()) + " segments (red), ") +
			  std::to_string(path.size()) + " keyframes (blue)";
	return o;
}

/** io's report with "slam_post" added. */
void writeSlamReport(const std::string& path, const io::ExportData& d, const json& slam)
{
	io::writeAtomically(path, [&](const std::string& tmp) {
		io::writeReport(tmp, d);
		json j = json::parse(slurp(tmp));
		j["slam_post"] = slam;
		rewriteChecked(tmp, path, j.dump(1, ' ', false, json::error_handler_t::replace) + "\n");
	});
}

/** Every output of one keyframe set, each atomically. */
void writeAll(const Keyframes& kf, const Config& c, const mrpt::maps::COccupancyGridMap2D& grid, const Outcome& out,
			  const std::vector<std::string>& files, const std::string& out_dir)
{
	io::MapInfo info;
	info.path = io::printablePath(files[0]);  // the vector map's source: the grid written below
	info.format = io::MapFormat::GridmapGz;
	const io::ExportData d = exportDataOf(grid, info, c, out, files);
	const auto path = io::keyframePath(kf.map);
	writeGridmap(files[0], grid);
	writeRosMap(files[2], files[1], grid);
	io::writeCsv(files[3], d);
	io::writeGeoJson(files[4], d);
	writeSvgWithPath(files[5], d, path);
	writePathCsv(files[6], kf.map);
	io::writeOverlay(files[7], overviewOf(grid, kf, out, path));
	writeSlamReport(files[8], d, slamJson(kf, c, grid, out, out_dir));
	for (size_t i = std::size(kStandard); i < files.size(); i++) io::writeOutput(files[i], d);
}
}  // namespace

Outcome process(const Keyframes& kf, const Config& c, const std::string& out_dir,
	const mrpt_rpv::ProgressCallback& progress)
{
	Outcome out;
	auto t0 = std::chrono::steady_clock::now();
	const auto grid = buildGrid(kf.map, c);
	out.build_ms = msSince(t0);
	out.grid_width = grid.getSizeX(), out.grid_height = grid.getSizeY();
	t0 = std::chrono::steady_clock::now();
	out.result = mrpt_rpv::vectorize(grid, c.rpv, progress);
	out.vectorize_ms = msSince(t0);
	if (c.structure)
	{
		const auto t1 = std::chrono::steady_clock::now();
		out.structure = io::buildStructureAfter(grid, out.result, c.rpv, c.structure_options, t0, progress);
		out.structure_ms = msSince(t1);
	}
	const auto files = outputsOf(out_dir, kf.name, c.extra_formats);
	writeAll(kf, c, grid, out, files, out_dir);
	out.written = files;
	return out;
}

}  // namespace rpv_slam_post
