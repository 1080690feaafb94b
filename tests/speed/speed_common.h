// Helpers shared by the speed benchmarks.
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TSegment2D.h>

#include <string>
#include <vector>

namespace rpv_speed
{
/** A bundled map (share/maps) or, if not there, one of the development set
 * (../shared/maps). Throws if neither exists. */
mrpt::maps::COccupancyGridMap2D loadNamedMap(const std::string& name);

/** `g` repeated nx x ny times (a bigger map with the same content). */
mrpt::maps::COccupancyGridMap2D tiled(const mrpt::maps::COccupancyGridMap2D& g, int nx, int ny);

/** OpenCV HoughLinesP on O = {p_occ >= 0.65} with the parameters of
 * docs/PEERS.md (rho 1, theta 1 deg, threshold 15, min length 5, max gap 3
 * cells), from the grid to metric segments. */
std::vector<mrpt::math::TSegment2D> houghSegments(const mrpt::maps::COccupancyGridMap2D& g);

/** Cells with p_occ >= 0.65. */
size_t occupiedCells(const mrpt::maps::COccupancyGridMap2D& g);

/** Peak resident set size of this process so far, MB. */
double peakRssMB();

/** Wall-clock seconds of f(), the minimum over `repeat` runs. */
template <typename F>
double timeMin(int repeat, F&& f);

}  // namespace rpv_speed

#include <chrono>
template <typename F>
double rpv_speed::timeMin(int repeat, F&& f)
{
	double best = 1e300;
	for (int i = 0; i < repeat; i++)
	{
		const auto t0 = std::chrono::steady_clock::now();
		f();
		best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
	}
	return best;
}
