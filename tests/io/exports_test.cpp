// The files of other tools, read back by real readers: every SDF world by
// SDFormat (sdf::Root::Load, the parser of Gazebo), the OpenRMF building and
// the Nav2 parameters by yaml-cpp (what traffic-editor and ROS 2 use), the
// route graph with the rules of Nav2's GeoJSON graph loader. And the
// straight wall runs of the SDF boxes against hand-made graphs.
#include <gtest/gtest.h>
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/export_options.h>
#include <mrpt_rpv/io/map_loader.h>
#include <mrpt_rpv/io/outputs.h>
#include <mrpt_rpv/structure/structure.h>
#include <mrpt_rpv/vectorize.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <nlohmann/json.hpp>
#include <sdf/sdf.hh>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <map>
#include <random>
#include <set>

#include "io/io_test_util.h"
#include "test_util.h"

using namespace mrpt_rpv;
using namespace mrpt_rpv::io;
using mrpt::math::TPoint2D;
using rpv_io_test::TempDir;

namespace
{
// --- straight wall runs ---------------------------------------------------------
WallGraph graphOf(const std::vector<TPoint2D>& v, const std::vector<std::pair<size_t, size_t>>& walls)
{
	WallGraph g;
	g.vertices = v;
	for (const auto& [a, b] : walls) g.walls.push_back({a, b});
	return g;
}

double pointLineDistance(const TPoint2D& p, const TPoint2D& a, const TPoint2D& b)
{
	const double dx = b.x - a.x, dy = b.y - a.y;
	return std::abs(dx * (p.y - a.y) - dy * (p.x - a.x)) / std::hypot(dx, dy);
}

/** Every wall in exactly one run; each run a path of its walls from one end
 * of its segment to the other, every vertex within tol of the segment's line. */
void expectValidRuns(const WallGraph& g, const std::vector<WallRun>& runs, double tol)
{
	std::vector<int> seen(g.walls.size(), 0);
	for (const WallRun& r : runs)
	{
		std::multiset<size_t> ends;	 // a path: every inner vertex twice, the two ends once
		for (size_t w : r.walls)
		{
			ASSERT_LT(w, g.walls.size());
			seen[w]++;
			ends.insert(g.walls[w].a), ends.insert(g.walls[w].b);
			for (size_t v : {g.walls[w].a, g.walls[w].b})
				EXPECT_LE(pointLineDistance(g.vertices[v], r.segment.point1, r.segment.point2), tol + 1e-12);
		}
		size_t odd = 0;
		for (size_t v : std::set<size_t>(ends.begin(), ends.end()))
			if (ends.count(v) == 1)
			{
				odd++;
				const bool at_end = (g.vertices[v] == r.segment.point1) || (g.vertices[v] == r.segment.point2);
				EXPECT_TRUE(at_end) << "a run's free vertex is not one of its ends";
			}
			else
				EXPECT_EQ(ends.count(v), 2u) << "a run branches";
		EXPECT_EQ(odd, 2u);
	}
	for (size_t w = 0; w < seen.size(); w++) EXPECT_EQ(seen[w], 1) << "wall " << w;
}

TEST(StraightWallRuns, CollinearPiecesAreOneRunCornersAndStemsAreNot)
{
	// A straight wall in 4 pieces; an L; a T (bar in 2 pieces + stem); a cross.
	const WallGraph line = graphOf({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}}, {{0, 1}, {2, 1}, {2, 3}, {3, 4}});
	const WallGraph ell = graphOf({{0, 0}, {2, 0}, {2, 2}}, {{0, 1}, {1, 2}});
	const WallGraph tee = graphOf({{0, 0}, {1, 0}, {2, 0}, {1, 1}}, {{1, 3}, {0, 1}, {1, 2}});
	const WallGraph cross = graphOf({{0, 0}, {1, 0}, {2, 0}, {1, 1}, {1, -1}}, {{0, 1}, {1, 3}, {1, 2}, {4, 1}});
	for (const auto& [g, runs] : std::vector<std::pair<WallGraph, size_t>>{{line, 1}, {ell, 2}, {tee, 2}, {cross, 2}})
	{
		const auto r = straightWallRuns(g, 0.01);
		EXPECT_EQ(r.size(), runs);
		expectValidRuns(g, r, 0.01);
	}
	// The T: the stem stops at the bar, which is joined there; the bar's ends are free.
	const auto t = straightWallRuns(tee, 0.01);
	ASSERT_EQ(t.size(), 2u);
	EXPECT_EQ(t[0].walls, std::vector<size_t>{0});
	EXPECT_TRUE(t[0].joined1 != t[0].joined2);
	EXPECT_FALSE(t[1].joined1 || t[1].joined2);
	EXPECT_NEAR(t[1].segment.length(), 2.0, 1e-12);
}

