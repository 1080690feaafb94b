#include "bench_util.h"

#include <mrpt/core/bits_math.h>
#include <mrpt/math/wrap2pi.h>
#include <mrpt/system/filesystem.h>
#include <mrpt_rpv/vectorize.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

namespace rpv_bench
{
double median(std::vector<double> v)
{
	if (v.empty()) return std::nan("");
	const size_t m = v.size() / 2;
	std::nth_element(v.begin(), v.begin() + long(m), v.end());
	if (v.size() % 2) return v[m];
	const double hi = v[m];
	return 0.5 * (hi + *std::max_element(v.begin(), v.begin() + long(m)));
}

double mean(const std::vector<double>& v)
{
	return v.empty() ? std::nan("") : std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
}

PoseError poseError(const mrpt::math::TPose2D& est, const mrpt::math::TPose2D& truth)
{
	return {std::hypot(est.x - truth.x, est.y - truth.y),
		std::abs(mrpt::RAD2DEG(mrpt::math::wrapToPi(est.phi - truth.phi)))};
}

void MethodStats::add(const PoseError& e, double ms, bool success)
{
	pos_m.push_back(e.pos_m), ang_deg.push_back(e.ang_deg), time_ms.push_back(ms);
	trials++;
	successes += success ? 1 : 0;
}

std::string MethodStats::header()
{
	return "| method | trials | success | median error (cm) | median error (deg) | gross errors | median time (ms) | mean time (ms) |\n"
		   "|---|---:|---:|---:|---:|---:|---:|---:|";
}

std::string MethodStats::row() const
{
	size_t gross = 0;
	for (size_t i = 0; i < pos_m.size(); i++) gross += pos_m[i] > kGrossPos || ang_deg[i] > kGrossDeg ? 1 : 0;
	char buf[300];
	std::snprintf(buf, sizeof(buf), "| %s | %zu | %.1f %% | %.2f | %.3f | %.1f %% | %.3f | %.3f |", name.c_str(),
		trials, trials ? 100.0 * double(successes) / double(trials) : 0.0, 100 * median(pos_m), median(ang_deg),
		trials ? 100.0 * double(gross) / double(trials) : 0.0, median(time_ms), mean(time_ms));
	return buf;
}

mrpt::maps::COccupancyGridMap2D gridFromSimpleMap(const mrpt::maps::CSimpleMap& sm, double res)
{
	mrpt::maps::COccupancyGridMap2D g(-10, 10, -10, 10, float(res));
	g.loadFromSimpleMap(sm);
	return g;
}

mrpt::maps::CSimpleMap loadSimpleMap(const std::string& path)
{
	mrpt::maps::CSimpleMap sm;
	if (!mrpt::system::fileExists(path) || !sm.loadFromFile(path))
		throw std::runtime_error(path + ": cannot load the simplemap");
	return sm;
}

mrpt::maps::CSimpleMap keyframes(const mrpt::maps::CSimpleMap& sm, size_t first, size_t last)
{
	mrpt::maps::CSimpleMap out;
	for (size_t i = first; i < last && i < sm.size(); i++)
	{
		const auto [pose, sf] = sm.get(i);
		out.insert(*pose, *sf);  // deep copy of the pose: callers move them
	}
	return out;
}

mrpt::math::TPose2D randomTransform(mrpt_rpv::Rng& rng, double max_shift)
{
	const double x = rng.uniform(-max_shift, max_shift), y = rng.uniform(-max_shift, max_shift);
	return {x, y, rng.uniform(-M_PI, M_PI)};
}

namespace
{
/** Free probability at metric p, bilinear between cell centres. */
double bilinear(const mrpt::maps::COccupancyGridMap2D& a, double x, double y)
{
	const double res = a.getResolution();
	const double u = (x - a.getXMin()) / res - 0.5, v = (y - a.getYMin()) / res - 0.5;
	const int u0 = int(std::floor(u)), v0 = int(std::floor(v));
	const double fu = u - u0, fv = v - v0;
	auto cell = [&](int cx, int cy) {
		if (cx < 0 || cy < 0 || cx >= int(a.getSizeX()) || cy >= int(a.getSizeY())) return 0.5;
		return double(a.getCell(cx, cy));
	};
	return (1 - fu) * (1 - fv) * cell(u0, v0) + fu * (1 - fv) * cell(u0 + 1, v0) +
		   (1 - fu) * fv * cell(u0, v0 + 1) + fu * fv * cell(u0 + 1, v0 + 1);
}
}  // namespace

mrpt::maps::COccupancyGridMap2D transformedCopy(
	const mrpt::maps::COccupancyGridMap2D& a, const mrpt::math::TPose2D& T)
{
	// A's corners in B's frame: p_B = T^-1 (+) p_A.
	const double c = std::cos(T.phi), s = std::sin(T.phi);
	double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
	for (double x : {double(a.getXMin()), double(a.getXMax())})
		for (double y : {double(a.getYMin()), double(a.getYMax())})
		{
			const double dx = x - T.x, dy = y - T.y;
			const double bx = c * dx + s * dy, by = -s * dx + c * dy;
			x0 = std::min(x0, bx), y0 = std::min(y0, by), x1 = std::max(x1, bx), y1 = std::max(y1, by);
		}
	const float res = a.getResolution();
	mrpt::maps::COccupancyGridMap2D b(float(x0), float(x1), float(y0), float(y1), res);
	for (unsigned cy = 0; cy < b.getSizeY(); cy++)
		for (unsigned cx = 0; cx < b.getSizeX(); cx++)
		{
			const double bx = b.idx2x(cx), by = b.idx2y(cy);
			const double ax = T.x + c * bx - s * by, ay = T.y + s * bx + c * by;
			b.setCell(int(cx), int(cy), float(bilinear(a, ax, ay)));
		}
	return b;
}

std::vector<mrpt::math::TSegment2D> vectorizeDefault(const mrpt::maps::COccupancyGridMap2D& g, double* ms)
{
	Stopwatch sw;
	auto r = mrpt_rpv::vectorize(g, mrpt_rpv::Options());
	if (ms) *ms = sw.ms();
	return r.segments;
}

}  // namespace rpv_bench

