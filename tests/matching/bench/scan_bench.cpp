// Scan matching benchmark: stored keyframe poses perturbed, re-aligned by our
// point-to-segment matcher (vector map) and MRPT's CICP (occupancy grid, and
// the vector map sampled as points), in the same run.
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3DPDF.h>
#include <mrpt/slam/CICP.h>
#include <mrpt/system/filesystem.h>

#include <cmath>
#include <iostream>

#include <mrpt_rpv/maps/CSegmentMap.h>

#include "bench_util.h"
#include "benches.h"

namespace rpv_bench
{
using mrpt::math::TPose2D;

namespace
{
struct Keyframe
{
	TPose2D pose;
	mrpt::obs::CObservation2DRangeScan::Ptr scan;
};

std::vector<Keyframe> scansOf(const mrpt::maps::CSimpleMap& sm)
{
	std::vector<Keyframe> out;
	for (size_t i = 0; i < sm.size(); i++)
	{
		auto [pdf, sf] = sm.get(i);
		auto scan = sf->getObservationByClass<mrpt::obs::CObservation2DRangeScan>();
		if (!scan) continue;
		const auto p = pdf->getMeanVal();
		out.push_back({{p.x(), p.y(), p.yaw()}, scan});
	}
	return out;
}

TPose2D perturb(const TPose2D& p, mrpt_rpv::Rng& rng, const ScanBenchConfig& c)
{
	const double r = c.max_shift_m * std::sqrt(rng.uniform01()), a = rng.uniform(-M_PI, M_PI);
	const double dphi = mrpt::DEG2RAD(rng.uniform(-c.max_rot_deg, c.max_rot_deg));
	return {p.x + r * std::cos(a), p.y + r * std::sin(a), p.phi + dphi};
}

/** Our matcher, CICP vs grid, CICP vs sampled segments. */
struct Methods
{
	MethodStats ours{"mrpt_rpv::matchScan vs vector map"};
	MethodStats icp_grid{"CICP (MRPT defaults) vs occupancy grid"};
	MethodStats icp_pts{"CICP (MRPT defaults) vs toPointsMap(segments, 0.05)"};
	MethodStats icp_seg{"CICP (MRPT defaults) vs CSegmentMap(segments)"};
	/** Our results flagged ok() and those of them that succeeded. */
	size_t ours_ok = 0, ours_ok_success = 0, ours_degenerate = 0;
};

bool success(const PoseError& e, const ScanBenchConfig& c) { return e.pos_m < c.ok_pos_m && e.ang_deg < c.ok_ang_deg; }

TPose2D runCicp(mrpt::slam::CICP& icp, const mrpt::maps::CMetricMap& m1,
	const mrpt::obs::CObservation2DRangeScan& scan, const TPose2D& guess)
{
	mrpt::maps::CSimplePointsMap m2;
	m2.insertObservation(scan);
	const auto pdf = icp.Align(&m1, &m2, mrpt::poses::CPose2D(guess));
	const auto m = pdf->getMeanVal();
	return {m.x(), m.y(), m.phi()};
}

void benchMap(const std::string& path, const ScanBenchConfig& c, Methods& all, std::ostream& md)
{
	const auto sm = loadSimpleMap(path);
	const auto grid = gridFromSimpleMap(sm);
	double vec_ms = 0;
	const auto segs = vectorizeDefault(grid, &vec_ms);
	const auto pts_map = mrpt_rpv::toPointsMap(segs, 0.05);
	const mrpt_rpv::CSegmentMap seg_map(segs);
	const mrpt_rpv::SegmentIndex index(segs, c.match);
	const auto kfs = scansOf(sm);
	std::cerr << path << ": " << kfs.size() << " scans, grid " << grid.getSizeX() << "x" << grid.getSizeY() << ", "
			  << segs.size() << " segments (vectorized in " << vec_ms << " ms)\n";
	mrpt::slam::CICP icp;
	icp.setMinLoggingLevel(mrpt::system::LVL_ERROR);
	Methods m;
	mrpt_rpv::Rng rng(c.seed);
	for (size_t k = 0; k < kfs.size(); k++)
		for (int d = 0; d < c.draws; d++)
		{
			const TPose2D guess = perturb(kfs[k].pose, rng, c);
			Stopwatch t0;
			const auto r = mrpt_rpv::matchScan(index, *kfs[k].scan, guess, c.match);
			const double t_ours = t0.ms();
			Stopwatch t1;
			const TPose2D p_grid = runCicp(icp, grid, *kfs[k].scan, guess);
			const double t_grid = t1.ms();
			Stopwatch t2;
			const TPose2D p_pts = runCicp(icp, *pts_map, *kfs[k].scan, guess);
			const double t_pts = t2.ms();
			Stopwatch t3;
			const TPose2D p_seg = runCicp(icp, seg_map, *kfs[k].scan, guess);
			const double t_seg = t3.ms();
			const auto e = poseError(r.pose, kfs[k].pose);
			for (Methods* dst : {&m, &all})
			{
				dst->ours.add(e, t_ours, success(e, c));
				dst->icp_grid.add(poseError(p_grid, kfs[k].pose), t_grid, success(poseError(p_grid, kfs[k].pose), c));
				dst->icp_pts.add(poseError(p_pts, kfs[k].pose), t_pts, success(poseError(p_pts, kfs[k].pose), c));
				dst->icp_seg.add(poseError(p_seg, kfs[k].pose), t_seg, success(poseError(p_seg, kfs[k].pose), c));
				dst->ours_ok += r.ok() ? 1 : 0;
				dst->ours_ok_success += r.ok() && success(e, c) ? 1 : 0;
				dst->ours_degenerate += r.degeneracy.degenerate ? 1 : 0;
			}
			if (!c.picture_dir.empty() && d == 0 && k % 25 == 0)
			{
				const auto pts = mrpt_rpv::scanPoints(*kfs[k].scan, c.match);
				auto moved = [&](const TPose2D& p) {
					std::vector<mrpt::math::TPoint2D> out;
					for (const auto& q : pts) out.push_back(p.composePoint(q));
					return out;
				};
				savePicture(c.picture_dir + "/scan_" + mrpt::system::extractFileName(path) + "_" + std::to_string(k) + ".png",
					{{segs, {}, 0, 0, 0, 1}, {{}, moved(guess), 230, 140, 0, 1}, {{}, moved(r.pose), 220, 0, 0, 1}});
			}
		}
	md << "\n### " << mrpt::system::extractFileName(path) << " (" << kfs.size() << " scans x " << c.draws
	   << " draws, " << segs.size() << " segments)\n\n"
	   << MethodStats::header() << "\n"
	   << m.ours.row() << "\n"
	   << m.icp_grid.row() << "\n"
	   << m.icp_pts.row() << "\n"
	   << m.icp_seg.row() << "\n\n"
	   << "ours: " << m.ours_ok << " results ok() (" << m.ours_ok_success << " of them successes), "
	   << m.ours_degenerate << " flagged degenerate.\n";
}
}  // namespace

void runScanBench(const ScanBenchConfig& c, std::ostream& md)
{
	md << "## Scan matching (draws " << c.draws << ", seed " << c.seed << ", up to " << c.max_shift_m << " m and "
	   << c.max_rot_deg << " deg; success: < " << 100 * c.ok_pos_m << " cm and < " << c.ok_ang_deg << " deg)\n";
	Methods all;
	for (const auto& p : c.simplemaps) benchMap(p, c, all, md);
	md << "\n### all maps\n\n"
	   << MethodStats::header() << "\n"
	   << all.ours.row() << "\n"
	   << all.icp_grid.row() << "\n"
	   << all.icp_pts.row() << "\n"
	   << all.icp_seg.row() << "\n\n"
	   << "ours: " << all.ours_ok << " results ok() (" << all.ours_ok_success << " of them successes), "
	   << all.ours_degenerate << " flagged degenerate.\n";
}

}  // namespace rpv_bench