TEST(StraightWallRuns, ToleranceDecidesABendAndAWallNeverTurnsBack)
{
	// A polyline with a 0.02 kink: one run at tolerance 0.05, two at 0.01.
	const WallGraph kink = graphOf({{0, 0}, {1, 0.02}, {2, 0}}, {{0, 1}, {1, 2}});
	EXPECT_EQ(straightWallRuns(kink, 0.05).size(), 1u);
	EXPECT_EQ(straightWallRuns(kink, 0.01).size(), 2u);
	// Going back over itself (a spike) is no continuation.
	const WallGraph spike = graphOf({{0, 0}, {2, 0}, {1, 0}}, {{0, 1}, {1, 2}});
	EXPECT_EQ(straightWallRuns(spike, 0.05).size(), 2u);
	// A long chain of collinear pieces within tolerance, in shuffled order.
	std::vector<TPoint2D> v;
	std::vector<std::pair<size_t, size_t>> w;
	for (int i = 0; i <= 20; i++) v.push_back({i * 0.5, 0.001 * (i % 2)});
	for (size_t i = 0; i < 20; i++) w.emplace_back(i, i + 1);
	std::shuffle(w.begin(), w.end(), std::mt19937(3));
	const WallGraph chain = graphOf(v, w);
	const auto r = straightWallRuns(chain, 0.005);
	EXPECT_EQ(r.size(), 1u);
	expectValidRuns(chain, r, 0.005);
}

TEST(StraightWallRuns, RandomGraphsArePartitionedIntoStraightPaths)
{
	std::mt19937 rng(11);
	for (int trial = 0; trial < 200; trial++)
	{
		// Vertices on a small lattice (many collinear triples and junctions).
		std::uniform_int_distribution<int> c(0, 4);
		std::vector<TPoint2D> v;
		for (int i = 0; i < 12; i++) v.push_back({double(c(rng)), double(c(rng))});
		std::vector<std::pair<size_t, size_t>> w;
		std::set<std::pair<size_t, size_t>> have;
		std::uniform_int_distribution<size_t> pick(0, v.size() - 1);
		for (int i = 0; i < 14; i++)
		{
			size_t a = pick(rng), b = pick(rng);
			if (v[a] == v[b] || !have.insert({std::min(a, b), std::max(a, b)}).second) continue;
			w.emplace_back(a, b);
		}
		const WallGraph g = graphOf(v, w);
		const double tol = trial % 2 ? 0.0 : 0.3;
		expectValidRuns(g, straightWallRuns(g, tol), tol);
	}
}

// --- a real map through the writers ---------------------------------------------
struct Sample
{
	LoadedMap map;
	Result result;
	Structure structure;
	ExportData data(const ExportOptions* e = nullptr) const
	{
		ExportData d;
		d.grid = &map.grid;
		d.map = &map.info;
		d.segments = result.segments;
		d.structure = &structure;
		d.export_options = e;
		d.tool = "exports_test";
		return d;
	}
};

