// The enhanced mode's driver: the map as overlapping tiles, each evolved by
// the paper's scheme (roulette selection, one operator per generation,
// inverse-roulette removal, the best kept) with the data-driven operators,
// in parallel; then the tiles' lines are stitched into one vector map.
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt_rpv/enhanced.h>
#include <mrpt_rpv/raster.h>
#include <mrpt_rpv/selection.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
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
	Polish,
	Rectify
};

EOp drawEOp(const Options& o, Rng& rng)
{
	const double p[] = {o.mix_add, o.mix_delete, o.mix_concat, o.mix_hill, o.mix_propose,
						o.mix_merge, o.mix_split, o.mix_snap, o.mix_polish, o.mix_rectify};
	double r = rng.uniform01();
	for (int k = 0; k < 9; k++)
	{
		r -= p[k];
		if (r < 0) return EOp(k);
	}
	return EOp::Rectify;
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
		case EOp::Rectify: return opRectify(ctx, s, rng);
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
			// One thread evolves a tile: its children draw from its generator.
			Rng& crng = rng;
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

/** Lines in buckets of kB x kB cells (each line in every bucket its
 * bounding box touches), for "which lines are near here" queries. */
class LineBuckets
{
   public:
	static constexpr int kB = 16;
	LineBuckets(const CellRect& roi) : m_roi(roi), m_nx(roi.width() / kB + 1), m_ny(roi.height() / kB + 1), m_b(size_t(m_nx) * m_ny) {}
	void insert(size_t id, const Line& l)
	{
		forBuckets(bboxOf(l, 0), [&](std::vector<size_t>& b) { b.push_back(id); });
	}
	/** Ids of the lines whose bucket touches r (may repeat, may be dead). */
	std::vector<size_t> near(const CellRect& r) const
	{
		std::vector<size_t> out;
		forBuckets(r, [&](const std::vector<size_t>& b) { out.insert(out.end(), b.begin(), b.end()); });
		std::sort(out.begin(), out.end());
		out.erase(std::unique(out.begin(), out.end()), out.end());
		return out;
	}
	static CellRect bboxOf(const Line& l, double margin)
	{
		return {int(std::floor(std::min(l.p1.u, l.p2.u) - margin)), int(std::floor(std::min(l.p1.v, l.p2.v) - margin)),
				int(std::ceil(std::max(l.p1.u, l.p2.u) + margin)) + 1, int(std::ceil(std::max(l.p1.v, l.p2.v) + margin)) + 1};
	}

   private:
	template <typename F>
	void forBuckets(const CellRect& r, F&& f) const
	{
		const int bx0 = std::clamp((r.x0 - m_roi.x0) / kB, 0, m_nx - 1), bx1 = std::clamp((r.x1 - m_roi.x0) / kB, 0, m_nx - 1);
		const int by0 = std::clamp((r.y0 - m_roi.y0) / kB, 0, m_ny - 1), by1 = std::clamp((r.y1 - m_roi.y0) / kB, 0, m_ny - 1);
		for (int y = by0; y <= by1; y++)
			for (int x = bx0; x <= bx1; x++) f(m_b[size_t(x) + size_t(y) * size_t(m_nx)]);
	}
	template <typename F>
	void forBuckets(const CellRect& r, F&& f)
	{
		const int bx0 = std::clamp((r.x0 - m_roi.x0) / kB, 0, m_nx - 1), bx1 = std::clamp((r.x1 - m_roi.x0) / kB, 0, m_nx - 1);
		const int by0 = std::clamp((r.y0 - m_roi.y0) / kB, 0, m_ny - 1), by1 = std::clamp((r.y1 - m_roi.y0) / kB, 0, m_ny - 1);
		for (int y = by0; y <= by1; y++)
			for (int x = bx0; x <= bx1; x++) f(m_b[size_t(x) + size_t(y) * size_t(m_nx)]);
	}
	CellRect m_roi;
	int m_nx, m_ny;
	std::vector<std::vector<size_t>> m_b;
};

CellRect unite(const CellRect& a, const CellRect& b)
{
	return {std::min(a.x0, b.x0), std::min(a.y0, b.y0), std::max(a.x1, b.x1), std::max(a.y1, b.y1)};
}

/** Joins the tiles' lines into one vector map: collinear pieces that meet
 * (across a tile border, or overlapping in the margins) are merged, and
 * lines that do not pay for themselves are dropped, each change accepted
 * only if it lowers the coverage fitness of its neighbourhood. */
Program stitch(const EvidenceMap& map, const CoverageParams& cp, const FitParams& fp, const Program& in)
{
	std::vector<Line> lines = in.lines;
	std::vector<bool> alive(lines.size(), true);
	LineBuckets buckets(map.roi());
	for (size_t i = 0; i < lines.size(); i++) buckets.insert(i, lines[i]);
	const double reach = cp.cover_outer + 1;
	// F of the neighbourhood `area` with the alive lines near it, where
	// `skip` are left out and `extra` added.
	auto localF = [&](const CellRect& area, const std::vector<size_t>& skip, const std::vector<Line>& extra) {
		const CoverageProblem local(map, map.cellsIn(area), cp);
		Program p;
		for (size_t id : buckets.near(area))
			if (alive[id] && std::find(skip.begin(), skip.end(), id) == skip.end()) p.lines.push_back(lines[id]);
		p.lines.insert(p.lines.end(), extra.begin(), extra.end());
		return local.evaluate(p).fitness;
	};
	const double sin_max = std::sin(fp.merge_angle_rad);
	for (int pass = 0; pass < 4; pass++)
	{
		bool changed = false;
		for (size_t i = 0; i < lines.size(); i++)
		{
			if (!alive[i]) continue;
			const Line a = lines[i];
			const double la = std::hypot(a.p2.u - a.p1.u, a.p2.v - a.p1.v);
			const double du = la > 0 ? (a.p2.u - a.p1.u) / la : 1, dv = la > 0 ? (a.p2.v - a.p1.v) / la : 0;
			for (size_t j : buckets.near(LineBuckets::bboxOf(a, fp.gap + 2)))
			{
				if (j == i || !alive[j]) continue;
				const Line b = lines[j];
				const double lb = std::hypot(b.p2.u - b.p1.u, b.p2.v - b.p1.v);
				if (lb > 0 && std::abs(du * (b.p2.v - b.p1.v) - dv * (b.p2.u - b.p1.u)) / lb > sin_max) continue;
				double t0 = 1e300, t1 = -1e300, lat = 0;
				for (const CellPoint& q : {b.p1, b.p2})
				{
					const double qu = q.u - a.p1.u, qv = q.v - a.p1.v, t = qu * du + qv * dv;
					lat = std::max(lat, std::abs(-qu * dv + qv * du));
					t0 = std::min(t0, t);
					t1 = std::max(t1, t);
				}
				if (lat > 2 * fp.band || std::max({0.0, t0 - la, -t1}) > fp.gap + 1) continue;
				// The merged line: least squares on the cells both explain.
				const CellRect area = unite(LineBuckets::bboxOf(a, reach), LineBuckets::bboxOf(b, reach));
				std::vector<EvidenceCell> sup;
				for (const EvidenceCell& c : map.cellsIn(area))
					if (distanceToLine(c.u, c.v, a) <= fp.band || distanceToLine(c.u, c.v, b) <= fp.band) sup.push_back(c);
				const std::optional<Line> m = fitSegment(sup, 0.75);
				if (!m) continue;
				const CellRect region = unite(area, LineBuckets::bboxOf(*m, reach));
				if (localF(region, {i, j}, {*m}) >= localF(region, {}, {})) continue;
				alive[i] = alive[j] = false;
				lines.push_back(*m);
				alive.push_back(true);
				buckets.insert(lines.size() - 1, *m);
				changed = true;
				break;
			}
		}
		// Lines that cost more than they explain, now that neighbours merged.
		for (size_t i = 0; i < lines.size(); i++)
		{
			if (!alive[i]) continue;
			const CellRect area = LineBuckets::bboxOf(lines[i], reach);
			if (localF(area, {i}, {}) < localF(area, {}, {}))
			{
				alive[i] = false;
				changed = true;
			}
		}
		if (!changed) break;
	}
	// Square up to the map's dominant direction: the peak of the length-
	// weighted histogram of line directions modulo 90 degrees. A line within
	// rectify_rad of it is turned to it if its neighbourhood's fitness does
	// not get worse (short faces of pillars and boxes, slightly skewed walls).
	constexpr int kBins = 90;
	std::vector<double> hist(kBins, 0.0);
	for (size_t i = 0; i < lines.size(); i++)
	{
		if (!alive[i]) continue;
		const Line& l = lines[i];
		double a = std::atan2(l.p2.v - l.p1.v, l.p2.u - l.p1.u) * 180 / M_PI;
		a = std::fmod(std::fmod(a, 90.0) + 90.0, 90.0);
		hist[size_t(int(a) % kBins)] += std::hypot(l.p2.u - l.p1.u, l.p2.v - l.p1.v);
	}
	size_t peak = 0;
	double peak_w = -1;
	for (int b = 0; b < kBins; b++)
	{
		const double w = hist[size_t((b + kBins - 1) % kBins)] + hist[size_t(b)] + hist[size_t((b + 1) % kBins)];
		if (w > peak_w)
		{
			peak_w = w;
			peak = size_t(b);
		}
	}
	// Refine the peak: length-weighted mean direction of the lines near it.
	double sx = 0, sy = 0;
	for (size_t i = 0; i < lines.size(); i++)
	{
		if (!alive[i]) continue;
		const Line& l = lines[i];
		const double turn = squareTurn(l, (double(peak) + 0.5) * M_PI / 180);
		if (std::abs(turn) > 1.5 * M_PI / 180) continue;
		// 4 x angle folds the four square directions onto one
		const double a4 = 4 * std::atan2(l.p2.v - l.p1.v, l.p2.u - l.p1.u), w = std::hypot(l.p2.u - l.p1.u, l.p2.v - l.p1.v);
		sx += w * std::cos(a4);
		sy += w * std::sin(a4);
	}
	const double dominant = (sx != 0 || sy != 0) ? std::atan2(sy, sx) / 4 : (double(peak) + 0.5) * M_PI / 180;
	for (size_t i = 0; i < lines.size(); i++)
	{
		if (!alive[i]) continue;
		const double turn = squareTurn(lines[i], dominant);
		if (std::abs(turn) < 1e-9 || std::abs(turn) > fp.rectify_rad) continue;
		const Line r = rotateLine(lines[i], turn);
		const CellRect area = unite(LineBuckets::bboxOf(lines[i], reach), LineBuckets::bboxOf(r, reach));
		if (localF(area, {i}, {r}) > localF(area, {}, {}) + 1e-9) continue;
		lines[i] = r;
		buckets.insert(i, r);
	}
	Program out;
	for (size_t i = 0; i < lines.size(); i++)
		if (alive[i]) out.lines.push_back(lines[i]);
	return out;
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
	r.timing.prepare_s = secondsSince(t0);
	const CoverageParams cp = CoverageParams::FromOptions(o, grid.getResolution());
	const FitParams fp = FitParams::FromOptions(o);
	std::vector<Tile> tiles;
	for (const Tile& t : makeTiles(map.roi(), o))
		if (!map.cellsIn(t.core).empty()) tiles.push_back(t);

	std::vector<std::vector<Line>> tile_lines(tiles.size());
	std::vector<TileOutcome> outcomes(tiles.size());
	std::atomic<size_t> next{0}, done{0};
	std::atomic<int64_t> generations{0};
	std::atomic<size_t> lines_done{0};	// lines of the finished tiles
	std::atomic<bool> stop{false};
	std::mutex mutex;  // guards `improvement`
	std::mutex wake_mutex;
	std::condition_variable wake;  // a tile finished: report at once
	double improvement = 0;	 // sum over finished tiles of (best - empty) fitness
	double empty_total = 0;
	// Largest tiles first (by wall cells; the work grows with them), so that
	// no core is left idle at the end waiting for one big tile. A tile's
	// seed is its index, so the order changes nothing in the result.
	// The same pass sums what the empty Program leaves unexplained: every
	// wall cell of every tile.
	std::vector<size_t> order(tiles.size());
	{
		std::vector<size_t> work(tiles.size());
		for (size_t k = 0; k < tiles.size(); k++)
		{
			order[k] = k;
			const std::vector<EvidenceCell> cells = map.cellsIn(tiles[k].ext);
			work[k] = cells.size();
			for (const EvidenceCell& c : cells) empty_total += c.w;
		}
		std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return work[a] > work[b]; });
	}
	// An exception in a worker (e.g. std::bad_alloc) or in the progress
	// callback stops every tile; the first one is rethrown to the caller
	// after the threads are joined.
	std::exception_ptr failure;	 // read after the join
	std::mutex failure_mutex;
	std::atomic<bool> failed{false};
	auto fail = [&](std::exception_ptr e) {
		{
			std::lock_guard<std::mutex> lock(failure_mutex);
			if (!failure) failure = e;
		}
		failed = true;
		stop = true;
	};
	auto worker = [&]() {
		for (size_t i; (i = next.fetch_add(1)) < tiles.size();)
		try
		{
			const size_t k = order[i];
			const Tile& t = tiles[k];
			const CoverageProblem problem(map, map.cellsIn(t.ext), cp);
			OperatorContext oc;
			oc.width = map.gridWidth();
			oc.height = map.gridHeight();
			oc.hill_k = std::min(o.hill_k, 5);
			const EnhancedContext ctx{problem, fp, oc, t.ext};
			outcomes[k] = evolveTile(ctx, o, Rng::mix(o.seed ^ Rng::mix(k + 1)), stop);
			for (const Line& l : outcomes[k].best.program.lines)
				if (auto c = clipToCore(l, t.core)) tile_lines[k].push_back(*c);
			generations += outcomes[k].generations;
			lines_done += tile_lines[k].size();
			{
				std::lock_guard<std::mutex> lock(mutex);
				improvement += outcomes[k].best.fitness - outcomes[k].initial_fitness;
			}
			{
				std::lock_guard<std::mutex> lock(wake_mutex);
				done.fetch_add(1);
			}
			wake.notify_all();
		}
		catch (...)
		{
			fail(std::current_exception());
			{
				std::lock_guard<std::mutex> lock(wake_mutex);
				done.fetch_add(1);
			}
			wake.notify_all();
		}
	};
	const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
	const unsigned n_threads = std::min<unsigned>(o.threads > 0 ? unsigned(o.threads) : hw, unsigned(tiles.size()));
	std::vector<std::thread> pool;
	for (unsigned i = 0; i < n_threads; i++) pool.emplace_back(worker);
	// The calling thread reports progress (so the callback runs on the
	// caller's thread), enforces max_seconds, and forwards a cancel.
	bool cancelled = false;
	TraceRecorder trace(size_t(o.trace_max_points));
	trace.record({0, secondsSince(t0), empty_total, empty_total});	// the empty Program
	int64_t last_traced = 0;
	for (bool finished = false; !finished;)
	{
		{
			// Progress every 20 ms, and at once when the last tile is done
			// (no polling delay: small maps take a few milliseconds).
			std::unique_lock<std::mutex> lock(wake_mutex);
			finished = wake.wait_for(lock, std::chrono::milliseconds(20), [&] { return done.load() == tiles.size(); });
		}
		Progress p;
		p.generation = generations.load();
		p.elapsed_s = secondsSince(t0);
		{
			std::lock_guard<std::mutex> lock(mutex);
			p.best_fitness = empty_total + improvement;
		}
		p.best_lines = lines_done.load();
		p.fraction_done = double(done.load()) / double(tiles.size());
		if (o.max_seconds > 0) p.fraction_done = std::max(p.fraction_done, std::min(1.0, p.elapsed_s / o.max_seconds));
		if (p.generation != last_traced)
		{
			// No population mean across tiles: the trace's mean is the best.
			trace.record({p.generation, p.elapsed_s, p.best_fitness, p.best_fitness});
			last_traced = p.generation;
		}
		try
		{
			if (progress && !cancelled && !failed && !progress(p)) cancelled = stop = true;
		}
		catch (...)
		{
			fail(std::current_exception());
		}
		if (o.max_seconds > 0 && p.elapsed_s >= o.max_seconds) stop = true;
	}
	for (auto& th : pool) th.join();
	if (failure) std::rethrow_exception(failure);

	Program all;
	for (const auto& tl : tile_lines) all.lines.insert(all.lines.end(), tl.begin(), tl.end());
	r.timing.evolve_s = secondsSince(t0) - r.timing.prepare_s;
	if (!cancelled) all = stitch(map, cp, fp, all);
	r.timing.stitch_s = secondsSince(t0) - r.timing.prepare_s - r.timing.evolve_s;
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
	r.stop_reason = cancelled ? StopReason::Cancelled : (stop ? StopReason::MaxSeconds : StopReason::Converged);
	r.trace = trace.finish();
	return r;
}

}  // namespace mrpt_rpv
