// mrpt_rpv: the vector map as an MRPT metric map (CMetricMap), so that
// MRPT's own machinery takes it: CICP aligns points to it, the particle
// filters weigh scans against it, CMultiMetricMap holds one from an INI
// [MetricMap] section, CArchive serializes it, classFactory() creates it.
#pragma once

#include <mrpt/config/CLoadableOptions.h>
#include <mrpt/maps/CMetricMap.h>
#include <mrpt/math/TSegment2D.h>
#include <mrpt/serialization/CSerializable.h>
#include <mrpt_rpv/structure/structure.h>

#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace mrpt::maps
{
class CPointsMap;
}

namespace mrpt_rpv
{
class SegmentIndex;
namespace detail
{
struct LikelihoodIndex;
}

/** How a scan is weighed against the walls (the likelihood field of Thrun,
 * Burgard & Fox): the same keys, meanings and defaults as
 * COccupancyGridMap2D::TLikelihoodOptions' likelihood field
 * (likelihoodMethod = lmLikelihoodField_Thrun), with the distance to the
 * nearest wall measured to the segments (in float precision) instead of to
 * cell centres.
 * Per scan point (every LF_decimation-th), with d the distance to the
 * nearest wall capped at LF_maxCorrsDistance:
 *   lik = LF_zRandom / LF_maxRange + LF_zHit * exp(-d^2 / (2 LF_stdHit^2))
 * (d^2 squared once more with LF_useSquareDist, as the grid does), and the
 * scan's log-likelihood is the sum of log(lik) (or, with
 * LF_alternateAverageMethod, the log of their mean). INI section e.g.
 * [<MetricMap>_mrpt_rpv::CSegmentMap_00_likelihoodOpts]; strict: an unknown
 * key or a value out of range throws std::invalid_argument naming the key. */
struct SegmentMapLikelihoodOptions : public mrpt::config::CLoadableOptions
{
	double LF_stdHit = 0.35;  //!< sigma of the hit model, m
	double LF_zHit = 0.95;	//!< weight of the hit model
	double LF_zRandom = 0.05;  //!< weight of random readings
	double LF_maxRange = 81.0;	//!< range of random readings, m
	uint32_t LF_decimation = 5;	 //!< use every n-th scan point
	double LF_maxCorrsDistance = 0.3;  //!< distances are capped here, m
	bool LF_useSquareDist = false;	//!< square d^2 once more (as the grid)
	bool LF_alternateAverageMethod = false;	 //!< log of the mean, not the sum of logs
	/** Scans tilted more than this are not weighed (as the grid's
	 * insertionOptions.horizontalTolerance), rad. */
	double horizontalTolerance = 0.0008726646259971648;	 // 0.05 deg
	/** Scan points closer than this to the previous one are merged before
	 * weighing, m (the grid uses half its resolution). */
	double min_point_spacing = 0.025;

	void loadFromConfigFile(
		const mrpt::config::CConfigFileBase& source,
		const std::string& section) override;
	/** Writes every key with a comment (a complete, valid [section]). */
	void saveToConfigFile(
		mrpt::config::CConfigFileBase& target,
		const std::string& section) const override;
	/** Throws std::invalid_argument("<key>: <problem>") for a value out of
	 * range. */
	void validate() const;
	static const std::vector<std::string>& keys();
};

/** How getVisualizationInto() draws the map. INI section
 * [<MetricMap>_mrpt_rpv::CSegmentMap_00_renderOpts]. */
struct SegmentMapRenderOptions : public mrpt::config::CLoadableOptions
{
	/** 0: walls as lines on the floor; > 0: walls as vertical faces this
	 * high, m. */
	double wall_height = 0;
	double line_width = 2;	//!< pixels, for lines
	double z = 0;  //!< height of the floor, m
	/** Colour, 0..1. */
	double r = 0.1, g = 0.1, b = 0.6;
	/** Doors of the graph (if any) drawn as lines of this colour. */
	double door_r = 0.9, door_g = 0.5, door_b = 0.1;

	void loadFromConfigFile(
		const mrpt::config::CConfigFileBase& source,
		const std::string& section) override;
	void saveToConfigFile(
		mrpt::config::CConfigFileBase& target,
		const std::string& section) const override;
	void validate() const;
	static const std::vector<std::string>& keys();
};

/** The wall graph and doors a CSegmentMap may carry (see
 * buildStructure()): the vertices the walls share, the walls as vertex
 * pairs, the doors as vertex pairs. */
struct SegmentMapGraph
{
	std::vector<mrpt::math::TPoint2D> vertices;
	std::vector<WallEdge> walls;
	std::vector<WallEdge> doors;

