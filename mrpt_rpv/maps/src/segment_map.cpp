// CSegmentMap: the vector map as an MRPT CMetricMap (matching, likelihood
// field, visualization, serialization, registration).
#include <mrpt_rpv/align/matching.h>
#include <mrpt_rpv/maps/CSegmentMap.h>

#include <mrpt/core/initializer.h>
#include <mrpt/maps/CPointsMap.h>
#include <mrpt/maps/CSimplePointsMap.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/opengl/CSetOfLines.h>
#include <mrpt/opengl/CSetOfObjects.h>
#include <mrpt/opengl/CSetOfTriangles.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/poses/CPose3D.h>
#include <mrpt/rtti/CObject.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <type_traits>

// The names MRPT's registry knows the map by: the full class name (its INI
// key is mrpt_rpv::CSegmentMap_count) and a short one (segmentMap_count).
MAP_DEFINITION_REGISTER("mrpt_rpv::CSegmentMap,segmentMap", mrpt_rpv::CSegmentMap)

namespace mrpt_rpv
{
using mrpt::math::TPoint2D;
using mrpt::math::TSegment2D;

IMPLEMENTS_SERIALIZABLE(CSegmentMap, CMetricMap, mrpt_rpv)

namespace
{
/** Counts in an archive beyond these are corrupt (a real map has far
 * fewer); below them, elements are still read one by one, so a count that
 * the stream does not back ends at its end, not in an allocation. */
constexpr uint32_t kMaxSegments = 1u << 24;
constexpr uint32_t kMaxGraphItems = 1u << 24;
/** Elements reserved ahead of reading, at most. */
constexpr uint32_t kReserveAhead = 1u << 16;
/** Queries reach at most this far (m): beyond, squareDistance... scans all
 * segments. */
constexpr double kMaxIndexReach = 10.0;

bool finite(const TPoint2D& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

void requireFinite(const std::vector<TSegment2D>& segments)
{
	for (size_t i = 0; i < segments.size(); i++)
		if (!finite(segments[i].point1) || !finite(segments[i].point2))
			throw std::invalid_argument(
				"CSegmentMap: segment " + std::to_string(i) + " has a non-finite coordinate");
}

[[noreturn]] void corrupt(const std::string& what)
{
	throw std::runtime_error("CSegmentMap: corrupt archive: " + what);
}

/** Exactly sizeof(T) bytes of `in` as a T (little-endian, as MRPT's
 * archives). MRPT's own operator>> accepts a short read and leaves the rest
 * of the value undefined; this throws. */
template <typename T>
T readPod(mrpt::serialization::CArchive& in, const char* what)
{
	static_assert(std::is_trivially_copyable_v<T> && !std::is_same_v<T, bool>);
	unsigned char buf[sizeof(T)];
	size_t got = 0;
	try
	{
		while (got < sizeof(T)) got += in.ReadBuffer(buf + got, sizeof(T) - got);
	}
	catch (const std::exception&)
	{
		corrupt(std::string("the stream ends inside ") + what);
	}
	T v;
	std::memcpy(&v, buf, sizeof(T));
	return v;
}

bool readBool(mrpt::serialization::CArchive& in, const char* what)
{
	const auto b = readPod<uint8_t>(in, what);
	if (b > 1) corrupt(std::string(what) + " is not a bool (" + std::to_string(b) + ")");
	return b == 1;
}

uint32_t readCount(mrpt::serialization::CArchive& in, uint32_t max, const char* what)
{
	const auto n = readPod<uint32_t>(in, what);
	if (n > max)
		corrupt(std::string(what) + " count " + std::to_string(n) + " exceeds " + std::to_string(max));
	return n;
}

TPoint2D readPoint(mrpt::serialization::CArchive& in, const char* what)
{
	TPoint2D p;
	p.x = readPod<double>(in, what);
	p.y = readPod<double>(in, what);
	return p;
}

void writeEdges(mrpt::serialization::CArchive& out, const std::vector<WallEdge>& edges)
{
	out.WriteAs<uint32_t>(edges.size());
	for (const auto& e : edges) out.WriteAs<uint32_t>(e.a).WriteAs<uint32_t>(e.b);
}

std::vector<WallEdge> readEdges(mrpt::serialization::CArchive& in, const char* what)
{
	const uint32_t n = readCount(in, kMaxGraphItems, what);
	std::vector<WallEdge> edges;
	edges.reserve(std::min(n, kReserveAhead));
	for (uint32_t i = 0; i < n; i++)
	{
		WallEdge e;
		e.a = readPod<uint32_t>(in, what);
		e.b = readPod<uint32_t>(in, what);
		edges.push_back(e);
	}
	return edges;
}

void writeLikelihood(mrpt::serialization::CArchive& out, const SegmentMapLikelihoodOptions& o)
{
	out << o.LF_stdHit << o.LF_zHit << o.LF_zRandom << o.LF_maxRange << o.LF_decimation
		<< o.LF_maxCorrsDistance << o.LF_useSquareDist << o.LF_alternateAverageMethod
		<< o.horizontalTolerance << o.min_point_spacing;
}

void readLikelihood(mrpt::serialization::CArchive& in, SegmentMapLikelihoodOptions& o)
{
	const char* w = "the likelihood options";
	o.LF_stdHit = readPod<double>(in, w);
	o.LF_zHit = readPod<double>(in, w);
	o.LF_zRandom = readPod<double>(in, w);
	o.LF_maxRange = readPod<double>(in, w);
	o.LF_decimation = readPod<uint32_t>(in, w);
	o.LF_maxCorrsDistance = readPod<double>(in, w);
	o.LF_useSquareDist = readBool(in, w);
	o.LF_alternateAverageMethod = readBool(in, w);
	o.horizontalTolerance = readPod<double>(in, w);
	o.min_point_spacing = readPod<double>(in, w);
}

void writeRender(mrpt::serialization::CArchive& out, const SegmentMapRenderOptions& o)
{
	out << o.wall_height << o.line_width << o.z << o.r << o.g << o.b << o.door_r << o.door_g
		<< o.door_b;
}

void readRender(mrpt::serialization::CArchive& in, SegmentMapRenderOptions& o)
{
	const char* w = "the render options";
	for (double* v : {&o.wall_height, &o.line_width, &o.z, &o.r, &o.g, &o.b, &o.door_r, &o.door_g, &o.door_b})
		*v = readPod<double>(in, w);
}

/** The points of a points map (z ignored), as the other map of a match. */
const mrpt::maps::CPointsMap& asPointsMap(const mrpt::maps::CMetricMap* m, const char* who)
{
	const auto* p = dynamic_cast<const mrpt::maps::CPointsMap*>(m);
	if (!p)
		throw std::invalid_argument(
			std::string("CSegmentMap::") + who + ": the other map must be a CPointsMap (got " +
			(m ? m->GetRuntimeClass()->className : "nullptr") + ")");
	return *p;
}
}  // namespace

// --- the likelihood field's index -------------------------------------------------

namespace detail
{
/** A bucket grid for the likelihood field: each bucket lists the segments
 * within LF_maxCorrsDistance of it (indices into one array of the segments
 * as floats, relative to the grid's corner), so a query reads one bucket,
 * and most buckets (far from walls) are empty. */
struct LikelihoodIndex
{
	struct Seg
	{
		float ax, ay, dx, dy, inv_len2;
	};
	double cap = 0;	 //!< the LF_maxCorrsDistance it was built for
	double x0 = 0, y0 = 0, cell = 1;
	float inv_cell = 1, cap2 = 0;
	float width_m = 0, height_m = 0;  //!< w * cell, h * cell
	int w = 0, h = 0;
	std::vector<uint32_t> start;  //!< bucket k: segs[ids[start[k] .. start[k+1])]
	std::vector<uint32_t> ids;
	std::vector<Seg> segs;	//!< one per segment

