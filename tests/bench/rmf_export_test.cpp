// The OpenRMF building writer (mrpt_rpv::io) read back by the reader that
// reads rmf_demos' hand-drawn buildings (readRmfBuilding()): a hand-drawn
// hotel level through our writer and back is the same plan, and so is the
// structure of a real map.
#include <gtest/gtest.h>
#include <mrpt_rpv/io/map_loader.h>
#include <mrpt_rpv/io/outputs.h>
#include <mrpt_rpv/structure/structure.h>
#include <mrpt_rpv/vectorize.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "structure_gt.h"

using mrpt::math::TPoint2D;

namespace
{
struct Tmp
{
	std::filesystem::path dir = std::filesystem::temp_directory_path() / ("rpv-rmf-" + std::to_string(::getpid()));
	Tmp() { std::filesystem::create_directories(dir); }
	~Tmp() { std::filesystem::remove_all(dir); }
};

/** Vertices relative to the lower-left corner of their bounding box (what
 * readRmfBuilding() returns). */
std::vector<TPoint2D> fromCorner(std::vector<TPoint2D> v)
{
	double x0 = 1e18, y0 = 1e18;
	for (const auto& p : v) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y);
	for (auto& p : v) p = {p.x - x0, p.y - y0};
	return v;
}

/** Writes s as a building over `grid` and reads it back. */
rpv_synth::StructurePlan roundTrip(const mrpt_rpv::Structure& s, const mrpt::maps::COccupancyGridMap2D& grid,
								   const std::string& path)
{
	mrpt_rpv::io::ExportData d;
	d.grid = &grid;
	d.structure = &s;
	mrpt_rpv::io::writeOutput(path, d);
	const auto levels = rpv_synth::readRmfBuilding(path);
	EXPECT_EQ(levels.size(), 1u);
	return levels.at(0);
}

/** Every vertex of the file holds the graph's first (then room rings and
 * lane nodes): compare the graph's part, relative to the file's corner. */
void expectSamePlan(const mrpt_rpv::Structure& s, const rpv_synth::StructurePlan& back, double tol)
{
	ASSERT_GE(back.vertices.size(), s.graph.vertices.size());
	// The file's corner may be set by a room or lane vertex: shift by vertex 0.
	for (size_t i = 0; i < s.graph.vertices.size(); i++)
	{
		const TPoint2D want = s.graph.vertices[i] - s.graph.vertices[0];
		const TPoint2D got = back.vertices[i] - back.vertices[0];
		EXPECT_NEAR(got.x, want.x, tol) << "vertex " << i;
		EXPECT_NEAR(got.y, want.y, tol) << "vertex " << i;
	}
	ASSERT_EQ(back.walls.size(), s.graph.walls.size());
	for (size_t i = 0; i < s.graph.walls.size(); i++)
	{
		EXPECT_EQ(back.walls[i].a, s.graph.walls[i].a);
		EXPECT_EQ(back.walls[i].b, s.graph.walls[i].b);
	}
	ASSERT_EQ(back.doors.size(), s.doors.size());
	for (size_t i = 0; i < s.doors.size(); i++)
	{
		EXPECT_EQ(back.doors[i].a, s.doors[i].a);
		EXPECT_EQ(back.doors[i].b, s.doors[i].b);
	}
}

TEST(RmfExport, AHandDrawnHotelLevelComesBackUnchanged)
{
	const auto hotel = rpv_synth::readRmfBuilding(std::string(RPV_BENCH_DATA_DIR) + "/rmf/hotel.building.yaml");
	ASSERT_FALSE(hotel.empty());
	for (const auto& plan : hotel)
	{
		SCOPED_TRACE(plan.name);
		mrpt_rpv::Structure s;
		s.graph.vertices = plan.vertices;
		for (const auto& w : plan.walls) s.graph.walls.push_back({w.a, w.b});
		for (const auto& d : plan.doors) s.doors.push_back({d.a, d.b, (plan.vertices[d.a] - plan.vertices[d.b]).norm(), 0, 0});
		ASSERT_FALSE(s.doors.empty());
		double x1 = 0, y1 = 0;
		for (const auto& p : plan.vertices) x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
		mrpt::maps::COccupancyGridMap2D grid(-1.0f, float(x1 + 1), -1.0f, float(y1 + 1), 0.05f);
		Tmp t;
		const auto back = roundTrip(s, grid, (t.dir / "hotel.building.yaml").string());
		expectSamePlan(s, back, 1e-6);
		// No room rings or lanes here: the file's vertices are the plan's, corner and all.
		const auto a = fromCorner(plan.vertices);
		ASSERT_EQ(back.vertices.size(), a.size());
		for (size_t i = 0; i < a.size(); i++) EXPECT_LT((back.vertices[i] - a[i]).norm(), 1e-6) << i;
	}
}

TEST(RmfExport, TheStructureOfARealMapComesBack)
{
	auto m = mrpt_rpv::io::loadMap(std::string(RPV_SHARE_DIR) + "/maps/raw_exhibition.yaml");
	mrpt_rpv::Options o;
	o.max_generations = 300;
	const auto r = mrpt_rpv::vectorize(m.grid, o);
	const auto s = mrpt_rpv::buildStructure(m.grid, r.segments);
	ASSERT_GT(s.graph.walls.size(), 10u);
	Tmp t;
	expectSamePlan(s, roundTrip(s, m.grid, (t.dir / "raw.building.yaml").string()), 1e-6);
}
}  // namespace
