#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt_rpv/distance.h>
#include <mrpt_rpv/geometry.h>
#include <mrpt_rpv/metrics.h>
#include <mrpt_rpv/target.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrpt_rpv
{
namespace
{
struct Seg
{
	CellPoint a, b;
};

double sqDist(double x, double y, const Seg& s)
{
	const double dx = s.b.u - s.a.u, dy = s.b.v - s.a.v;
	const double len2 = dx * dx + dy * dy;
	double t = len2 > 0 ? ((x - s.a.u) * dx + (y - s.a.v) * dy) / len2 : 0.0;
	t = std::clamp(t, 0.0, 1.0);
	const double ex = s.a.u + t * dx - x, ey = s.a.v + t * dy - y;
	return ex * ex + ey * ey;
}

/** Buckets of kB x kB cells, each listing the segments that come within tau
 * of some point of the bucket. */
class SegmentBuckets
{
   public:
	static constexpr int kB = 8;
	SegmentBuckets(const std::vector<Seg>& segs, int W, int H, double tau)
		: m_nx((W + kB - 1) / kB), m_ny((H + kB - 1) / kB), m_lists(size_t(m_nx) * m_ny)
	{
		const double reach = tau + kB * 0.7072;	 // tau + half diagonal
		for (size_t id = 0; id < segs.size(); id++)
		{
			const Seg& s = segs[id];
			// Clip to the grid grown by tau: beyond it no cell centre is in reach.
			CellPoint a = s.a, b = s.b;
			if (!clipToRect(a, b, -0.5 - tau, W - 0.5 + tau, -0.5 - tau, H - 0.5 + tau))
				continue;
			const double len = std::hypot(b.u - a.u, b.v - a.v);
			const int steps = int(std::ceil(len / (kB * 0.5))) + 1;
			const int r = int(std::ceil(reach / kB));
			for (int k = 0; k <= steps; k++)
			{
				const double t = steps > 0 ? double(k) / steps : 0.0;
				const double u = a.u + t * (b.u - a.u), v = a.v + t * (b.v - a.v);
				const int bx = int(std::floor((u + 0.5) / kB)), by = int(std::floor((v + 0.5) / kB));
				for (int y = by - r; y <= by + r; y++)
					for (int x = bx - r; x <= bx + r; x++)
					{
						if (x < 0 || y < 0 || x >= m_nx || y >= m_ny) continue;
						auto& L = m_lists[size_t(x + y * m_nx)];
						if (!L.empty() && L.back() == id) continue;
						const double cu = x * kB - 0.5 + kB * 0.5, cv = y * kB - 0.5 + kB * 0.5;
						if (sqDist(cu, cv, s) <= reach * reach) L.push_back(id);
					}
			}
		}
	}
	const std::vector<size_t>& at(int cx, int cy) const
	{
		return m_lists[size_t(cx / kB + (cy / kB) * m_nx)];
	}

   private:
	int m_nx, m_ny;
	std::vector<std::vector<size_t>> m_lists;
};
}  // namespace

Quality evaluateQuality(
	const mrpt::maps::COccupancyGridMap2D& grid,
	const std::vector<mrpt::math::TSegment2D>& segments,
	const QualityParams& prm)
{
	const GridFrame frame = GridFrame::FromGrid(grid);
	const int W = frame.width, H = frame.height;
	const double tau = prm.tau_cells, tau2 = tau * tau;
	// O and the free cells, one byte per cell (no float copy of the grid).
	const BinaryImage O = occupiedMask(grid, prm.occupied_threshold);
	const BinaryImage freeCells = freeMask(grid, prm.free_threshold);

	Quality q;
	q.n_segments = segments.size();
	std::vector<Seg> segs;
	for (const auto& s : segments)
	{
		segs.push_back({frame.toCell(s.point1), frame.toCell(s.point2)});
		q.total_length_m += s.length();
	}

	// recall: O cell centres within tau of a segment
	const SegmentBuckets buckets(segs, W, H, tau);
	size_t covered = 0;
	for (int cy = 0; cy < H; cy++)
		for (int cx = 0; cx < W; cx++)
		{
			if (!O.at(cx, cy)) continue;
			q.n_occupied++;
			for (size_t id : buckets.at(cx, cy))
				if (sqDist(cx, cy, segs[id]) <= tau2)
				{
					covered++;
					break;
				}
		}
	q.recall = q.n_occupied ? double(covered) / double(q.n_occupied) : 1.0;

	// precision and free violations over points sampled every half cell
	auto nearO = [&](double u, double v) {
		const int x0 = std::max(0, int(std::ceil(u - tau))), x1 = std::min(W - 1, int(std::floor(u + tau)));
		const int y0 = std::max(0, int(std::ceil(v - tau))), y1 = std::min(H - 1, int(std::floor(v + tau)));
		for (int y = y0; y <= y1; y++)
			for (int x = x0; x <= x1; x++)
				if (O.at(x, y) && (x - u) * (x - u) + (y - v) * (y - v) <= tau2) return true;
		return false;
	};
	double n_samples = 0, n_good = 0, n_violations = 0;
	for (const Seg& s : segs)
	{
		const double len = std::hypot(s.b.u - s.a.u, s.b.v - s.a.v);
		if (!std::isfinite(len)) continue;
		const double n = len > 0 ? std::ceil(len / 0.5) + 1 : 1;
		n_samples += n;
		CellPoint a = s.a, b = s.b;
		if (!clipToGrid(a, b, W, H)) continue;
		// Samples i/(n-1) that fall inside the clipped part [t0, t1].
		double t0 = 0, t1 = 1;
		if (len > 0)
		{
			const double dx = s.b.u - s.a.u, dy = s.b.v - s.a.v;
			const bool by_x = std::abs(dx) >= std::abs(dy);
			t0 = by_x ? (a.u - s.a.u) / dx : (a.v - s.a.v) / dy;
			t1 = by_x ? (b.u - s.a.u) / dx : (b.v - s.a.v) / dy;
		}
		const double i0 = n > 1 ? std::max(0.0, std::ceil(t0 * (n - 1) - 1e-9)) : 0;
		const double i1 = n > 1 ? std::min(n - 1, std::floor(t1 * (n - 1) + 1e-9)) : 0;
		for (double i = i0; i <= i1; i++)
		{
			const double t = n > 1 ? i / (n - 1) : 0.0;
			const double u = s.a.u + t * (s.b.u - s.a.u), v = s.a.v + t * (s.b.v - s.a.v);
			const int cx = int(std::floor(u + 0.5)), cy = int(std::floor(v + 0.5));
			if (cx < 0 || cy < 0 || cx >= W || cy >= H) continue;
			const bool near = nearO(u, v);
			if (near)
				n_good++;
			else if (freeCells.data[size_t(cx + cy * W)])
				n_violations++;
		}
	}
	q.n_samples = size_t(n_samples);
	q.precision = n_samples > 0 ? n_good / n_samples : 0.0;
	q.free_violation = n_samples > 0 ? n_violations / n_samples : 0.0;
	q.f1 = q.precision + q.recall > 0 ? 2 * q.precision * q.recall / (q.precision + q.recall) : 0.0;

	// the paper's D and fitness on the binary O image
	q.paper_D = pictureDistance(O, render(fromSegments(segments, frame), W, H)).total();
	q.paper_fitness = q.paper_D + 5.0 * double(q.n_segments);
	q.compression = q.n_segments ? double(W) * H / (16.0 * double(q.n_segments))
								 : std::numeric_limits<double>::infinity();
	return q;
}

}  // namespace mrpt_rpv
