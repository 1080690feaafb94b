// Nav2's two vector inputs: the Vector Object Server's parameters YAML
// (shapes that it rasterizes into a mask for the costmap filters: keep-out
// or speed zones, virtual walls) and the Route Server's GeoJSON graph (Point
// nodes, LineString edges from "startid" to "endid", ids unique over nodes
// and edges, as its geojson_graph_file_loader reads them).
#include <mrpt_rpv/io/atomic_file.h>
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/outputs.h>
#include <mrpt_rpv/io/segments_io.h>
#include <nlohmann/json.hpp>
#include "structure_out.h"
#include "text_util.h"

#include <algorithm>

namespace mrpt_rpv::io
{
using mrpt::math::TPoint2D;
using detail::plainNumber;

namespace
{
struct Shape
{
	std::string name;
	std::vector<TPoint2D> points;  // output frame
	bool closed = true;
	int value = 100;
};

/** Nav2 wants 3 points or more: a 2-point polyline gets its middle. */
std::vector<TPoint2D> atLeastThree(std::vector<TPoint2D> pts)
{
	if (pts.size() == 2) pts.insert(pts.begin() + 1, {(pts[0].x + pts[1].x) / 2, (pts[0].y + pts[1].y) / 2});
	return pts;
}

void addRooms(const ExportData& d, const ExportOptions& o, std::vector<Shape>& out)
{
	if (!d.structure) return;
	for (const Room& r : d.structure->rooms)
		if (r.polygon.outer.size() >= 3)
			out.push_back({"room_" + std::to_string(r.id), detail::ringOut(d, r.polygon.outer), true, o.nav2_room_value});
}

void addWalls(const ExportData& d, const ExportOptions& o, std::vector<Shape>& out)
{
	size_t n = 0;
	if (d.structure)
		for (const auto& chain : d.structure->graph.chains)
			out.push_back({"wall_" + std::to_string(++n), atLeastThree(detail::chainPoints(d, chain)), false, o.nav2_wall_value});
	else
		for (const auto& s : d.frame.apply(d.segments))
			out.push_back({"wall_" + std::to_string(++n), atLeastThree({s.point1, s.point2}), false, o.nav2_wall_value});
}

void addDoors(const ExportData& d, const ExportOptions& o, std::vector<Shape>& out)
{
	if (!d.structure) return;
	size_t n = 0;
	for (const auto& s : d.frame.apply(detail::doorSegments(*d.structure)))
		out.push_back({"door_" + std::to_string(++n), atLeastThree({s.point1, s.point2}), false, o.nav2_door_value});
}

void addObstacles(const ExportData& d, const ExportOptions& o, std::vector<Shape>& out)
{
	if (!d.structure) return;
	size_t n = 0;
	for (const Polygon& p : d.structure->free_space)
		for (const auto& h : p.holes)
			if (h.size() >= 3)
				out.push_back({"obstacle_" + std::to_string(++n), detail::ringOut(d, h), true, o.nav2_obstacle_value});
}

/** The shapes of the kinds asked for, in that order (later ones are drawn
 * over earlier ones: overlay_type 0). */
std::vector<Shape> shapesOf(const ExportData& d, const ExportOptions& o)
{
	std::vector<Shape> out;
	for (const std::string& kind : o.nav2KindList())
	{
		if (kind == "rooms") addRooms(d, o, out);
		if (kind == "walls") addWalls(d, o, out);
		if (kind == "doors") addDoors(d, o, out);
		if (kind == "obstacles") addObstacles(d, o, out);
	}
	return out;
}

void writeShape(std::ostream& o, const Shape& s, const std::string& frame)
{
	o << "    " << s.name << ":\n      type: \"polygon\"\n      frame_id: \"" << frame << "\"\n"
	  << "      closed: " << (s.closed ? "True" : "False") << "\n      value: " << s.value << "\n      points: [";
	for (size_t i = 0; i < s.points.size(); i++)
		o << (i ? ", " : "") << plainNumber(s.points[i].x) << ", " << plainNumber(s.points[i].y);
	o << "]\n";
}

// --- the route graph -----------------------------------------------------------
nlohmann::json node(unsigned id, const TPoint2D& p, const std::string& frame, nlohmann::json metadata)
{
	return {{"type", "Feature"}, {"properties", {{"id", id}, {"frame", frame}, {"metadata", std::move(metadata)}}},
		{"geometry", {{"type", "Point"}, {"coordinates", detail::xy(p)}}}};
}

nlohmann::json edge(unsigned id, unsigned from, unsigned to, const TPoint2D& a, const TPoint2D& b, size_t door)
{
	return {{"type", "Feature"},
		{"properties", {{"id", id}, {"startid", from}, {"endid", to}, {"metadata", {{"door", door + 1}}}}},
		{"geometry", {{"type", "LineString"}, {"coordinates", nlohmann::json::array({detail::xy(a), detail::xy(b)})}}}};
}

nlohmann::json routeGraph(const ExportData& d, const std::string& frame)
{
	const Structure& s = *d.structure;
	nlohmann::json features = nlohmann::json::array();
	unsigned id = 0;
	std::vector<TPoint2D> room_p, door_p;
	for (const Room& r : s.rooms)
	{
		room_p.push_back(d.frame.apply(r.label_point));
		features.push_back(node(id++, room_p.back(), frame,
			{{"kind", "room"}, {"room", r.id}, {"area_m2", roundNano(r.area_m2)}, {"closed", r.closed}}));
	}
	// A door node only for a door with a room on at least one side (one with
	// none would be a node no edge reaches).
	auto isRoom = [&](int room) { return room > 0 && size_t(room) <= s.rooms.size(); };
	std::vector<unsigned> door_node(s.doors.size(), 0);
	door_p.resize(s.doors.size());
	for (size_t i = 0; i < s.doors.size(); i++)
	{
		if (!isRoom(s.doors[i].room_a) && !isRoom(s.doors[i].room_b)) continue;
		door_p[i] = d.frame.apply(detail::doorMiddle(s, s.doors[i]));
		door_node[i] = id;
		features.push_back(node(id++, door_p[i], frame,
			{{"kind", "door"}, {"door", i + 1}, {"width_m", roundNano(s.doors[i].width_m)}}));
	}
	for (size_t i = 0; i < s.doors.size(); i++)
		for (int room : {s.doors[i].room_a, s.doors[i].room_b})
		{
			if (!isRoom(room)) continue;
			const unsigned rn = unsigned(room - 1), dn = door_node[i];
			features.push_back(edge(id++, rn, dn, room_p[rn], door_p[i], i));
			features.push_back(edge(id++, dn, rn, door_p[i], room_p[rn], i));
		}
	return {{"type", "FeatureCollection"}, {"name", "graph"}, {"features", std::move(features)}};
}
}  // namespace

void writeNav2Zones(const std::string& path, const ExportData& data)
{
	const ExportOptions opt = data.export_options ? *data.export_options : ExportOptions{};
	opt.validate();
	const std::vector<Shape> shapes = shapesOf(data, opt);
	writeTextAtomically(path, [&](std::ostream& o) {
		o << "# " << detail::oneLine(data.tool.empty() ? "mrpt_rpv" : data.tool)
		  << ": Nav2 Vector Object Server parameters from "
		  << detail::oneLine(data.map ? data.map->path : std::string("a grid map")) << "\n# shapes: " << opt.nav2_kinds
		  << "; frame " << detail::oneLine(data.frame.description) << "; metres\n"
		  << "vector_object_server:\n  ros__parameters:\n    global_frame_id: \"" << opt.frame_id << "\"\n"
		  << "    resolution: " << plainNumber(data.grid ? data.grid->getResolution() : 0.05) << "\n"
		  << "    default_value: -1\n    overlay_type: 0\n";
		if (!shapes.empty())  // an empty list has no type for ROS 2's parameter parser
		{
			o << "    shapes: [";
			for (size_t i = 0; i < shapes.size(); i++) o << (i ? ", " : "") << "\"" << shapes[i].name << "\"";
			o << "]\n";
		}
		for (const Shape& s : shapes) writeShape(o, s, opt.frame_id);
	});
}

void writeRouteGraph(const std::string& path, const ExportData& data)
{
	if (!data.structure)
		throw InputError(path, "a route graph needs the structure stage (rooms and doors); it is off (--no-structure)");
	const ExportOptions opt = data.export_options ? *data.export_options : ExportOptions{};
	opt.validate();
	const nlohmann::json j = routeGraph(data, opt.frame_id);
	writeTextAtomically(path, [&](std::ostream& o) { o << j.dump(1) << "\n"; });
}

}  // namespace mrpt_rpv::io
