// The enhanced mode: its operators, the tiles, and the whole run.
#include <gtest/gtest.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt_rpv/enhanced/enhanced.h>
#include <mrpt_rpv/metrics.h>

#include <cmath>

#include "test_util.h"

using namespace mrpt_rpv;

namespace
{
// Straight walls drawn into a free 120 x 90 grid; unknown outside [2, W-3].
mrpt::maps::COccupancyGridMap2D wallsMap(const std::vector<Line>& walls, int W = 120, int H = 90)
{
	auto g = rpv_test::makeGrid(W, H, 0.05, -1.3, 2.45, 1.0f);
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++)
		{
			bool on = false;
			for (const Line& l : walls) on = on || distanceToLine(x, y, l) <= 0.5;
			if (on) rpv_test::setOcc(g, x, y, 1.0f);
		}
	return g;
}

struct Fixture
{
	explicit Fixture(const mrpt::maps::COccupancyGridMap2D& g)
		: map(g, opts), problem(map, map.cells(), CoverageParams::FromOptions(opts, g.getResolution())),
		  ctx{problem, FitParams::FromOptions(opts), OperatorContext{}, map.roi()}
	{
		ctx.paper.width = map.gridWidth();
		ctx.paper.height = map.gridHeight();
		ctx.paper.hill_k = 5;
	}
	Options opts;
	EvidenceMap map;
	CoverageProblem problem;
	EnhancedContext ctx;
};

double angleDeg(const Line& a, const Line& b)
{
	const double t1 = std::atan2(a.p2.v - a.p1.v, a.p2.u - a.p1.u), t2 = std::atan2(b.p2.v - b.p1.v, b.p2.u - b.p1.u);
	double d = std::fmod(std::abs(t1 - t2), M_PI);
	return std::min(d, M_PI - d) * 180 / M_PI;
}

// The state an operator returns must be the exact evaluation of its Program.
void expectConsistent(const Fixture& f, const State& s)
{
	const State full = f.problem.evaluate(s.program);
	EXPECT_EQ(s.dist, full.dist);
	EXPECT_EQ(s.nearest, full.nearest);
	EXPECT_NEAR(s.fitness, full.fitness, 1e-9 * (1 + full.fitness));
}
}  // namespace

TEST(Fitting, LeastSquaresRecoversALine)
{
	std::vector<EvidenceCell> cells;
	for (int k = 0; k <= 20; k++) cells.push_back({float(3 + 2 * k), float(5 + k), 1.0f});
	const auto l = fitSegment(cells);
	ASSERT_TRUE(l);
	const double lo = std::min(l->p1.u, l->p2.u), hi = std::max(l->p1.u, l->p2.u);
	EXPECT_NEAR(lo, 3, 1e-4);
	EXPECT_NEAR(hi, 43, 1e-4);
	for (const auto& c : cells) EXPECT_LT(distanceToLine(c.u, c.v, *l), 1e-4);
	EXPECT_FALSE(fitSegment({cells[0]}));
	// A heavy outlier pulls less when it weighs less.
	cells.push_back({20.0f, 30.0f, 0.01f});
	const auto w = fitSegment(cells);
	cells.back().w = 5.0f;
	const auto h = fitSegment(cells);
	EXPECT_LT(distanceToLine(20, 30, *h), distanceToLine(20, 30, *w));
}

TEST(Fitting, GrowLineFollowsAWallAcrossSmallGapsOnly)
{
	// y = 40: x 10..49, a 3-cell gap, 53..79, an 8-cell gap, 88..110.
	auto g = rpv_test::makeGrid(120, 90, 0.05, 0, 0, 1.0f);
	for (int x = 10; x <= 110; x++)
		if (x < 50 || (x >= 53 && x < 80) || x >= 88) rpv_test::setOcc(g, x, 40, 1.0f);
	Fixture f(g);
	size_t seed = 0;
	for (size_t i = 0; i < f.problem.cells().size(); i++)
		if (f.problem.cells()[i].u == 30) seed = i;
	const auto l = growLine(f.ctx, seed);
	ASSERT_TRUE(l);
	EXPECT_NEAR(std::min(l->p1.u, l->p2.u), 10, 1e-3);
	EXPECT_NEAR(std::max(l->p1.u, l->p2.u), 79, 1e-3);
	EXPECT_NEAR(l->p1.v, 40, 1e-3);
	EXPECT_NEAR(l->p2.v, 40, 1e-3);
}

