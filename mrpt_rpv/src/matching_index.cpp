// SegmentIndex (a bucket grid of segments) and segments -> points.
#include <mrpt_rpv/matching.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mrpt_rpv
{
using mrpt::math::TPoint2D;
using mrpt::math::TSegment2D;

namespace
{
/** Buckets beyond this many: the cell grows (very large maps). */
constexpr double kMaxBuckets = 2.0e7;

/** Closest point of segment s to p, and whether it lies strictly inside. */
TPoint2D closestOnSegment(const TSegment2D& s, const TPoint2D& p, bool& interior)
{
	const TPoint2D d = s.point2 - s.point1;
	const double len2 = d.sqrNorm();
	if (len2 <= 0)
	{
		interior = false;
		return s.point1;
	}
	const double t = ((p - s.point1).x * d.x + (p - s.point1).y * d.y) / len2;
	interior = t > 0 && t < 1;
	const double tc = std::clamp(t, 0.0, 1.0);
	return {s.point1.x + tc * d.x, s.point1.y + tc * d.y};
}

bool finite(const TSegment2D& s)
{
	return std::isfinite(s.point1.x) && std::isfinite(s.point1.y) &&
		   std::isfinite(s.point2.x) && std::isfinite(s.point2.y);
}
}  // namespace

SegmentIndex::SegmentIndex(
	std::vector<TSegment2D> segments, const MatchOptions& options)
	: SegmentIndex(
		  std::move(segments), options.max_corr_distance, options.index_cell)
{
}

SegmentIndex::SegmentIndex(
	std::vector<TSegment2D> segments, double max_distance, double cell_size)
	: m_segments(std::move(segments)),
	  m_max_distance(max_distance),
	  m_cell(cell_size)
{
	if (!(max_distance > 0) || !(cell_size > 0) || !std::isfinite(max_distance) ||
		!std::isfinite(cell_size))
		throw std::invalid_argument(
			"SegmentIndex: max_distance and cell_size must be finite and > 0");
	if (m_segments.empty()) return;
	double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
	for (const auto& s : m_segments)
	{
		if (!finite(s))
			throw std::invalid_argument("SegmentIndex: a segment has a non-finite coordinate");
		for (const auto& p : {s.point1, s.point2})
			x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
			y1 = std::max(y1, p.y);
	}
	const double r = max_distance;
	m_x0 = x0 - r - m_cell, m_y0 = y0 - r - m_cell;
	const double W = x1 - x0 + 2 * (r + m_cell), H = y1 - y0 + 2 * (r + m_cell);
	while ((W / m_cell) * (H / m_cell) > kMaxBuckets) m_cell *= 2;
	m_w = int(std::ceil(W / m_cell)) + 1, m_h = int(std::ceil(H / m_cell)) + 1;

	// Two passes (count, fill): bucket k lists every segment within
	// r + half a cell diagonal of its centre.
	const double reach = r + m_cell * std::sqrt(0.5);
	m_start.assign(size_t(m_w) * m_h + 1, 0);
	for (int pass = 0; pass < 2; pass++)
	{
		std::vector<uint32_t> fill;
		if (pass == 1)
		{
			for (size_t k = 1; k < m_start.size(); k++) m_start[k] += m_start[k - 1];
			m_ids.resize(m_start.back());
			fill.assign(m_start.begin(), m_start.end() - 1);
		}
		for (size_t i = 0; i < m_segments.size(); i++)
		{
			const auto& s = m_segments[i];
			const int cx0 = int((std::min(s.point1.x, s.point2.x) - r - m_x0) / m_cell);
			const int cx1 = int((std::max(s.point1.x, s.point2.x) + r - m_x0) / m_cell);
			const int cy0 = int((std::min(s.point1.y, s.point2.y) - r - m_y0) / m_cell);
			const int cy1 = int((std::max(s.point1.y, s.point2.y) + r - m_y0) / m_cell);
			for (int cy = std::max(cy0, 0); cy <= std::min(cy1, m_h - 1); cy++)
				for (int cx = std::max(cx0, 0); cx <= std::min(cx1, m_w - 1); cx++)
				{
					const TPoint2D c{m_x0 + (cx + 0.5) * m_cell, m_y0 + (cy + 0.5) * m_cell};
					bool in = false;
					if ((closestOnSegment(s, c, in) - c).norm() > reach) continue;
					const size_t k = size_t(cx) + size_t(cy) * m_w;
					if (pass == 0)
						m_start[k + 1]++;
					else
						m_ids[fill[k]++] = uint32_t(i);
				}
		}
	}
}

std::optional<SegmentIndex::Nearest> SegmentIndex::nearest(
	const TPoint2D& p, double max_distance) const
{
	if (m_segments.empty()) return std::nullopt;
	const double fx = (p.x - m_x0) / m_cell, fy = (p.y - m_y0) / m_cell;
	if (!(fx >= 0 && fy >= 0 && fx < m_w && fy < m_h)) return std::nullopt;
	const size_t k = size_t(fx) + size_t(fy) * m_w;
	const double limit = std::min(max_distance, m_max_distance);
	double best2 = limit * limit;
	std::optional<Nearest> out;
	for (uint32_t j = m_start[k]; j < m_start[k + 1]; j++)
	{
		const auto& s = m_segments[m_ids[j]];
		bool interior = false;
		const TPoint2D c = closestOnSegment(s, p, interior);
		const double d2 = (c - p).sqrNorm();
		if (d2 > best2) continue;
		best2 = d2;
		out = Nearest{m_ids[j], std::sqrt(d2), c, interior};
	}
	return out;
}

std::vector<TPoint2D> samplePoints(
	const std::vector<TSegment2D>& segments, double step)
{
	if (!(step > 0) || !std::isfinite(step))
		throw std::invalid_argument("samplePoints: step must be finite and > 0");
	std::vector<TPoint2D> out;
	for (const auto& s : segments)
	{
		const double len = s.length();
		const int n = std::max(1, int(std::ceil(len / step)));
		if (len <= 0)
		{
			out.push_back(s.point1);
			continue;
		}
		for (int i = 0; i <= n; i++)
		{
			const double t = double(i) / n;
			out.push_back({s.point1.x + t * (s.point2.x - s.point1.x),
				s.point1.y + t * (s.point2.y - s.point1.y)});
		}
	}
	return out;
}

mrpt::maps::CSimplePointsMap::Ptr toPointsMap(
	const std::vector<TSegment2D>& segments, double step)
{
	auto map = mrpt::maps::CSimplePointsMap::Create();
	const auto pts = samplePoints(segments, step);
	map->reserve(pts.size());
	for (const auto& p : pts) map->insertPoint(float(p.x), float(p.y), 0.0f);
	return map;
}

}  // namespace mrpt_rpv