	/** min(d^2, cap^2), d the distance from (x, y) to the nearest segment. */
	float d2(double x, double y) const { return d2Local(static_cast<float>(x - x0), static_cast<float>(y - y0)); }

	/** d2() of a point given relative to the corner (x0, y0). */
	float d2Local(float fx, float fy) const
	{
		// Outside the grid (or NaN): checked before the conversion to int,
		// which is undefined for values out of its range.
		if (!(fx >= 0.0f && fy >= 0.0f && fx < width_m && fy < height_m)) return cap2;
		const int cx = std::min(w - 1, static_cast<int>(fx * inv_cell));
		const int cy = std::min(h - 1, static_cast<int>(fy * inv_cell));
		const size_t k = static_cast<size_t>(cy) * static_cast<size_t>(w) + static_cast<size_t>(cx);
		float best = cap2;
		for (uint32_t i = start[k]; i < start[k + 1]; i++)
		{
			const Seg& g = segs[ids[i]];
			const float px = fx - g.ax, py = fy - g.ay;
			const float t = std::clamp((px * g.dx + py * g.dy) * g.inv_len2, 0.0f, 1.0f);
			const float ex = px - t * g.dx, ey = py - t * g.dy;
			best = std::min(best, ex * ex + ey * ey);
		}
		return best;
	}

