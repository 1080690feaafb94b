// The structure stage: walls on shared vertices, doors, rooms, free space,
// on small drawn plans whose answer is known, on odd maps, and against the
// generator's plans (tests/bench) and a bundled real map.
#include <geos_c.h>
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt_rpv/metrics.h>
#include <mrpt_rpv/structure/structure.h>
#include <mrpt_rpv/vectorize.h>

#include <cmath>
#include <set>

#include "structure_test_util.h"

using namespace mrpt_rpv;
using namespace rpv_structure_test;

namespace
{
/** One 3 x 4 m room (walls on x 0.3..3.3, y 0.3..4.3), free inside, and
 * `extra` walls in it. */
Plan oneRoom(const std::vector<Plan::Wall>& extra)
{
	Plan p;
	p.size_x = 3.6, p.size_y = 4.6;
	p.walls = {{0.3, 0.3, 3.3, 0.3}, {3.3, 0.3, 3.3, 4.3}, {3.3, 4.3, 0.3, 4.3}, {0.3, 4.3, 0.3, 0.3}};
	p.walls.insert(p.walls.end(), extra.begin(), extra.end());
	p.free_boxes = {{0.3, 0.3, 3.3, 4.3}};
	return p;
}

/** Two 4 x 4 m rooms side by side, a 0.9 m door between them, a closed
 * outline: walls 3 cells thick, free inside, unknown outside. */
Plan twoRooms()
{
	Plan p;
	p.size_x = 8.6, p.size_y = 4.6;
	p.walls = {{0.3, 0.3, 8.3, 0.3}, {8.3, 0.3, 8.3, 4.3}, {8.3, 4.3, 0.3, 4.3}, {0.3, 4.3, 0.3, 0.3},
		{4.3, 0.3, 4.3, 1.6}, {4.3, 2.5, 4.3, 4.3}};
	p.free_boxes = {{0.3, 0.3, 8.3, 4.3}};
	return p;
}

size_t countDegree(const WallGraph& g, size_t d)
{
	const auto deg = g.degrees();
	return size_t(std::count(deg.begin(), deg.end(), d));
}

/** The vertex nearest to (x, y) and its distance. */
std::pair<size_t, double> nearestVertex(const WallGraph& g, double x, double y)
{
	size_t best = 0;
	double d = 1e300;
	for (size_t v = 0; v < g.vertices.size(); v++)
	{
		const double e = std::hypot(g.vertices[v].x - x, g.vertices[v].y - y);
		if (e < d) d = e, best = v;
	}
	return {best, d};
}

bool validPolygon(const Polygon& p)
{
	GEOSContextHandle_t ctx = GEOS_init_r();
	auto ring = [&](const std::vector<TPoint2D>& pts) {
		GEOSCoordSequence* s = GEOSCoordSeq_create_r(ctx, unsigned(pts.size() + 1), 2);
		for (size_t i = 0; i <= pts.size(); i++) GEOSCoordSeq_setXY_r(ctx, s, unsigned(i), pts[i % pts.size()].x, pts[i % pts.size()].y);
		return GEOSGeom_createLinearRing_r(ctx, s);
	};
	std::vector<GEOSGeometry*> holes;
	for (const auto& h : p.holes) holes.push_back(ring(h));
	GEOSGeometry* g = GEOSGeom_createPolygon_r(ctx, ring(p.outer), holes.data(), unsigned(holes.size()));
	const bool ok = g && GEOSisValid_r(ctx, g) == 1;
	if (g) GEOSGeom_destroy_r(ctx, g);
	GEOS_finish_r(ctx);
	return ok;
}
}  // namespace

TEST(Structure, TwoRoomsGiveSharedCornersOneDoorTwoRooms)
{
	const Plan plan = twoRooms();
	const auto grid = drawPlan(plan, 0.05);
	const Structure s = buildStructure(grid, plan.segments(), {});
	// The outline's four corners are shared vertices (two walls meet).
	for (const auto& [x, y] : {std::pair{0.3, 0.3}, {8.3, 0.3}, {8.3, 4.3}, {0.3, 4.3}})
	{
		const auto [v, d] = nearestVertex(s.graph, x, y);
		EXPECT_LT(d, 0.1) << x << "," << y;
		EXPECT_EQ(s.graph.degrees()[v], 2u) << x << "," << y;
	}
	// The partition wall meets the outline in two T junctions.
	EXPECT_EQ(countDegree(s.graph, 3), 2u);
	ASSERT_EQ(s.doors.size(), 1u);
	EXPECT_NEAR(s.doors[0].width_m, 0.9, 0.15);
	ASSERT_EQ(s.rooms.size(), 2u);
	EXPECT_NE(s.doors[0].room_a, s.doors[0].room_b);
	for (const Room& r : s.rooms)
	{
		EXPECT_NEAR(r.area_m2, 16.0, 0.5);	// bounded by the walls' centre lines
		EXPECT_TRUE(r.closed);
		EXPECT_TRUE(validPolygon(r.polygon));
		ASSERT_EQ(r.neighbours.size(), 1u);
		EXPECT_EQ(r.neighbours[0].second, 0u);
	}
	EXPECT_EQ(s.stats.closed_rooms, 2u);
	ASSERT_FALSE(s.free_space.empty());
	EXPECT_TRUE(validPolygon(s.free_space[0]));
}