	bool empty() const { return vertices.empty(); }
	bool operator==(const SegmentMapGraph& o) const;
	/** The graph and doors of a built structure. */
	static SegmentMapGraph FromStructure(const Structure& s);
	/** Throws std::invalid_argument unless every coordinate is finite and
	 * every index names a vertex. */
	void validate() const;
};

/** A map of wall segments (metres, map frame) as a CMetricMap.
 *
 * - Matching (CICP, icpClassic, with this map as m1, the reference): the
 *   correspondence of a point of the other map (a CPointsMap) is the
 *   closest point of the nearest segment within
 *   TMatchingParams::maxDistForCorrespondence (plus its angular term);
 *   globalIdx is that segment's index. onlyUniqueRobust is ignored (every
 *   point of a segment is a distinct reference point).
 * - Likelihood of a CObservation2DRangeScan: the likelihood field of
 *   SegmentMapLikelihoodOptions (particle filters:
 *   CMonteCarloLocalization2D); canComputeObservationLikelihood() is true
 *   for planar 2D scans (and genericMapParams.enableObservationLikelihood).
 * - insertObservation() refuses every observation (returns false): a vector
 *   map is made by vectorizing a grid, not by inserting scans.
 * - Serialization (version 0): the generic map parameters, the segments,
 *   the graph, the likelihood and render options. Reading checks every
 *   count against what the stream holds, every coordinate for finiteness
 *   and every index: a corrupt or truncated archive throws, never crashes
 *   nor allocates what the stream does not hold.
 *
 * Queries are const and safe to run concurrently; the spatial index they
 * share is built on first use (under a mutex) and dropped when the segments
 * change. */
class CSegmentMap : public mrpt::maps::CMetricMap
{
	DEFINE_SERIALIZABLE(CSegmentMap, mrpt_rpv)

   public:
	CSegmentMap();
	explicit CSegmentMap(std::vector<mrpt::math::TSegment2D> segments);
	CSegmentMap(const CSegmentMap& o);
	CSegmentMap& operator=(const CSegmentMap& o);
	~CSegmentMap() override;

	/** Replaces the segments (the graph stays); throws
	 * std::invalid_argument for a non-finite coordinate. */
	void setSegments(std::vector<mrpt::math::TSegment2D> segments);
	const std::vector<mrpt::math::TSegment2D>& segments() const { return m_segments; }
	size_t size() const { return m_segments.size(); }

	/** Replaces the graph (validated). */
	void setGraph(SegmentMapGraph graph);
	const SegmentMapGraph& graph() const { return m_graph; }

	SegmentMapLikelihoodOptions likelihoodOptions;
	SegmentMapRenderOptions renderOptions;

	/** Bytes held: the segments, the graph and the likelihood field's
	 * bucket grid and tables (built with the first weighed scan); of the
	 * matching index (built by the first match) only its copy of the
	 * segments. */
	size_t memoryBytes() const;

	/** Distance from p to the nearest segment, m (+inf for an empty map). */
	double distanceToNearest(const mrpt::math::TPoint2D& p) const;

	/** log-likelihood of the points of `points` (robot frame) seen from
	 * `pose` under the likelihood field (see SegmentMapLikelihoodOptions);
	 * -100 for no points, as the grid. */
	double computeLikelihoodField(
		const mrpt::maps::CPointsMap& points, const mrpt::poses::CPose2D& pose) const;

	// --- CMetricMap -------------------------------------------------------
	bool isEmpty() const override { return m_segments.empty(); }
	void determineMatching2D(
		const mrpt::maps::CMetricMap* otherMap,
		const mrpt::poses::CPose2D& otherMapPose,
		mrpt::tfest::TMatchingPairList& correspondences,
		const mrpt::maps::TMatchingParams& params,
		mrpt::maps::TMatchingExtraResults& extraResults) const override;
	/** The fraction of the other map's points (z ignored) within
	 * params.maxDistForCorr of a wall. */
	float compute3DMatchingRatio(
		const mrpt::maps::CMetricMap* otherMap,
		const mrpt::poses::CPose3D& otherMapPose,
		const mrpt::maps::TMatchingRatioParams& params) const override;
	float squareDistanceToClosestCorrespondence(float x0, float y0) const override;
	/** Writes <prefix>_segments.txt: "x1 y1 x2 y2" per line, metres. */
	void saveMetricMapRepresentationToFile(const std::string& filNamePrefix) const override;
	/** Walls as lines (renderOptions.wall_height == 0) or as vertical
	 * faces, doors as lines. */
	void getVisualizationInto(mrpt::opengl::CSetOfObjects& outObj) const override;
	std::string asString() const override;

	// clang-format off
	MAP_DEFINITION_START(CSegmentMap)
	SegmentMapLikelihoodOptions likelihoodOpts;
	SegmentMapRenderOptions renderOpts;
	MAP_DEFINITION_END(CSegmentMap)
	// clang-format on

   private:
	std::vector<mrpt::math::TSegment2D> m_segments;
	SegmentMapGraph m_graph;

	/** The nearest-segment index of the matching queries and the bucket
	 * grid of the likelihood field, each built on first use. */
	mutable std::mutex m_index_mutex;
	mutable std::shared_ptr<const SegmentIndex> m_index;
	mutable std::shared_ptr<const detail::LikelihoodIndex> m_lf_index;
	/** The index that answers queries up to `reach` metres. */
	std::shared_ptr<const SegmentIndex> index(double reach) const;
	/** The likelihood field's index for the current likelihoodOptions. */
	std::shared_ptr<const detail::LikelihoodIndex> likelihoodIndex() const;
	void dropIndex();

	void internal_clear() override;
	bool internal_insertObservation(
		const mrpt::obs::CObservation& obs,
		const std::optional<const mrpt::poses::CPose3D>& robotPose) override;
	double internal_computeObservationLikelihood(
		const mrpt::obs::CObservation& obs,
		const mrpt::poses::CPose3D& takenFrom) const override;
	bool internal_canComputeObservationLikelihood(
		const mrpt::obs::CObservation& obs) const override;
};

/** Registers CSegmentMap with MRPT's class registry (classFactory(),
 * CArchive::ReadObject()). Runs when the library is loaded; call it again
 * freely (idempotent), e.g. from a static build whose linker dropped the
 * initializer. */
void registerSegmentMapClasses();

}  // namespace mrpt_rpv
