#include "gt_metrics.h"

#include <mrpt/maps/COccupancyGridMap2D.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rpv_synth
{
using mrpt::math::TPoint2D;
using mrpt::math::TSegment2D;

namespace
{
constexpr double kPi = 3.14159265358979323846;

/** Undirected angle between two directions, radians in [0, pi/2]. */
double undirectedAngle(const TPoint2D& d1, const TPoint2D& d2)
{
	double a = std::abs(std::atan2(d1.x * d2.y - d1.y * d2.x, d1.x * d2.x + d1.y * d2.y));
	return a > kPi / 2 ? kPi - a : a;
}

double sqDistToSegment(const TPoint2D& p, const TPoint2D& a, const TPoint2D& b)
{
	const TPoint2D d = b - a;
	const double L2 = d.sqrNorm();
	double t = L2 > 0 ? ((p.x - a.x) * d.x + (p.y - a.y) * d.y) / L2 : 0.0;
	t = std::clamp(t, 0.0, 1.0);
	return (a + d * t - p).sqrNorm();
}

/** Square buckets (metres) listing the segments within `reach` of them. */
class Buckets
{
   public:
	Buckets(const std::vector<TSegment2D>& segs, double size, double reach) : m_size(size)
	{
		double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
		for (const auto& s : segs)
			for (const TPoint2D& p : {s.point1, s.point2})
			{
				x0 = std::min(x0, p.x), y0 = std::min(y0, p.y);
				x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
			}
		if (segs.empty()) x0 = y0 = x1 = y1 = 0;
		m_x0 = x0 - reach, m_y0 = y0 - reach;
		m_nx = int((x1 + reach - m_x0) / size) + 1;
		m_ny = int((y1 + reach - m_y0) / size) + 1;
		m_cells.resize(size_t(m_nx) * size_t(m_ny));
		for (size_t id = 0; id < segs.size(); id++)
		{
			const auto& s = segs[id];
			const int bx0 = col(std::min(s.point1.x, s.point2.x) - reach);
			const int bx1 = col(std::max(s.point1.x, s.point2.x) + reach);
			const int by0 = row(std::min(s.point1.y, s.point2.y) - reach);
			const int by1 = row(std::max(s.point1.y, s.point2.y) + reach);
			for (int by = by0; by <= by1; by++)
				for (int bx = bx0; bx <= bx1; bx++)
				{
					// keep only buckets the segment's tau-band can reach
					const TPoint2D c{m_x0 + (bx + 0.5) * size, m_y0 + (by + 0.5) * size};
					const double r = reach + size * 0.7072;
					if (sqDistToSegment(c, s.point1, s.point2) <= r * r)
						m_cells[size_t(bx + by * m_nx)].push_back(id);
				}
		}
	}
	/** Segments that may lie within reach of p (empty outside). */
	const std::vector<size_t>& at(const TPoint2D& p) const
	{
		const int bx = int(std::floor((p.x - m_x0) / m_size)), by = int(std::floor((p.y - m_y0) / m_size));
		if (bx < 0 || by < 0 || bx >= m_nx || by >= m_ny) return m_empty;
		return m_cells[size_t(bx + by * m_nx)];
	}

   private:
	int col(double x) const { return std::clamp(int(std::floor((x - m_x0) / m_size)), 0, m_nx - 1); }
	int row(double y) const { return std::clamp(int(std::floor((y - m_y0) / m_size)), 0, m_ny - 1); }
	double m_size, m_x0 = 0, m_y0 = 0;
	int m_nx = 1, m_ny = 1;
	std::vector<std::vector<size_t>> m_cells;
	std::vector<size_t> m_empty;
};
}  // namespace

GtQuality evaluateGroundTruth(
	const mrpt::maps::COccupancyGridMap2D& grid, const std::vector<TSegment2D>& predicted,
	const std::vector<TSegment2D>& ground_truth, const GtParams& prm)
{
	GtQuality q;
	q.n_gt = ground_truth.size();
	const double nan = std::numeric_limits<double>::quiet_NaN();
	q.segments_per_gt = q.n_gt ? double(predicted.size()) / double(q.n_gt) : nan;
	const double res = grid.getResolution();
	const double tau = prm.tau_cells * res, tau2 = tau * tau;
	const double max_angle = prm.max_angle_deg * kPi / 180.0;
	const Buckets buckets(predicted, std::max(16 * res, 4 * tau), tau);

	double total = 0, good = 0, good_any = 0;
	for (const auto& g : ground_truth)
	{
		const TPoint2D d = g.point2 - g.point1;
		const double L = d.norm();
		q.gt_length_m += L;
		const int n = L > 0 ? int(std::ceil(L / res / 0.5)) + 1 : 1;
		const double w = L / n;
		for (int i = 0; i < n; i++)
		{
			const TPoint2D p = g.point1 + d * (n > 1 ? double(i) / (n - 1) : 0.0);
			bool near = false, aligned = false;
			for (size_t id : buckets.at(p))
			{
				const TSegment2D& s = predicted[id];
				if (sqDistToSegment(p, s.point1, s.point2) > tau2) continue;
				near = true;
				const TPoint2D ds = s.point2 - s.point1;
				if (ds.sqrNorm() > 0 && L > 0 && undirectedAngle(d, ds) <= max_angle + 1e-12)
				{
					aligned = true;
					break;
				}
			}
			total += w;
			good += aligned ? w : 0;
			good_any += near ? w : 0;
		}
	}
	q.length_recall = total > 0 ? good / total : nan;
	q.length_recall_any_angle = total > 0 ? good_any / total : nan;
	return q;
}

}  // namespace rpv_synth