TEST(EnhancedOperators, ChildrenAreConsistentAndParentsUntouched)
{
	const auto g = wallsMap({rpv_test::line(10, 10, 100, 10), rpv_test::line(10, 10, 10, 80),
							 rpv_test::line(30, 60, 100, 75)});
	Fixture f(g);
	Rng rng(1);
	const State base = greedyCover(f.ctx, nullptr);
	const State copy = base;
	using Op = std::optional<State> (*)(const EnhancedContext&, const State&, Rng&);
	for (Op op : {Op(opPropose), Op(opDeleteLine), Op(opMerge), Op(opSplit), Op(opSnap), Op(opPolish),
				  Op(opHill), Op(opAddRandom)})
		for (int k = 0; k < 20; k++)
		{
			const auto child = op(f.ctx, base, rng);
			EXPECT_EQ(base.program, copy.program);
			EXPECT_EQ(base.fitness, copy.fitness);
			if (child) expectConsistent(f, *child);
		}
}

TEST(EnhancedOperators, GreedyCoverFindsEachWallOnce)
{
	const std::vector<Line> walls = {rpv_test::line(10, 10, 100, 10), rpv_test::line(10, 20, 10, 80),
									 rpv_test::line(30, 60, 100, 75)};
	Fixture f(wallsMap(walls));
	const State s = greedyCover(f.ctx, nullptr);
	ASSERT_EQ(s.program.size(), 3u);
	EXPECT_DOUBLE_EQ(s.uncovered, 0.0);
	for (const Line& w : walls)
	{
		bool found = false;
		for (const Line& l : s.program.lines)
			found = found || (angleDeg(l, w) < 1 && distanceToLine(l.p1.u, l.p1.v, w) < 0.7 &&
							  distanceToLine(l.p2.u, l.p2.v, w) < 0.7);
		EXPECT_TRUE(found);
	}
}

TEST(EnhancedOperators, MergeSplitSnapPolishDoWhatTheySay)
{
	const auto g = wallsMap({rpv_test::line(10, 10, 100, 10), rpv_test::line(60, 10, 60, 70)});
	Fixture f(g);
	Rng rng(2);
	// Two collinear halves of the first wall merge into one line.
	const State two = f.problem.evaluate(Program{{rpv_test::line(10, 10, 52, 10.4), rpv_test::line(55, 10, 100, 10)}});
	std::optional<State> merged;
	for (int k = 0; k < 10 && !merged; k++) merged = opMerge(f.ctx, two, rng);
	ASSERT_TRUE(merged);
	ASSERT_EQ(merged->program.size(), 1u);
	EXPECT_LT(merged->fitness, two.fitness);
	// A line that bridges the 40-cell gap between two walls is split there.
	const auto gapped = wallsMap({rpv_test::line(5, 30, 40, 30), rpv_test::line(80, 30, 115, 30)});
	Fixture fg(gapped);
	const State bridged = fg.problem.evaluate(Program{{rpv_test::line(5, 30, 115, 30)}});
	const auto split = opSplit(fg.ctx, bridged, rng);
	ASSERT_TRUE(split);
	EXPECT_EQ(split->program.size(), 2u);
	EXPECT_LT(split->fitness, bridged.fitness);
	// An end point 2 cells short of the junction snaps onto it.
	const State shortT = f.problem.evaluate(Program{{rpv_test::line(10, 10, 100, 10), rpv_test::line(60, 12, 60, 70)}});
	std::optional<State> snapped;
	for (int k = 0; k < 40; k++)
	{
		auto c = opSnap(f.ctx, shortT, rng);
		if (c && c->program.lines.back().p1.v != 12) snapped = c;
	}
	ASSERT_TRUE(snapped);
	const Line& moved = snapped->program.lines.back();
	EXPECT_NEAR(std::min(moved.p1.v, moved.p2.v), 10, 1e-9);
	// Polish moves a line that is 1 cell off back onto its wall.
	const State off = f.problem.evaluate(Program{{rpv_test::line(10, 11, 100, 11)}});
	const auto pol = opPolish(f.ctx, off, rng);
	ASSERT_TRUE(pol);
	EXPECT_NEAR(pol->program.lines[0].p1.v, 10, 1e-3);
	EXPECT_NEAR(pol->program.lines[0].p2.v, 10, 1e-3);
}