const Sample& sample(const std::string& name)
{
	static std::map<std::string, Sample> cache;
	auto it = cache.find(name);
	if (it != cache.end()) return it->second;
	Sample s;
	s.map = loadMap(rpv_test::mapPath(name), LoadOptions{});
	Options o;
	o.seed = 3;
	o.max_generations = 400;
	s.result = vectorize(s.map.grid, o);
	s.structure = buildStructure(s.map.grid, s.result.segments);
	return cache.emplace(name, std::move(s)).first->second;
}

const std::vector<std::string> kMaps = {"lse_arena.yaml", "raw_exhibition.yaml", "uwb_ro_demo.gridmap.gz"};

TEST(ExportSamples, HaveWallsDoorsRoomsAndObstacles)
{
	size_t doors = 0, rooms = 0, holes = 0, merged = 0;
	for (const auto& name : kMaps)
	{
		const Sample& s = sample(name);
		doors += s.structure.doors.size(), rooms += s.structure.rooms.size();
		for (const auto& f : s.structure.free_space) holes += f.holes.size();
		merged += s.structure.graph.walls.size() - straightWallRuns(s.structure.graph, 0.05).size();
		EXPECT_GT(s.structure.graph.walls.size(), 5u) << name;
	}
	EXPECT_GT(doors, 0u);
	EXPECT_GT(rooms, 2u);
	EXPECT_GT(holes, 0u);
	EXPECT_GT(merged, 0u);	// some boxes merge several walls
}

/** The walls model of a world file, loaded by SDFormat without errors. */
struct LoadedWorld
{
	sdf::Root root;
	const sdf::Model* walls = nullptr;
};

void loadWorld(const std::string& path, LoadedWorld& w)
{
	const sdf::Errors errors = w.root.Load(path);
	for (const auto& e : errors) ADD_FAILURE() << path << ": " << e.Message();
	ASSERT_TRUE(errors.empty());
	ASSERT_EQ(w.root.WorldCount(), 1u);
	w.walls = w.root.WorldByIndex(0)->ModelByName("walls");
}

TEST(SdfWorld, SdformatLoadsItWithOneBoxPerStraightRun)
{
	for (const auto& name : kMaps)
	{
		SCOPED_TRACE(name);
		const Sample& s = sample(name);
		TempDir d;
		ExportOptions e;
		e.wall_height = 3.0, e.wall_thickness = 0.2, e.wall_material = "Gazebo/Grey";
		writeOutput(d / "w.sdf", s.data(&e));
		LoadedWorld w;
		loadWorld(d / "w.sdf", w);
		ASSERT_NE(w.walls, nullptr);
		EXPECT_TRUE(w.walls->Static());
		const auto runs = straightWallRuns(s.structure.graph, e.merge_tolerance);
		ASSERT_EQ(w.walls->LinkCount(), runs.size());
		EXPECT_LE(runs.size(), s.structure.graph.walls.size());
		double box_length = 0, run_length = 0;
		for (uint64_t i = 0; i < w.walls->LinkCount(); i++)
		{
			const sdf::Link* l = w.walls->LinkByIndex(i);
			ASSERT_EQ(l->VisualCount(), 1u);
			ASSERT_EQ(l->CollisionCount(), 1u);
			const sdf::Box* box = l->CollisionByIndex(0)->Geom()->BoxShape();
			ASSERT_NE(box, nullptr);
			EXPECT_DOUBLE_EQ(box->Size().Y(), 0.2);
			EXPECT_DOUBLE_EQ(box->Size().Z(), 3.0);
			EXPECT_NEAR(l->RawPose().Pos().Z(), 1.5, 1e-9);
			EXPECT_EQ(l->VisualByIndex(0)->Material()->ScriptName(), "Gazebo/Grey");
			const WallRun& r = runs[i];
			const double ext = 0.1 * (int(r.joined1) + int(r.joined2));
			EXPECT_NEAR(box->Size().X(), r.segment.length() + ext, 1e-6);
			// The box's centre line holds the run's segment.
			const TPoint2D c(l->RawPose().Pos().X(), l->RawPose().Pos().Y());
			const double yaw = l->RawPose().Rot().Yaw();
			const TPoint2D a(c.x - std::cos(yaw) * box->Size().X() / 2, c.y - std::sin(yaw) * box->Size().X() / 2);
			const TPoint2D b(c.x + std::cos(yaw) * box->Size().X() / 2, c.y + std::sin(yaw) * box->Size().X() / 2);
			const mrpt::math::TSegment2D axis(a, b);
			EXPECT_LT(axis.distance(r.segment.point1), 1e-6);
			EXPECT_LT(axis.distance(r.segment.point2), 1e-6);
			box_length += box->Size().X(), run_length += r.segment.length();
		}
		EXPECT_GT(box_length, 0);
		EXPECT_GE(box_length, run_length - 1e-6);
		ASSERT_NE(w.root.WorldByIndex(0)->ModelByName("ground_plane"), nullptr);
		EXPECT_EQ(w.root.WorldByIndex(0)->LightCount(), 1u);
	}
}

