// A Gazebo world (SDFormat 1.6): a ground plane, a sun and one static model
// "walls" with one box link per straight run of walls. Walls that continue
// each other through a shared vertex become one box (what a world loads and
// simulates fast: open-rmf notes that thousands of wall pieces make a world
// slow); boxes reach half a thickness past a corner so corners are closed,
// and stop at a free end so doors stay as wide as they are.
#include <mrpt_rpv/io/atomic_file.h>
#include <mrpt_rpv/io/outputs.h>
#include "structure_out.h"
#include "text_util.h"

#include <cmath>
#include <limits>

namespace mrpt_rpv::io
{
using mrpt::math::TPoint2D;
using mrpt::math::TSegment2D;

namespace
{
double distanceToLine(const TPoint2D& p, const TPoint2D& a, const TPoint2D& b)
{
	const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
	if (len == 0) return std::hypot(p.x - a.x, p.y - a.y);
	return std::abs(dx * (p.y - a.y) - dy * (p.x - a.x)) / len;
}

/** A run under construction: its vertices in order and its walls. */
struct Run
{
	std::vector<size_t> vertices, walls;
};

bool straightEnough(const WallGraph& g, const std::vector<size_t>& vs, double tol)
{
	const TPoint2D& a = g.vertices[vs.front()];
	const TPoint2D& b = g.vertices[vs.back()];
	for (size_t v : vs)
		if (distanceToLine(g.vertices[v], a, b) > tol) return false;
	return true;
}

/** The unused wall at the run's last vertex that continues it straightest
 * (pointing on), or npos. */
size_t bestContinuation(const WallGraph& g, const std::vector<std::vector<size_t>>& at,
						const std::vector<char>& used, const Run& r)
{
	const size_t end = r.vertices.back(), before = r.vertices[r.vertices.size() - 2];
	const TPoint2D& e = g.vertices[end];
	const double dx = e.x - g.vertices[before].x, dy = e.y - g.vertices[before].y;
	size_t best = std::numeric_limits<size_t>::max();
	double best_cos = 0;
	for (size_t w : at[end])
	{
		if (used[w]) continue;
		const size_t other = g.walls[w].a == end ? g.walls[w].b : g.walls[w].a;
		const double ox = g.vertices[other].x - e.x, oy = g.vertices[other].y - e.y;
		const double n = std::hypot(dx, dy) * std::hypot(ox, oy);
		const double c = n > 0 ? (dx * ox + dy * oy) / n : 0;
		if (c > best_cos) best_cos = c, best = w;
	}
	return best;
}

/** Grows r at its last vertex while a continuation keeps it straight. */
void extend(const WallGraph& g, const std::vector<std::vector<size_t>>& at, std::vector<char>& used, Run& r,
			double tol)
{
	for (;;)
	{
		const size_t w = bestContinuation(g, at, used, r);
		if (w == std::numeric_limits<size_t>::max()) return;
		const size_t other = g.walls[w].a == r.vertices.back() ? g.walls[w].b : g.walls[w].a;
		r.vertices.push_back(other);
		if (!straightEnough(g, r.vertices, tol))
		{
			r.vertices.pop_back();
			return;
		}
		used[w] = 1;
		r.walls.push_back(w);
	}
}

struct WallBox
{
	TPoint2D centre;
	double length = 0, yaw = 0;
};

/** The box of a run in the output frame: half a thickness past joined ends. */
WallBox boxOf(const ExportData& d, const TSegment2D& s, bool joined1, bool joined2, double thickness)
{
	const TPoint2D a = d.frame.apply(s.point1), b = d.frame.apply(s.point2);
	const double len = std::hypot(b.x - a.x, b.y - a.y);
	WallBox box;
	box.yaw = std::atan2(b.y - a.y, b.x - a.x);
	const double e1 = joined1 ? thickness / 2 : 0, e2 = joined2 ? thickness / 2 : 0;
	box.length = len + e1 + e2;
	const double ux = std::cos(box.yaw), uy = std::sin(box.yaw);
	const double mid = (len + e2 - e1) / 2;	 // along the run from a
	box.centre = {a.x + ux * mid, a.y + uy * mid};
	return box;
}

/** Text for an XML comment: escaped, without "--". */
std::string commentText(const std::string& s)
{
	std::string t = detail::xmlEscape(detail::oneLine(s));
	for (size_t p; (p = t.find("--")) != std::string::npos;) t.replace(p, 2, "- -");
	return t;
}

std::string triple(double a, double b, double c)
{
	return detail::plainNumber(a) + " " + detail::plainNumber(b) + " " + detail::plainNumber(c);
}

std::string material(const ExportOptions& o)
{
	const auto rgba = o.wallRgba();
	std::string c;
	for (double v : rgba) c += (c.empty() ? "" : " ") + detail::plainNumber(v);
	std::string m = "<material><ambient>" + c + "</ambient><diffuse>" + c + "</diffuse>";
	if (!o.wall_material.empty())
		m += "<script><uri>file://media/materials/scripts/gazebo.material</uri><name>" +
			 detail::xmlEscape(o.wall_material) + "</name></script>";
	return m + "</material>";
}

void boxLink(std::ostream& o, size_t i, const WallBox& b, const ExportOptions& opt, const std::string& mat)
{
	const std::string size = triple(b.length, opt.wall_thickness, opt.wall_height);
	const std::string geometry = "<geometry><box><size>" + size + "</size></box></geometry>";
	o << "      <link name=\"wall_" << i << "\">\n"
	  << "        <pose>" << triple(b.centre.x, b.centre.y, opt.wall_height / 2) << " 0 0 "
	  << detail::plainNumber(b.yaw) << "</pose>\n"
	  << "        <collision name=\"collision\">" << geometry << "</collision>\n"
	  << "        <visual name=\"visual\">" << geometry << mat << "</visual>\n"
	  << "      </link>\n";
}

/** The ground plane, under the grid's extent (output frame) with a margin. */
void ground(std::ostream& o, const ExportData& d)
{
	detail::OutputBox b{0, 0, 0, 0};
	if (d.grid) b = detail::outputBox(d, {});
	const double x0 = b.x0, y0 = b.y0, x1 = b.x1, y1 = b.y1;
	const std::string plane = "<geometry><plane><normal>0 0 1</normal><size>" + detail::plainNumber(x1 - x0 + 10) +
							  " " + detail::plainNumber(y1 - y0 + 10) + "</size></plane></geometry>";
	o << "    <model name=\"ground_plane\">\n      <static>true</static>\n"
	  << "      <pose>" << triple((x0 + x1) / 2, (y0 + y1) / 2, 0) << " 0 0 0</pose>\n"
	  << "      <link name=\"link\">\n"
	  << "        <collision name=\"collision\">" << plane << "</collision>\n"
	  << "        <visual name=\"visual\">" << plane
	  << "<material><ambient>0.8 0.8 0.8 1</ambient><diffuse>0.8 0.8 0.8 1</diffuse></material></visual>\n"
	  << "      </link>\n    </model>\n";
}

void sun(std::ostream& o)
{
	o << "    <light name=\"sun\" type=\"directional\">\n"
	  << "      <cast_shadows>true</cast_shadows>\n      <pose>0 0 10 0 0 0</pose>\n"
	  << "      <diffuse>0.8 0.8 0.8 1</diffuse>\n      <specular>0.2 0.2 0.2 1</specular>\n"
	  << "      <direction>-0.5 0.1 -0.9</direction>\n    </light>\n";
}

/** The boxes: one per run of the structure, or one per segment. */
std::vector<WallBox> boxesOf(const ExportData& d, const ExportOptions& opt)
{
	std::vector<WallBox> boxes;
	if (d.structure)
		for (const WallRun& r : straightWallRuns(d.structure->graph, opt.merge_tolerance))
		{
			if (r.segment.length() > 0) boxes.push_back(boxOf(d, r.segment, r.joined1, r.joined2, opt.wall_thickness));
		}
	else
		for (const TSegment2D& s : d.segments)
			if (s.length() > 0) boxes.push_back(boxOf(d, s, false, false, opt.wall_thickness));
	return boxes;
}
}  // namespace

std::vector<WallRun> straightWallRuns(const WallGraph& g, double tolerance)
{
	std::vector<std::vector<size_t>> at(g.vertices.size());
	for (size_t w = 0; w < g.walls.size(); w++)
	{
		at[g.walls[w].a].push_back(w);
		if (g.walls[w].b != g.walls[w].a) at[g.walls[w].b].push_back(w);
	}
	std::vector<char> used(g.walls.size(), 0);
	std::vector<WallRun> runs;
	for (size_t w = 0; w < g.walls.size(); w++)
	{
		if (used[w]) continue;
		used[w] = 1;
		Run r{{g.walls[w].a, g.walls[w].b}, {w}};
		extend(g, at, used, r, tolerance);	// forwards from b
		std::reverse(r.vertices.begin(), r.vertices.end());
		extend(g, at, used, r, tolerance);	// and on from a
		WallRun out;
		out.segment = TSegment2D(g.vertices[r.vertices.front()], g.vertices[r.vertices.back()]);
		out.joined1 = at[r.vertices.front()].size() > 1;
		out.joined2 = at[r.vertices.back()].size() > 1;
		out.walls = std::move(r.walls);
		std::sort(out.walls.begin(), out.walls.end());
		runs.push_back(std::move(out));
	}
	return runs;
}

void writeSdfWorld(const std::string& path, const ExportData& data)
{
	const ExportOptions opt = data.export_options ? *data.export_options : ExportOptions{};
	opt.validate();
	const std::vector<WallBox> boxes = boxesOf(data, opt);
	const std::string mat = material(opt);
	writeTextAtomically(path, [&](std::ostream& o) {
		o << "<?xml version=\"1.0\"?>\n<!-- " << commentText(data.tool.empty() ? "mrpt_rpv" : data.tool) << ": "
		  << boxes.size() << " wall boxes from " << commentText(data.map ? data.map->path : std::string("a grid map"))
		  << "; frame " << commentText(data.frame.description) << "; metres -->\n"
		  << "<sdf version=\"1.6\">\n  <world name=\"" << detail::mapStemName(data, "rpv_world") << "\">\n";
		sun(o);
		ground(o, data);
		if (!boxes.empty())	 // SDFormat refuses a model without links
		{
			o << "    <model name=\"walls\">\n      <static>true</static>\n      <pose>0 0 0 0 0 0</pose>\n";
			for (size_t i = 0; i < boxes.size(); i++) boxLink(o, i, boxes[i], opt, mat);
			o << "    </model>\n";
		}
		o << "  </world>\n</sdf>\n";
	});
}

}  // namespace mrpt_rpv::io
