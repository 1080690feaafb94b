// Map merging benchmark: pairs of grids with a known transform (overlapping
// halves of a simplemap, one of them moved; grid maps against moved copies),
// vectorized, aligned by mrpt_rpv::alignSegmentMaps and by MRPT's
// CGridMapAligner on the same grids, in the same run.
#include <mrpt/maps/CMultiMetricMap.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/poses/CPosePDFSOG.h>
#include <mrpt/random/RandomGenerators.h>
#include <mrpt/slam/CGridMapAligner.h>
#include <mrpt/system/filesystem.h>
#include <mrpt_rpv/io/map_loader.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>

#include "bench_util.h"
#include "benches.h"

namespace rpv_bench
{
using mrpt::maps::COccupancyGridMap2D;
using mrpt::math::TPose2D;
using mrpt::math::TSegment2D;

namespace
{
/** Two grids, their vector maps and the truth (pose of B in A). */
struct Pair
{
	std::string name;
	std::shared_ptr<COccupancyGridMap2D> a, b;
	std::vector<TSegment2D> segs_a, segs_b;
	TPose2D truth{0, 0, 0};
	bool overlapping = true;
	double vectorize_ms = 0;  //!< both maps
};

struct Methods
{
	MethodStats ours{"mrpt_rpv::alignSegmentMaps (vector maps)"};
	MethodStats plain{"CGridMapAligner (ModifiedRANSAC, plain grids)"};
	MethodStats multi{"CGridMapAligner (ModifiedRANSAC, grid + points, ICP-refined)"};
	std::vector<double> vectorize_ms;
	/** ours: accepted (confidence >= accept) among successes / failures. */
	size_t accepted_success = 0, accepted_failure = 0, skipped_aligner = 0;
	std::vector<double> conf_success, conf_failure;
};

struct NonOverlap
{
	size_t pairs = 0, ours_rejected = 0;
	std::vector<double> ours_conf, multi_goodness;
};

void finishPair(Pair& p)
{
	double ms_a = 0, ms_b = 0;
	p.segs_a = vectorizeDefault(*p.a, &ms_a);
	p.segs_b = vectorizeDefault(*p.b, &ms_b);
	p.vectorize_ms = ms_a + ms_b;
}

std::vector<Pair> halvesPairs(const MergeBenchConfig& c, mrpt_rpv::Rng& rng)
{
	std::vector<Pair> out;
	for (const auto& path : c.simplemaps)
	{
		const auto sm = loadSimpleMap(path);
		const size_t n = sm.size();
		const size_t end_a = size_t(std::lround(n * (0.5 + c.overlap / 2)));
		const size_t start_b = size_t(std::lround(n * (0.5 - c.overlap / 2)));
		auto grid_a = std::make_shared<COccupancyGridMap2D>(gridFromSimpleMap(keyframes(sm, 0, end_a)));
		for (int d = 0; d < c.halves_draws; d++)
		{
			Pair p;
			p.name = mrpt::system::extractFileName(path) + " halves #" + std::to_string(d);
			p.truth = randomTransform(rng, c.max_shift_m);
			// B's keyframes in B's frame: p_B = T^-1 (+) p_A.
			auto smb = keyframes(sm, start_b, n);
			smb.changeCoordinatesOrigin(-mrpt::poses::CPose3D(mrpt::poses::CPose2D(p.truth)));
			p.a = grid_a;
			p.b = std::make_shared<COccupancyGridMap2D>(gridFromSimpleMap(smb));
			finishPair(p);
			out.push_back(std::move(p));
		}
	}
	return out;
}

std::vector<Pair> copyPairs(const MergeBenchConfig& c, mrpt_rpv::Rng& rng)
{
	std::vector<Pair> out;
	std::set<std::string> seen;
	for (const auto& path : c.grid_maps)
	{
		if (!seen.insert(mrpt_rpv::io::mapName(path)).second) continue;  // a.yaml and a.gridmap.gz
		auto a = std::make_shared<COccupancyGridMap2D>(mrpt_rpv::io::loadMap(path).grid);
		for (int d = 0; d < c.copy_draws; d++)
		{
			Pair p;
			p.name = mrpt_rpv::io::mapName(path) + " copy #" + std::to_string(d);
			p.truth = randomTransform(rng, c.max_shift_m);
			p.a = a;
			p.b = std::make_shared<COccupancyGridMap2D>(transformedCopy(*a, p.truth));
			finishPair(p);
			out.push_back(std::move(p));
		}
	}
	return out;
}

bool success(const PoseError& e, const MergeBenchConfig& c) { return e.pos_m < c.ok_pos_m && e.ang_deg < c.ok_ang_deg; }

TPose2D meanOf(const mrpt::poses::CPosePDF& pdf)
{
	const auto m = pdf.getMeanVal();
	return {m.x(), m.y(), m.phi()};
}

/** CGridMapAligner on two plain grids (no result info: MRPT 2.5.8 crashes
 * copying it, see MRPT-NOTES.md 5). */
TPose2D alignPlain(const COccupancyGridMap2D& a, const COccupancyGridMap2D& b, uint64_t seed)
{
	mrpt::random::getRandomGenerator().randomize(uint32_t(seed));	// its RANSAC draws from the global one
	mrpt::slam::CGridMapAligner al;
	al.setMinLoggingLevel(mrpt::system::LVL_ERROR);
	return meanOf(*al.Align(&a, &b, mrpt::poses::CPose2D()));
}

mrpt::maps::CMultiMetricMap gridAndPoints(const COccupancyGridMap2D& g)
{
	mrpt::maps::CMultiMetricMap mm;
	auto grid = std::make_shared<COccupancyGridMap2D>(g);
	auto pts = mrpt::maps::CSimplePointsMap::Create();
	g.getAsPointCloud(*pts);
	mm.maps.push_back(grid);
	mm.maps.push_back(pts);
	return mm;
}

/** CGridMapAligner on multimaps grid + points (ICP-refined modes). */
TPose2D alignMulti(const COccupancyGridMap2D& a, const COccupancyGridMap2D& b, uint64_t seed, double* goodness)
{
	mrpt::random::getRandomGenerator().randomize(uint32_t(seed));
	const auto ma = gridAndPoints(a), mb = gridAndPoints(b);
	mrpt::slam::CGridMapAligner al;
	al.setMinLoggingLevel(mrpt::system::LVL_ERROR);
	mrpt::slam::CGridMapAligner::TReturnInfo info;
	const auto pdf = al.Align(&ma, &mb, mrpt::poses::CPose2D(), info);
	if (goodness) *goodness = info.goodness;
	return meanOf(*pdf);
}

void picture(const MergeBenchConfig& c, const Pair& p, const TPose2D& est, const std::string& tag)
{
	if (c.picture_dir.empty()) return;
	std::string name = tag + "_" + p.name;
	for (auto& ch : name)
		if (ch == ' ' || ch == '#') ch = '_';
	savePicture(c.picture_dir + "/" + name + ".png",
		{{p.segs_a, {}, 0, 0, 0, 2}, {mrpt_rpv::transformSegments(p.segs_b, est), {}, 220, 0, 0, 1}}, 10);
}

void benchPair(const MergeBenchConfig& c, const Pair& p, const std::vector<Methods*>& into, std::ostream& log)
{
	Stopwatch t0;
	const auto r = mrpt_rpv::alignSegmentMaps(p.segs_a, p.segs_b, c.merge);
	const double t_ours = t0.ms();
	const auto e = poseError(r.pose, p.truth);
	const bool ok = success(e, c);
	for (Methods* m : into)
	{
		m->ours.add(e, t_ours, ok);
		m->vectorize_ms.push_back(p.vectorize_ms);
		(ok ? m->conf_success : m->conf_failure).push_back(r.confidence);
		(ok ? m->accepted_success : m->accepted_failure) += r.overlap ? 1 : 0;
	}
	picture(c, p, r.pose, "ours");
	char buf[400];
	std::snprintf(buf, sizeof(buf), "  %-28s ours %7.3f m %7.3f deg conf %.2f (inl A %.2f B %.2f, %.1f m, amb %.2f, margin %.1f m, X %.3f/m) %6.1f ms",
		p.name.c_str(), e.pos_m, e.ang_deg, r.confidence, r.inlier_ratio_a, r.inlier_ratio_b, r.matched_length_m,
		r.ambiguity, r.margin_length_m, r.crossing_rate, t_ours);
	log << buf;
	const double cells = double(p.a->getSizeX()) * p.a->getSizeY() + double(p.b->getSizeX()) * p.b->getSizeY();
	if (c.max_aligner_cells > 0 && cells > c.max_aligner_cells)
	{
		for (Methods* m : into) m->skipped_aligner++;
		log << " | CGridMapAligner skipped (" << cells << " cells)\n";
		return;
	}
	Stopwatch t1;
	const TPose2D pp = alignPlain(*p.a, *p.b, c.seed);
	const double t_plain = t1.ms();
	Stopwatch t2;
	const TPose2D pm = alignMulti(*p.a, *p.b, c.seed, nullptr);
	const double t_multi = t2.ms();
	const auto ep = poseError(pp, p.truth), em = poseError(pm, p.truth);
	for (Methods* m : into)
	{
		m->plain.add(ep, t_plain, success(ep, c));
		m->multi.add(em, t_multi, success(em, c));
	}
	std::snprintf(buf, sizeof(buf), " | plain %7.3f m %7.3f deg %7.1f ms | multi %7.3f m %7.3f deg %7.1f ms\n",
		ep.pos_m, ep.ang_deg, t_plain, em.pos_m, em.ang_deg, t_multi);
	log << buf;
}

void table(std::ostream& md, const std::string& title, const Methods& m)
{
	md << "\n### " << title << "\n\n"
	   << MethodStats::header() << "\n"
	   << m.ours.row() << "\n"
	   << m.plain.row() << "\n"
	   << m.multi.row() << "\n\n"
	   << "ours: median vectorization of both maps " << median(m.vectorize_ms) << " ms (not in the times above); "
	   << "median confidence " << median(m.conf_success) << " on successes, " << median(m.conf_failure)
	   << " on failures; accepted (confidence >= " << "accept_confidence) " << m.accepted_success << " successes and "
	   << m.accepted_failure << " failures.";
	if (m.skipped_aligner) md << " CGridMapAligner skipped on " << m.skipped_aligner << " large pairs.";
	md << "\n";
}

void nonOverlap(const MergeBenchConfig& c, const std::vector<Pair>& copies, std::ostream& md)
{
	NonOverlap no;
	std::ostringstream lines;
	for (size_t i = 0; i + 1 < copies.size(); i++)
	{
		const Pair& a = copies[i];
		const Pair& b = copies[i + 1];
		if (a.a == b.a) continue;  // two copies of the same map
		const auto r = mrpt_rpv::alignSegmentMaps(a.segs_a, b.segs_b, c.merge);
		no.pairs++;
		no.ours_rejected += r.overlap ? 0 : 1;
		no.ours_conf.push_back(r.confidence);
		lines << "| " << a.name.substr(0, a.name.find(" copy")) << " vs " << b.name.substr(0, b.name.find(" copy"))
			  << " | " << r.confidence << " | " << (r.overlap ? "accepted" : "rejected") << " |\n";
		std::cerr << "  non-overlap " << a.name << " / " << b.name << ": " << r.summary() << "\n";
	}
	md << "\n### Non-overlapping pairs (each grid map vs the next one's copy)\n\n"
	   << "ours rejected " << no.ours_rejected << " of " << no.pairs << " (confidence < accept_confidence "
	   << c.merge.accept_confidence << "); median confidence " << median(no.ours_conf) << ".\n\n"
	   << "| pair | confidence | verdict |\n|---|---:|---|\n"
	   << lines.str();
}
}  // namespace

void runMergeBench(const MergeBenchConfig& c, std::ostream& md)
{
	md << "\n## Map merging (success: < " << 100 * c.ok_pos_m << " cm and < " << c.ok_ang_deg
	   << " deg; random rotation in [-180, 180) deg, shift up to " << c.max_shift_m << " m; seed " << c.seed << ")\n";
	mrpt_rpv::Rng rng(c.seed);
	Methods halves, copies, all;
	std::cerr << "building the halves...\n";
	const auto hp = halvesPairs(c, rng);
	for (const auto& p : hp)
	{
		benchPair(c, p, {&halves, &all}, std::cerr);
	}
	std::cerr << "building the copies...\n";
	const auto cp = copyPairs(c, rng);
	for (const auto& p : cp) benchPair(c, p, {&copies, &all}, std::cerr);
	table(md, "Overlapping halves of the simplemaps", halves);
	table(md, "Grid maps vs moved copies of themselves", copies);
	table(md, "All overlapping pairs", all);
	if (c.non_overlap) nonOverlap(c, cp, md);
}

}  // namespace rpv_bench