TEST(Structure, TAndXJunctionsAreSharedVerticesOfTheirDegree)
{
	// A cross of two walls (X) and a wall ending on another (T), drawn as
	// two segments each.
	Plan p;
	p.size_x = p.size_y = 6;
	p.walls = {{0.5, 3, 5.5, 3}, {3, 0.5, 3, 5.5}, {0.5, 1, 2.5, 1}};
	p.free_boxes = {{0, 0, 6, 6}};
	const auto grid = drawPlan(p, 0.05);
	// The T: the short wall stops 2 cells short of the vertical one.
	std::vector<TSegment2D> segs = p.segments();
	segs[2] = TSegment2D(TPoint2D(0.5, 1), TPoint2D(2.9, 1));
	const Structure s = buildStructure(grid, segs, {});
	const auto x = nearestVertex(s.graph, 3, 3), t = nearestVertex(s.graph, 3, 1);
	EXPECT_LT(x.second, 0.08);
	EXPECT_EQ(s.graph.degrees()[x.first], 4u);
	EXPECT_LT(t.second, 0.08);
	EXPECT_EQ(s.graph.degrees()[t.first], 3u);
}

TEST(Structure, GapOfFreeCellsIsNotClosedByAJunction)
{
	// Two walls at a right angle whose ends are 4 cells apart across free
	// space: a corner would run over free cells, so the ends stay apart.
	Plan p;
	p.size_x = p.size_y = 4;
	p.walls = {{0.5, 0.5, 3.0, 0.5}, {3.2, 0.7, 3.2, 3.5}};
	p.free_boxes = {{0, 0, 4, 4}};
	const auto grid = drawPlan(p, 0.05);
	const Structure s = buildStructure(grid, p.segments(), {});
	EXPECT_EQ(countDegree(s.graph, 1), 4u);
	EXPECT_EQ(s.stats.junctions, 0u);
}

TEST(Structure, OddMapsGiveValidResults)
{
	// No wall, no free space, walls that never close: valid, never throws.
	const StructureOptions o;
	for (float p_free : {0.5f, 1.0f, 0.0f})
	{
		const auto g = flatGrid(40, 30, 0.05, p_free);
		const Structure s = buildStructure(g, {}, o);
		EXPECT_TRUE(s.graph.walls.empty());
		for (const Room& r : s.rooms) EXPECT_TRUE(validPolygon(r.polygon));
		EXPECT_LE(s.rooms.size(), 1u) << p_free;
		EXPECT_EQ(s.free_space.size(), p_free == 1.0f ? 1u : 0u) << p_free;
	}
	const auto empty = flatGrid(1, 1, 0.05, 1.0f);
	EXPECT_NO_THROW(buildStructure(empty, {TSegment2D(TPoint2D(-1e6, 0), TPoint2D(1e6, 0))}, o));
	// A corridor open at both ends: no enclosed room, still a region.
	Plan c;
	c.size_x = 10, c.size_y = 2;
	c.walls = {{0, 0.3, 10, 0.3}, {0, 1.7, 10, 1.7}};
	c.free_boxes = {{0, 0.3, 10, 1.7}};
	const Structure s = buildStructure(drawPlan(c, 0.05), c.segments(), o);
	ASSERT_EQ(s.rooms.size(), 1u);
	EXPECT_FALSE(s.rooms[0].closed);
	EXPECT_TRUE(s.doors.empty());
}

