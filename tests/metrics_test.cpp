// The quality metrics of DESIGN.md against a brute-force implementation.
#include <gtest/gtest.h>
#include <mrpt_rpv/metrics.h>

#include <cmath>

#include "test_util.h"

using namespace mrpt_rpv;
using mrpt::math::TPoint2D;
using mrpt::math::TSegment2D;

namespace
{
struct Ref
{
	double recall, precision, free_violation;
};
// Straight from the definitions: every O cell against every segment, every
// sample point against every O cell.
Ref bruteQuality(const mrpt::maps::COccupancyGridMap2D& g, const std::vector<TSegment2D>& segs, double tau)
{
	const GridFrame f = GridFrame::FromGrid(g);
	std::vector<std::pair<int, int>> O;
	for (int y = 0; y < f.height; y++)
		for (int x = 0; x < f.width; x++)
			if (1.0 - g.getCell(x, y) >= 0.65) O.emplace_back(x, y);
	size_t covered = 0;
	for (auto [x, y] : O)
		for (const auto& s : segs)
			if (rpv_test::sqDistToSegment(x, y, f.toCell(s.point1), f.toCell(s.point2)) <= tau * tau)
			{
				covered++;
				break;
			}
	double n = 0, good = 0, viol = 0;
	for (const auto& s : segs)
	{
		const CellPoint a = f.toCell(s.point1), b = f.toCell(s.point2);
		const double L = std::hypot(b.u - a.u, b.v - a.v);
		const int k = L > 0 ? int(std::ceil(L / 0.5)) + 1 : 1;
		for (int i = 0; i < k; i++)
		{
			n++;
			const double t = k > 1 ? double(i) / (k - 1) : 0;
			const double u = a.u + t * (b.u - a.u), v = a.v + t * (b.v - a.v);
			const int cx = int(std::floor(u + 0.5)), cy = int(std::floor(v + 0.5));
			if (!f.contains(cx, cy)) continue;
			bool near = false;
			for (auto [x, y] : O) near = near || (x - u) * (x - u) + (y - v) * (y - v) <= tau * tau;
			if (near)
				good++;
			else if (1.0 - g.getCell(cx, cy) <= 0.35)
				viol++;
		}
	}
	return {O.empty() ? 1.0 : double(covered) / O.size(), n ? good / n : 0, n ? viol / n : 0};
}
}  // namespace

TEST(Metrics, EqualBruteForceOnRandomMapsAndSegments)
{
	Rng rng(17);
	for (int trial = 0; trial < 60; trial++)
	{
		const int W = 5 + int(rng.index(30)), H = 5 + int(rng.index(30));
		const double res = 0.05 + 0.1 * rng.uniform01();
		auto g = rpv_test::makeGrid(W, H, res, rng.uniform(-5, 5), rng.uniform(-5, 5), 0.5f);
		for (int y = 0; y < H; y++)
			for (int x = 0; x < W; x++)
			{
				const double r = rng.uniform01();
				g.setCell(x, y, r < 0.1 ? 0.0f : (r < 0.7 ? 1.0f : 0.5f));
			}
		const GridFrame f = GridFrame::FromGrid(g);
		std::vector<TSegment2D> segs;
		for (int k = 0, n = int(rng.index(6)); k < n; k++)
		{
			// some segments leave the grid
			const CellPoint a{rng.uniform(-8, W + 8), rng.uniform(-8, H + 8)};
			const CellPoint b = rng.uniform01() < 0.1 ? a : CellPoint{rng.uniform(-8, W + 8), rng.uniform(-8, H + 8)};
			segs.emplace_back(f.toMetric(a), f.toMetric(b));
		}
		const double tau = trial % 3 == 0 ? 1.0 : 2.0;
		QualityParams prm;
		prm.tau_cells = tau;
		const Quality q = evaluateQuality(g, segs, prm);
		const Ref ref = bruteQuality(g, segs, tau);
		EXPECT_DOUBLE_EQ(q.recall, ref.recall) << "trial " << trial;
		EXPECT_NEAR(q.precision, ref.precision, 1e-12) << "trial " << trial;
		EXPECT_NEAR(q.free_violation, ref.free_violation, 1e-12) << "trial " << trial;
		const double f1 = q.precision + q.recall > 0 ? 2 * q.precision * q.recall / (q.precision + q.recall) : 0;
		EXPECT_DOUBLE_EQ(q.f1, f1);
		EXPECT_EQ(q.n_segments, segs.size());
	}
}

TEST(Metrics, PerfectWallsScoreOneAndNothingScoresZero)
{
	auto g = rpv_test::makeGrid(30, 20, 0.1, 1.05, -3.2, 1.0f);
	for (int x = 2; x <= 27; x++) rpv_test::setOcc(g, x, 10, 1.0f);
	const GridFrame f = GridFrame::FromGrid(g);
	const std::vector<TSegment2D> wall = {TSegment2D(f.toMetric({2, 10}), f.toMetric({27, 10}))};
	const Quality q = evaluateQuality(g, wall);
	EXPECT_DOUBLE_EQ(q.recall, 1.0);
	EXPECT_DOUBLE_EQ(q.precision, 1.0);
	EXPECT_DOUBLE_EQ(q.f1, 1.0);
	EXPECT_DOUBLE_EQ(q.free_violation, 0.0);
	EXPECT_DOUBLE_EQ(q.paper_D, 0.0);
	EXPECT_DOUBLE_EQ(q.paper_fitness, 5.0);
	EXPECT_DOUBLE_EQ(q.compression, 30.0 * 20 / 16);
	EXPECT_NEAR(q.total_length_m, 2.5, 1e-6);

	const Quality none = evaluateQuality(g, {});
	EXPECT_EQ(none.recall, 0.0);
	EXPECT_EQ(none.precision, 0.0);
	EXPECT_EQ(none.f1, 0.0);
	EXPECT_TRUE(std::isinf(none.compression));
	// W + H for the walls; the 26 undrawn wall cells are 1 from the background
	EXPECT_DOUBLE_EQ(none.paper_D, 50.0 + 26.0 / 600.0);

	// A segment through free space far from the wall: all violations.
	const std::vector<TSegment2D> off = {TSegment2D(f.toMetric({2, 2}), f.toMetric({27, 2}))};
	const Quality qo = evaluateQuality(g, off);
	EXPECT_DOUBLE_EQ(qo.precision, 0.0);
	EXPECT_DOUBLE_EQ(qo.free_violation, 1.0);
}
