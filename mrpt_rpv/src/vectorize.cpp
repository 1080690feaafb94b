// The driver: the paper's algorithm Vectorize(Image, Threshold) of section 5.
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt_rpv/distance.h>
#include <mrpt_rpv/enhanced.h>
#include <mrpt_rpv/operators.h>
#include <mrpt_rpv/selection.h>
#include <mrpt_rpv/vectorize.h>

#include "trace.h"

#include <algorithm>
#include <chrono>
#include <numeric>

namespace mrpt_rpv
{
namespace
{
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0)
{
	return std::chrono::duration<double>(Clock::now() - t0).count();
}

/** The population and the paper's operators on it, for one fitness. */
class Evolution
{
   public:
	Evolution(const PictureDistance& pd, const Options& o) : m_pd(pd), m_opt(o), m_rng(o.seed)
	{
		m_ctx.width = pd.width();
		m_ctx.height = pd.height();
		m_ctx.thickness = float(o.line_thickness);
		m_ctx.hill_k = o.hill_k;
		m_ctx.hill_range = o.hill_range;
	}

	/** F = D + line_penalty * len (section 3). */
	double fitness(const Program& p)
	{
		m_evaluations++;
		return m_pd.evaluate(p, m_scratch).total() + m_opt.line_penalty * double(p.size());
	}

	/** Step 1: population_size Programs of [init_min, init_max] random lines. */
	void createInitialPopulation()
	{
		m_pop.clear();
		for (int i = 0; i < m_opt.population_size; i++)
		{
			Rng rng = Rng::Stream(m_opt.seed, 0, uint64_t(i));
			Individual ind;
			const int n = rng.uniformInt(m_opt.init_min_lines, m_opt.init_max_lines);
			for (int k = 0; k < n; k++) ind.program.lines.push_back(randomLine(m_ctx, rng));
			ind.fitness = fitness(ind.program);
			m_pop.push_back(std::move(ind));
		}
		saveBest();
	}

	/** Steps 3-7: selection, evolve, add, remove, save best. */
	void generation(int64_t gen)
	{
		std::vector<double> f(m_pop.size());
		for (size_t i = 0; i < f.size(); i++) f[i] = m_pop[i].fitness;
		const std::vector<size_t> selection =
			rouletteSelect(f, size_t(m_opt.selection_size), m_rng);
		const Operator op = drawOperator(
			{m_opt.p_add, m_opt.p_delete, m_opt.p_concat, m_opt.p_hill}, m_rng);
		std::vector<Individual> children = evolve(selection, op, gen);
		const size_t added = children.size();
		for (auto& c : children) m_pop.push_back(std::move(c));
		inverseRouletteRemove(m_pop, added, m_rng);
		saveBest();
	}

	const Individual& best() const { return m_best; }
	double meanFitness() const
	{
		double s = 0;
		for (const auto& i : m_pop) s += i.fitness;
		return m_pop.empty() ? 0 : s / double(m_pop.size());
	}
	int64_t evaluations() const { return m_evaluations; }

   private:
	/** Evolve(Selection): one operator for the whole selection; children get
	 * their own random streams (seed, generation, child). */
	std::vector<Individual> evolve(
		const std::vector<size_t>& sel, Operator op, int64_t gen)
	{
		std::vector<Individual> out;
		const size_t step = op == Operator::Concat ? 2 : 1;
		for (size_t j = 0; j + step <= sel.size(); j += step)
		{
			const Individual& parent = m_pop[sel[j]];
			Rng rng = Rng::Stream(m_opt.seed, uint64_t(gen), j);
			Individual child;
			switch (op)
			{
				case Operator::Add:
					child.program = addRandomLine(parent.program, m_ctx, rng);
					break;
				case Operator::Delete:
					if (parent.program.empty()) continue;
					child.program = deleteRandomLine(parent.program, rng);
					break;
				case Operator::Concat:
					child.program = concatenate(parent.program, m_pop[sel[j + 1]].program);
					break;
				case Operator::Hill:
					if (parent.program.empty()) continue;
					child.program = hillClimb(parent.program, m_ctx, rng,
						[this](const Program& p) { return fitness(p); }, &child.fitness);
					out.push_back(std::move(child));
					continue;
			}
			child.fitness = fitness(child.program);
			out.push_back(std::move(child));
		}
		return out;
	}

	void saveBest()
	{
		const Individual& b = m_pop[bestIndex(m_pop)];
		if (!m_has_best || b.fitness < m_best.fitness)
		{
			m_best = b;
			m_has_best = true;
		}
	}

	const PictureDistance& m_pd;
	const Options& m_opt;
	Rng m_rng;
	OperatorContext m_ctx;
	DistanceScratch m_scratch;
	Population m_pop;
	Individual m_best;
	bool m_has_best = false;
	int64_t m_evaluations = 0;
};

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
	if (options.mode == Mode::Enhanced) return vectorizeEnhanced(grid, options, progress);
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
	Evolution evo(pd, options);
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
	r.trace = trace.finish();
	return r;
}

}  // namespace mrpt_rpv
