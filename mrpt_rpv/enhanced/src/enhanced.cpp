// The enhanced mode's driver: the map as overlapping tiles, each evolved by
// the paper's scheme with the data-driven operators (tile_evolution.cpp), in
// parallel (TileRunner); then the tiles' lines are stitched into one vector
// map (stitch.cpp).
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt_rpv/core/raster.h>
#include <mrpt_rpv/core/tile_runner.h>
#include <mrpt_rpv/enhanced/enhanced.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "detail/trace.h"

namespace mrpt_rpv
{
namespace
{
using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0)
{
	return std::chrono::duration<double>(Clock::now() - t0).count();
}

/** A tile: the cells it owns (core) and the cells it sees (ext). */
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

/** The part of l inside the core (the half-open cell rectangle as a closed
 * rectangle of cell-edge coordinates), if any. */
std::optional<Line> clipToCore(Line l, const CellRect& core)
{
	if (!clipToRect(l.p1, l.p2, core.x0 - 0.5, core.x1 - 0.5, core.y0 - 0.5, core.y1 - 0.5)) return std::nullopt;
	if (std::hypot(l.p2.u - l.p1.u, l.p2.v - l.p1.v) < 1e-6) return std::nullopt;
	return l;
}

/** The tiles of one map, their evolution, and what it produced. */
class TiledEvolution
{
   public:
	TiledEvolution(const EvidenceMap& map, const Options& o, double resolution)
		: cp(CoverageParams::FromOptions(o, resolution)), fp(FitParams::FromOptions(o)), m_map(map), m_o(o)
	{
		for (const Tile& t : makeTiles(map.roi(), o))
			if (!map.cellsIn(t.core).empty()) m_tiles.push_back(t);
		m_lines.resize(m_tiles.size());
		m_outcomes.resize(m_tiles.size());
	}

	/** How the evolution ended. */
	enum class End
	{
		Converged,
		Cancelled,
		MaxSeconds
	};

	/** Evolves every tile on the worker threads; the calling thread reports
	 * progress (so the callback runs on the caller's thread), enforces
	 * max_seconds and forwards a cancel. */
	End run(const ProgressCallback& progress, Clock::time_point t0, TraceRecorder& trace)
	{
		const std::vector<size_t> order = edgesFirst();
		trace.record({0, secondsSince(t0), m_empty_total, m_empty_total});	// the empty Program
		End end = End::Converged;
		TileRunner::Config config;
		config.threads = unsigned(std::max(0, m_o.threads));
		TileRunner::run(
			order, [&](size_t k, const std::atomic<bool>& stop) { evolve(k, stop); },
			[&](const TileRunner::Status& s) { return watch(s, progress, t0, trace, end); }, config);
		return end;
	}

	/** The tiles' lines, each clipped to its tile's core, in tile order. */
	Program lines() const
	{
		Program all;
		for (const auto& tl : m_lines) all.lines.insert(all.lines.end(), tl.begin(), tl.end());
		return all;
	}

	/** The last progress of the tiles (for the stitching's callbacks). */
	Progress last()
	{
		Progress p;
		p.generation = m_generations.load();
		p.best_fitness = tilesFitness();
		p.best_lines = m_lines_done.load();
		p.fraction_done = 1.0;
		return p;
	}

	/** The tiles' fitness summed (what the progress reports): the score of
	 * the stitched lines up to the seams. */
	double tilesFitness()
	{
		std::lock_guard<std::mutex> lock(m_mutex);
		return m_empty_total + m_improvement;
	}

	void addCounts(Result& r) const
	{
		for (const auto& oc : m_outcomes)
		{
			r.generations += oc.generations;
			r.evaluations += oc.evaluations;
		}
	}

	const CoverageParams cp;
	const FitParams fp;