TEST(SdfWorld, WithoutStructureOneBoxPerSegmentAndWithoutWallsNoWallModel)
{
	const Sample& s = sample("lse_arena.yaml");
	TempDir d;
	ExportData data = s.data();
	data.structure = nullptr;
	writeOutput(d / "w.world", data);
	LoadedWorld w;
	loadWorld(d / "w.world", w);
	ASSERT_NE(w.walls, nullptr);
	EXPECT_EQ(w.walls->LinkCount(), s.result.segments.size());
	data.segments.clear();
	writeOutput(d / "empty.sdf", data);
	LoadedWorld e;
	loadWorld(d / "empty.sdf", e);
	EXPECT_EQ(e.walls, nullptr);
}

// --- OpenRMF building ------------------------------------------------------------
/** A traffic-editor param: [type, value]. */
void expectParam(const YAML::Node& p, int type)
{
	ASSERT_TRUE(p.IsSequence());
	ASSERT_EQ(p.size(), 2u);
	EXPECT_EQ(p[0].as<int>(), type);
}

void expectEdges(const YAML::Node& list, size_t vertices)
{
	ASSERT_TRUE(list.IsSequence());
	for (const auto& e : list)
	{
		ASSERT_EQ(e.size(), 3u);
		EXPECT_LT(e[0].as<size_t>(), vertices);
		EXPECT_LT(e[1].as<size_t>(), vertices);
		ASSERT_TRUE(e[2].IsMap());
		for (const auto& kv : e[2]) expectParam(kv.second, kv.second[0].as<int>());
	}
}

