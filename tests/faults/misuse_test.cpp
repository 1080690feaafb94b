// The library API under misuse (issue 7), in every mode: degenerate grids
// (0 and 1 cells, one row, nothing occupied, everything occupied or unknown),
// options changed between calls on the same object, calls from several
// threads at once, and absurd option values (rejected naming the key, before
// any work, or else harmless).
#include <gtest/gtest.h>
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt_rpv/vectorize.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <thread>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "test_util.h"

using mrpt::maps::COccupancyGridMap2D;
using namespace mrpt_rpv;

namespace
{
const Mode kModes[] = {Mode::Paper, Mode::Weighted, Mode::Enhanced};

/** Short, deterministic runs in any mode (no time limit). */
Options quick(Mode m, uint64_t seed = 1)
{
	Options o;
	o.mode = m;
	o.seed = seed;
	o.max_generations = 120;
	o.max_seconds = 0;
	o.stagnation_generations = 0;
	o.tile_generations = 20;
	o.tile_stagnation = 10;
	o.threads = 2;
	return o;
}

/** A W x H grid, every cell at occupancy p_occ. */
COccupancyGridMap2D uniform(int W, int H, float p_occ) { return rpv_test::makeGrid(W, H, 0.05, 0, 0, 1.0f - p_occ); }

/** Free space with an L of walls and a few pillars. */
COccupancyGridMap2D lMap(int W = 40, int H = 30)
{
	auto g = uniform(W, H, 0.0f);
	for (int x = 4; x < W - 4; x++) rpv_test::setOcc(g, x, 5, 1.0f);
	for (int y = 5; y < H - 4; y++) rpv_test::setOcc(g, 6, y, 1.0f);
	rpv_test::setOcc(g, W - 8, H - 8, 1.0f);
	rpv_test::setOcc(g, W - 12, H - 6, 0.8f);
	return g;
}

/** Random clutter: walls, free and unknown cells (seeded). */
COccupancyGridMap2D clutter(int W, int H, uint64_t seed)
{
	auto g = uniform(W, H, 0.5f);
	Rng rng(seed);
	for (int y = 0; y < H; y++)
		for (int x = 0; x < W; x++)
		{
			const double r = rng.uniform01();
			rpv_test::setOcc(g, x, y, r < 0.15 ? 1.0f : r < 0.7 ? 0.0f : 0.5f);
		}
	return g;
}

const char* name(Mode m) { return m == Mode::Paper ? "paper" : m == Mode::Weighted ? "weighted" : "enhanced"; }

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/** The same result, bit for bit. */
void expectSame(const Result& a, const Result& b, const std::string& what)
{
	EXPECT_EQ(a.program, b.program) << what;
	ASSERT_EQ(a.segments.size(), b.segments.size()) << what;
	for (size_t i = 0; i < a.segments.size(); i++)
		EXPECT_TRUE(a.segments[i] == b.segments[i]) << what << ": segment " << i;
	EXPECT_TRUE(sameBits(a.best_fitness, b.best_fitness)) << what << ": " << a.best_fitness << " vs " << b.best_fitness;
	EXPECT_EQ(a.generations, b.generations) << what;
	EXPECT_EQ(a.evaluations, b.evaluations) << what;
	EXPECT_EQ(a.stop_reason, b.stop_reason) << what;
}

/** Finite segments within the grid (a cell of slack). */
void expectSane(const Result& r, const COccupancyGridMap2D& g, const std::string& what)
{
	const double res = g.getResolution();
	EXPECT_FALSE(std::isnan(r.best_fitness)) << what;
	for (const auto& s : r.segments)
		for (const auto& p : {s.point1, s.point2})
		{
			ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)) << what;
			EXPECT_GE(p.x, g.getXMin() - res) << what;
			EXPECT_LE(p.x, g.getXMax() + res) << what;
			EXPECT_GE(p.y, g.getYMin() - res) << what;
			EXPECT_LE(p.y, g.getYMax() + res) << what;
		}
}
}  // namespace

// --- degenerate grids ------------------------------------------------------------