TEST(Structure, RoomsAreDisjointAndHoldTheirFreeCells)
{
	const Plan plan = twoRooms();
	const auto grid = drawPlan(plan, 0.05);
	const Structure s = buildStructure(grid, plan.segments(), {});
	const std::vector<int32_t> cells = rasterizeRooms(s, grid);
	size_t free = 0, in_room = 0;
	for (unsigned y = 0; y < grid.getSizeY(); y++)
		for (unsigned x = 0; x < grid.getSizeX(); x++)
			if (grid.getCell(x, y) > 0.65f)
			{
				free++;
				in_room += cells[x + y * grid.getSizeX()] > 0;
			}
	EXPECT_GT(double(in_room) / double(free), 0.99);
	// Disjoint: every cell centre is in at most one polygon (brute force).
	const GridFrame f = GridFrame::FromGrid(grid);
	std::vector<int> hits(f.cellCount(), 0);
	for (const Room& r : s.rooms)
	{
		Structure one;
		one.rooms = {r};
		const auto mine = rasterizeRooms(one, grid);
		for (size_t i = 0; i < mine.size(); i++) hits[i] += mine[i] > 0;
	}
	EXPECT_EQ(*std::max_element(hits.begin(), hits.end()), 1);
}

TEST(Structure, SameInputSameOutputAndCancelGivesAValidPart)
{
	const Plan plan = twoRooms();
	const auto grid = drawPlan(plan, 0.05);
	const Structure a = buildStructure(grid, plan.segments(), {}), b = buildStructure(grid, plan.segments(), {});
	ASSERT_EQ(a.graph.vertices.size(), b.graph.vertices.size());
	for (size_t v = 0; v < a.graph.vertices.size(); v++) EXPECT_EQ(a.graph.vertices[v], b.graph.vertices[v]);
	ASSERT_EQ(a.rooms.size(), b.rooms.size());
	for (size_t r = 0; r < a.rooms.size(); r++) EXPECT_EQ(a.rooms[r].polygon.outer, b.rooms[r].polygon.outer);
	int calls = 0;
	const Structure c = buildStructure(grid, plan.segments(), {}, [&](double) { return ++calls < 2; });
	EXPECT_TRUE(c.stats.cancelled);
	EXPECT_TRUE(c.rooms.empty());
	for (const auto& w : c.graph.walls) EXPECT_LT(std::max(w.a, w.b), c.graph.vertices.size());
}

TEST(Structure, OptionsAreStrictAndValidated)
{
	StructureOptions o;
	mrpt::config::CConfigFileMemory ini("[STRUCTURE]\ndoor_min_width = 0.7\nsnap_cells = 4\n");
	o.loadFromConfigFile(ini, "STRUCTURE");
	EXPECT_DOUBLE_EQ(o.door_min_width, 0.7);
	EXPECT_DOUBLE_EQ(o.snap_cells, 4);
	mrpt::config::CConfigFileMemory bad("[STRUCTURE]\ndoor_wdth = 1\n");
	EXPECT_THROW(o.loadFromConfigFile(bad, "STRUCTURE"), std::invalid_argument);
	mrpt::config::CConfigFileMemory nan("[STRUCTURE]\nsnap_cells = abc\n");
	EXPECT_THROW(o.loadFromConfigFile(nan, "STRUCTURE"), std::invalid_argument);
	StructureOptions w;
	w.door_max_width = 0.3;	 // below door_min_width
	try
	{
		w.validate();
		FAIL() << "no throw";
	}
	catch (const std::invalid_argument& e)
	{
		EXPECT_NE(std::string(e.what()).find("door_max_width"), std::string::npos);
	}
	w = StructureOptions();
	w.door_room_area = -1;
	EXPECT_THROW(w.validate(), std::invalid_argument);
	w = StructureOptions();
	w.snap_cells = std::nan("");
	EXPECT_THROW(buildStructure(flatGrid(4, 4, 0.05, 1.0f), {}, w), std::invalid_argument);
	mrpt::config::CConfigFileMemory out;
	StructureOptions().saveToConfigFile(out, "STRUCTURE");
	std::vector<std::string> keys;
	out.getAllKeys("STRUCTURE", keys);
	EXPECT_EQ(keys.size(), StructureOptions::keys().size());
}

TEST(Structure, GraphIsAsFaithfulAsTheSegmentsOnARealMap)
{
	// The wall graph may move ends to corners and junctions, never away
	// from the grid's evidence: F1 at least the segments'.
	for (const char* map : {"raw_exhibition.yaml", "uwb_ro_demo.gridmap.gz"})
	{
		const auto grid = loadBundledMap(map);
		const Result r = vectorize(grid, Options());
		const Structure s = buildStructure(grid, r.segments, {});
		const Quality q0 = evaluateQuality(grid, r.segments), q1 = evaluateQuality(grid, s.graph.segments());
		EXPECT_GE(q1.f1, q0.f1 - 1e-9) << map;
		EXPECT_LE(q1.free_violation, q0.free_violation + 5e-4) << map;
		for (const Room& room : s.rooms) EXPECT_TRUE(validPolygon(room.polygon)) << map;
		for (const Polygon& p : s.free_space) EXPECT_TRUE(validPolygon(p)) << map;
	}
}