TEST(RmfBuilding, YamlCppReadsItBackToTheStructure)
{
	for (const auto& name : kMaps)
	{
		SCOPED_TRACE(name);
		const Sample& s = sample(name);
		TempDir d;
		ExportOptions e;
		e.level_name = "ground";
		writeOutput(d / "b.building.yaml", s.data(&e));
		const YAML::Node root = YAML::LoadFile(d / "b.building.yaml");
		EXPECT_EQ(root["coordinate_system"].as<std::string>(), "reference_image");
		EXPECT_FALSE(root["name"].as<std::string>().empty());
		const YAML::Node level = root["levels"]["ground"];
		ASSERT_TRUE(level.IsMap());
		const YAML::Node vs = level["vertices"];
		const auto& g = s.structure.graph;
		ASSERT_GE(vs.size(), g.vertices.size());
		const auto& grid = s.map.grid;
		const double res = grid.getResolution();
		auto metres = [&](size_t i) {
			return TPoint2D(grid.getXMin() + vs[i][0].as<double>() * res, grid.getYMax() - vs[i][1].as<double>() * res);
		};
		for (size_t i = 0; i < g.vertices.size(); i++)
		{
			ASSERT_EQ(vs[i].size(), 4u);
			EXPECT_LT(mrpt::math::TPoint2D(metres(i) - g.vertices[i]).norm(), 1e-6) << "vertex " << i;
		}
		// The scale: distance / pixel distance is the resolution.
		const YAML::Node m = level["measurements"][0];
		const size_t ma = m[0].as<size_t>(), mb = m[1].as<size_t>();
		expectParam(m[2]["distance"], 3);
		const double px = std::hypot(vs[ma][0].as<double>() - vs[mb][0].as<double>(), vs[ma][1].as<double>() - vs[mb][1].as<double>());
		EXPECT_NEAR(m[2]["distance"][1].as<double>() / px, res, 1e-9);
		// Walls and doors: the graph's, as vertex-index pairs.
		expectEdges(level["walls"], vs.size());
		ASSERT_EQ(level["walls"].size(), g.walls.size());
		for (size_t i = 0; i < g.walls.size(); i++)
		{
			EXPECT_EQ(level["walls"][i][0].as<size_t>(), g.walls[i].a);
			EXPECT_EQ(level["walls"][i][1].as<size_t>(), g.walls[i].b);
		}
		expectEdges(level["doors"], vs.size());
		ASSERT_EQ(level["doors"].size(), s.structure.doors.size());
		for (size_t i = 0; i < s.structure.doors.size(); i++)
		{
			EXPECT_EQ(level["doors"][i][0].as<size_t>(), s.structure.doors[i].a);
			EXPECT_EQ(level["doors"][i][2]["name"][1].as<std::string>(), "door_" + std::to_string(i + 1));
			const std::string type = level["doors"][i][2]["type"][1].as<std::string>();
			EXPECT_TRUE(type == "hinged" || type == "double_hinged") << type;
		}
		// Floors: one per room, its outer ring.
		ASSERT_EQ(level["floors"].size(), s.structure.rooms.size());
		for (size_t r = 0; r < s.structure.rooms.size(); r++)
		{
			const YAML::Node ring = level["floors"][r]["vertices"];
			ASSERT_GE(ring.size(), 3u);
			for (const auto& v : ring)
			{
				const TPoint2D p = metres(v.as<size_t>());
				double best = 1e9;
				for (const auto& q : s.structure.rooms[r].polygon.outer) best = std::min(best, (p - q).norm());
				EXPECT_LT(best, 1e-6);
			}
		}
		// Lanes: between a room node and a door node.
		expectEdges(level["lanes"], vs.size());
		for (const auto& l : level["lanes"])
		{
			EXPECT_EQ(vs[l[0].as<size_t>()][3].as<std::string>().rfind("room_", 0), 0u);
			EXPECT_EQ(vs[l[1].as<size_t>()][3].as<std::string>().rfind("door_", 0), 0u);
		}
		if (!s.structure.doors.empty())
		{
			EXPECT_GT(level["lanes"].size(), 0u);
		}
	}
}

TEST(RmfBuilding, WithoutWallsTheScaleStillHoldsAndWithoutStructureTheSegments)
{
	const Sample& s = sample("lse_arena.yaml");
	TempDir d;
	ExportData data = s.data();
	data.structure = nullptr;
	writeOutput(d / "seg.building.yaml", data);
	YAML::Node level = YAML::LoadFile(d / "seg.building.yaml")["levels"]["L1"];
	EXPECT_EQ(level["walls"].size(), s.result.segments.size());
	EXPECT_EQ(level["floors"].size(), 0u);
	data.segments.clear();
	writeOutput(d / "none.building.yaml", data);
	level = YAML::LoadFile(d / "none.building.yaml")["levels"]["L1"];
	EXPECT_EQ(level["walls"].size(), 0u);
	ASSERT_EQ(level["vertices"].size(), 2u);
	const double px = std::abs(level["vertices"][0][0].as<double>() - level["vertices"][1][0].as<double>());
	EXPECT_NEAR(level["measurements"][0][2]["distance"][1].as<double>(), px * s.map.grid.getResolution(), 1e-6);
}

