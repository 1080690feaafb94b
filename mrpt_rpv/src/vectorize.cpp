// The driver: the paper's algorithm Vectorize(Image, Threshold) of section 5.
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt_rpv/distance.h>
#include <mrpt_rpv/enhanced.h>
#include <mrpt_rpv/evolution.h>
#include <mrpt_rpv/vectorize.h>

#include "trace.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

namespace mrpt_rpv
{
namespace
{
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0)
{
	return std::chrono::duration<double>(Clock::now() - t0).count();
}

/** Enhanced mode: a worker holds tile_population + tile_selection States
 * with a few numbers per cell of its tile: refuse what cannot fit before
 * allocating it (std::invalid_argument naming the key). */
void checkTileMemory(const mrpt::maps::COccupancyGridMap2D& grid, const Options& o)
{
	const auto side = uint64_t(o.tile_size) + 2 * uint64_t(o.tile_margin);
	const uint64_t cells = std::min<uint64_t>(side, grid.getSizeX()) * std::min<uint64_t>(side, grid.getSizeY());
	const uint64_t states = uint64_t(o.tile_population + o.tile_selection) * cells;
	if (states > uint64_t(kMaxTileCellStates))
		throw std::invalid_argument("tile_population: (tile_population + tile_selection) x " + std::to_string(cells) +
									" cells of a tile = " + std::to_string(states) +
									" cell states would not fit in memory (at most " +
									std::to_string(kMaxTileCellStates) + "; lower tile_population or tile_size)");
}

double fractionDone(const Options& o, int64_t gen, double t)
{
	double f = 0;
	if (o.max_generations > 0) f = std::max(f, double(gen) / double(o.max_generations));
	if (o.max_seconds > 0) f = std::max(f, t / o.max_seconds);
	return std::min(f, 1.0);
}
}  // namespace

Result vectorize(
	const mrpt::maps::COccupancyGridMap2D& grid, const Options& options,
	const ProgressCallback& progress)
{
	options.validate();
	if (options.mode == Mode::Enhanced)
	{
		checkTileMemory(grid, options);
		return vectorizeEnhanced(grid, options, progress);
	}
	const auto t0 = Clock::now();
	Result r;
	r.frame = GridFrame::FromGrid(grid);
	const Evidence evidence = evidenceFor(grid, options);
	const bool any_occupied = std::any_of(
		evidence.occ.begin(), evidence.occ.end(), [](float w) { return w > 0; });
	if (!any_occupied)
	{
		// No wall evidence: the empty Program is optimal for any fitness here.
		r.stop_reason = StopReason::NothingToDo;
		r.elapsed_s = secondsSince(t0);
		r.trace.push_back({0, r.elapsed_s, 0, 0});
		return r;
	}
	const PictureDistance pd(evidence, options.faint_offset, options.unknown_draw_weight);
	r.timing.prepare_s = secondsSince(t0);
	PaperEvolution evo(pd, options);
	evo.createInitialPopulation();

	TraceRecorder trace(size_t(options.trace_max_points));
	trace.record({0, secondsSince(t0), evo.best().fitness, evo.meanFitness()});
	int64_t gen = 0, last_improvement = 0;
	double best_f = evo.best().fitness;
	for (;;)
	{
		// Stop rules, checked before each generation.
		const double t = secondsSince(t0);
		if (options.fitness_threshold > 0 && best_f < options.fitness_threshold)
		{
			r.stop_reason = StopReason::FitnessThreshold;
			break;
		}
		if (options.max_generations > 0 && gen >= options.max_generations)
		{
			r.stop_reason = StopReason::MaxGenerations;
			break;
		}
		if (options.max_seconds > 0 && t >= options.max_seconds)
		{
			r.stop_reason = StopReason::MaxSeconds;
			break;
		}
		if (options.stagnation_generations > 0 &&
			gen - last_improvement >= options.stagnation_generations)
		{
			r.stop_reason = StopReason::Stagnation;
			break;
		}
		evo.generation(++gen);
		if (evo.best().fitness < best_f)
		{
			best_f = evo.best().fitness;
			last_improvement = gen;
		}
		const double t_now = secondsSince(t0);
		trace.record({gen, t_now, best_f, evo.meanFitness()});
		if (progress)
		{
			Progress p;
			p.generation = gen;
			p.best_fitness = best_f;
			p.elapsed_s = t_now;
			p.best_lines = evo.best().program.size();
			p.fraction_done = fractionDone(options, gen, t_now);
			if (!progress(p))
			{
				r.stop_reason = StopReason::Cancelled;
				break;
			}
		}
	}
	r.program = evo.best().program;
	r.segments = toSegments(r.program, r.frame);
	r.best_fitness = evo.best().fitness;
	r.generations = gen;
	r.evaluations = evo.evaluations();
	r.elapsed_s = secondsSince(t0);
	r.timing.evolve_s = r.elapsed_s - r.timing.prepare_s;
	r.trace = trace.finish();
	return r;
}

}  // namespace mrpt_rpv