#include <mrpt/img/CImage.h>

namespace rpv_bench
{
void savePicture(const std::string& path, const std::vector<Layer>& layers, double k)
{
	double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
	auto grow = [&](const mrpt::math::TPoint2D& p) {
		x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
	};
	for (const auto& l : layers)
	{
		for (const auto& s : l.segments) grow(s.point1), grow(s.point2);
		for (const auto& p : l.points) grow(p);
	}
	if (x0 > x1) return;
	k = std::min(k, 2000.0 / std::max(x1 - x0, y1 - y0));
	const int W = int((x1 - x0) * k) + 21, H = int((y1 - y0) * k) + 21;
	mrpt::img::CImage im(W, H, mrpt::img::CH_RGB);
	im.filledRectangle(0, 0, W - 1, H - 1, mrpt::img::TColor(255, 255, 255));
	auto px = [&](const mrpt::math::TPoint2D& p) {
		return std::pair<int, int>{int((p.x - x0) * k) + 10, H - 11 - int((p.y - y0) * k)};
	};
	for (const auto& l : layers)
	{
		const mrpt::img::TColor col(l.r, l.g, l.b);
		for (const auto& s : l.segments)
		{
			const auto [u0, v0] = px(s.point1);
			const auto [u1, v1] = px(s.point2);
			im.line(u0, v0, u1, v1, col, unsigned(l.width));
		}
		for (const auto& p : l.points)
		{
			const auto [u, v] = px(p);
			im.filledRectangle(u - l.width, v - l.width, u + l.width, v + l.width, col);
		}
	}
	im.saveToFile(path);
}
}  // namespace rpv_bench
