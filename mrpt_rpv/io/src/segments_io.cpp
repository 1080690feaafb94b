#include <mrpt_rpv/io/atomic_file.h>
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/file_checks.h>
#include <mrpt_rpv/io/segments_io.h>
#include "text_util.h"
#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace mrpt_rpv::io
{
using namespace detail;

using nlohmann::json;

double roundNano(double v)
{
	// Beyond 1e15 a double has no nanometres to round (and v * 1e9 would
	// overflow to inf for |v| > 1.8e299, which the readers then reject).
	if (!(std::abs(v) < 1e15)) return v;
	const double r = std::round(v * 1e9) / 1e9;
	return r == 0 ? 0.0 : r;  // no "-0"
}

double angleDegrees(const mrpt::math::TSegment2D& s)
{
	double a = std::atan2(s.point2.y - s.point1.y, s.point2.x - s.point1.x) * 180.0 / M_PI;
	a = std::fmod(a + 360.0, 180.0);
	return a >= 180.0 ? 0.0 : a;
}

namespace
{
// Shortest text that reads back as roundNano(v).
std::string number(double v)
{
	char buf[64];
	const auto r = std::to_chars(buf, buf + sizeof(buf), roundNano(v));
	return std::string(buf, r.ptr);
}

std::vector<std::string> splitCommas(const std::string& line)
{
	std::vector<std::string> out;
	std::stringstream ss(line);
	std::string f;
	while (std::getline(ss, f, ',')) out.push_back(trim(f));
	return out;
}

bool parseDouble(const std::string& s, double& out)
{
	std::string t = s;
	if (!t.empty() && t[0] == '+') t.erase(0, 1);
	const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
	return !t.empty() && ec == std::errc() && ptr == t.data() + t.size();
}

std::string where(const std::string& path, size_t line)
{
	return path + ":" + std::to_string(line);
}

void parseCsvComment(const std::string& line, SegmentFile& f)
{
	const std::string body = trim(line.substr(1));
	const auto colon = body.find(": ");
	if (colon == std::string::npos || colon == 0) return;
	const std::string key = body.substr(0, colon);
	if (key.find(' ') != std::string::npos) return;
	f.meta[key] = trim(body.substr(colon + 2));
}

// A header line: x1,y1,x2,y2 (any case, more columns after them allowed) or
// four other names; anything else is no vector map (e.g. rpv-match's poses).
bool checkCsvHeader(const std::string& path, size_t n, const std::string& line, const std::vector<std::string>& fields)
{
	const char* names[4] = {"x1", "y1", "x2", "y2"};
	bool ours = fields.size() >= 4;
	for (size_t i = 0; ours && i < 4; i++) ours = lower(fields[i]) == names[i];
	if (ours || fields.size() == 4) return false;
	const std::string shown = line.size() > 60 ? line.substr(0, 60) + "..." : line;
	throw InputError(where(path, n), "the columns '" + shown + "' are not x1,y1,x2,y2 (not a vector map of segments)");
}

// A CSV data line -> segment; false if it is a header (first line only).
bool parseCsvLine(const std::string& path, size_t n, const std::string& line, bool first, SegmentFile& f)
{
	const auto fields = splitCommas(line);
	double v[4];
	const bool numeric = fields.size() >= 4 && parseDouble(fields[0], v[0]);
	if (!numeric && first) return checkCsvHeader(path, n, line, fields);
	if (fields.size() < 4)
		throw InputError(where(path, n), "expected 4 numbers x1,y1,x2,y2, found " + std::to_string(fields.size()) + " fields");
	for (int i = 0; i < 4; i++)
		if (!parseDouble(fields[size_t(i)], v[i]) || !std::isfinite(v[i]))
			throw InputError(where(path, n), "'" + fields[size_t(i)] + "' is not a finite number");
	f.segments.push_back({{v[0], v[1]}, {v[2], v[3]}});
	return true;
}

// A regular, non-empty file, opened.
std::ifstream openInput(const std::string& path)
{
	requireRegularFile(path);
	std::error_code ec;
	if (std::filesystem::file_size(path, ec) == 0 && !ec) throw InputError(path, "empty file");
	std::ifstream in(path, std::ios::binary);
	if (!in) throw InputError(path, "cannot be read");
	return in;
}

constexpr const char* kBom = "\xef\xbb\xbf";

std::string withoutBom(const std::string& line)
{
	return line.compare(0, 3, kBom) == 0 ? line.substr(3) : line;
}

json featureOf(const mrpt::math::TSegment2D& s, size_t id)
{
	json f;
	f["type"] = "Feature";
	f["geometry"] = {{"type", "LineString"},
		{"coordinates", {{roundNano(s.point1.x), roundNano(s.point1.y)}, {roundNano(s.point2.x), roundNano(s.point2.y)}}}};
	f["properties"] = {{"id", id}, {"length_m", roundNano(s.length())}, {"angle_deg", roundNano(angleDegrees(s))}};
	return f;
}

mrpt::math::TPoint2D pointOf(const std::string& path, const std::string& feature, const json& c)
{
	if (!c.is_array() || c.size() < 2 || !c[0].is_number() || !c[1].is_number())
		throw InputError(path, feature + ": a coordinate is not a [x, y] pair of numbers");
	const mrpt::math::TPoint2D p{c[0].get<double>(), c[1].get<double>()};
	if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw InputError(path, feature + ": a coordinate is not finite");
	return p;
}

[[noreturn]] void tooMany(const std::string& path, size_t max_segments)
{
	throw InputError(path, "more than " + std::to_string(max_segments) + " segments (the reader's limit)");
}

// A vector map takes well under 200 bytes per segment in either format;
// a larger file (or one long line) is not read into memory.
void checkFileSize(const std::string& path, size_t max_segments)
{
	std::error_code ec;
	const double bytes = double(std::filesystem::file_size(path, ec));
	if (!ec && bytes > 200.0 * double(max_segments) + 1e6)
		throw InputError(path, std::to_string(uintmax_t(bytes)) + " bytes: too large for a vector map of at most " +
								   std::to_string(max_segments) + " segments (the reader's limit)");
}

// JSON nesting accepted (a GeoJSON needs 6 or so).
constexpr int kMaxJsonDepth = 64;
// A GeometryCollection may hold collections: at most this deep.
constexpr int kMaxGeoJsonDepth = 16;

/** Where a geometry is: "feature 3" (or "the geometry"). */
struct GeoContext
{
	const std::string& path;
	std::string feature;
	SegmentFile& f;
	size_t max_segments;
};

void addLineString(const GeoContext& g, const json& coords)
{
	if (!coords.is_array()) throw InputError(g.path, g.feature + ": LineString coordinates are not an array");
	for (size_t i = 1; i < coords.size(); i++)
	{
		if (g.f.segments.size() >= g.max_segments) tooMany(g.path, g.max_segments);
		g.f.segments.push_back({pointOf(g.path, g.feature, coords[i - 1]), pointOf(g.path, g.feature, coords[i])});
	}
}

void addGeometry(const GeoContext& c, const json& g, int depth)
{
	if (!g.is_object() || !g.contains("type")) return;
	if (depth > kMaxGeoJsonDepth) throw InputError(c.path, c.feature + ": GeometryCollections nested too deep");
	const std::string type = g["type"].is_string() ? g["type"].get<std::string>() : "";
	if (type == "LineString") addLineString(c, g.value("coordinates", json()));
	else if (type == "MultiLineString")
		for (const auto& l : g.value("coordinates", json::array())) addLineString(c, l);
	else if (type == "GeometryCollection")
		for (const auto& sub : g.value("geometries", json::array())) addGeometry(c, sub, depth + 1);
}

/** A feature without a "kind" property, or of kind "wall": doors, rooms and
 * free space of the structure stage are not wall segments. */
bool isWall(const json& feature)
{
	const auto p = feature.find("properties");
	if (p == feature.end() || !p->is_object()) return true;
	const auto k = p->find("kind");
	return k == p->end() || !k->is_string() || k->get<std::string>() == "wall";
}

void addGeoJson(const std::string& path, const json& j, SegmentFile& f, size_t max_segments)
{
	if (!j.is_object()) throw InputError(path, "not a GeoJSON object");
	const std::string type = j.value("type", "");
	if (type == "FeatureCollection")
	{
		size_t i = 0;
		for (const auto& feat : j.value("features", json::array()))
		{
			const GeoContext c{path, "feature " + std::to_string(i++), f, max_segments};
			if (!feat.is_object() || !isWall(feat)) continue;
			addGeometry(c, feat.value("type", "") == "Feature" ? feat.value("geometry", json()) : feat, 0);
		}
	}
	else if (type == "Feature" && isWall(j)) addGeometry({path, "the feature", f, max_segments}, j.value("geometry", json()), 0);
	else addGeometry({path, "the geometry", f, max_segments}, j, 0);
}

/** JSON nesting of `text`, counted on the bytes before any parser runs
 * (nlohmann's DOM and its destructor recurse per level). */
void checkJsonDepth(const std::string& path, const std::string& text)
{
	int depth = 0;
	bool in_string = false;
	for (size_t i = 0; i < text.size(); i++)
	{
		const char c = text[i];
		if (in_string)
		{
			if (c == '\\') i++;
			else if (c == '"') in_string = false;
		}
		else if (c == '"') in_string = true;
		else if (c == '[' || c == '{')
		{
			if (++depth > kMaxJsonDepth)
				throw InputError(path, "not a GeoJSON vector map (nested deeper than " + std::to_string(kMaxJsonDepth) +
										   " levels, at byte " + std::to_string(i) + ")");
		}
		else if ((c == ']' || c == '}') && depth > 0) depth--;
	}
}

json parseJson(const std::string& path, const std::string& text)
{
	try
	{
		return json::parse(text);
	}
	catch (const json::exception& e)
	{
		throw InputError(path, std::string("not valid JSON (") + e.what() + ")");
	}
}
}  // namespace

void writeSegmentsCsv(const std::string& path, const SegmentFile& file)
{
	writeTextAtomically(path, [&](std::ostream& o) {
		// The usual keys first, in this order, then the others.
		const std::vector<std::string> first = {"source", "format", "frame", "units", "tool", "options", "result"};
		for (const auto& k : first)
			if (file.meta.count(k)) o << "# " << k << ": " << oneLine(file.meta.at(k)) << "\n";
		for (const auto& [k, v] : file.meta)
			if (std::find(first.begin(), first.end(), k) == first.end()) o << "# " << k << ": " << oneLine(v) << "\n";
		o << "# segments: " << file.segments.size() << "\n";
		o << "x1,y1,x2,y2\n";
		for (const auto& s : file.segments)
			o << number(s.point1.x) << ',' << number(s.point1.y) << ',' << number(s.point2.x) << ','
			  << number(s.point2.y) << '\n';
	});
}

SegmentFile readSegmentsCsv(const std::string& path, size_t max_segments)
{
	std::ifstream in = openInput(path);
	checkFileSize(path, max_segments);
	SegmentFile f;
	std::string line;
	bool first = true;
	for (size_t n = 1; std::getline(in, line); n++)
	{
		const std::string t = trim(n == 1 ? withoutBom(line) : line);
		if (t.empty()) continue;
		if (t[0] == '#')
		{
			parseCsvComment(t, f);
			continue;
		}
		if (f.segments.size() >= max_segments) tooMany(path, max_segments);
		parseCsvLine(path, n, t, first, f);
		first = false;
	}
	f.meta.erase("segments");
	return f;
}

void writeSegmentsGeoJson(const std::string& path, const SegmentFile& file)
{
	json j;
	j["type"] = "FeatureCollection";
	j["rpv"] = file.meta;
	j["features"] = json::array();
	for (size_t i = 0; i < file.segments.size(); i++) j["features"].push_back(featureOf(file.segments[i], i));
	writeTextAtomically(path, [&](std::ostream& o) { o << j.dump(1) << "\n"; });
}

SegmentFile readSegmentsGeoJson(const std::string& path, size_t max_segments)
{
	openInput(path);
	checkFileSize(path, max_segments);
	const std::string text = readRegularFile(path, uint64_t(200.0 * double(max_segments) + 1e6), "vector map");
	checkJsonDepth(path, text);
	const json j = parseJson(path, text);
	SegmentFile f;
	try
	{
		addGeoJson(path, j, f, max_segments);
		if (j.is_object() && j.contains("rpv") && j["rpv"].is_object())
			for (const auto& [k, v] : j["rpv"].items())
				f.meta[k] = v.is_string() ? v.get<std::string>() : v.dump();
	}
	catch (const json::exception& e)
	{
		throw InputError(path, std::string("not a valid GeoJSON vector map (") + e.what() + ")");
	}
	return f;
}

SegmentFile readSegments(const std::string& path, size_t max_segments)
{
	std::ifstream in = openInput(path);
	std::string head(3, '\0');
	in.read(head.data(), 3);
	head.resize(size_t(in.gcount()));
	if (head != kBom) in.seekg(0);
	char c = 0;
	while (in.get(c) && std::isspace(static_cast<unsigned char>(c))) {}
	return c == '{' || c == '[' ? readSegmentsGeoJson(path, max_segments) : readSegmentsCsv(path, max_segments);
}

}  // namespace mrpt_rpv::io
