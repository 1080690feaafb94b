// mrpt_rpv::io: every output format, chosen by the extension of its path.
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/math/TSegment2D.h>
#include <mrpt_rpv/io/export_options.h>
#include <mrpt_rpv/io/frame.h>
#include <mrpt_rpv/io/map_loader.h>
#include <mrpt_rpv/maps/CSegmentMap.h>
#include <mrpt_rpv/metrics.h>
#include <mrpt_rpv/options.h>
#include <mrpt_rpv/result.h>
#include <mrpt_rpv/structure/structure.h>

#include <string>
#include <vector>

namespace mrpt_rpv::io
{
/** The output formats. */
enum class OutputFormat
{
	Csv,  //!< .csv: x1,y1,x2,y2 (metres) with a header comment
	GeoJson,  //!< .geojson: FeatureCollection of LineStrings
	Svg,  //!< .svg: the grid picture with the segments over it, metres
	Png,  //!< .png: the same overlay as a raster picture, north up
	Dxf,  //!< .dxf: AutoCAD R12 LINE entities, metres
	Scene,	//!< .3Dscene: MRPT COpenGLScene (grid + CSetOfLines)
	Report,	 //!< .json: input, options, quality, run statistics, trace
	SdfWorld,  //!< .sdf or .world: a Gazebo SDF world, one box per straight wall
	RmfBuilding,  //!< .building.yaml: an OpenRMF traffic-editor building
	Nav2Zones,	//!< .nav2.yaml: Nav2 Vector Object Server parameters
	RouteGraph,	 //!< .route.geojson: a Nav2 Route Server graph (needs the structure)
	SegmentMap,	 //!< .segmentmap.gz: a serialized mrpt_rpv::CSegmentMap (MRPT CMetricMap)
};
/** The extension, with its dot: ".csv", ..., ".3Dscene", ".json", ".sdf",
 * ".building.yaml", ".nav2.yaml", ".route.geojson", ".segmentmap.gz". */
std::string extensionOf(OutputFormat f);
/** The format of an output path, by extension (case-insensitive; ".world"
 * is SdfWorld too, the longest extension wins: a.route.geojson is a route
 * graph); throws InputError naming the path and the supported extensions
 * otherwise. */
OutputFormat outputFormatOf(const std::string& path);
/** All formats, in the order of OutputFormat. */
const std::vector<OutputFormat>& allOutputFormats();
/** Whether the format needs the structure stage (rooms and doors): only the
 * route graph; the others fall back to the segments without it. */
bool needsStructure(OutputFormat f);

/** Everything an output may show. The pointers must outlive the call;
 * `result` may be null (segments that come from elsewhere). */
struct ExportData
{
	const mrpt::maps::COccupancyGridMap2D* grid = nullptr;
	const MapInfo* map = nullptr;
	/** The segments in the grid's frame (metres), e.g. Result::segments. */
	std::vector<mrpt::math::TSegment2D> segments;
	/** Grid frame -> the frame of the vector outputs. */
	FrameTransform frame;
	const Options* options = nullptr;
	const Result* result = nullptr;
	/** evaluateQuality(*grid, segments). */
	Quality quality;
	/** The program that writes the files, e.g. "rpv-convert 0.1.0". */
	std::string tool;
	/** Every output path of the run (listed in the report). */
	std::vector<std::string> outputs;
	/** The vector map of the segments (buildStructure(), grid frame), or
	 * null. With it, GeoJSON, SVG, PNG, DXF and the report show the wall
	 * graph, doors and rooms (see writeOutput()); the CSV and the .3Dscene
	 * stay the segments. */
	const Structure* structure = nullptr;
	const StructureOptions* structure_options = nullptr;  //!< listed in the report
	/** Options of the SDF, OpenRMF and Nav2 writers (null: the defaults). */
	const ExportOptions* export_options = nullptr;
};

/** A straight run of walls: one box of an SDF world. */
struct WallRun
{
	mrpt::math::TSegment2D segment;	 //!< from the run's first vertex to its last
	/** Whether more walls meet at each end (a corner or junction: the box
	 * reaches half a thickness past it to close the corner) or the wall ends
	 * there (a free end, a door jamb: the box stops at the vertex). */
	bool joined1 = false, joined2 = false;
	std::vector<size_t> walls;	//!< the WallGraph::walls it covers
};

/** The walls of `g` merged into straight runs: walls that continue each
 * other through a shared vertex (pointing on, not back) are one run while
 * every vertex of it lies within `tolerance` (metres) of the line through the
 * run's ends; at a junction the straightest continuation wins. Every wall is
 * in exactly one run. Deterministic (walls in index order). */
std::vector<WallRun> straightWallRuns(const WallGraph& g, double tolerance);

/** Writes `path` in the format of its extension, atomically. Throws
 * InputError (unknown extension, a route graph without data.structure) or
 * OutputError.
 * With data.structure (every coordinate through data.frame):
 * - GeoJSON: one Feature per wall chain (LineString through shared vertex
 *   coordinates, properties kind "wall", id, vertices, length_m), per door
 *   (LineString, kind "door", id, width_m, rooms [a, b]), per room (Polygon
 *   with holes, kind "room", id, area_m2, centroid, label_point, closed,
 *   neighbours [{room, door}]) and per free-space polygon (kind
 *   "free_space", id, area_m2); walls first. readSegmentsGeoJson() reads the
 *   walls only (features whose kind is absent or "wall").
 * - SVG and PNG: rooms filled and numbered, doors marked, the wall graph.
 * - DXF: layers WALLS (LINE per wall), DOORS (LINE per door), ROOMS (closed
 *   POLYLINE per ring: R12 has no LWPOLYLINE) and ROOM_LABELS (TEXT).
 * - Report: "structure" with the counts, the graph, doors, rooms and the
 *   graph's quality (evaluateQuality() of its walls).
 * The files of other tools (data.export_options):
 * - SDF world (SDFormat 1.6): a ground plane, a sun, and a static model
 *   "walls" with one box link per straightWallRuns() run (doors stay open);
 *   without a structure one box per segment.
 * - OpenRMF building (traffic-editor, coordinate_system reference_image):
 *   one level with the graph's vertices in the pixels of the grid's picture
 *   (x right, y down, one pixel a cell), walls and doors as vertex-index
 *   pairs, one floor per room (outer ring), a measurement that fixes the
 *   scale (metres per pixel = the resolution), and lanes from every room
 *   through its doors (the route graph).
 * - Nav2 Vector Object Server parameters (vector_object_server:
 *   ros__parameters: shapes ...): rooms, walls, doors, obstacles as chosen.
 * - Nav2 Route Server GeoJSON: a Point node per room (its label point, inside
 *   the room) and per door (its middle), two LineString edges (one each way)
 *   per room-door pair; ids unique over nodes and edges.
 * - Segment map (.segmentmap.gz): an mrpt_rpv::CSegmentMap of the segments
 *   and, with the structure, its wall graph and doors (segmentMapOf()), as
 *   writeSegmentMapFile() writes it; read it with readSegmentMapFile() or
 *   MRPT's CFileGZInputStream + archiveFrom(f) >> map. */
void writeOutput(const std::string& path, const ExportData& data);

/** Writes the fitness plot (best and mean fitness over generations) of
 * data.result->trace as SVG or PNG, by the extension of `path`. */
void writeFitnessPlot(const std::string& path, const ExportData& data);
/** Throws InputError unless `path` ends in .svg or .png. */
void checkPlotPath(const std::string& path);

// --- the writers behind writeOutput() (each atomic) --------------------------
void writeCsv(const std::string& path, const ExportData& data);
void writeGeoJson(const std::string& path, const ExportData& data);
void writeSvgOverlay(const std::string& path, const ExportData& data);
void writePngOverlay(const std::string& path, const ExportData& data);
void writeDxf(const std::string& path, const ExportData& data);
void writeScene(const std::string& path, const ExportData& data);
void writeReport(const std::string& path, const ExportData& data);
void writeSdfWorld(const std::string& path, const ExportData& data);
void writeRmfBuilding(const std::string& path, const ExportData& data);
void writeNav2Zones(const std::string& path, const ExportData& data);
void writeRouteGraph(const std::string& path, const ExportData& data);
void writeSegmentMap(const std::string& path, const ExportData& data);

/** The CSegmentMap of `data`: its segments and (with data.structure) the
 * wall graph's vertices, walls and doors, all through data.frame. */
CSegmentMap segmentMapOf(const ExportData& data);

}  // namespace mrpt_rpv::io