TEST(MisuseGrids, ZeroCellGrid)
{
	// MRPT refuses equal limits, but limits closer than a cell round to a
	// grid of no cell.
	COccupancyGridMap2D g;
	EXPECT_ANY_THROW(g.setSize(0, 0, 0, 0, 0.05f));
	g.setSize(0, 0.01f, 0, 0.01f, 0.05f);
	ASSERT_EQ(size_t(g.getSizeX()) * g.getSizeY(), 0u) << g.getSizeX() << " x " << g.getSizeY();
	for (Mode m : kModes)
	{
		const Result r = vectorize(g, quick(m));
		EXPECT_TRUE(r.segments.empty()) << name(m);
		EXPECT_EQ(r.stop_reason, StopReason::NothingToDo) << name(m);
	}
}

TEST(MisuseGrids, OneCellGrids)
{
	for (float p_occ : {1.0f, 0.0f, 0.5f})
		for (Mode m : kModes)
		{
			const auto g = uniform(1, 1, p_occ);
			const std::string what = std::string(name(m)) + ", 1x1 cell of p_occ " + std::to_string(p_occ);
			const Result r = vectorize(g, quick(m));
			expectSane(r, g, what);
			expectSame(r, vectorize(g, quick(m)), what + " (again)");
			if (p_occ < 0.65f)
			{
				EXPECT_TRUE(r.segments.empty()) << what;
				EXPECT_EQ(r.stop_reason, StopReason::NothingToDo) << what;
			}
		}
}

TEST(MisuseGrids, NoOccupiedCellAllOccupiedAllUnknownAndSingleRows)
{
	struct Case
	{
		std::string what;
		COccupancyGridMap2D grid;
		bool walls;
	};
	const std::vector<Case> cases = {{"all free (no occupied cell)", uniform(30, 20, 0.0f), false},
		{"all unknown", uniform(30, 20, 0.5f), false}, {"barely free", uniform(30, 20, 0.3f), false},
		{"all occupied", uniform(30, 20, 1.0f), true}, {"one occupied row", uniform(60, 1, 1.0f), true},
		{"one occupied column", uniform(1, 60, 1.0f), true}};
	for (const auto& c : cases)
		for (Mode m : kModes)
		{
			const std::string what = std::string(name(m)) + ", " + c.what;
			const Result r = vectorize(c.grid, quick(m));
			expectSane(r, c.grid, what);
			if (!c.walls)
			{
				EXPECT_TRUE(r.segments.empty()) << what;
				EXPECT_EQ(r.stop_reason, StopReason::NothingToDo) << what;
			}
			else
				EXPECT_NE(r.stop_reason, StopReason::NothingToDo) << what;
		}
}

// --- options changed between calls ------------------------------------------------

TEST(MisuseOptions, ChangedBetweenCallsGiveWhatAFreshObjectGives)
{
	const auto g = lMap();
	const std::vector<std::pair<std::string, std::function<void(Options&)>>> steps = {
		{"paper", [](Options&) {}},
		{"enhanced", [](Options& o) { o.mode = Mode::Enhanced; }},
		{"seed 7", [](Options& o) { o.seed = 7; }},
		{"weighted, line_penalty 2", [](Options& o) { o.mode = Mode::Weighted; o.line_penalty = 2; }},
		{"paper, smaller population", [](Options& o) { o.mode = Mode::Paper; o.population_size = 20; o.selection_size = 4; }},
		{"enhanced, small tiles", [](Options& o) { o.mode = Mode::Enhanced; o.tile_size = 16; o.tile_margin = 4; o.line_cost = 0.4; }},
		{"one thread", [](Options& o) { o.threads = 1; }},
		{"back to the first", [](Options& o) { o = quick(Mode::Paper); }},
	};
	Options reused = quick(Mode::Paper);
	Result first;
	for (size_t i = 0; i < steps.size(); i++)
	{
		steps[i].second(reused);
		const auto before = reused.values();
		const Result r = vectorize(g, reused);
		EXPECT_EQ(reused.values(), before) << "vectorize() changed its options";
		// A fresh object with the same values, through an INI text.
		mrpt::config::CConfigFileMemory ini;
		reused.saveToConfigFile(ini, "RPV");
		Options fresh;
		fresh.loadFromConfigFile(ini, "RPV");
		ASSERT_EQ(fresh.values(), reused.values());
		expectSame(r, vectorize(g, fresh), steps[i].first);
		if (i == 0) first = r;
		expectSane(r, g, steps[i].first);
	}
	expectSame(vectorize(g, reused), first, "the first options again");
}