	/** The likelihood as a function of d^2 in [0, cap^2] (kLutSize + 1
	 * samples, linear in between): log(lik) and lik, so that the field
	 * costs no exp() nor log() per point. Made for these options: */
	static constexpr int kLutSize = 256;
	double std_hit = 0, z_hit = 0, z_random = 0, max_range = 0;
	bool square = false;
	float lut_scale = 0;  //!< kLutSize / cap^2
	std::vector<float> log_lik, lik;

	bool madeFor(const SegmentMapLikelihoodOptions& o) const
	{
		return cap == o.LF_maxCorrsDistance && std_hit == o.LF_stdHit && z_hit == o.LF_zHit &&
			   z_random == o.LF_zRandom && max_range == o.LF_maxRange && square == o.LF_useSquareDist;
	}

	void makeTables(const SegmentMapLikelihoodOptions& o)
	{
		std_hit = o.LF_stdHit, z_hit = o.LF_zHit, z_random = o.LF_zRandom, max_range = o.LF_maxRange;
		square = o.LF_useSquareDist;
		const double c2 = o.LF_maxCorrsDistance * o.LF_maxCorrsDistance;
		lut_scale = static_cast<float>(kLutSize / c2);
		log_lik.resize(kLutSize + 2);
		lik.resize(kLutSize + 2);
		for (int i = 0; i <= kLutSize + 1; i++)
		{
			double d2 = std::min(c2, c2 * i / kLutSize);
			if (square) d2 *= d2;
			const double l = z_random / max_range + z_hit * std::exp(-0.5 * d2 / (std_hit * std_hit));
			lik[size_t(i)] = static_cast<float>(l);
			log_lik[size_t(i)] = static_cast<float>(std::log(l));
		}
	}

	/** tab (log_lik or lik) at d2 in [0, cap^2]. */
	float at(const std::vector<float>& tab, float d2) const
	{
		const float f = d2 * lut_scale;
		const int i = std::min(static_cast<int>(f), kLutSize);
		const float t = f - static_cast<float>(i);
		return tab[size_t(i)] + t * (tab[size_t(i) + 1] - tab[size_t(i)]);
	}

