// rpv_synth: quality against known walls (synthetic maps), the two figures of
// DESIGN.md "How we judge the output" that need a ground truth.
#pragma once

#include <mrpt/math/TSegment2D.h>

#include <cstddef>
#include <vector>

namespace mrpt::maps
{
class COccupancyGridMap2D;
}

namespace rpv_synth
{
/** Parameters of evaluateGroundTruth(). */
struct GtParams
{
	double tau_cells = 2.0;	 //!< distance tolerance, cells (Euclidean)
	double max_angle_deg = 5.0;	 //!< undirected angle tolerance
};

/** Definitions (lengths in cells of the grid, res = its resolution):
 * - every ground-truth segment of length L gets n = ceil(L / 0.5) + 1 sample
 *   points evenly spaced from end to end, each standing for L / n of its
 *   length (a zero-length segment: one point of weight 0);
 * - a sample is *recovered* if some predicted segment (finite, exact
 *   point-to-segment distance) lies within tau_cells of it AND the
 *   undirected angle between that predicted segment and the ground-truth
 *   segment is <= max_angle_deg (a zero-length prediction has no direction
 *   and only counts for the any-angle figure);
 * - length_recall = recovered weight / total weight (NaN without ground
 *   truth); length_recall_any_angle the same without the angle condition;
 * - segments_per_gt = number of predicted segments / number of ground-truth
 *   segments (NaN without ground truth). */
struct GtQuality
{
	double length_recall = 0;
	double length_recall_any_angle = 0;
	double segments_per_gt = 0;
	size_t n_gt = 0;
	double gt_length_m = 0;
};

GtQuality evaluateGroundTruth(
	const mrpt::maps::COccupancyGridMap2D& grid,
	const std::vector<mrpt::math::TSegment2D>& predicted,
	const std::vector<mrpt::math::TSegment2D>& ground_truth,
	const GtParams& params = {});

}  // namespace rpv_synth