// --- calls from several threads at once -------------------------------------------

TEST(MisuseThreads, ConcurrentCallsAreBitIdenticalToSequentialOnes)
{
	std::vector<COccupancyGridMap2D> grids = {lMap(), lMap(56, 44), clutter(36, 28, 3), clutter(48, 20, 4),
		uniform(12, 9, 1.0f), uniform(20, 20, 0.5f)};
	struct Call
	{
		size_t grid;
		Options opts;
	};
	std::vector<Call> calls;
	for (size_t i = 0; i < grids.size(); i++)
		for (Mode m : kModes) calls.push_back({i, quick(m, 10 + i)});
	// Several threads on the same grid too (the grid is only read).
	for (Mode m : kModes) calls.push_back({0, quick(m, 99)});
	std::vector<Result> sequential;
	for (const auto& c : calls) sequential.push_back(vectorize(grids[c.grid], c.opts));
	std::vector<Result> parallel(calls.size());
	std::atomic<bool> go{false};
	std::vector<std::thread> pool;
	for (size_t i = 0; i < calls.size(); i++)
		pool.emplace_back([&, i] {
			while (!go) std::this_thread::yield();	// start together
			parallel[i] = vectorize(grids[calls[i].grid], calls[i].opts);
		});
	go = true;
	for (auto& t : pool) t.join();
	for (size_t i = 0; i < calls.size(); i++)
		expectSame(parallel[i], sequential[i],
			"call " + std::to_string(i) + " (" + name(calls[i].opts.mode) + ", grid " + std::to_string(calls[i].grid) + ")");
}

// --- absurd options ------------------------------------------------------------------