TEST(Enhanced, LongWallsAcrossTilesComeOutWhole)
{
	// 400 x 120 cells with 32-cell tiles: the walls cross a dozen tiles.
	const std::vector<Line> walls = {rpv_test::line(5, 20, 394, 20), rpv_test::line(5, 100, 394, 60)};
	const auto g = wallsMap(walls, 400, 120);
	Options o;
	o.tile_size = 32;
	o.tile_margin = 6;
	const Result r = vectorize(g, o);
	EXPECT_EQ(r.segments.size(), 2u) << r.summary();
	const Quality q = evaluateQuality(g, r.segments);
	EXPECT_GT(q.f1, 0.99);
}

TEST(Enhanced, SameResultWithAnyNumberOfThreads)
{
	const auto g = mrpt::maps::COccupancyGridMap2D::FromROSMapServerYAML(rpv_test::mapPath("raw_exhibition.yaml"));
	Options o;
	o.tile_size = 48;
	o.threads = 1;
	const Result one = vectorize(g, o);
	for (int t : {2, 5})
	{
		o.threads = t;
		const Result many = vectorize(g, o);
		ASSERT_EQ(many.program, one.program) << t << " threads";
		EXPECT_EQ(many.best_fitness, one.best_fitness);
	}
}

TEST(Enhanced, CancelAndTimeLimitReturnPromptly)
{
	const auto g = mrpt::maps::COccupancyGridMap2D::FromROSMapServerYAML(rpv_test::mapPath("raw_exhibition.yaml"));
	Options o;
	int calls = 0;
	const Result c = vectorize(g, o, [&](const Progress& p) {
		calls++;
		EXPECT_GE(p.fraction_done, 0);
		EXPECT_LE(p.fraction_done, 1);
		return false;
	});
	EXPECT_EQ(c.stop_reason, StopReason::Cancelled);
	EXPECT_EQ(calls, 1);
	const Result full = vectorize(g, o, [&](const Progress&) { return true; });
	EXPECT_EQ(full.stop_reason, StopReason::Converged);
	ASSERT_GE(full.trace.size(), 2u);
	for (size_t i = 1; i < full.trace.size(); i++)
	{
		EXPECT_GT(full.trace[i].generation, full.trace[i - 1].generation);
		EXPECT_LE(full.trace[i].best_fitness, full.trace[i - 1].best_fitness + 1e-9);
	}
	EXPECT_EQ(full.trace.back().generation, full.generations);
}

TEST(Enhanced, ATimeLimitLeavesSolidAreasUndoneNotTheWalls)
{
	// Left: a solid occupied block of 32 x 4 tiles (maps that save unknown
	// space as occupied have one around the building), which the evolution
	// hatches line by line, for seconds. Right: a room of 2-cell walls. The
	// tiles along wall edges go first, so when max_seconds stops the run,
	// the room is done: before, the tiles with most wall cells went first
	// and the room was never started.
	const int W = 1100, H = 128, block = 1024;
	auto g = rpv_test::makeGrid(W, H, 0.05, 0, 0, 1.0f);
	auto room = rpv_test::makeGrid(W, H, 0.05, 0, 0, 1.0f);
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++)
		{
			const bool in_block = x < block;
			const bool wall = x >= 1040 && x <= 1090 && y >= 30 && y <= 90 &&
							  (x <= 1041 || x >= 1089 || y <= 31 || y >= 89);
			if (in_block || wall) rpv_test::setOcc(g, x, y, 1.0f);
			if (wall) rpv_test::setOcc(room, x, y, 1.0f);
		}
	Options o;
	o.tile_size = 32;
	o.tile_margin = 6;
	o.threads = 1;
	o.max_seconds = 2;
	const Result r = vectorize(g, o);
	ASSERT_EQ(r.stop_reason, StopReason::MaxSeconds) << "the block must take longer than the limit: " << r.summary();
	std::vector<mrpt::math::TSegment2D> right;
	for (const auto& s : r.segments)
		if (std::min(s.point1.x, s.point2.x) > (block + 4) * 0.05) right.push_back(s);
	const Quality q = evaluateQuality(room, right);
	EXPECT_GT(q.recall, 0.95) << q.recall << " of the room's walls with " << right.size() << " segments";
}

