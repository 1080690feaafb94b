// An OpenRMF traffic-editor building (NAME.building.yaml), in the
// conventions of rmf_demos' files: coordinate_system reference_image (vertex
// coordinates in the pixels of the drawing, x right, y down; the level's
// measurements fix metres per pixel), walls / doors / lanes / measurements as
// [i, j, {params}] with params as [type, value] (1 string, 2 int, 3 double,
// 4 bool), floors as vertex-index rings.
//
// The drawing is the grid's picture, one pixel a cell: vertex (px, py) is
// grid point (x_min + px * res, y_max - py * res). The first vertices are the
// wall graph's, in its order (vertex i of the file is Structure::graph
// vertex i), then the room rings' own vertices, then the lane nodes.
#include <mrpt_rpv/io/atomic_file.h>
#include <mrpt_rpv/io/outputs.h>
#include "structure_out.h"
#include "text_util.h"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

namespace mrpt_rpv::io
{
using mrpt::math::TPoint2D;
using detail::plainNumber;

namespace
{
/** The level's vertex list, in drawing pixels. */
class Vertices
{
   public:
	explicit Vertices(const ExportData& d)
	{
		if (d.grid) x0_ = d.grid->getXMin(), y1_ = d.grid->getYMax(), res_ = d.grid->getResolution();
	}
	/** Appends a vertex (grid metres). */
	size_t add(const TPoint2D& p, const std::string& name = "")
	{
		px_.push_back({(p.x - x0_) / res_, (y1_ - p.y) / res_});
		names_.push_back(name);
		index_.emplace(key(px_.back()), px_.size() - 1);
		return px_.size() - 1;
	}
	/** The vertex at p (the first one there), or a new one. */
	size_t at(const TPoint2D& p)
	{
		const TPoint2D q{(p.x - x0_) / res_, (y1_ - p.y) / res_};
		const auto it = index_.find(key(q));
		return it != index_.end() ? it->second : add(p);
	}
	double metresPerPixel() const { return res_; }
	size_t size() const { return px_.size(); }
	const TPoint2D& pixel(size_t i) const { return px_[i]; }
	void write(std::ostream& o) const
	{
		o << "    vertices:\n";
		for (size_t i = 0; i < px_.size(); i++)
			o << "      - [" << plainNumber(px_[i].x) << ", " << plainNumber(px_[i].y) << ", 0, \"" << names_[i]
			  << "\"]\n";
	}