namespace
{
std::string errorOf(const std::function<void()>& f)
{
	try
	{
		f();
	}
	catch (const std::invalid_argument& e)
	{
		return e.what();
	}
	return "";
}

/** Expects vectorize() to throw std::invalid_argument starting with `key`
 * before any generation (the progress callback is never called). */
void expectRejected(const Options& o, const std::string& key, const std::string& what,
	const COccupancyGridMap2D& g = uniform(8, 8, 1.0f))
{
	bool called = false;
	const std::string e = errorOf([&] { vectorize(g, o, [&](const Progress&) { return called = true; }); });
	EXPECT_EQ(e.rfind(key + ":", 0), 0u) << what << ": the error does not name " << key << ": '" << e << "'";
	EXPECT_FALSE(called) << what << ": work was done";
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kAsan = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kAsan = true;
#else
constexpr bool kAsan = false;
#endif
#else
constexpr bool kAsan = false;
#endif

/** expectRejected() for options that, if accepted, would allocate far too
 * much: vectorize() runs in a child process limited to 2 GB of address space
 * (not under AddressSanitizer, which reserves more), so that a missing check
 * fails the test instead of the machine. */
void expectRejectedBeforeAllocation(const Options& o, const std::string& key, const std::string& what,
	const COccupancyGridMap2D& g = uniform(8, 8, 1.0f))
{
	const pid_t pid = fork();
	if (pid == 0)
	{
		if (!kAsan)
		{
			struct rlimit rl;
			rl.rlim_cur = rl.rlim_max = rlim_t(2) << 30;
			setrlimit(RLIMIT_AS, &rl);
		}
		int code = 1;  // accepted
		try
		{
			vectorize(g, o);
		}
		catch (const std::invalid_argument& e)
		{
			code = std::string(e.what()).rfind(key + ":", 0) == 0 ? 0 : 2;
		}
		catch (const std::bad_alloc&)
		{
			code = 3;
		}
		_exit(code);
	}
	int status = 0;
	waitpid(pid, &status, 0);
	ASSERT_TRUE(WIFEXITED(status)) << what << ": the child died (signal " << WTERMSIG(status) << ")";
	const char* why[] = {"", "accepted", "rejected without naming the key", "accepted: out of memory"};
	EXPECT_EQ(WEXITSTATUS(status), 0) << what << ": " << why[std::min(WEXITSTATUS(status), 3)];
	expectRejected(o, key, what, g);  // and the same in this process, now known to be safe
}

/** Every double option, by name. */
const std::vector<std::pair<std::string, double Options::*>>& doubleKeys()
{
	static const std::vector<std::pair<std::string, double Options::*>> k = {{"line_penalty", &Options::line_penalty},
		{"occupied_threshold", &Options::occupied_threshold}, {"line_thickness", &Options::line_thickness},
		{"unknown_band", &Options::unknown_band}, {"confident_level", &Options::confident_level},
		{"faint_offset", &Options::faint_offset}, {"unknown_draw_weight", &Options::unknown_draw_weight},
		{"line_cost", &Options::line_cost}, {"cover_inner", &Options::cover_inner},
		{"cover_outer", &Options::cover_outer}, {"precision_weight", &Options::precision_weight},
		{"precision_inner", &Options::precision_inner}, {"precision_outer", &Options::precision_outer},
		{"unknown_line_weight", &Options::unknown_line_weight}, {"evidence_floor", &Options::evidence_floor},
		{"gap_cells", &Options::gap_cells}, {"merge_angle_deg", &Options::merge_angle_deg},
		{"snap_cells", &Options::snap_cells}, {"rectify_angle_deg", &Options::rectify_angle_deg},
		{"mix_add", &Options::mix_add}, {"mix_delete", &Options::mix_delete}, {"mix_concat", &Options::mix_concat},
		{"mix_hill", &Options::mix_hill}, {"mix_propose", &Options::mix_propose}, {"mix_merge", &Options::mix_merge},
		{"mix_split", &Options::mix_split}, {"mix_snap", &Options::mix_snap}, {"mix_polish", &Options::mix_polish},
		{"mix_rectify", &Options::mix_rectify}, {"p_add", &Options::p_add}, {"p_delete", &Options::p_delete},
		{"p_concat", &Options::p_concat}, {"p_hill", &Options::p_hill}, {"hill_range", &Options::hill_range},
		{"fitness_threshold", &Options::fitness_threshold}, {"max_seconds", &Options::max_seconds}};
	return k;
}
}  // namespace

TEST(MisuseOptions, NanAndInfinityAreRejectedNamingTheKey)
{
	const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
	for (const auto& [key, member] : doubleKeys())
	{
		ASSERT_FALSE(Options::describe(key).empty()) << key << " is not an option";
		for (double v : {nan, inf, -inf})
			for (Mode m : kModes)
			{
				Options o = quick(m);
				o.*member = v;
				expectRejected(o, key, key + " = " + std::to_string(v) + " (" + name(m) + ")");
			}
	}
}

TEST(MisuseOptions, ZeroNegativeAndHugeSizesAreRejectedNamingTheKey)
{
	const int big = std::numeric_limits<int>::max(), small = std::numeric_limits<int>::min();
	struct Case
	{
		std::string key;
		std::function<void(Options&)> set;
	};
	const std::vector<Case> cases = {
		{"population_size", [](Options& o) { o.population_size = 0; }},
		{"population_size", [](Options& o) { o.population_size = -1; }},
		{"population_size", [&](Options& o) { o.population_size = big; }},
		{"selection_size", [](Options& o) { o.selection_size = 0; }},
		{"selection_size", [&](Options& o) { o.selection_size = big; }},
		{"init_min_lines", [](Options& o) { o.init_min_lines = -1; }},
		{"init_max_lines", [&](Options& o) { o.init_max_lines = big; }},
		{"init_max_lines", [&](Options& o) { o.init_max_lines = small; }},
		{"hill_k", [](Options& o) { o.hill_k = 0; }},
		{"hill_k", [&](Options& o) { o.hill_k = big; }},
		{"hill_range", [](Options& o) { o.hill_range = 0; }},
		{"hill_range", [](Options& o) { o.hill_range = -2; }},
		{"line_thickness", [](Options& o) { o.line_thickness = 0; }},
		{"line_thickness", [](Options& o) { o.line_thickness = 1e300; }},
		{"tile_size", [](Options& o) { o.tile_size = 0; }},
		{"tile_size", [](Options& o) { o.tile_size = -96; }},
		{"tile_size", [&](Options& o) { o.tile_size = big; }},
		{"tile_margin", [](Options& o) { o.tile_margin = -1; }},
		{"tile_population", [](Options& o) { o.tile_population = 0; }},
		{"tile_population", [&](Options& o) { o.tile_population = big; }},
		{"tile_selection", [](Options& o) { o.tile_selection = -4; }},
		{"tile_generations", [](Options& o) { o.tile_generations = -1; }},
		{"threads", [](Options& o) { o.threads = -1; }},
		{"threads", [&](Options& o) { o.threads = big; }},
		{"trace_max_points", [](Options& o) { o.trace_max_points = 0; }},
		{"trace_max_points", [&](Options& o) { o.trace_max_points = small; }},
		{"max_generations", [](Options& o) { o.max_generations = -1; }},
		{"max_seconds", [](Options& o) { o.max_seconds = -1; }},
		{"stagnation_generations", [](Options& o) { o.stagnation_generations = std::numeric_limits<int64_t>::min(); }},
		{"cover_outer", [](Options& o) { o.cover_outer = 1e300; }},
		{"line_cost", [](Options& o) { o.line_cost = 1e300; }},
	};
	for (const auto& c : cases)
		for (Mode m : kModes)
		{
			Options o = quick(m);
			c.set(o);
			expectRejected(o, c.key, c.key + " (" + name(m) + ")");
		}
}

TEST(MisuseOptions, PopulationsThatWouldNotFitInMemoryAreRejectedBeforeAllocation)
{
	// Each value within its own range, together 1e10 lines (400 GB).
	Options o = quick(Mode::Paper);
	o.population_size = 100000;
	o.init_min_lines = 1;
	o.init_max_lines = 100000;
	expectRejectedBeforeAllocation(o, "population_size", "100000 Programs of up to 100000 lines");
	o = quick(Mode::Weighted);
	o.population_size = 50;
	o.selection_size = 100000;
	o.init_max_lines = 1000;
	expectRejectedBeforeAllocation(o, "population_size", "100000 children of up to 1000 lines");
	// The paper's sizes are far from the limit.
	o = Options();
	EXPECT_NO_THROW(o.validate());
	// Enhanced: 10000 Programs per tile of 120 x 120 cells (1.4e8 cell states
	// per worker); the tile is clipped to the grid, so a small grid passes.
	o = quick(Mode::Enhanced);
	o.tile_population = 10000;
	o.tile_selection = 4;
	EXPECT_NO_THROW(o.validate());
	expectRejectedBeforeAllocation(o, "tile_population", "10000 Programs per 120 x 120 tile", uniform(200, 200, 1.0f));
	o.tile_size = 100000;  // one tile for the whole map: 10 x 1.1e7 cell states
	o.tile_population = 6;
	expectRejectedBeforeAllocation(o, "tile_population", "a 3300 x 3300 map in one tile", rpv_test::makeGrid(3300, 3300, 0.05, 0, 0, 1.0f));
}

TEST(MisuseOptions, HugeFiniteValuesAreRejectedOrHarmless)
{
	// +-1e300 in every double option: rejected naming the key, or a run that
	// ends (by the generation limit) with finite segments inside the grid.
	const auto g = lMap(24, 18);
	int rejected = 0, ran = 0;
	for (const auto& [key, member] : doubleKeys())
		for (double v : {1e300, -1e300})
			for (Mode m : kModes)
			{
				Options o = quick(m);
				o.max_generations = 40;
				o.tile_generations = 5;
				o.*member = v;
				const std::string what = key + " = " + std::to_string(v) + " (" + name(m) + ")";
				bool valid = true;
				try
				{
					o.validate();
				}
				catch (const std::invalid_argument& e)
				{
					valid = false;
					rejected++;
					EXPECT_EQ(std::string(e.what()).rfind(key + ":", 0), 0u) << what << ": " << e.what();
				}
				if (!valid) continue;
				ran++;
				expectSane(vectorize(g, o), g, what);
			}
	std::cerr << "1e300 / -1e300 in " << doubleKeys().size() << " keys x 3 modes: " << rejected << " rejected, " << ran
			  << " ran\n";
}

TEST(MisuseOptions, ExtremeValidValuesRunCleanly)
{
	// Every option at the ends of its valid range, and every operator mix
	// reduced to one operator: a run in each mode that ends with finite
	// segments inside the grid.
	const auto g = lMap(24, 18);
	struct Case
	{
		std::string what;
		std::function<void(Options&)> set;
	};
	std::vector<Case> cases = {
		{"occupied_threshold 1e-9", [](Options& o) { o.occupied_threshold = 1e-9; }},
		{"occupied_threshold 1", [](Options& o) { o.occupied_threshold = 1; }},
		{"line_thickness 100", [](Options& o) { o.line_thickness = 100; o.max_generations = 3; }},
		{"unknown_band 0.999", [](Options& o) { o.unknown_band = 0.999; o.confident_level = 1; }},
		{"unknown_band 0", [](Options& o) { o.unknown_band = 0; o.confident_level = 1e-9; }},
		{"unknown_draw_weight 0", [](Options& o) { o.unknown_draw_weight = 0; }},
		{"line_cost 0", [](Options& o) { o.line_cost = 0; }},
		{"line_cost 1000", [](Options& o) { o.line_cost = 1000; }},
		{"cover 0..1e-9", [](Options& o) { o.cover_inner = 0; o.cover_outer = 1e-9; }},
		{"cover 49..50", [](Options& o) { o.cover_inner = 49; o.cover_outer = 50; }},
		{"precision 0..1e-9", [](Options& o) { o.precision_inner = 0; o.precision_outer = 1e-9; }},
		{"precision 49..50", [](Options& o) { o.precision_inner = 49; o.precision_outer = 50; }},
		{"precision_weight 0", [](Options& o) { o.precision_weight = 0; }},
		{"unknown_line_weight 0", [](Options& o) { o.unknown_line_weight = 0; }},
		{"evidence_floor 0", [](Options& o) { o.evidence_floor = 0; }},
		{"gap_cells 1000", [](Options& o) { o.gap_cells = 1000; }},
		{"gap_cells 0", [](Options& o) { o.gap_cells = 0; }},
		{"merge_angle_deg 45, snap 100, rectify 45", [](Options& o) { o.merge_angle_deg = 45; o.snap_cells = 100; o.rectify_angle_deg = 45; }},
		{"merge_angle_deg 0, snap 0, rectify 0", [](Options& o) { o.merge_angle_deg = 0; o.snap_cells = 0; o.rectify_angle_deg = 0; }},
		{"tile_size 8, margin 0", [](Options& o) { o.tile_size = 8; o.tile_margin = 0; }},
		{"tile_size 8, margin 8", [](Options& o) { o.tile_size = 8; o.tile_margin = 8; }},
		{"tile_size 100000", [](Options& o) { o.tile_size = 100000; }},
		{"tile_population 2, selection 1", [](Options& o) { o.tile_population = 2; o.tile_selection = 1; }},
		{"tile_selection 10000", [](Options& o) { o.tile_selection = 10000; o.tile_generations = 0; }},
		{"tile_generations 0, stagnation 0", [](Options& o) { o.tile_generations = 0; o.tile_stagnation = 0; }},
		{"threads 1024", [](Options& o) { o.threads = 1024; }},
		{"population 2, selection 1", [](Options& o) { o.population_size = 2; o.selection_size = 1; }},
		{"selection 1000 > population", [](Options& o) { o.selection_size = 1000; o.max_generations = 5; }},
		{"empty initial Programs", [](Options& o) { o.init_min_lines = 0; o.init_max_lines = 0; }},
		{"hill_k 1, hill_range 1e-300", [](Options& o) { o.hill_k = 1; o.hill_range = 1e-300; }},
		{"hill_range 1e6", [](Options& o) { o.hill_range = 1e6; }},
		{"trace_max_points 2", [](Options& o) { o.trace_max_points = 2; }},
		{"fitness_threshold -1e300", [](Options& o) { o.fitness_threshold = -1e300; }},
		{"line_penalty 0", [](Options& o) { o.line_penalty = 0; }},
	};
	double Options::*const paper_ops[] = {&Options::p_add, &Options::p_delete, &Options::p_concat, &Options::p_hill};
	for (auto op : paper_ops)
		for (bool empty : {false, true})
			cases.push_back({"one paper operator" + std::string(empty ? ", empty Programs" : ""), [op, empty](Options& o) {
								 o.p_add = o.p_delete = o.p_concat = o.p_hill = 0;
								 o.*op = 1;
								 if (empty) o.init_min_lines = o.init_max_lines = 0;
							 }});
	double Options::*const mix_ops[] = {&Options::mix_add, &Options::mix_delete, &Options::mix_concat, &Options::mix_hill,
		&Options::mix_propose, &Options::mix_merge, &Options::mix_split, &Options::mix_snap, &Options::mix_polish,
		&Options::mix_rectify};
	for (size_t k = 0; k < std::size(mix_ops); k++)
		cases.push_back({"one enhanced operator #" + std::to_string(k), [op = mix_ops[k]](Options& o) {
							 o.mix_add = o.mix_delete = o.mix_concat = o.mix_hill = o.mix_propose = o.mix_merge =
								 o.mix_split = o.mix_snap = o.mix_polish = o.mix_rectify = 0;
							 o.*op = 1;
						 }});
	for (const auto& c : cases)
		for (Mode m : kModes)
		{
			Options o = quick(m);
			o.max_generations = 30;
			o.tile_generations = 8;
			c.set(o);
			const std::string what = c.what + " (" + name(m) + ")";
			ASSERT_NO_THROW(o.validate()) << what;
			Result r;
			ASSERT_NO_THROW(r = vectorize(g, o)) << what;
			expectSane(r, g, what);
		}
}

// --- a progress callback that throws ------------------------------------------------

namespace
{
/** How a vectorize() call whose progress callback throws ends, run in a
 * child process: "propagated" (the caller catches the callback's exception),
 * or how the child died. */
std::string throwingCallbackOutcome(Mode m)
{
	const auto g = lMap(200, 150);  // several tiles in enhanced mode
	Options o = quick(m);
	o.tile_size = 32;
	o.tile_generations = 100000;  // still running at the first callback
	o.threads = 2;
	const pid_t pid = fork();
	if (pid == 0)
	{
		int code = 1;
		try
		{
			vectorize(g, o, [](const Progress&) -> bool { throw std::runtime_error("stop from the callback"); });
		}
		catch (const std::runtime_error& e)
		{
			code = std::string(e.what()) == "stop from the callback" ? 0 : 2;
		}
		_exit(code);
	}
	int status = 0;
	waitpid(pid, &status, 0);
	if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
	return WEXITSTATUS(status) == 0 ? "propagated" : "exit " + std::to_string(WEXITSTATUS(status));
}
}  // namespace

TEST(MisuseCallback, AnExceptionFromTheProgressCallbackReachesTheCaller)
{
	for (Mode m : {Mode::Paper, Mode::Weighted}) EXPECT_EQ(throwingCallbackOutcome(m), "propagated") << name(m);
}

// The callback runs on the caller's thread while the tile workers run: an
// exception from it used to unwind past the joinable std::threads (SIGABRT).
// Now the workers are stopped and joined, then the exception is rethrown.
TEST(MisuseCallback, AnExceptionFromTheProgressCallbackReachesTheCallerInEnhancedMode)
{
	EXPECT_EQ(throwingCallbackOutcome(Mode::Enhanced), "propagated");
}