TEST(Enhanced, AllUnknownAndAllFreeMapsGiveNoSegments)
{
	for (float p : {0.5f, 1.0f})
	{
		const auto g = rpv_test::makeGrid(50, 40, 0.05, 0, 0, p);
		const Result r = vectorize(g, Options{});
		EXPECT_TRUE(r.segments.empty());
		EXPECT_EQ(r.stop_reason, StopReason::NothingToDo);
	}
}

// Real maps, default options: the quality the mode exists for. The issue's
// criterion against the classical extractors of docs/PEERS.md (F1 /
// segments of Hough, LSD, FLD, RANSAC, RANSAC+gap, thinning+DP on the map):
// no peer has an F1 higher by more than 0.005 with no more segments, F1 at
// least Hough's, and free_violation <= 0.005.
struct Peer
{
	double f1;
	size_t n;
};
struct RealMap
{
	const char* file;
	std::vector<Peer> peers;  // Hough first
};
class EnhancedOnRealMaps : public ::testing::TestWithParam<RealMap>
{
};
TEST_P(EnhancedOnRealMaps, NoClassicalExtractorIsBetterOnBothCounts)
{
	const RealMap m = GetParam();
	const std::string path = rpv_test::mapPath(m.file);
	mrpt::maps::COccupancyGridMap2D g;
	if (path.find(".yaml") != std::string::npos)
		g = mrpt::maps::COccupancyGridMap2D::FromROSMapServerYAML(path);
	else
	{
		mrpt::io::CFileGZInputStream f(path);
		mrpt::serialization::archiveFrom(f) >> g;
	}
	const Result r = vectorize(g, Options{});
	const Quality q = evaluateQuality(g, r.segments);
	for (const Peer& p : m.peers)
		EXPECT_FALSE(p.f1 > q.f1 + 0.005 && p.n <= q.n_segments)
			<< "peer " << p.f1 << " / " << p.n << " beats " << q.f1 << " / " << q.n_segments;
	EXPECT_GE(q.f1, m.peers[0].f1) << "Hough";
	EXPECT_LE(q.free_violation, 0.005);
}
INSTANTIATE_TEST_SUITE_P(
	Bundled, EnhancedOnRealMaps,
	::testing::Values(
		RealMap{"lse_arena.yaml", {{0.958, 5}, {1.0, 10}, {1.0, 10}, {0.970, 6}, {1.0, 9}, {1.0, 9}}},
		RealMap{"raw_exhibition.yaml", {{0.986, 22}, {0.940, 29}, {0.889, 16}, {0.988, 14}, {0.994, 20}, {0.969, 19}}},
		RealMap{"mrpt_map_pgm_32.yaml", {{0.915, 5}, {0.888, 12}, {0.918, 4}, {0.902, 5}, {0.928, 8}, {0.948, 6}}},
		RealMap{"uwb_ro_demo.gridmap.gz", {{0.938, 84}, {0.806, 185}, {0.647, 214}, {0.880, 55}, {0.985, 92}, {0.988, 166}}},
		RealMap{"localization_demo.gridmap.gz",
				{{0.860, 214}, {0.590, 308}, {0.543, 322}, {0.714, 125}, {0.970, 336}, {0.975, 443}}}));