namespace
{
/** Sets every cell within `band` metres of a wall of `p` (but not on it) to
 * unknown: the band of uncertain cells many maps draw along their walls. */
void addHalo(mrpt::maps::COccupancyGridMap2D& g, const Plan& p, double band)
{
	for (unsigned cy = 0; cy < g.getSizeY(); cy++)
		for (unsigned cx = 0; cx < g.getSizeX(); cx++)
		{
			const TPoint2D c(g.idx2x(cx), g.idx2y(cy));
			for (const auto& w : p.walls)
			{
				const double d = TSegment2D(TPoint2D(w.x1, w.y1), TPoint2D(w.x2, w.y2)).distance(c);
				if (d > p.thickness / 2 + 1e-9 && d <= p.thickness / 2 + band) g.setCell(cx, cy, 0.5f);
			}
		}
}
}  // namespace

TEST(Structure, AHaloOfUnknownAlongTheWallsAndPocketsInsideKeepRoomsClosed)
{
	Plan plan = twoRooms();
	auto grid = drawPlan(plan, 0.05);
	addHalo(grid, plan, 0.09);	// 2 cells of unknown on both sides of every wall
	// Unknown pockets inside the left room (under furniture the laser missed).
	for (int cx = 40; cx < 52; cx++)
		for (int cy = 40; cy < 50; cy++) grid.setCell(unsigned(cx), unsigned(cy), 0.5f);
	const Structure s = buildStructure(grid, plan.segments(), {});
	ASSERT_EQ(s.rooms.size(), 2u);
	for (const Room& r : s.rooms)
	{
		EXPECT_TRUE(r.closed) << "room " << r.id;
		EXPECT_NEAR(r.area_m2, 16.0, 0.8);
	}
	// A real opening to unexplored space still opens the room: remove a
	// stretch of the outer wall and make the outside unknown.
	Plan open = twoRooms();
	open.walls[0] = {0.3, 0.3, 2.0, 0.3};
	open.walls.push_back({3.5, 0.3, 8.3, 0.3});
	auto g2 = drawPlan(open, 0.05);
	const Structure s2 = buildStructure(g2, open.segments(), {});
	EXPECT_LT(s2.stats.closed_rooms, s2.rooms.size());
}

TEST(Structure, FurnitureOutlinesMakeNoDoors)
{
	// One room with a free-standing box (0.4 m, apart from the walls) across
	// its middle: the gaps from its ends to the side walls are door-wide (1.0
	// and 1.6 m) and would cut the room in two, but a box is no jamb; with
	// door_jamb_walls 0 it would.
	const Plan p = oneRoom({{1.3, 2.3, 1.7, 2.3}});
	const auto grid = drawPlan(p, 0.05);
	const Structure s = buildStructure(grid, p.segments(), {});
	EXPECT_TRUE(s.doors.empty()) << s.doors.size() << " doors";
	EXPECT_EQ(s.rooms.size(), 1u);
	StructureOptions any;
	any.door_jamb_walls = 0;
	const Structure loose = buildStructure(grid, p.segments(), any);
	EXPECT_EQ(loose.doors.size(), 2u) << "the box does not make door candidates at all";
	EXPECT_EQ(loose.rooms.size(), 2u);
	// A real door (two wall stubs of the building) is still found.
	const Plan two = twoRooms();
	EXPECT_EQ(buildStructure(drawPlan(two, 0.05), two.segments(), {}).doors.size(), 1u);
}

TEST(Structure, ADoorMustSeparateTwoRegionsOfDoorRoomArea)
{
	// A 3 x 4 m room with a nook of 1.6 x 1.2 m in a corner behind two wall
	// stubs of the building (one from the left wall, one from the floor),
	// 0.7 m apart: a door-wide gap of aligned jambs. Below door_room_area
	// (2 m^2 by default) the nook stays part of the room -- the common case
	// in robot maps is furniture against a wall -- and with a smaller
	// door_room_area it is a room of its own behind a door.
	const Plan p = oneRoom({{0.3, 1.5, 1.2, 1.5}, {1.9, 0.3, 1.9, 1.5}});
	const auto grid = drawPlan(p, 0.05);
	const Structure s = buildStructure(grid, p.segments(), {});
	EXPECT_TRUE(s.doors.empty()) << s.doors.size() << " doors";
	EXPECT_EQ(s.rooms.size(), 1u);
	StructureOptions small;
	small.door_room_area = 1.0;
	const Structure nook = buildStructure(grid, p.segments(), small);
	ASSERT_EQ(nook.doors.size(), 1u);
	EXPECT_NEAR(nook.doors[0].width_m, 0.7, 0.1);
	ASSERT_EQ(nook.rooms.size(), 2u);
	const double smaller = std::min(nook.rooms[0].area_m2, nook.rooms[1].area_m2);
	EXPECT_GT(smaller, 1.2);
	EXPECT_LT(smaller, 2.5);
}

