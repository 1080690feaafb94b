// rpv-bench-quality: the classical line extractors of PEERS.md, with its
// exact parameters, on the same occupied set O as the metrics.
#pragma once

#include <mrpt/math/TSegment2D.h>

#include <string>
#include <vector>

namespace mrpt::maps
{
class COccupancyGridMap2D;
}

namespace rpv_bench
{
/** The segments of one extractor and the wall-clock time it took from the
 * grid to the metric segments (O mask or image built, extraction,
 * conversion; no file I/O). */
struct PeerResult
{
	std::vector<mrpt::math::TSegment2D> segments;
	double elapsed_s = 0;
};

/** OpenCV HoughLinesP on O = {p_occ >= occupied_threshold}: rho 1 cell,
 * theta 1 deg, threshold 15, minLineLength 5 cells, maxLineGap 3 cells. */
PeerResult houghPeer(const mrpt::maps::COccupancyGridMap2D& grid, double occupied_threshold = 0.65);

/** Which image LSD sees. */
enum class LsdImage
{
	Mask,  //!< the O mask (PEERS.md's wording)
	Render	//!< grey = 255 (1 - p_occ) (what produced PEERS.md's numbers)
};

/** OpenCV cv::createLineSegmentDetector(LSD_REFINE_STD) with its defaults,
 * on the image padded by 8 replicated cells (results shifted back). */
PeerResult lsdPeer(
	const mrpt::maps::COccupancyGridMap2D& grid, LsdImage image = LsdImage::Mask,
	double occupied_threshold = 0.65);

}  // namespace rpv_bench