	size_t bytes() const
	{
		return sizeof(*this) + (start.capacity() + ids.capacity()) * sizeof(uint32_t) + segs.capacity() * sizeof(Seg) +
			   (log_lik.capacity() + lik.capacity()) * sizeof(float);
	}
};
}  // namespace detail

namespace
{
/** Buckets beyond this many: the buckets grow (very large maps). */
constexpr double kMaxLfBuckets = 4.0e6;

/** Distance between a segment and the box [x0, x1] x [y0, y1] (0 if they
 * meet): apart, the closest pair is an end point and the box, or a corner
 * and the segment. */
double segmentBoxDistance(const TSegment2D& sg, double x0, double y0, double x1, double y1)
{
	// Liang-Barsky: does the segment enter the box?
	double t0 = 0, t1 = 1;
	const double dx = sg.point2.x - sg.point1.x, dy = sg.point2.y - sg.point1.y;
	bool meets = true;
	for (const auto& [p, q] : {std::pair{-dx, sg.point1.x - x0}, {dx, x1 - sg.point1.x}, {-dy, sg.point1.y - y0},
			 {dy, y1 - sg.point1.y}})
	{
		if (p == 0)
		{
			if (q < 0) meets = false;
			continue;
		}
		const double r = q / p;
		if (p < 0)
			t0 = std::max(t0, r);
		else
			t1 = std::min(t1, r);
	}
	if (meets && t0 <= t1) return 0;
	auto pointBox = [&](const TPoint2D& p) {
		return std::hypot(std::max({x0 - p.x, 0.0, p.x - x1}), std::max({y0 - p.y, 0.0, p.y - y1}));
	};
	double d = std::min(pointBox(sg.point1), pointBox(sg.point2));
	for (const TPoint2D& c : {TPoint2D(x0, y0), TPoint2D(x1, y0), TPoint2D(x0, y1), TPoint2D(x1, y1)})
		d = std::min(d, sg.distance(c));
	return d;
}

std::shared_ptr<detail::LikelihoodIndex> buildLikelihoodIndex(const std::vector<TSegment2D>& segments, double cap)
{
	auto ix = std::make_shared<detail::LikelihoodIndex>();
	ix->cap = cap;
	ix->cap2 = static_cast<float>(cap * cap);
	if (segments.empty()) return ix;
	double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
	for (const auto& sg : segments)
		for (const TPoint2D& p : {sg.point1, sg.point2})
			x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
	x0 -= cap, y0 -= cap, x1 += cap, y1 += cap;
	// Buckets two reaches wide: few of them (memory), few segments in each
	// (time).
	double cell = std::clamp(3 * cap, 0.25, 2.0);
	while ((x1 - x0) / cell * (y1 - y0) / cell > kMaxLfBuckets) cell *= 2;
	ix->x0 = x0, ix->y0 = y0, ix->cell = cell;
	ix->inv_cell = static_cast<float>(1.0 / cell);
	ix->w = static_cast<int>(std::floor((x1 - x0) / cell)) + 1;
	ix->h = static_cast<int>(std::floor((y1 - y0) / cell)) + 1;
	ix->width_m = static_cast<float>(ix->w * cell);
	ix->height_m = static_cast<float>(ix->h * cell);
	const size_t nb = static_cast<size_t>(ix->w) * static_cast<size_t>(ix->h);
	// A segment goes into every bucket whose square comes within cap of it.
	auto forEachBucket = [&](const TSegment2D& sg, auto&& f) {
		const int bx0 = std::max(0, static_cast<int>(std::floor((std::min(sg.point1.x, sg.point2.x) - cap - x0) / cell)));
		const int bx1 = std::min(ix->w - 1, static_cast<int>(std::floor((std::max(sg.point1.x, sg.point2.x) + cap - x0) / cell)));
		const int by0 = std::max(0, static_cast<int>(std::floor((std::min(sg.point1.y, sg.point2.y) - cap - y0) / cell)));
		const int by1 = std::min(ix->h - 1, static_cast<int>(std::floor((std::max(sg.point1.y, sg.point2.y) + cap - y0) / cell)));
		for (int by = by0; by <= by1; by++)
			for (int bx = bx0; bx <= bx1; bx++)
			{
				const double bx0m = x0 + bx * cell, by0m = y0 + by * cell;
				if (segmentBoxDistance(sg, bx0m, by0m, bx0m + cell, by0m + cell) <= cap)
					f(static_cast<size_t>(by) * static_cast<size_t>(ix->w) + static_cast<size_t>(bx));
			}
	};
	std::vector<uint32_t> count(nb + 1, 0);
	for (const auto& sg : segments) forEachBucket(sg, [&](size_t k) { count[k + 1]++; });
	for (size_t k = 0; k < nb; k++) count[k + 1] += count[k];
	ix->start = count;
	ix->ids.resize(count[nb]);
	ix->segs.reserve(segments.size());
	std::vector<uint32_t> fill(count.begin(), count.end() - 1);
	for (size_t i = 0; i < segments.size(); i++)
	{
		const TSegment2D& sg = segments[i];
		const double dx = sg.point2.x - sg.point1.x, dy = sg.point2.y - sg.point1.y;
		const double len2 = dx * dx + dy * dy;
		ix->segs.push_back({static_cast<float>(sg.point1.x - x0), static_cast<float>(sg.point1.y - y0),
			static_cast<float>(dx), static_cast<float>(dy), len2 > 0 ? static_cast<float>(1.0 / len2) : 0.0f});
		forEachBucket(sg, [&](size_t k) { ix->ids[fill[k]++] = static_cast<uint32_t>(i); });
	}
	return ix;
}
}  // namespace

// --- SegmentMapGraph ---------------------------------------------------------

bool SegmentMapGraph::operator==(const SegmentMapGraph& o) const
{
	return vertices == o.vertices && walls == o.walls && doors == o.doors;
}

SegmentMapGraph SegmentMapGraph::FromStructure(const Structure& s)
{
	SegmentMapGraph g;
	g.vertices = s.graph.vertices;
	g.walls = s.graph.walls;
	for (const Door& d : s.doors) g.doors.push_back({d.a, d.b});
	return g;
}

void SegmentMapGraph::validate() const
{
	for (size_t i = 0; i < vertices.size(); i++)
		if (!finite(vertices[i]))
			throw std::invalid_argument(
				"SegmentMapGraph: vertex " + std::to_string(i) + " has a non-finite coordinate");
	auto check = [&](const std::vector<WallEdge>& edges, const char* what) {
		for (size_t i = 0; i < edges.size(); i++)
			if (edges[i].a >= vertices.size() || edges[i].b >= vertices.size())
				throw std::invalid_argument(
					std::string("SegmentMapGraph: ") + what + " " + std::to_string(i) +
					" names a vertex beyond the " + std::to_string(vertices.size()) + " there are");
	};
	check(walls, "wall");
	check(doors, "door");
}

// --- CSegmentMap: content -------------------------------------------------------

CSegmentMap::CSegmentMap() = default;

CSegmentMap::CSegmentMap(std::vector<TSegment2D> segments) { setSegments(std::move(segments)); }

CSegmentMap::CSegmentMap(const CSegmentMap& o)
	: mrpt::maps::CMetricMap(o),
	  likelihoodOptions(o.likelihoodOptions),
	  renderOptions(o.renderOptions),
	  m_segments(o.m_segments),
	  m_graph(o.m_graph)
{
}

CSegmentMap& CSegmentMap::operator=(const CSegmentMap& o)
{
	if (this == &o) return *this;
	mrpt::maps::CMetricMap::operator=(o);
	likelihoodOptions = o.likelihoodOptions;
	renderOptions = o.renderOptions;
	m_segments = o.m_segments;
	m_graph = o.m_graph;
	dropIndex();
	return *this;
}

CSegmentMap::~CSegmentMap() = default;

void CSegmentMap::setSegments(std::vector<TSegment2D> segments)
{
	requireFinite(segments);
	m_segments = std::move(segments);
	dropIndex();
}

void CSegmentMap::setGraph(SegmentMapGraph graph)
{
	graph.validate();
	m_graph = std::move(graph);
}

void CSegmentMap::dropIndex()
{
	std::lock_guard<std::mutex> lock(m_index_mutex);
	m_index.reset();
	m_lf_index.reset();
}

std::shared_ptr<const detail::LikelihoodIndex> CSegmentMap::likelihoodIndex() const
{
	const double cap = likelihoodOptions.LF_maxCorrsDistance;
	std::lock_guard<std::mutex> lock(m_index_mutex);
	if (!m_lf_index || !m_lf_index->madeFor(likelihoodOptions))
	{
		auto ix = m_lf_index && m_lf_index->cap == cap
					  ? std::make_shared<detail::LikelihoodIndex>(*m_lf_index)
					  : buildLikelihoodIndex(m_segments, cap);
		ix->makeTables(likelihoodOptions);
		m_lf_index = ix;
	}
	return m_lf_index;
}

size_t CSegmentMap::memoryBytes() const
{
	size_t b = sizeof(*this) + m_segments.capacity() * sizeof(TSegment2D) +
			   m_graph.vertices.capacity() * sizeof(TPoint2D) +
			   (m_graph.walls.capacity() + m_graph.doors.capacity()) * sizeof(WallEdge);
	std::lock_guard<std::mutex> lock(m_index_mutex);
	if (m_lf_index) b += m_lf_index->bytes();
	// The matching index's own buckets are private to it: not counted.
	if (m_index) b += sizeof(SegmentIndex) + m_index->segments().capacity() * sizeof(TSegment2D);
	return b;
}

std::shared_ptr<const SegmentIndex> CSegmentMap::index(double reach) const
{
	reach = std::clamp(reach, 1e-3, kMaxIndexReach);
	std::lock_guard<std::mutex> lock(m_index_mutex);
	if (!m_index || m_index->maxDistance() < reach)
	{
		// Some slack so that a slowly growing reach does not rebuild each
		// time; buckets about as wide as the reach (few per query, few ids
		// each).
		const double r = std::min(kMaxIndexReach, std::max(reach, 1.0));
		m_index = std::make_shared<const SegmentIndex>(m_segments, r, std::clamp(r, 0.25, 2.0));
	}
	return m_index;
}

double CSegmentMap::distanceToNearest(const TPoint2D& p) const
{
	if (m_segments.empty()) return std::numeric_limits<double>::infinity();
	const auto idx = index(1.0);
	if (const auto q = idx->nearest(p, idx->maxDistance())) return q->distance;
	double best = std::numeric_limits<double>::infinity();
	for (const auto& s : m_segments) best = std::min(best, s.distance(p));
	return best;
}

void CSegmentMap::internal_clear()
{
	m_segments.clear();
	m_graph = {};
	dropIndex();
}

bool CSegmentMap::internal_insertObservation(
	const mrpt::obs::CObservation&, const std::optional<const mrpt::poses::CPose3D>&)
{
	return false;  // a vector map is made from a grid, not from observations
}

// --- matching ------------------------------------------------------------------

void CSegmentMap::determineMatching2D(
	const mrpt::maps::CMetricMap* otherMap, const mrpt::poses::CPose2D& otherMapPose,
	mrpt::tfest::TMatchingPairList& correspondences, const mrpt::maps::TMatchingParams& params,
	mrpt::maps::TMatchingExtraResults& extraResults) const
{
	extraResults = mrpt::maps::TMatchingExtraResults();
	correspondences.clear();
	const auto& other = asPointsMap(otherMap, "determineMatching2D");
	if (params.decimation_other_map_points < 1 ||
		params.offset_other_map_points >= params.decimation_other_map_points)
		throw std::invalid_argument(
			"CSegmentMap::determineMatching2D: need decimation_other_map_points >= 1 and "
			"offset_other_map_points < decimation_other_map_points");
	const size_t n = other.size();
	if (n == 0 || m_segments.empty()) return;

	const auto& xs = other.getPointsBufferRef_x();
	const auto& ys = other.getPointsBufferRef_y();
	const auto& zs = other.getPointsBufferRef_z();
	const double c = std::cos(otherMapPose.phi()), s = std::sin(otherMapPose.phi());
	const double ang = std::max(0.0f, params.maxAngularDistForCorrespondence);
	const double lin = std::max(0.0f, params.maxDistForCorrespondence);

	// One index for every point: its reach is the largest gate of any point.
	std::vector<TPoint2D> global(n);
	double max_gate = lin;
	for (size_t i = params.offset_other_map_points; i < n; i += params.decimation_other_map_points)
	{
		global[i] = {otherMapPose.x() + c * xs[i] - s * ys[i], otherMapPose.y() + s * xs[i] + c * ys[i]};
		if (ang > 0)
			max_gate = std::max(max_gate, lin + ang * std::hypot(global[i].x - params.angularDistPivotPoint.x,
														global[i].y - params.angularDistPivotPoint.y));
	}
	if (!(max_gate > 0)) return;
	const auto idx = index(max_gate);

	double sum_sq = 0;
	size_t matched = 0;
	for (size_t i = params.offset_other_map_points; i < n; i += params.decimation_other_map_points)
	{
		const TPoint2D& g = global[i];
		double gate = lin;
		if (ang > 0)
			gate += ang * std::hypot(g.x - params.angularDistPivotPoint.x, g.y - params.angularDistPivotPoint.y);
		gate = std::min(gate, idx->maxDistance());
		const auto q = idx->nearest(g, gate);
		if (!q || !(q->distance < gate)) continue;
		mrpt::tfest::TMatchingPair& p = correspondences.emplace_back();
		p.globalIdx = static_cast<uint32_t>(q->segment);
		p.global = {static_cast<float>(q->closest.x), static_cast<float>(q->closest.y), 0.0f};
		p.localIdx = static_cast<uint32_t>(i);
		p.local = {xs[i], ys[i], zs[i]};
		p.errorSquareAfterTransformation = static_cast<float>(q->distance * q->distance);
		sum_sq += q->distance * q->distance;
		matched++;
	}
	extraResults.sumSqrDist = matched ? static_cast<float>(sum_sq / matched) : 0.0f;
	extraResults.correspondencesRatio =
		static_cast<float>(params.decimation_other_map_points * matched) / static_cast<float>(n);
}

float CSegmentMap::compute3DMatchingRatio(
	const mrpt::maps::CMetricMap* otherMap, const mrpt::poses::CPose3D& otherMapPose,
	const mrpt::maps::TMatchingRatioParams& params) const
{
	const auto& other = asPointsMap(otherMap, "compute3DMatchingRatio");
	const size_t n = other.size();
	if (n == 0 || m_segments.empty() || !(params.maxDistForCorr > 0)) return 0;
	const auto idx = index(params.maxDistForCorr);
	const double gate = std::min<double>(params.maxDistForCorr, idx->maxDistance());
	size_t hits = 0;
	for (size_t i = 0; i < n; i++)
	{
		double x, y, z;
		other.getPoint(i, x, y, z);
		double gx, gy, gz;
		otherMapPose.composePoint(x, y, z, gx, gy, gz);
		const auto q = idx->nearest({gx, gy}, gate);
		if (q && q->distance < gate) hits++;
	}
	return static_cast<float>(hits) / static_cast<float>(n);
}

float CSegmentMap::squareDistanceToClosestCorrespondence(float x0, float y0) const
{
	const double d = distanceToNearest({x0, y0});
	return static_cast<float>(d * d);
}

// --- likelihood --------------------------------------------------------------------

bool CSegmentMap::internal_canComputeObservationLikelihood(const mrpt::obs::CObservation& obs) const
{
	const auto* scan = dynamic_cast<const mrpt::obs::CObservation2DRangeScan*>(&obs);
	return scan && scan->isPlanarScan(likelihoodOptions.horizontalTolerance);
}

double CSegmentMap::computeLikelihoodField(
	const mrpt::maps::CPointsMap& points, const mrpt::poses::CPose2D& pose) const
{
	const SegmentMapLikelihoodOptions& o = likelihoodOptions;
	const size_t n = points.size();
	if (n == 0) return -100;  // as the grid: no way to weigh it
	const size_t step = n < 10 ? 1 : std::max<uint32_t>(1, o.LF_decimation);
	const auto idx = likelihoodIndex();
	const std::vector<float>& tab = o.LF_alternateAverageMethod ? idx->lik : idx->log_lik;
	// The pose relative to the index's corner, in floats (as the points).
	const float c = static_cast<float>(std::cos(pose.phi())), s = static_cast<float>(std::sin(pose.phi()));
	const float ox = static_cast<float>(pose.x() - idx->x0), oy = static_cast<float>(pose.y() - idx->y0);
	const auto& xs = points.getPointsBufferRef_x();
	const auto& ys = points.getPointsBufferRef_y();

	double sum = 0;
	size_t used = 0;
	for (size_t i = 0; i < n; i += step)
	{
		sum += idx->at(tab, idx->d2Local(ox + c * xs[i] - s * ys[i], oy + s * xs[i] + c * ys[i]));
		used++;
	}
	return o.LF_alternateAverageMethod ? std::log(sum / static_cast<double>(used)) : sum;
}

double CSegmentMap::internal_computeObservationLikelihood(
	const mrpt::obs::CObservation& obs, const mrpt::poses::CPose3D& takenFrom) const
{
	// MRPT's class id, not a dynamic_cast: this runs once per particle.
	if (obs.GetRuntimeClass() != CLASS_ID(mrpt::obs::CObservation2DRangeScan)) return -10;
	const auto* scan = static_cast<const mrpt::obs::CObservation2DRangeScan*>(&obs);
	// As the grid: an observation it cannot weigh, or a tilted scan, -10.
	if (!scan->isPlanarScan(likelihoodOptions.horizontalTolerance)) return -10;
	mrpt::maps::CPointsMap::TInsertionOptions opts;
	opts.minDistBetweenLaserPoints = static_cast<float>(likelihoodOptions.min_point_spacing);
	opts.isPlanarMap = true;
	opts.horizontalTolerance = static_cast<float>(likelihoodOptions.horizontalTolerance);
	const auto* pts = scan->buildAuxPointsMap<mrpt::maps::CPointsMap>(&opts);
	if (!pts) return -100;
	return computeLikelihoodField(*pts, mrpt::poses::CPose2D(takenFrom));
}

// --- output ------------------------------------------------------------------------

void CSegmentMap::saveMetricMapRepresentationToFile(const std::string& filNamePrefix) const
{
	const std::string path = filNamePrefix + "_segments.txt";
	const std::string tmp = path + ".tmp";
	{
		std::ofstream f(tmp, std::ios::trunc);
		if (!f) throw std::runtime_error("CSegmentMap: cannot write " + tmp);
		f.precision(17);
		f << "# x1 y1 x2 y2 (m), one wall segment per line\n";
		for (const auto& s : m_segments)
			f << s.point1.x << ' ' << s.point1.y << ' ' << s.point2.x << ' ' << s.point2.y << '\n';
		f.flush();
		if (!f) throw std::runtime_error("CSegmentMap: cannot write " + tmp);
	}
	if (std::rename(tmp.c_str(), path.c_str()) != 0)
	{
		std::remove(tmp.c_str());
		throw std::runtime_error("CSegmentMap: cannot rename " + tmp + " to " + path);
	}
}

void CSegmentMap::getVisualizationInto(mrpt::opengl::CSetOfObjects& outObj) const
{
	if (!genericMapParams.enableSaveAs3DObject) return;
	const SegmentMapRenderOptions& ro = renderOptions;
	const float z = static_cast<float>(ro.z);
	if (ro.wall_height > 0)
	{
		auto faces = mrpt::opengl::CSetOfTriangles::Create();
		const float top = z + static_cast<float>(ro.wall_height);
		for (const auto& s : m_segments)
		{
			const mrpt::math::TPoint3Df a(s.point1.x, s.point1.y, z), b(s.point2.x, s.point2.y, z);
			const mrpt::math::TPoint3Df at(a.x, a.y, top), bt(b.x, b.y, top);
			faces->insertTriangle(mrpt::opengl::TTriangle(a, b, bt));
			faces->insertTriangle(mrpt::opengl::TTriangle(a, bt, at));
		}
		faces->setColor(ro.r, ro.g, ro.b);
		outObj.insert(faces);
	}
	else
	{
		auto lines = mrpt::opengl::CSetOfLines::Create();
		for (const auto& s : m_segments)
			lines->appendLine(s.point1.x, s.point1.y, z, s.point2.x, s.point2.y, z);
		lines->setLineWidth(static_cast<float>(ro.line_width));
		lines->setColor(ro.r, ro.g, ro.b);
		outObj.insert(lines);
	}
	if (!m_graph.doors.empty())
	{
		auto doors = mrpt::opengl::CSetOfLines::Create();
		for (const auto& d : m_graph.doors)
		{
			const TPoint2D& a = m_graph.vertices[d.a];
			const TPoint2D& b = m_graph.vertices[d.b];
			doors->appendLine(a.x, a.y, z, b.x, b.y, z);
		}
		doors->setLineWidth(static_cast<float>(ro.line_width));
		doors->setColor(ro.door_r, ro.door_g, ro.door_b);
		outObj.insert(doors);
	}
}

std::string CSegmentMap::asString() const
{
	std::ostringstream s;
	s << "CSegmentMap: " << m_segments.size() << " segments";
	if (!m_graph.empty())
		s << ", graph of " << m_graph.vertices.size() << " vertices, " << m_graph.walls.size()
		  << " walls, " << m_graph.doors.size() << " doors";
	return s.str();
}

// --- serialization -----------------------------------------------------------------

uint8_t CSegmentMap::serializeGetVersion() const { return 0; }

void CSegmentMap::serializeTo(mrpt::serialization::CArchive& out) const
{
	out << genericMapParams;
	out.WriteAs<uint32_t>(m_segments.size());
	for (const auto& s : m_segments) out << s.point1.x << s.point1.y << s.point2.x << s.point2.y;
	out.WriteAs<uint32_t>(m_graph.vertices.size());
	for (const auto& v : m_graph.vertices) out << v.x << v.y;
	writeEdges(out, m_graph.walls);
	writeEdges(out, m_graph.doors);
	writeLikelihood(out, likelihoodOptions);
	writeRender(out, renderOptions);
}

void CSegmentMap::serializeFrom(mrpt::serialization::CArchive& in, uint8_t version)
{
	if (version != 0)
		corrupt("unknown version " + std::to_string(version) + " (this build reads version 0)");
	// Read into locals: a throw leaves this map as it was.
	mrpt::maps::TMapGenericParams generic;
	in >> generic;
	const uint32_t n = readCount(in, kMaxSegments, "segment");
	std::vector<TSegment2D> segments;
	segments.reserve(std::min(n, kReserveAhead));
	for (uint32_t i = 0; i < n; i++)
	{
		const TPoint2D a = readPoint(in, "a segment"), b = readPoint(in, "a segment");
		if (!finite(a) || !finite(b)) corrupt("segment " + std::to_string(i) + " has a non-finite coordinate");
		segments.emplace_back(a, b);
	}
	SegmentMapGraph graph;
	const uint32_t nv = readCount(in, kMaxGraphItems, "vertex");
	graph.vertices.reserve(std::min(nv, kReserveAhead));
	for (uint32_t i = 0; i < nv; i++) graph.vertices.push_back(readPoint(in, "a vertex"));
	graph.walls = readEdges(in, "wall");
	graph.doors = readEdges(in, "door");
	SegmentMapLikelihoodOptions lik;
	SegmentMapRenderOptions render;
	readLikelihood(in, lik);
	readRender(in, render);
	try
	{
		graph.validate();
		lik.validate();
		render.validate();
	}
	catch (const std::invalid_argument& e)
	{
		corrupt(e.what());
	}
	genericMapParams = generic;
	m_segments = std::move(segments);
	m_graph = std::move(graph);
	likelihoodOptions = lik;
	renderOptions = render;
	dropIndex();
}

// --- map definition (CMultiMetricMap, INI) ------------------------------------------

CSegmentMap::TMapDefinition::TMapDefinition() = default;

void CSegmentMap::TMapDefinition::loadFromConfigFile_map_specific(
	const mrpt::config::CConfigFileBase& source, const std::string& sectionNamePrefix)
{
	likelihoodOpts.loadFromConfigFile(source, sectionNamePrefix + "_likelihoodOpts");
	renderOpts.loadFromConfigFile(source, sectionNamePrefix + "_renderOpts");
}

void CSegmentMap::TMapDefinition::dumpToTextStream_map_specific(std::ostream& out) const
{
	likelihoodOpts.dumpToTextStream(out);
	renderOpts.dumpToTextStream(out);
}

mrpt::maps::CMetricMap* CSegmentMap::internal_CreateFromMapDefinition(
	const mrpt::maps::TMetricMapInitializer& def_)
{
	const auto* def = dynamic_cast<const CSegmentMap::TMapDefinition*>(&def_);
	if (!def) throw std::invalid_argument("CSegmentMap: not a CSegmentMap map definition");
	auto* m = new CSegmentMap();
	m->likelihoodOptions = def->likelihoodOpts;
	m->renderOptions = def->renderOpts;
	return m;
}

// --- registration --------------------------------------------------------------------

void registerSegmentMapClasses()
{
	mrpt::rtti::registerClass(CLASS_ID(CSegmentMap));
}

}  // namespace mrpt_rpv

MRPT_INITIALIZER(registerAllClasses_mrpt_rpv) { mrpt_rpv::registerSegmentMapClasses(); }