   private:
	const EvidenceMap& m_map;
	const Options& m_o;
	std::vector<Tile> m_tiles;
	std::vector<std::vector<Line>> m_lines;
	std::vector<TileOutcome> m_outcomes;
	double m_empty_total = 0;  // what the empty Program leaves unexplained
	std::atomic<int64_t> m_generations{0};
	std::atomic<size_t> m_lines_done{0};  // lines of the finished tiles
	std::mutex m_mutex;	 // guards m_improvement
	double m_improvement = 0;  // sum over finished tiles of (best - empty) fitness
	int64_t m_last_traced = 0;

	/** Tiles with the most wall cells on the edge of a wall (a 4-neighbour
	 * in the tile not a wall cell) first. For load balance: the work grows
	 * with the wall cells, which in robot maps are nearly all edge cells, so
	 * no core is left idle at the end waiting for one big tile. And when
	 * max_seconds stops a run, the tiles left undone are those of solid
	 * occupied areas (the black outside of maps that save unknown space as
	 * occupied, where the evolution hatches the area line by line), not the
	 * walls between rooms. A tile's seed is its index, so the order changes
	 * nothing in the result. The same pass sums what the empty Program
	 * leaves unexplained: every wall cell of every tile. */
	std::vector<size_t> edgesFirst()
	{
		std::vector<size_t> order(m_tiles.size()), work(m_tiles.size()), edge(m_tiles.size());
		for (size_t k = 0; k < m_tiles.size(); k++)
		{
			order[k] = k;
			const std::vector<EvidenceCell> cells = m_map.cellsIn(m_tiles[k].ext);
			work[k] = cells.size();
			edge[k] = edgeCells(m_tiles[k].ext, cells);
			for (const EvidenceCell& c : cells) m_empty_total += c.w;
		}
		std::stable_sort(order.begin(), order.end(),
			[&](size_t a, size_t b) { return edge[a] != edge[b] ? edge[a] > edge[b] : work[a] > work[b]; });
		return order;
	}

	/** Cells of `cells` (inside `r`) with a 4-neighbour inside r that is
	 * not a wall cell (the evidence map's distance to E there is not 0). */
	size_t edgeCells(const CellRect& r, const std::vector<EvidenceCell>& cells) const
	{
		auto open = [&](int x, int y) {
			return x >= r.x0 && y >= r.y0 && x < r.x1 && y < r.y1 && m_map.distanceToEvidence(x, y) > 0.5f;
		};
		size_t n = 0;
		for (const EvidenceCell& c : cells)
		{
			const int x = int(std::lround(c.u)), y = int(std::lround(c.v));
			n += open(x + 1, y) || open(x - 1, y) || open(x, y + 1) || open(x, y - 1);
		}
		return n;
	}

	/** Tile k, on a worker thread. */
	void evolve(size_t k, const std::atomic<bool>& stop)
	{
		const Tile& t = m_tiles[k];
		const CoverageProblem problem(m_map, m_map.cellsIn(t.ext), cp);
		OperatorContext oc;
		oc.width = m_map.gridWidth();
		oc.height = m_map.gridHeight();
		oc.hill_k = std::min(m_o.hill_k, 5);
		const EnhancedContext ctx{problem, fp, oc, t.ext};
		m_outcomes[k] = evolveTile(ctx, m_o, Rng::mix(m_o.seed ^ Rng::mix(k + 1)), stop);
		for (const Line& l : m_outcomes[k].best.program.lines)
			if (auto c = clipToCore(l, t.core)) m_lines[k].push_back(*c);
		m_generations += m_outcomes[k].generations;
		m_lines_done += m_lines[k].size();
		std::lock_guard<std::mutex> lock(m_mutex);
		m_improvement += m_outcomes[k].best.fitness - m_outcomes[k].initial_fitness;
	}

	Progress progressOf(const TileRunner::Status& s, Clock::time_point t0)
	{
		Progress p;
		p.generation = m_generations.load();
		p.elapsed_s = secondsSince(t0);
		{
			std::lock_guard<std::mutex> lock(m_mutex);
			p.best_fitness = m_empty_total + m_improvement;
		}
		p.best_lines = m_lines_done.load();
		p.fraction_done = double(s.done) / double(m_tiles.size());
		if (m_o.max_seconds > 0) p.fraction_done = std::max(p.fraction_done, std::min(1.0, p.elapsed_s / m_o.max_seconds));
		return p;
	}

