// The structure stage in the outputs: GeoJSON features, the report's
// "structure" member, the SVG and PNG layers.
#include <mrpt_rpv/io/atomic_file.h>
#include <mrpt_rpv/io/segments_io.h>
#include <mrpt_rpv/metrics.h>
#include "structure_out.h"
#include "text_util.h"

#include <opencv2/imgproc.hpp>

#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace mrpt_rpv::io::detail
{
using nlohmann::json;
using mrpt::math::TPoint2D;

json xy(const TPoint2D& p) { return json::array({roundNano(p.x), roundNano(p.y)}); }

std::vector<TPoint2D> chainPoints(const ExportData& d, const std::vector<size_t>& chain)
{
	std::vector<TPoint2D> pts;
	for (size_t v : chain) pts.push_back(d.frame.apply(d.structure->graph.vertices[v]));
	return pts;
}

namespace
{

json lineString(const std::vector<TPoint2D>& pts)
{
	json c = json::array();
	for (const auto& p : pts) c.push_back(xy(p));
	return {{"type", "LineString"}, {"coordinates", c}};
}

/** A GeoJSON ring: closed (first vertex repeated). */
json ringJson(const std::vector<TPoint2D>& ring)
{
	json c = json::array();
	for (const auto& p : ring) c.push_back(xy(p));
	if (!ring.empty()) c.push_back(xy(ring.front()));
	return c;
}

json polygonJson(const ExportData& d, const Polygon& poly)
{
	json rings = json::array({ringJson(ringOut(d, poly.outer))});
	for (const auto& h : poly.holes) rings.push_back(ringJson(ringOut(d, h)));
	return {{"type", "Polygon"}, {"coordinates", rings}};
}

json feature(json geometry, json properties)
{
	return {{"type", "Feature"}, {"geometry", std::move(geometry)}, {"properties", std::move(properties)}};
}

double polylineLength(const std::vector<TPoint2D>& pts)
{
	double len = 0;
	for (size_t i = 1; i < pts.size(); i++) len += std::hypot(pts[i].x - pts[i - 1].x, pts[i].y - pts[i - 1].y);
	return len;
}

json neighboursJson(const Room& r)
{
	json n = json::array();
	for (const auto& [room, door] : r.neighbours) n.push_back({{"room", room}, {"door", door}});
	return n;
}

void addWalls(const ExportData& d, json& features)
{
	const auto& chains = d.structure->graph.chains;
	for (size_t i = 0; i < chains.size(); i++)
	{
		const auto pts = chainPoints(d, chains[i]);
		features.push_back(feature(lineString(pts),
			{{"kind", "wall"}, {"id", i}, {"vertices", chains[i]}, {"length_m", roundNano(polylineLength(pts))}}));
	}
}

void addDoors(const ExportData& d, json& features)
{
	const auto& g = d.structure->graph;
	for (size_t i = 0; i < d.structure->doors.size(); i++)
	{
		const Door& door = d.structure->doors[i];
		features.push_back(feature(lineString({d.frame.apply(g.vertices[door.a]), d.frame.apply(g.vertices[door.b])}),
			{{"kind", "door"}, {"id", i}, {"vertices", {door.a, door.b}}, {"width_m", roundNano(door.width_m)},
				{"rooms", {door.room_a, door.room_b}}}));
	}
}

json roomProperties(const ExportData& d, const Room& r)
{
	return {{"kind", "room"}, {"id", r.id}, {"area_m2", roundNano(r.area_m2)}, {"centroid", xy(d.frame.apply(r.centroid))},
		{"label_point", xy(d.frame.apply(r.label_point))}, {"closed", r.closed}, {"free_cells", r.free_cells},
		{"neighbours", neighboursJson(r)}};
}

void addAreas(const ExportData& d, json& features)
{
	for (const Room& r : d.structure->rooms) features.push_back(feature(polygonJson(d, r.polygon), roomProperties(d, r)));
	const auto& free = d.structure->free_space;
	for (size_t i = 0; i < free.size(); i++)
		features.push_back(feature(polygonJson(d, free[i]), {{"kind", "free_space"}, {"id", i}}));
}

json statsJson(const StructureStats& s)
{
	return {{"input_segments", s.input_segments}, {"junctions", s.junctions}, {"dangling_ends", s.dangling_ends},
		{"snapped_ends", s.snapped_ends}, {"door_candidates", s.door_candidates}, {"closed_rooms", s.closed_rooms},
		{"closed_room_fraction", s.closed_room_fraction}, {"elapsed_s", s.elapsed_s}, {"cancelled", s.cancelled},
		{"timing_s", {{"graph", s.timing.graph_s}, {"doors", s.timing.doors_s}, {"rooms", s.timing.rooms_s},
						 {"polygons", s.timing.polygons_s}, {"free_space", s.timing.free_space_s}}},
		{"warnings", s.warnings}};
}

json graphQuality(const ExportData& d)
{
	if (!d.grid) return nullptr;
	const Quality q = evaluateQuality(*d.grid, d.structure->graph.segments());
	return {{"recall", q.recall}, {"precision", q.precision}, {"f1", q.f1}, {"free_violation", q.free_violation},
		{"n_segments", q.n_segments}};
}

json graphJson(const ExportData& d)
{
	const auto& g = d.structure->graph;
	json v = json::array(), w = json::array();
	for (const auto& p : g.vertices) v.push_back(xy(d.frame.apply(p)));
	for (const auto& e : g.walls) w.push_back({e.a, e.b});
	return {{"vertices", v}, {"walls", w}, {"chains", g.chains}};
}

json roomsJson(const ExportData& d)
{
	json rooms = json::array();
	for (const Room& r : d.structure->rooms)
	{
		json j = roomProperties(d, r);
		j.erase("kind");
		j["polygon"] = polygonJson(d, r.polygon)["coordinates"];
		rooms.push_back(j);
	}
	return rooms;
}

json doorsJson(const ExportData& d)
{
	json doors = json::array();
	for (const Door& door : d.structure->doors)
		doors.push_back({{"vertices", {door.a, door.b}}, {"width_m", roundNano(door.width_m)},
			{"rooms", {door.room_a, door.room_b}}});
	return doors;
}


/** A pale colour of its own for each room id. */
cv::Scalar roomBgr(int id)
{
	const double h = std::fmod(id * 0.618033988749895, 1.0) * 6;
	const int i = int(h);
	const double f = h - i, hi = 235, lo = 150, up = lo + (hi - lo) * f, down = hi - (hi - lo) * f;
	const double rgb[6][3] = {{hi, up, lo}, {down, hi, lo}, {lo, hi, up}, {lo, down, hi}, {up, lo, hi}, {hi, lo, down}};
	return {rgb[i % 6][2], rgb[i % 6][1], rgb[i % 6][0]};
}

std::string roomSvgColour(int id)
{
	const cv::Scalar c = roomBgr(id);
	char buf[8];
	std::snprintf(buf, sizeof(buf), "#%02x%02x%02x", int(c[2]), int(c[1]), int(c[0]));
	return buf;
}

void svgRing(std::ostream& o, const std::vector<TPoint2D>& ring)
{
	for (size_t i = 0; i < ring.size(); i++) o << (i ? " L" : "M") << svgNumber(ring[i].x) << ',' << svgNumber(ring[i].y);
	o << " Z";
}

void svgRooms(std::ostream& o, const ExportData& d, double res)
{
	o << "  <g id=\"rooms\" fill-rule=\"evenodd\" fill-opacity=\"0.45\" stroke=\"none\">\n";
	for (const Room& r : d.structure->rooms)
	{
		o << "   <path id=\"room" << r.id << "\" fill=\"" << roomSvgColour(r.id) << "\" d=\"";
		svgRing(o, ringOut(d, r.polygon.outer));
		for (const auto& h : r.polygon.holes) o << ' ', svgRing(o, ringOut(d, h));
		o << "\"><title>room " << r.id << ": " << svgNumber(std::round(r.area_m2 * 10) / 10) << " m2</title></path>\n";
	}
	o << "  </g>\n  <g id=\"room_numbers\" font-family=\"sans-serif\" font-size=\"" << svgNumber(8 * res)
	  << "\" text-anchor=\"middle\" fill=\"#202020\">\n";
	// Text must not be mirrored: each label flips y back around its point.
	for (const Room& r : d.structure->rooms)
	{
		const auto p = d.frame.apply(r.label_point);
		o << "   <text transform=\"translate(" << svgNumber(p.x) << ',' << svgNumber(p.y) << ") scale(1,-1)\">" << r.id << "</text>\n";
	}
	o << "  </g>\n";
}

std::vector<cv::Point> pixelsOf(const mrpt::maps::COccupancyGridMap2D& g, const std::vector<TPoint2D>& ring, int k)
{
	std::vector<cv::Point> out;
	for (const auto& p : ring) out.push_back(overlayPixel(g, p, k));
	return out;
}
}  // namespace

std::string plainNumber(double v)
{
	const double r = roundNano(v);
	char buf[64];
	const auto res = std::to_chars(buf, buf + sizeof(buf), r == 0 ? 0.0 : r);
	return std::string(buf, res.ptr);
}

std::string mapStemName(const ExportData& d, const std::string& fallback)
{
	if (!d.map) return fallback;
	std::string stem = std::filesystem::path(d.map->path).filename().string();
	stem = stem.substr(0, stem.find('.'));
	for (char& c : stem)
		if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-') c = '_';
	return stem.empty() ? fallback : stem;
}

std::vector<mrpt::math::TSegment2D> doorSegments(const Structure& s)
{
	std::vector<mrpt::math::TSegment2D> out;
	for (const Door& d : s.doors) out.emplace_back(s.graph.vertices[d.a], s.graph.vertices[d.b]);
	return out;
}

TPoint2D doorMiddle(const Structure& s, const Door& d)
{
	const auto& a = s.graph.vertices[d.a];
	const auto& b = s.graph.vertices[d.b];
	return {(a.x + b.x) / 2, (a.y + b.y) / 2};
}

std::vector<TPoint2D> ringOut(const ExportData& d, const std::vector<TPoint2D>& ring)
{
	std::vector<TPoint2D> out;
	out.reserve(ring.size());
	for (const auto& p : ring) out.push_back(d.frame.apply(p));
	return out;
}

json structureGeoJson(const ExportData& data, const std::map<std::string, std::string>& meta)
{
	json features = json::array();
	addWalls(data, features);
	addDoors(data, features);
	addAreas(data, features);
	return {{"type", "FeatureCollection"}, {"rpv", meta}, {"features", features}};
}

json structureReport(const ExportData& d)
{
	const Structure& s = *d.structure;
	json j = statsJson(s.stats);
	j["counts"] = {{"vertices", s.graph.vertices.size()}, {"walls", s.graph.walls.size()},
		{"chains", s.graph.chains.size()}, {"junctions", s.stats.junctions}, {"dangling_ends", s.stats.dangling_ends},
		{"doors", s.doors.size()}, {"rooms", s.rooms.size()}, {"closed_rooms", s.stats.closed_rooms},
		{"closed_room_fraction", s.stats.closed_room_fraction}, {"free_space_polygons", s.free_space.size()},
		{"frontiers", s.frontiers.size()}};
	j["graph_quality"] = graphQuality(d);
	j["graph"] = graphJson(d);
	j["doors"] = doorsJson(d);
	j["rooms"] = roomsJson(d);
	return j;
}

void svgStructure(std::ostream& o, const ExportData& d)
{
	const double res = d.grid ? d.grid->getResolution() : 0.05;
	svgRooms(o, d, res);
	const auto& g = d.structure->graph;
	std::vector<mrpt::math::TSegment2D> doors;
	for (const auto& door : d.structure->doors) doors.emplace_back(g.vertices[door.a], g.vertices[door.b]);
	svgLineGroup(o, "walls", "#d01c1c", 1.5 * res, d.frame.apply(g.segments()));
	svgLineGroup(o, "doors", "#1c8a2e", 2.5 * res, d.frame.apply(doors));
}

void pngStructure(cv::Mat& img, const ExportData& d, int k)
{
	const auto& g = *d.grid;
	cv::Mat tint = img.clone();
	for (const Room& r : d.structure->rooms)
	{
		std::vector<std::vector<cv::Point>> rings{pixelsOf(g, r.polygon.outer, k)};
		for (const auto& h : r.polygon.holes) rings.push_back(pixelsOf(g, h, k));
		cv::fillPoly(tint, rings, roomBgr(r.id), cv::LINE_8, 4);
	}
	cv::addWeighted(tint, 0.5, img, 0.5, 0, img);
	const int thick = std::max(2, k / 2 + 1);
	const auto& v = d.structure->graph.vertices;
	for (const auto& door : d.structure->doors)
		cv::line(img, overlayPixel(g, v[door.a], k), overlayPixel(g, v[door.b], k), cv::Scalar(46, 138, 28), thick + 1, cv::LINE_AA, 4);
	for (const Room& r : d.structure->rooms)
	{
		const cv::Point p = overlayPixel(g, r.label_point, k);
		cv::putText(img, std::to_string(r.id), {p.x / 16 - 4, p.y / 16 + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4,
					cv::Scalar(32, 32, 32), 1, cv::LINE_AA);
	}
}

}  // namespace mrpt_rpv::io::detail