// --- Nav2 ---------------------------------------------------------------------------
TEST(Nav2Zones, EveryShapeIsWhatTheVectorObjectServerAccepts)
{
	for (const auto& name : kMaps)
	{
		SCOPED_TRACE(name);
		const Sample& s = sample(name);
		TempDir d;
		ExportOptions e;
		e.nav2_kinds = "obstacles, rooms,walls,doors";
		e.nav2_room_value = 30, e.frame_id = "world";
		writeOutput(d / "z.nav2.yaml", s.data(&e));
		const YAML::Node p = YAML::LoadFile(d / "z.nav2.yaml")["vector_object_server"]["ros__parameters"];
		EXPECT_EQ(p["global_frame_id"].as<std::string>(), "world");
		EXPECT_NEAR(p["resolution"].as<double>(), s.map.grid.getResolution(), 1e-9);
		const YAML::Node shapes = p["shapes"];
		ASSERT_TRUE(shapes.IsSequence());
		std::map<std::string, size_t> kinds;
		std::set<std::string> names;
		for (const auto& n : shapes)
		{
			const std::string shape = n.as<std::string>();
			EXPECT_TRUE(names.insert(shape).second) << "twice: " << shape;
			const YAML::Node sh = p[shape];
			ASSERT_TRUE(sh.IsMap()) << shape;
			EXPECT_EQ(sh["type"].as<std::string>(), "polygon");
			EXPECT_EQ(sh["frame_id"].as<std::string>(), "world");
			const auto pts = sh["points"].as<std::vector<double>>();
			EXPECT_GE(pts.size(), 6u) << shape;
			EXPECT_EQ(pts.size() % 2, 0u) << shape;
			const int v = sh["value"].as<int>();
			EXPECT_TRUE(v >= -1 && v <= 100);
			const std::string kind = shape.substr(0, shape.find('_'));
			kinds[kind]++;
			EXPECT_EQ(sh["closed"].as<bool>(), kind == "room" || kind == "obstacle") << shape;
			if (kind == "room")
			{
				EXPECT_EQ(v, 30);
			}
		}
		EXPECT_EQ(kinds["room"], s.structure.rooms.size());
		EXPECT_EQ(kinds["wall"], s.structure.graph.chains.size());
		EXPECT_EQ(kinds["door"], s.structure.doors.size());
		size_t holes = 0;
		for (const auto& f : s.structure.free_space) holes += f.holes.size();
		EXPECT_EQ(kinds["obstacle"], holes);
		// The order of nav2_kinds is the drawing order: obstacles first.
		if (holes)
		{
			EXPECT_EQ(shapes[0].as<std::string>().rfind("obstacle_", 0), 0u);
		}
	}
}

TEST(RouteGraph, NodesAndEdgesFollowNav2sGeoJsonLoader)
{
	for (const auto& name : kMaps)
	{
		SCOPED_TRACE(name);
		const Sample& s = sample(name);
		TempDir d;
		writeOutput(d / "r.route.geojson", s.data());
		std::ifstream in(d / "r.route.geojson");
		const nlohmann::json j = nlohmann::json::parse(in);
		ASSERT_EQ(j.at("type"), "FeatureCollection");
		std::map<unsigned, TPoint2D> nodes;
		std::set<unsigned> ids;
		size_t edges = 0;
		for (const auto& f : j.at("features"))
		{
			const unsigned id = f.at("properties").at("id").get<unsigned>();
			EXPECT_TRUE(ids.insert(id).second) << "id " << id << " twice (nodes and edges share one id space)";
			const auto& geo = f.at("geometry");
			if (geo.at("type") == "Point")
				nodes[id] = {geo.at("coordinates")[0].get<double>(), geo.at("coordinates")[1].get<double>()};
		}
		for (const auto& f : j.at("features"))
		{
			if (f.at("geometry").at("type") != "LineString") continue;
			edges++;
			const auto& p = f.at("properties");
			const unsigned a = p.at("startid").get<unsigned>(), b = p.at("endid").get<unsigned>();
			ASSERT_TRUE(nodes.count(a) && nodes.count(b));
			const auto& c = f.at("geometry").at("coordinates");
			EXPECT_NEAR(c[0][0].get<double>(), nodes[a].x, 1e-9);
			EXPECT_NEAR(c[1][1].get<double>(), nodes[b].y, 1e-9);
		}
		size_t links = 0, linked_doors = 0;
		for (const Door& door : s.structure.doors)
		{
			links += (door.room_a > 0) + (door.room_b > 0);
			linked_doors += door.room_a > 0 || door.room_b > 0;
		}
		EXPECT_EQ(nodes.size(), s.structure.rooms.size() + linked_doors);
		EXPECT_EQ(edges, 2 * links);
		// Room nodes lie in their rooms.
		const auto rooms = rasterizeRooms(s.structure, s.map.grid);
		for (const Room& r : s.structure.rooms)
		{
			const int cx = s.map.grid.x2idx(r.label_point.x), cy = s.map.grid.y2idx(r.label_point.y);
			EXPECT_EQ(rooms[size_t(cy) * s.map.grid.getSizeX() + size_t(cx)], r.id);
		}
	}
}

