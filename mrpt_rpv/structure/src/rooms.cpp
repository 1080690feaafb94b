// The free space cut into rooms (see rooms.h).
#include "rooms.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <numeric>

#include "cell_geom.h"
#include "union_find.h"

namespace mrpt_rpv::structure
{
namespace
{
cv::Point pixel(const CellPoint& p) { return {int(std::lround(p.u)), int(std::lround(p.v))}; }

/** Wall cells, and the graph's edges and the doors drawn over the grid. */
/** The graph's edges and the doors drawn over the grid (8-connected). */
cv::Mat lineMask(const CellGraph& g, const std::vector<CellDoor>& doors, cv::Size size)
{
	cv::Mat lines(size, CV_8U, cv::Scalar(0));
	for (const auto& e : g.edges) cv::line(lines, pixel(g.vertices[e.a]), pixel(g.vertices[e.b]), 255, 1, cv::LINE_8);
	for (const auto& d : doors) cv::line(lines, pixel(g.vertices[d.a]), pixel(g.vertices[d.b]), 255, 1, cv::LINE_8);
	return lines;
}

/** Wall cells and the lines. */
cv::Mat barrierMask(const CellMap& m, const cv::Mat& lines)
{
	return (m.classes() == CellMap::kWall) | lines;
}

/** 4-connected regions of the free cells off the barriers; their count
 * (labels 1..n-1, 0 = none) and sizes. */
int freeRegions(const CellMap& m, const cv::Mat& barrier, cv::Mat& labels, std::vector<size_t>& sizes)
{
	const cv::Mat free = (m.classes() == CellMap::kFree) & ~barrier;
	cv::Mat stats, centroids;
	const int n = cv::connectedComponentsWithStats(free, labels, stats, centroids, 4, CV_32S);
	sizes.assign(size_t(n), 0);
	for (int i = 1; i < n; i++) sizes[size_t(i)] = size_t(stats.at<int>(i, cv::CC_STAT_AREA));
	return n;
}

int labelAt(const cv::Mat& labels, const CellPoint& p)
{
	const cv::Point q = pixel(p);
	if (q.x < 0 || q.y < 0 || q.x >= labels.cols || q.y >= labels.rows) return 0;
	return labels.at<int32_t>(q.y, q.x);
}

}  // namespace

std::pair<int, int> doorSides(const CellGraph& g, const CellDoor& d, const cv::Mat& labels)
{
	const CellPoint a = g.vertices[d.a], b = g.vertices[d.b], mid = (a + b) * 0.5, t = unit(a, b), n{-t.v, t.u};
	int sides[2] = {0, 0};
	for (int s = 0; s < 2; s++)
		for (double k = 1; k <= 4 && !sides[s]; k += 0.5) sides[s] = labelAt(labels, mid + n * (s ? -k : k));
	return {sides[0], sides[1]};
}

namespace
{

/** The 4-neighbours of cell i = x + y W of a W x H grid (flat indices),
 * -1 outside. */
inline void neighbours4(int i, int x, int y, int W, int H, int out[4])
{
	out[0] = x + 1 < W ? i + 1 : -1;
	out[1] = x > 0 ? i - 1 : -1;
	out[2] = y + 1 < H ? i + W : -1;
	out[3] = y > 0 ? i - W : -1;
}

/** Grows the labels over barrier cells (4-connected, breadth first from
 * the labelled cells next to a barrier, raster order) up to `reach` cells,
 * not across the drawn lines (the walls' centre lines and the doors, where
 * rooms meet), then one step onto the lines. */
cv::Mat growOverBarriers(const cv::Mat& labels, const cv::Mat& barrier, const cv::Mat& lines, int reach)
{
	const int W = labels.cols, H = labels.rows;
	cv::Mat grown = labels.clone();
	int32_t* g = grown.ptr<int32_t>(0);
	const uint8_t* bar = barrier.ptr<uint8_t>(0);
	const uint8_t* line = lines.ptr<uint8_t>(0);
	std::vector<int> queue, depth;	// cells and their distance, in order
	int nb[4];
	for (int y = 0, i = 0; y < H; y++)
		for (int x = 0; x < W; x++, i++)
		{
			if (g[i] <= 0) continue;
			neighbours4(i, x, y, W, H, nb);
			if (std::any_of(nb, nb + 4, [&](int q) { return q >= 0 && bar[q]; })) queue.push_back(i), depth.push_back(0);
		}
	for (size_t head = 0; head < queue.size(); head++)
	{
		const int p = queue[head], d = depth[head] + 1;
		if (d > reach || line[p]) continue;	 // on a line: the rooms meet here
		neighbours4(p, p % W, p / W, W, H, nb);
		for (int q : nb)
			if (q >= 0 && bar[q] && g[q] == 0) g[q] = g[p], queue.push_back(q), depth.push_back(d);
	}
	return grown;
}

/** Unknown cells enclosed by one room (pockets the laser did not reach,
 * not touching the grid's edge, another room or an unroomed free cell)
 * join it. */
void fillPockets(const CellMap& m, const cv::Mat& barrier, cv::Mat& grown)
{
	const cv::Mat unknown = (m.classes() == CellMap::kUnknown) & ~barrier;
	cv::Mat comp;
	const int n = cv::connectedComponents(unknown, comp, 4, CV_32S);
	const int W = comp.cols, H = comp.rows;
	const int32_t* c = comp.ptr<int32_t>(0);
	int32_t* g = grown.ptr<int32_t>(0);
	std::vector<int> owner(size_t(n), 0);	// 0: none yet, -1: not a pocket
	int nb[4];
	for (int y = 0, i = 0; y < H; y++)
		for (int x = 0; x < W; x++, i++)
		{
			if (c[i] == 0 || owner[size_t(c[i])] < 0) continue;
			neighbours4(i, x, y, W, H, nb);
			for (int q : nb)
			{
				if (q >= 0 && c[q] == c[i]) continue;
				int& o = owner[size_t(c[i])];
				const int l = q >= 0 ? g[q] : -1;
				o = l <= 0 || (o > 0 && o != l) ? -1 : l;
				if (o < 0) break;
			}
		}
	for (int i = 0; i < W * H; i++)
		if (c[i] > 0 && owner[size_t(c[i])] > 0) g[i] = owner[size_t(c[i])];
}

/** The barrier cells and the cells within 2 cells of one (the band of
 * uncertain cells many maps draw along their walls is this wide). */
cv::Mat nearBarrier(const cv::Mat& barrier)
{
	cv::Mat near;
	cv::dilate(barrier, near, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
	return near;
}

/** Per region: 4-neighbour sides of its cells on `near_barrier` cells
 * (nearBarrier(): the barriers, and unknown cells within 2 cells of one,
 * the band of uncertain cells many maps draw along their walls) and on
 * unknown space (or the grid's edge). Unknown
 * pockets of the region itself (cells the laser did not reach inside it:
 * fillPockets() gave them to it in `grown`) are not its boundary: a
 * cluttered office is still closed. */
struct Boundary
{
	std::vector<size_t> barrier, unknown;
};

Boundary boundaryOf(const CellMap& m, const cv::Mat& labels, const cv::Mat& grown, const cv::Mat& near_barrier, int n)
{
	Boundary b{std::vector<size_t>(size_t(n), 0), std::vector<size_t>(size_t(n), 0)};
	const int W = labels.cols, H = labels.rows;
	const int32_t* l = labels.ptr<int32_t>(0);
	const int32_t* own = grown.ptr<int32_t>(0);
	const uint8_t* bar = near_barrier.ptr<uint8_t>(0);
	const uint8_t* cls = m.classes().ptr<uint8_t>(0);
	int nb[4];
	for (int y = 0, i = 0; y < H; y++)
		for (int x = 0; x < W; x++, i++)
		{
			const int r = l[i];
			if (r <= 0) continue;
			neighbours4(i, x, y, W, H, nb);
			for (int q : nb)
				if (q >= 0 && bar[q])
					b.barrier[size_t(r)]++;
				else if (q < 0 || (cls[q] == CellMap::kUnknown && own[q] != r))
					b.unknown[size_t(r)]++;
		}
	return b;
}

/** How often two labels touch (4-neighbours) in the grown image. */
std::map<std::pair<int, int>, size_t> contacts(const cv::Mat& grown)
{
	const int W = grown.cols, H = grown.rows;
	const int32_t* g = grown.ptr<int32_t>(0);
	std::vector<std::pair<int, int>> pairs;
	auto meet = [&](int a, int b) {
		if (b > 0 && b != a) pairs.push_back(std::minmax(a, b));
	};
	for (int y = 0, i = 0; y < H; y++)
		for (int x = 0; x < W; x++, i++)
		{
			if (g[i] <= 0) continue;
			if (x + 1 < W) meet(g[i], g[i + 1]);
			if (y + 1 < H) meet(g[i], g[i + W]);
		}
	std::sort(pairs.begin(), pairs.end());
	std::map<std::pair<int, int>, size_t> c;
	for (size_t i = 0, j = 0; i < pairs.size(); i = j)
	{
		while (j < pairs.size() && pairs[j] == pairs[i]) j++;
		c.emplace_hint(c.end(), pairs[i], j - i);
	}
	return c;
}

/** Builds the partition step by step (see partitionRooms()). */
class Partition
{
   public:
	Partition(const CellMap& m, const CellGraph& g, const StructureOptions& o)
		: m_map(m), m_g(g), m_o(o),
		  m_min_cells(size_t(std::ceil(cellsOf(o.min_room_area)))),
		  m_door_cells(size_t(std::ceil(cellsOf(o.door_room_area)))),
		  m_open_cells(cellsOf(o.open_area))
	{
	}

	/** Regions with the doors as barriers, dropping the doors that do not
	 * separate two large enough regions, until all do. */
	void separate(std::vector<CellDoor>& doors, const std::function<bool()>& cancelled)
	{
		for (int round = 0; round < 6; round++)
		{
			m_lines = lineMask(m_g, doors, m_map.classes().size());
			m_barrier = barrierMask(m_map, m_lines);
			m_n = freeRegions(m_map, m_barrier, m_labels, m_sizes);
			std::vector<CellDoor> keep;
			for (const CellDoor& d : doors)
				if (separates(d)) keep.push_back(d);
			const bool done = keep.size() == doors.size();
			doors = std::move(keep);
			if (done || (cancelled && cancelled())) return;
		}
		m_lines = lineMask(m_g, doors, m_map.classes().size());
		m_barrier = barrierMask(m_map, m_lines);
		m_n = freeRegions(m_map, m_barrier, m_labels, m_sizes);
	}

	/** Small regions merged, fans dropped, rooms numbered and grown. */
	RoomLabels rooms() const
	{
		const int reach = int(std::ceil(m_o.snap_cells)) + 2;
		// Rooms reach the walls over the walls' halo of unknown cells too.
		const cv::Mat near = nearBarrier(m_barrier);
		const cv::Mat halo = near & (m_map.classes() == CellMap::kUnknown);
		cv::Mat grown = growOverBarriers(m_labels, m_barrier | halo, m_lines, reach);
		fillPockets(m_map, m_barrier, grown);
		const Boundary b = boundaryOf(m_map, m_labels, grown, near, m_n);
		std::vector<int> final_id = mergeAndFilter(grown, b);
		return relabel(grown, final_id, b);
	}

   private:
	const CellMap& m_map;
	const CellGraph& m_g;
	const StructureOptions& m_o;
	size_t m_min_cells, m_door_cells;

	/** An area (m^2) in cells of the map. */
	double cellsOf(double m2) const { return m2 / (m_map.frame().resolution * m_map.frame().resolution); }

	double m_open_cells;
	cv::Mat m_lines, m_barrier, m_labels;
	int m_n = 0;
	std::vector<size_t> m_sizes;

	bool separates(const CellDoor& d) const
	{
		const auto [l, r] = doorSides(m_g, d, m_labels);
		return l > 0 && r > 0 && l != r && m_sizes[size_t(l)] >= m_door_cells && m_sizes[size_t(r)] >= m_door_cells;
	}

	/** Per region its room (its own label, a neighbour's, or 0). */
	std::vector<int> mergeAndFilter(const cv::Mat& grown, const Boundary& b) const
	{
		UnionFind uf{size_t(m_n)};
		mergeSmall(grown, uf);
		std::vector<size_t> area(size_t(m_n), 0), bar(size_t(m_n), 0), unk(size_t(m_n), 0);
		for (int r = 1; r < m_n; r++)
		{
			const size_t root = uf.find(size_t(r));
			area[root] += m_sizes[size_t(r)], bar[root] += b.barrier[size_t(r)], unk[root] += b.unknown[size_t(r)];
		}
		std::vector<int> id(size_t(m_n), 0);
		for (int r = 1; r < m_n; r++)
		{
			const size_t root = uf.find(size_t(r));
			if (root != 0 && keepRoom(area[root], bar[root], unk[root])) id[size_t(r)] = int(root);
		}
		return id;
	}

	bool keepRoom(size_t area, size_t barrier, size_t unknown) const
	{
		if (area < m_min_cells) return false;
		const double walls = double(barrier) / double(std::max<size_t>(1, barrier + unknown));
		return walls >= m_o.room_wall_fraction || double(area) >= m_open_cells;
	}

	/** Regions below min_room_area join the neighbour they touch most,
	 * smallest first; label 0 (none) for those without a neighbour. */
	void mergeSmall(const cv::Mat& grown, UnionFind& uf) const
	{
		const std::vector<int> best = mostTouched(contacts(grown));
		std::vector<int> order(size_t(std::max(0, m_n - 1)));
		std::iota(order.begin(), order.end(), 1);
		std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return m_sizes[size_t(a)] < m_sizes[size_t(b)]; });
		std::vector<size_t> size = m_sizes;
		for (int r : order)
		{
			if (size[uf.find(size_t(r))] >= m_min_cells) continue;
			const size_t into = best[size_t(r)] > 0 ? uf.find(size_t(best[size_t(r)])) : 0;
			const size_t total = size[uf.find(size_t(r))] + (into ? size[into] : 0);
			uf.unite(size_t(r), into);
			size[uf.find(size_t(r))] = total;
		}
	}