TEST(Structure, AThickWallSeenAsTwoFacesHasOneDoor)
{
	// The partition wall is 0.25 m thick and comes as its two faces (what a
	// vectorizer gives for thick walls): one gap, two door candidates (one
	// per face) with a sliver between them; one door must stay.
	Plan p = twoRooms();
	p.thickness = 0.25;
	const auto grid = drawPlan(p, 0.05);
	std::vector<TSegment2D> segs;
	for (size_t i = 0; i < 4; i++) segs.push_back(p.segments()[i]);
	for (double x : {4.2, 4.4})
	{
		segs.emplace_back(TPoint2D(x, 0.3), TPoint2D(x, 1.6));
		segs.emplace_back(TPoint2D(x, 2.5), TPoint2D(x, 4.3));
	}
	const Structure s = buildStructure(grid, segs, {});
	ASSERT_EQ(s.doors.size(), 1u);
	EXPECT_NEAR(s.doors[0].width_m, 0.9, 0.2);
	ASSERT_EQ(s.rooms.size(), 2u);
	EXPECT_NE(s.doors[0].room_a, s.doors[0].room_b);
	EXPECT_GT(s.doors[0].room_a, 0);
	EXPECT_GT(s.doors[0].room_b, 0);
}

TEST(Structure, ADoorwayWhoseJambsTouchClutterIsFound)
{
	// twoRooms()'s door, with a 0.5 m piece of clutter touching each jamb
	// (what robot maps show: a shelf or a door leaf against the jamb): the
	// jambs are corners, not wall ends, so no pair of wall ends spans the
	// gap; the wall line stopping and starting again is the door.
	Plan p = twoRooms();
	p.walls.push_back({4.3, 1.6, 3.8, 1.6});
	p.walls.push_back({4.3, 2.5, 3.8, 2.5});
	const auto grid = drawPlan(p, 0.05);
	const Structure s = buildStructure(grid, p.segments(), {});
	ASSERT_EQ(s.doors.size(), 1u);
	EXPECT_NEAR(s.doors[0].width_m, 0.9, 0.15);
	const TPoint2D a = s.graph.vertices[s.doors[0].a], b = s.graph.vertices[s.doors[0].b];
	EXPECT_NEAR((a.x + b.x) / 2, 4.3, 0.1);
	EXPECT_NEAR((a.y + b.y) / 2, 2.05, 0.1);
	ASSERT_EQ(s.rooms.size(), 2u);
	EXPECT_NE(s.doors[0].room_a, s.doors[0].room_b);
}

TEST(Structure, WallsInLineAcrossACorridorMakeNoDoor)
{
	// A corridor (y 2.3..3.8) between two rows of closed rooms whose
	// partition walls (x = 4.3) line up across it: the gap between them is
	// door-wide and in one line, but its jambs are the corridor's walls
	// running across it (T junctions), not the ends of a wall: no door, the
	// corridor stays one room.
	Plan p;
	p.size_x = 8.6, p.size_y = 6.1;
	p.walls = {{0.3, 0.3, 8.3, 0.3}, {8.3, 0.3, 8.3, 5.8}, {8.3, 5.8, 0.3, 5.8}, {0.3, 5.8, 0.3, 0.3},
		{0.3, 2.3, 8.3, 2.3}, {0.3, 3.8, 8.3, 3.8}, {4.3, 0.3, 4.3, 2.3}, {4.3, 3.8, 4.3, 5.8}};
	p.free_boxes = {{0.3, 0.3, 8.3, 5.8}};
	const auto grid = drawPlan(p, 0.05);
	const Structure s = buildStructure(grid, p.segments(), {});
	EXPECT_TRUE(s.doors.empty()) << s.doors.size() << " doors";
	ASSERT_EQ(s.rooms.size(), 5u);
	const double corridor = 8.0 * 1.5;
	EXPECT_EQ(std::count_if(s.rooms.begin(), s.rooms.end(), [&](const Room& r) { return std::abs(r.area_m2 - corridor) < 1.0; }), 1);
}