TEST(RouteGraph, ADoorWithoutRoomsIsNoNode)
{
	// A door between no rooms (its rooms were dropped, e.g. as ray fans)
	// would be a node that no edge reaches.
	const Sample& s = sample("lse_arena.yaml");
	ASSERT_GE(s.structure.graph.vertices.size(), 2u);
	Structure st = s.structure;
	st.doors.push_back({0, 1, 0, 0, 0});
	ExportData data = s.data();
	data.structure = &st;
	TempDir d;
	writeOutput(d / "r.route.geojson", data);
	std::ifstream in(d / "r.route.geojson");
	const nlohmann::json j = nlohmann::json::parse(in);
	std::set<unsigned> nodes, door_nodes, reached;
	for (const auto& f : j.at("features"))
	{
		const auto& p = f.at("properties");
		if (f.at("geometry").at("type") != "Point")
		{
			reached.insert(p.at("startid").get<unsigned>()), reached.insert(p.at("endid").get<unsigned>());
			continue;
		}
		nodes.insert(p.at("id").get<unsigned>());
		if (p.at("metadata").at("kind") == "door") door_nodes.insert(p.at("id").get<unsigned>());
	}
	EXPECT_EQ(nodes.size(), st.rooms.size() + st.doors.size() - 1);
	EXPECT_EQ(door_nodes.size(), st.doors.size() - 1);
	for (unsigned n : door_nodes) EXPECT_TRUE(reached.count(n)) << "door node " << n << " is isolated";
}

TEST(RouteGraph, NeedsTheStructure)
{
	const Sample& s = sample("lse_arena.yaml");
	TempDir d;
	ExportData data = s.data();
	data.structure = nullptr;
	EXPECT_THROW(writeOutput(d / "r.route.geojson", data), InputError);
	EXPECT_FALSE(std::filesystem::exists(d / "r.route.geojson"));
	EXPECT_TRUE(needsStructure(OutputFormat::RouteGraph));
	EXPECT_FALSE(needsStructure(OutputFormat::SdfWorld));
}

