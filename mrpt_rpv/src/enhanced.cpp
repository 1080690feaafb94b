// The enhanced mode's driver: the map as overlapping tiles, each evolved by
// the paper's scheme (roulette selection, one operator per generation,
// inverse-roulette removal, the best kept) with the data-driven operators,
// in parallel; then the tiles' lines are stitched into one vector map.
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt_rpv/enhanced.h>
#include <mrpt_rpv/raster.h>
#include <mrpt_rpv/selection.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>

#include "trace.h"

namespace mrpt_rpv
{
namespace
{
using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0)
{
	return std::chrono::duration<double>(Clock::now() - t0).count();
}

enum class EOp
{
	Add,
	Delete,
	Concat,
	Hill,
	Propose,
	Merge,
	Split,
	Snap,
	Polish
};

EOp drawEOp(const Options& o, Rng& rng)
{
	const double p[] = {o.mix_add, o.mix_delete, o.mix_concat, o.mix_hill, o.mix_propose,
						o.mix_merge, o.mix_split, o.mix_snap, o.mix_polish};
	double r = rng.uniform01();
	for (int k = 0; k < 8; k++)
	{
		r -= p[k];
		if (r < 0) return EOp(k);
	}
	return EOp::Polish;
}

std::optional<State> applyOp(EOp op, const EnhancedContext& ctx, const State& s, Rng& rng)
{
	switch (op)
	{
		case EOp::Add: return opAddRandom(ctx, s, rng);
		case EOp::Delete: return opDeleteLine(ctx, s, rng);
		case EOp::Hill: return opHill(ctx, s, rng);
		case EOp::Propose: return opPropose(ctx, s, rng);
		case EOp::Merge: return opMerge(ctx, s, rng);
		case EOp::Split: return opSplit(ctx, s, rng);
		case EOp::Snap: return opSnap(ctx, s, rng);
		case EOp::Polish: return opPolish(ctx, s, rng);
		case EOp::Concat: break;  // binary: see evolveTile
	}
	return std::nullopt;
}

std::vector<double> fitnessOf(const std::vector<State>& pop)
{
	std::vector<double> f;
	for (const auto& s : pop) f.push_back(s.fitness);
	return f;
}
}  // namespace

TileOutcome evolveTile(const EnhancedContext& ctx, const Options& o, uint64_t seed, const std::atomic<bool>& stop)
{
	TileOutcome out;
	out.initial_fitness = ctx.problem.evaluate(Program{}).fitness;
	Rng rng(seed);
	// Initial population: greedy covers, the first heaviest-first, the others
	// in random cell order (the diversity the evolution starts from).
	std::vector<State> pop;
	pop.push_back(greedyCover(ctx, nullptr));
	for (int i = 1; i < o.tile_population; i++)
	{
		Rng r = Rng::Stream(seed, 0, uint64_t(i));
		pop.push_back(greedyCover(ctx, &r));
	}
	auto bestOf = [](const std::vector<State>& p) {
		return size_t(std::min_element(p.begin(), p.end(), [](const State& a, const State& b) {
						  return a.fitness < b.fitness;
					  }) - p.begin());
	};
	out.best = pop[bestOf(pop)];
	const int64_t max_gen = o.tile_generations + int64_t(ctx.problem.cells().size()) / 4;
	int64_t last_improvement = 0;
	for (int64_t gen = 1; gen <= max_gen && !stop.load(std::memory_order_relaxed); gen++)
	{
		const std::vector<size_t> sel = rouletteSelect(fitnessOf(pop), size_t(o.tile_selection), rng);
		const EOp op = drawEOp(o, rng);
		std::vector<State> children;
		for (size_t j = 0; j < sel.size(); j++)
		{
			Rng crng = Rng::Stream(seed, uint64_t(gen), j);
			if (op == EOp::Concat)
			{
				if (j + 1 >= sel.size()) break;
				const State& a = pop[sel[j]];
				Program u = concatenate(a.program, pop[sel[++j]].program);
				State c = ctx.problem.evaluate(u);
				// Keep per cell the line that explains it best: drop the rest.
				std::vector<int> count(c.program.size(), 0);
				for (int32_t n : c.nearest)
					if (n >= 0) count[size_t(n)]++;
				std::vector<size_t> dead;
				for (size_t k = 0; k < count.size(); k++)
					if (!count[k]) dead.push_back(k);
				children.push_back(ctx.problem.edit(c, dead, {}));
				continue;
			}
			if (auto c = applyOp(op, ctx, pop[sel[j]], crng)) children.push_back(std::move(*c));
		}
		out.evaluations += int64_t(children.size());
		const size_t added = children.size();
		for (auto& c : children) pop.push_back(std::move(c));
		// Inverse roulette removes as many as were added.
		std::vector<size_t> victims = inverseRouletteVictims(fitnessOf(pop), added, rng);
		std::sort(victims.rbegin(), victims.rend());
		for (size_t v : victims) pop.erase(pop.begin() + long(v));
		const size_t b = bestOf(pop);
		if (pop[b].fitness < out.best.fitness - 1e-9)
		{
			out.best = pop[b];
			last_improvement = gen;
		}
		out.generations = gen;
		if (o.tile_stagnation > 0 && gen - last_improvement >= o.tile_stagnation) break;
	}
	return out;
}