   private:
	static std::pair<long long, long long> key(const TPoint2D& p)
	{
		return {std::llround(p.x * 1e6), std::llround(p.y * 1e6)};
	}
	double x0_ = 0, y1_ = 0, res_ = 1;
	std::vector<TPoint2D> px_;
	std::vector<std::string> names_;
	std::map<std::pair<long long, long long>, size_t> index_;
};

using Edge = std::pair<size_t, size_t>;

struct Level
{
	explicit Level(const ExportData& d) : vertices(d) {}
	Vertices vertices;
	std::vector<Edge> walls, lanes;
	std::vector<std::pair<Edge, std::string>> doors;  // (jambs, name)
	std::vector<std::vector<size_t>> floors;
	Edge measured{0, 0};
	double measured_m = 0;
};

double pixelDistance(const Vertices& v, const Edge& e)
{
	return std::hypot(v.pixel(e.first).x - v.pixel(e.second).x, v.pixel(e.first).y - v.pixel(e.second).y);
}

void addStructure(const Structure& s, Level& l)
{
	for (size_t i = 0; i < s.graph.vertices.size(); i++) l.vertices.add(s.graph.vertices[i]);
	for (const WallEdge& w : s.graph.walls) l.walls.emplace_back(w.a, w.b);
	for (size_t i = 0; i < s.doors.size(); i++)
		l.doors.push_back({{s.doors[i].a, s.doors[i].b}, "door_" + std::to_string(i + 1)});
	for (const Room& r : s.rooms)
	{
		std::vector<size_t> ring;
		for (const TPoint2D& p : r.polygon.outer)
		{
			const size_t v = l.vertices.at(p);
			if (ring.empty() || ring.back() != v) ring.push_back(v);
		}
		while (ring.size() > 1 && ring.back() == ring.front()) ring.pop_back();
		if (ring.size() >= 3) l.floors.push_back(std::move(ring));
	}
	// Lanes: every room's node to the middle of each of its doors.
	std::vector<size_t> room_node;
	for (const Room& r : s.rooms) room_node.push_back(l.vertices.add(r.label_point, "room_" + std::to_string(r.id)));
	for (size_t i = 0; i < s.doors.size(); i++)
	{
		const Door& d = s.doors[i];
		size_t door_node = 0;
		bool have_node = false;
		for (int room : {d.room_a, d.room_b})
		{
			if (room <= 0 || size_t(room) > room_node.size()) continue;
			if (!have_node) door_node = l.vertices.add(detail::doorMiddle(s, d), "door_" + std::to_string(i + 1));
			have_node = true;
			l.lanes.emplace_back(room_node[size_t(room) - 1], door_node);
		}
	}
}

void addSegments(const std::vector<mrpt::math::TSegment2D>& segs, Level& l)
{
	for (const auto& s : segs) l.walls.emplace_back(l.vertices.at(s.point1), l.vertices.at(s.point2));
}

/** The scale: the longest wall, or two vertices along the grid's bottom edge. */
void measure(const ExportData& d, Level& l)
{
	double best = 0;
	for (const Edge& w : l.walls)
		if (pixelDistance(l.vertices, w) > best) best = pixelDistance(l.vertices, w), l.measured = w;
	if (best == 0)
	{
		const double w = d.grid ? d.grid->getXMax() - d.grid->getXMin() : 1.0;
		const double x0 = d.grid ? d.grid->getXMin() : 0, y0 = d.grid ? d.grid->getYMin() : 0;
		l.measured = {l.vertices.add({x0, y0}, "scale_a"), l.vertices.add({x0 + w, y0}, "scale_b")};
		best = pixelDistance(l.vertices, l.measured);
	}
	l.measured_m = best * l.vertices.metresPerPixel();
}

void edges(std::ostream& o, const char* key, const std::vector<Edge>& es, const std::string& params)
{
	o << "    " << key << ":" << (es.empty() ? " []" : "") << "\n";
	for (const Edge& e : es) o << "      - [" << e.first << ", " << e.second << ", " << params << "]\n";
}

void doors(std::ostream& o, const Level& l)
{
	o << "    doors:" << (l.doors.empty() ? " []" : "") << "\n";
	for (const auto& [e, name] : l.doors)
	{
		const double width_m = pixelDistance(l.vertices, e) * l.vertices.metresPerPixel();
		o << "      - [" << e.first << ", " << e.second
		  << ", {motion_axis: [1, start], motion_degrees: [3, 90], motion_direction: [2, 1], name: [1, " << name
		  << "], right_left_ratio: [3, 1], type: [1, " << (width_m > 1.2 ? "double_hinged" : "hinged") << "]}]\n";
	}
}

void floors(std::ostream& o, const Level& l)
{
	o << "    floors:" << (l.floors.empty() ? " []" : "") << "\n";
	for (const auto& ring : l.floors)
	{
		o << "      - parameters: {texture_name: [1, blue_linoleum], texture_rotation: [3, 0], texture_scale: [3, 1]}\n"
		  << "        vertices: [";
		for (size_t i = 0; i < ring.size(); i++) o << (i ? ", " : "") << ring[i];
		o << "]\n";
	}
}

/** The map's picture, when it was read from one (ROS YAML or image). */
std::string drawingOf(const ExportData& d)
{
	if (!d.map || d.map->image_path.empty()) return "";
	std::string name = std::filesystem::path(d.map->image_path).filename().string();
	for (char c : name)
		if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') return "";
	return name;
}

void writeLevel(std::ostream& o, const ExportData& d, const Level& l, const std::string& name)
{
	o << "  " << name << ":\n";
	const std::string drawing = drawingOf(d);
	doors(o, l);
	if (!drawing.empty()) o << "    drawing:\n      filename: " << drawing << "\n";
	o << "    elevation: 0\n    flattened_x_offset: 0\n    flattened_y_offset: 0\n";
	floors(o, l);
	edges(o, "lanes", l.lanes, "{bidirectional: [4, true], graph_idx: [2, 0], orientation: [1, \"\"]}");
	o << "    layers: {}\n";
	o << "    measurements:\n      - [" << l.measured.first << ", " << l.measured.second << ", {distance: [3, "
	  << plainNumber(l.measured_m) << "]}]\n";
	l.vertices.write(o);
	edges(o, "walls", l.walls, "{alpha: [3, 1], texture_name: [1, default]}");
}
}  // namespace

void writeRmfBuilding(const std::string& path, const ExportData& data)
{
	const ExportOptions opt = data.export_options ? *data.export_options : ExportOptions{};
	opt.validate();
	Level level(data);
	if (data.structure) addStructure(*data.structure, level);
	else addSegments(data.segments, level);
	measure(data, level);
	writeTextAtomically(path, [&](std::ostream& o) {
		o << "# " << detail::oneLine(data.tool.empty() ? "mrpt_rpv" : data.tool) << ": an OpenRMF building from "
		  << detail::oneLine(data.map ? data.map->path : std::string("a grid map")) << "\n"
		  << "# vertices in pixels of the grid's picture (one pixel a cell, y down); the\n"
		  << "# measurement gives the scale: " << plainNumber(level.vertices.metresPerPixel()) << " m per pixel\n"
		  << "coordinate_system: reference_image\n"
		  << "levels:\n";
		writeLevel(o, data, level, opt.level_name);
		o << "lifts: {}\nname: " << detail::mapStemName(data, "building") << "\n";
	});
}

}  // namespace mrpt_rpv::io