// --- [EXPORT] -------------------------------------------------------------------------
TEST(ExportOptions, StrictIniRoundTripAndValidation)
{
	ExportOptions o;
	EXPECT_NO_THROW(o.validate());
	o.wall_height = 4, o.wall_colour = "0.1 0.2 0.3 0.5", o.nav2_kinds = "walls", o.level_name = "L2";
	mrpt::config::CConfigFileMemory ini;
	o.saveToConfigFile(ini, "EXPORT");
	ExportOptions back;
	back.loadFromConfigFile(ini, "EXPORT");
	EXPECT_EQ(back.values(), o.values());
	EXPECT_EQ(back.wallRgba(), (std::vector<double>{0.1, 0.2, 0.3, 0.5}));

	mrpt::config::CConfigFileMemory unknown;
	unknown.write("EXPORT", "wall_heigth", "3");
	EXPECT_THROW(back.loadFromConfigFile(unknown, "EXPORT"), std::invalid_argument);
	mrpt::config::CConfigFileMemory bad;
	bad.write("EXPORT", "wall_height", "tall");
	EXPECT_THROW(back.loadFromConfigFile(bad, "EXPORT"), std::invalid_argument);

	auto invalid = [](auto change, const std::string& key) {
		ExportOptions e;
		change(e);
		try
		{
			e.validate();
			ADD_FAILURE() << key << ": no error";
		}
		catch (const std::invalid_argument& err)
		{
			EXPECT_EQ(std::string(err.what()).rfind(key + ":", 0), 0u) << err.what();
		}
	};
	invalid([](ExportOptions& e) { e.wall_height = 0; }, "wall_height");
	invalid([](ExportOptions& e) { e.wall_thickness = -1; }, "wall_thickness");
	invalid([](ExportOptions& e) { e.merge_tolerance = std::nan(""); }, "merge_tolerance");
	invalid([](ExportOptions& e) { e.wall_colour = "0.5 0.5 0.5"; }, "wall_colour");
	invalid([](ExportOptions& e) { e.wall_colour = "1 1 1 2"; }, "wall_colour");
	invalid([](ExportOptions& e) { e.wall_colour = "red"; }, "wall_colour");
	invalid([](ExportOptions& e) { e.wall_material = "<evil/>"; }, "wall_material");
	invalid([](ExportOptions& e) { e.nav2_kinds = "rooms,stairs"; }, "nav2_kinds");
	invalid([](ExportOptions& e) { e.nav2_kinds = " , "; }, "nav2_kinds");
	invalid([](ExportOptions& e) { e.nav2_wall_value = 101; }, "nav2_wall_value");
	invalid([](ExportOptions& e) { e.nav2_room_value = -2; }, "nav2_room_value");
	invalid([](ExportOptions& e) { e.frame_id = "a b"; }, "frame_id");
	invalid([](ExportOptions& e) { e.level_name = "a:b"; }, "level_name");
}

TEST(ExportOptions, LoadedFromAFileWithItsName)
{
	TempDir d;
	rpv_io_test::writeFile(d / "a.ini", "[EXPORT]\nwall_height = 3.5\nframe_id = odom\n");
	ExportOptions o;
	loadExportOptionsFile(d / "a.ini", o);
	EXPECT_EQ(o.wall_height, 3.5);
	EXPECT_EQ(o.frame_id, "odom");
	rpv_io_test::writeFile(d / "b.ini", "[EXPORT]\nnav2_kinds = doors,windows\n");
	try
	{
		loadExportOptionsFile(d / "b.ini", o);
		ADD_FAILURE() << "no error";
	}
	catch (const InputError& e)
	{
		EXPECT_NE(std::string(e.what()).find("b.ini"), std::string::npos) << e.what();
		EXPECT_NE(std::string(e.what()).find("nav2_kinds"), std::string::npos) << e.what();
	}
	EXPECT_NE(exportOptionsIni(ExportOptions{}).find("[EXPORT]"), std::string::npos);
}

}  // namespace

namespace
{
TEST(ExportOptions, TheBundledDefaultIniHoldsTheExportDefaults)
{
	const std::string path = std::string(RPV_SHARE_DIR) + "/config/rpv-default.ini";
	ExportOptions o;
	o.wall_height = 9, o.wall_material = "x";  // must be overwritten by the file
	loadExportOptionsFile(path, o);
	EXPECT_EQ(o.values(), ExportOptions().values()) << "regenerate it with rpv-convert --dump-config";
	std::vector<std::string> keys;
	mrpt::config::CConfigFileMemory(rpv_io_test::readFile(path)).getAllKeys("EXPORT", keys);
	EXPECT_EQ(keys.size(), ExportOptions::keys().size());
}
}  // namespace
