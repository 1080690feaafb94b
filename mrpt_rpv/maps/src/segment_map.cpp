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
#include <limits>
#include <sstream>
#include <cstring>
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

bool CSegmentMap::canComputeObservationLikelihood(const mrpt::obs::CObservation& obs) const
{
	return internal_canComputeObservationLikelihood(obs);
}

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
	const double z_random = o.LF_zRandom / o.LF_maxRange;
	const double q_hit = -0.5 / (o.LF_stdHit * o.LF_stdHit);
	const double cap = o.LF_maxCorrsDistance;
	const size_t step = n < 10 ? 1 : std::max<uint32_t>(1, o.LF_decimation);
	const auto idx = m_segments.empty() ? nullptr : index(cap);
	const double c = std::cos(pose.phi()), s = std::sin(pose.phi());
	const auto& xs = points.getPointsBufferRef_x();
	const auto& ys = points.getPointsBufferRef_y();

	double sum = 0;
	size_t used = 0;
	for (size_t i = 0; i < n; i += step)
	{
		const TPoint2D g{pose.x() + c * xs[i] - s * ys[i], pose.y() + s * xs[i] + c * ys[i]};
		double d = cap;
		if (idx)
			if (const auto q = idx->nearest(g, cap)) d = std::min(cap, q->distance);
		double d2 = d * d;
		if (o.LF_useSquareDist) d2 *= d2;
		const double lik = z_random + o.LF_zHit * std::exp(q_hit * d2);
		sum += o.LF_alternateAverageMethod ? lik : std::log(lik);
		used++;
	}
	return o.LF_alternateAverageMethod ? std::log(sum / static_cast<double>(used)) : sum;
}

double CSegmentMap::internal_computeObservationLikelihood(
	const mrpt::obs::CObservation& obs, const mrpt::poses::CPose3D& takenFrom) const
{
	const auto* scan = dynamic_cast<const mrpt::obs::CObservation2DRangeScan*>(&obs);
	// As the grid: an observation it cannot weigh, or a tilted scan, -10.
	if (!scan || !scan->isPlanarScan(likelihoodOptions.horizontalTolerance)) return -10;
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