	/** The watcher, on the calling thread: false stops the run. */
	bool watch(const TileRunner::Status& s, const ProgressCallback& progress, Clock::time_point t0, TraceRecorder& trace, End& end)
	{
		const Progress p = progressOf(s, t0);
		if (p.generation != m_last_traced)
		{
			// No population mean across tiles: the trace's mean is the best.
			trace.record({p.generation, p.elapsed_s, p.best_fitness, p.best_fitness});
			m_last_traced = p.generation;
		}
		if (progress && !progress(p))
		{
			end = End::Cancelled;
			return false;
		}
		if (m_o.max_seconds > 0 && p.elapsed_s >= m_o.max_seconds)
		{
			end = End::MaxSeconds;
			return false;
		}
		return true;
	}
};

StopReason stopReasonOf(TiledEvolution::End e)
{
	switch (e)
	{
		case TiledEvolution::End::Cancelled: return StopReason::Cancelled;
		case TiledEvolution::End::MaxSeconds: return StopReason::MaxSeconds;
		case TiledEvolution::End::Converged: break;
	}
	return StopReason::Converged;
}

/** When stitching stops: at max_seconds + 0.5 s (a run stopped by time gets
 * what is left of one extra second), or when `progress` cancels (SIGINT),
 * which sets `cancelled`. Runs that end well within max_seconds and are not
 * cancelled never stop early: their result does not depend on the machine. */
std::function<bool()> stitchStop(const Options& o, Clock::time_point t0, const ProgressCallback& progress,
								 const Progress& last, bool& cancelled)
{
	const double limit = o.max_seconds > 0 ? o.max_seconds + 0.5 : 0;
	return [limit, t0, &progress, p = Progress(last), &cancelled]() mutable {
		p.elapsed_s = secondsSince(t0);
		if (limit > 0 && p.elapsed_s >= limit) return true;
		cancelled = cancelled || (progress && !progress(p));
		return cancelled;
	};
}
}  // namespace

Result vectorizeEnhanced(const mrpt::maps::COccupancyGridMap2D& grid, const Options& o, const ProgressCallback& progress)
{
	const auto t0 = Clock::now();
	Result r;
	r.frame = GridFrame::FromGrid(grid);
	const EvidenceMap map(grid, o);
	if (map.cells().empty()) return Result::NothingToDo(r.frame, secondsSince(t0));
	r.timing.prepare_s = secondsSince(t0);
	TiledEvolution tiles(map, o, grid.getResolution());
	TraceRecorder trace(size_t(o.trace_max_points));
	const TiledEvolution::End end = tiles.run(progress, t0, trace);
	r.timing.evolve_s = secondsSince(t0) - r.timing.prepare_s;
	r.program = tiles.lines();
	// A cancelled run returns at once: its tiles' lines as they are.
	bool cancelled = end == TiledEvolution::End::Cancelled;
	if (!cancelled) r.program = stitch(map, tiles.cp, tiles.fp, r.program, stitchStop(o, t0, progress, tiles.last(), cancelled));
	r.timing.stitch_s = secondsSince(t0) - r.timing.prepare_s - r.timing.evolve_s;
	tiles.addCounts(r);
	r.segments = toSegments(r.program, r.frame);
	// After a time stop the exact score of every cell (0.5 s on a dense
	// 2000 x 2000 map) would overrun max_seconds + 1 s: the tiles' sum.
	r.best_fitness = end == TiledEvolution::End::MaxSeconds || cancelled
						 ? tiles.tilesFitness()
						 : CoverageProblem(map, map.cells(), tiles.cp).evaluate(r.program).fitness;
	r.elapsed_s = secondsSince(t0);
	r.stop_reason = cancelled ? StopReason::Cancelled : stopReasonOf(end);
	r.trace = trace.finish();
	return r;
}

}  // namespace mrpt_rpv