namespace
{
struct Tile
{
	CellRect core, ext;
};

std::vector<Tile> makeTiles(const CellRect& roi, const Options& o)
{
	std::vector<Tile> tiles;
	const int T = o.tile_size, M = o.tile_margin;
	for (int y = roi.y0; y < roi.y1; y += T)
		for (int x = roi.x0; x < roi.x1; x += T)
		{
			Tile t;
			t.core = {x, y, std::min(x + T, roi.x1), std::min(y + T, roi.y1)};
			t.ext = {std::max(roi.x0, x - M), std::max(roi.y0, y - M), std::min(roi.x1, x + T + M),
					 std::min(roi.y1, y + T + M)};
			tiles.push_back(t);
		}
	return tiles;
}

// The part of l inside the core (the half-open cell rectangle as a closed
// rectangle of cell-edge coordinates), if any.
std::optional<Line> clipToCore(Line l, const CellRect& core)
{
	if (!clipToRect(l.p1, l.p2, core.x0 - 0.5, core.x1 - 0.5, core.y0 - 0.5, core.y1 - 0.5)) return std::nullopt;
	if (std::hypot(l.p2.u - l.p1.u, l.p2.v - l.p1.v) < 1e-6) return std::nullopt;
	return l;
}
}  // namespace

Result vectorizeEnhanced(
	const mrpt::maps::COccupancyGridMap2D& grid, const Options& o, const ProgressCallback& progress)
{
	const auto t0 = Clock::now();
	Result r;
	r.frame = GridFrame::FromGrid(grid);
	const EvidenceMap map(grid, o);
	if (map.cells().empty())
	{
		r.stop_reason = StopReason::NothingToDo;
		r.elapsed_s = secondsSince(t0);
		r.trace.push_back({0, r.elapsed_s, 0, 0});
		return r;
	}
	const CoverageParams cp = CoverageParams::FromOptions(o);
	const FitParams fp = FitParams::FromOptions(o);
	std::vector<Tile> tiles;
	for (const Tile& t : makeTiles(map.roi(), o))
		if (!map.cellsIn(t.core).empty()) tiles.push_back(t);

	std::vector<std::vector<Line>> tile_lines(tiles.size());
	std::vector<TileOutcome> outcomes(tiles.size());
	std::atomic<size_t> next{0}, done{0};
	std::atomic<int64_t> generations{0};
	std::atomic<bool> stop{false};
	std::mutex mutex;  // guards `improvement`
	double improvement = 0;	 // sum over finished tiles of (best - empty) fitness
	double empty_total = 0;
	auto worker = [&]() {
		for (size_t k; (k = next.fetch_add(1)) < tiles.size();)
		{
			const Tile& t = tiles[k];
			const CoverageProblem problem(map, map.cellsIn(t.ext), cp);
			const CellIndex index(problem.cells());
			OperatorContext oc;
			oc.width = map.gridWidth();
			oc.height = map.gridHeight();
			oc.hill_k = std::min(o.hill_k, 5);
			const EnhancedContext ctx{problem, index, fp, oc, t.ext};
			outcomes[k] = evolveTile(ctx, o, Rng::mix(o.seed ^ Rng::mix(k + 1)), stop);
			for (const Line& l : outcomes[k].best.program.lines)
				if (auto c = clipToCore(l, t.core)) tile_lines[k].push_back(*c);
			generations += outcomes[k].generations;
			{
				std::lock_guard<std::mutex> lock(mutex);
				improvement += outcomes[k].best.fitness - outcomes[k].initial_fitness;
			}
			done.fetch_add(1);
		}
	};
	for (const Tile& t : tiles) empty_total += CoverageProblem(map, map.cellsIn(t.ext), cp).evaluate(Program{}).fitness;
	const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
	const unsigned n_threads = std::min<unsigned>(o.threads > 0 ? unsigned(o.threads) : hw, unsigned(tiles.size()));
	std::vector<std::thread> pool;
	for (unsigned i = 0; i < n_threads; i++) pool.emplace_back(worker);
	// The calling thread reports progress (so the callback runs on the
	// caller's thread), enforces max_seconds, and forwards a cancel.
	bool cancelled = false;
	TraceRecorder trace(size_t(o.trace_max_points));
	for (bool finished = false; !finished;)
	{
		finished = done.load() == tiles.size();
		if (!finished) std::this_thread::sleep_for(std::chrono::milliseconds(20));
		Progress p;
		p.generation = generations.load();
		p.elapsed_s = secondsSince(t0);
		{
			std::lock_guard<std::mutex> lock(mutex);
			p.best_fitness = empty_total + improvement;
		}
		p.fraction_done = double(done.load()) / double(tiles.size());
		if (o.max_seconds > 0) p.fraction_done = std::max(p.fraction_done, std::min(1.0, p.elapsed_s / o.max_seconds));
		trace.record({p.generation, p.elapsed_s, p.best_fitness, p.best_fitness});
		if (progress && !cancelled && !progress(p)) cancelled = stop = true;
		if (o.max_seconds > 0 && p.elapsed_s >= o.max_seconds) stop = true;
	}
	for (auto& th : pool) th.join();

	Program all;
	for (const auto& tl : tile_lines) all.lines.insert(all.lines.end(), tl.begin(), tl.end());
	for (const auto& oc : outcomes)
	{
		r.generations += oc.generations;
		r.evaluations += oc.evaluations;
	}
	r.program = all;
	r.segments = toSegments(r.program, r.frame);
	const CoverageProblem global(map, map.cells(), cp);
	r.best_fitness = global.evaluate(r.program).fitness;
	r.elapsed_s = secondsSince(t0);
	r.stop_reason = cancelled ? StopReason::Cancelled : (stop ? StopReason::MaxSeconds : StopReason::MaxGenerations);
	r.trace = trace.finish();
	return r;
}

}  // namespace mrpt_rpv
