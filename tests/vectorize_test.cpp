// The driver: stop rules, determinism, cancellation, the metric frame.
#include <gtest/gtest.h>
#include <mrpt_rpv/metrics.h>
#include <mrpt_rpv/vectorize.h>

#include <thread>

#include "test_util.h"

using namespace mrpt_rpv;

namespace
{
// An L-shaped wall on a small free map with a non-zero origin.
mrpt::maps::COccupancyGridMap2D lMap()
{
	auto g = rpv_test::makeGrid(40, 30, 0.1, -2.3, 5.1, 1.0f);
	for (int x = 5; x < 35; x++) rpv_test::setOcc(g, x, 8, 1.0f);
	for (int y = 8; y < 26; y++) rpv_test::setOcc(g, 5, y, 1.0f);
	return g;
}
// The paper's algorithm (weighted picture distance) with a small budget.
Options quick()
{
	Options o;
	o.mode = Mode::Weighted;
	o.line_penalty = 1;
	o.max_generations = 1500;
	o.max_seconds = 0;
	o.stagnation_generations = 0;
	return o;
}
}  // namespace

TEST(Vectorize, SameSeedSameSegmentsBitForBit)
{
	const auto g = lMap();
	const Result a = vectorize(g, quick()), b = vectorize(g, quick());
	ASSERT_EQ(a.segments.size(), b.segments.size());
	for (size_t i = 0; i < a.segments.size(); i++)
	{
		EXPECT_EQ(a.segments[i].point1.x, b.segments[i].point1.x);
		EXPECT_EQ(a.segments[i].point1.y, b.segments[i].point1.y);
		EXPECT_EQ(a.segments[i].point2.x, b.segments[i].point2.x);
		EXPECT_EQ(a.segments[i].point2.y, b.segments[i].point2.y);
	}
	EXPECT_EQ(a.best_fitness, b.best_fitness);
	Options other = quick();
	other.seed = 2;
	const Result c = vectorize(g, other);
	EXPECT_FALSE(c.program == a.program) << "a different seed should explore differently";
}

TEST(Vectorize, FindsTheWallsInTheMetricFrame)
{
	const auto g = lMap();
	const Result r = vectorize(g, quick());
	const Quality q = evaluateQuality(g, r.segments);
	EXPECT_GT(q.f1, 0.9) << r.summary();
	EXPECT_LE(r.segments.size(), 4u);
	// every end point within 2 cells of a wall cell centre, in metres
	const GridFrame f = GridFrame::FromGrid(g);
	for (const auto& s : r.segments)
		for (const auto& p : {s.point1, s.point2})
		{
			const double u = (p.x - g.getXMin()) / g.getResolution() - 0.5;
			const double v = (p.y - g.getYMin()) / g.getResolution() - 0.5;
			const bool on_h = std::abs(v - 8) <= 2 && u >= 3 && u <= 36;
			const bool on_v = std::abs(u - 5) <= 2 && v >= 6 && v <= 27;
			EXPECT_TRUE(on_h || on_v) << p.x << "," << p.y << " = cell " << u << "," << v;
			EXPECT_TRUE(f.contains(f.columnOf(p.x), f.rowOf(p.y)));
		}
}

TEST(Vectorize, CancellationReturnsTheBestSoFar)
{
	const auto g = lMap();
	Options o = quick();
	double last_best = -1;
	int calls = 0;
	const Result r = vectorize(g, o, [&](const Progress& p) {
		calls++;
		EXPECT_EQ(p.generation, calls);
		EXPECT_GE(p.elapsed_s, 0);
		if (last_best >= 0) { EXPECT_LE(p.best_fitness, last_best); }
		last_best = p.best_fitness;
		return p.generation < 200;
	});
	EXPECT_EQ(r.stop_reason, StopReason::Cancelled);
	EXPECT_EQ(r.generations, 200);
	EXPECT_EQ(calls, 200);
	EXPECT_EQ(r.best_fitness, last_best);
	EXPECT_FALSE(r.segments.empty());
	EXPECT_EQ(r.trace.back().generation, 200);
}

TEST(Vectorize, StopRules)
{
	const auto g = lMap();
	Options o = quick();
	o.max_generations = 37;
	Result r = vectorize(g, o);
	EXPECT_EQ(r.stop_reason, StopReason::MaxGenerations);
	EXPECT_EQ(r.generations, 37);

	o = quick();
	o.fitness_threshold = 1e9;	// met by the initial population
	r = vectorize(g, o);
	EXPECT_EQ(r.stop_reason, StopReason::FitnessThreshold);
	EXPECT_EQ(r.generations, 0);

	o = quick();
	o.max_generations = 0;
	o.stagnation_generations = 60;
	r = vectorize(g, o);
	EXPECT_EQ(r.stop_reason, StopReason::Stagnation);
	EXPECT_GE(r.generations, 60);

	o = quick();
	o.max_generations = 0;
	o.max_seconds = 0.3;
	r = vectorize(g, o);
	EXPECT_EQ(r.stop_reason, StopReason::MaxSeconds);
	EXPECT_GE(r.elapsed_s, 0.3);
}

TEST(Vectorize, TraceIsThinnedAndMonotone)
{
	const auto g = lMap();
	Options o = quick();
	o.trace_max_points = 16;
	o.max_generations = 500;
	const Result r = vectorize(g, o);
	ASSERT_GE(r.trace.size(), 2u);
	EXPECT_LE(r.trace.size(), 16u);
	EXPECT_EQ(r.trace.front().generation, 0);
	EXPECT_EQ(r.trace.back().generation, 500);
	for (size_t i = 1; i < r.trace.size(); i++)
	{
		EXPECT_GT(r.trace[i].generation, r.trace[i - 1].generation);
		EXPECT_LE(r.trace[i].best_fitness, r.trace[i - 1].best_fitness);
		EXPECT_GE(r.trace[i].mean_fitness, r.trace[i].best_fitness);
	}
	EXPECT_EQ(r.trace.back().best_fitness, r.best_fitness);
}

TEST(Vectorize, InvalidOptionsThrowBeforeAnyWork)
{
	const auto g = lMap();
	Options o = quick();
	o.p_add = 0.9;	// sum != 1
	bool called = false;
	EXPECT_THROW(vectorize(g, o, [&](const Progress&) { return called = true; }), std::invalid_argument);
	EXPECT_FALSE(called);
}

TEST(Vectorize, AllUnknownMapGivesNoSegments)
{
	const auto g = rpv_test::makeGrid(30, 20, 0.05, 0, 0, 0.5f);
	for (Mode m : {Mode::Weighted, Mode::Paper})
	{
		Options o = quick();
		o.mode = m;
		const Result r = vectorize(g, o);
		EXPECT_TRUE(r.segments.empty());
		EXPECT_EQ(r.stop_reason, StopReason::NothingToDo);
	}
}

TEST(Vectorize, ConcurrentCallsOnDifferentGridsAgreeWithSerialOnes)
{
	const auto g1 = lMap();
	auto g2 = rpv_test::makeGrid(30, 30, 0.05, 1, 1, 1.0f);
	for (int i = 3; i < 27; i++) rpv_test::setOcc(g2, i, i, 1.0f);
	const Result s1 = vectorize(g1, quick()), s2 = vectorize(g2, quick());
	Result p1, p2;
	std::thread t1([&] { p1 = vectorize(g1, quick()); });
	std::thread t2([&] { p2 = vectorize(g2, quick()); });
	t1.join();
	t2.join();
	EXPECT_EQ(p1.program, s1.program);
	EXPECT_EQ(p2.program, s2.program);
}