	/** Per region the neighbour it touches most (0: none; ties to the
	 * lower label). */
	std::vector<int> mostTouched(const std::map<std::pair<int, int>, size_t>& touch) const
	{
		std::vector<int> best(size_t(std::max(1, m_n)), 0);
		std::vector<size_t> most(best.size(), 0);
		auto offer = [&](int r, int other, size_t n) {
			if (n > most[size_t(r)]) most[size_t(r)] = n, best[size_t(r)] = other;
		};
		for (const auto& [pair, n] : touch) offer(pair.first, pair.second, n), offer(pair.second, pair.first, n);
		return best;
	}

	/** Rooms 1..n in raster order of their first cell, on the grown image. */
	RoomLabels relabel(const cv::Mat& grown, const std::vector<int>& id, const Boundary& b) const
	{
		RoomLabels out;
		out.labels = cv::Mat(grown.size(), CV_32S, cv::Scalar(0));
		std::vector<int> number(size_t(std::max(1, m_n)), 0);	// region root -> room id
		for (int y = 0; y < grown.rows; y++)
		{
			const int32_t* g = grown.ptr<int32_t>(y);
			const int32_t* l = m_labels.ptr<int32_t>(y);
			int32_t* o = out.labels.ptr<int32_t>(y);
			for (int x = 0; x < grown.cols; x++)
			{
				const int r = g[x], root = r > 0 ? id[size_t(r)] : 0;
				if (root == 0) continue;
				int& n = number[size_t(root)];
				if (n == 0) n = ++out.n, out.free_cells.push_back(0), out.closed.push_back(true);
				o[x] = n;
				if (l[x] != r) continue;  // grown over a barrier: not a free cell
				out.free_cells[size_t(n - 1)]++;
				if (b.unknown[size_t(r)] > 0) out.closed[size_t(n - 1)] = false;
			}
		}
		return out;
	}
};
}  // namespace

RoomLabels partitionRooms(const CellMap& map, const CellGraph& g, std::vector<CellDoor>& doors,
						  const StructureOptions& o, const std::function<bool()>& cancelled)
{
	Partition p(map, g, o);
	p.separate(doors, cancelled);
	return p.rooms();
}

}  // namespace mrpt_rpv::structure
