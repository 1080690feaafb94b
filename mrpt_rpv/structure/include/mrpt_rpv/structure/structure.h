// mrpt_rpv: from segments to a vector map -- walls on shared vertices, doors,
// rooms and free space as polygons, the frontier to unexplored space.
//
//   mrpt_rpv::Result r = mrpt_rpv::vectorize(grid, options);
//   mrpt_rpv::Structure s = mrpt_rpv::buildStructure(grid, r.segments, {});
//   for (const auto& room : s.rooms) ... room.polygon.outer, room.area_m2
//   for (const auto& w : s.graph.walls) ... s.graph.vertices[w.a], [w.b]
//
// Metres in the map frame throughout. See structure_options.h for [STRUCTURE].
#pragma once

#include <mrpt/math/TPoint2D.h>
#include <mrpt/math/TSegment2D.h>
#include <mrpt_rpv/structure/structure_options.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace mrpt::maps
{
class COccupancyGridMap2D;
}

namespace mrpt_rpv
{
using mrpt::math::TPoint2D;
using mrpt::math::TSegment2D;

/** A wall: an edge of the wall graph between two vertex indices. */
struct WallEdge
{
	size_t a = 0, b = 0;
	bool operator==(const WallEdge& o) const { return a == o.a && b == o.b; }
};

/** Walls that share their vertices: a corner or junction is one vertex,
 * whatever number of walls meet there. */
struct WallGraph
{
	std::vector<TPoint2D> vertices;
	std::vector<WallEdge> walls;
	/** Maximal paths through vertices where exactly two walls meet (a
	 * straight wall, or a curved wall as a chain of short edges), as vertex
	 * indices; a closed loop repeats its first vertex at the end. */
	std::vector<std::vector<size_t>> chains;

	/** Walls meeting at each vertex. */
	std::vector<size_t> degrees() const;
	/** The walls as segments (vertices[a] -> vertices[b]). */
	std::vector<TSegment2D> segments() const;
};

/** A door or opening: the free span between two vertices of the graph (the
 * jambs: wall ends, or a point on a wall the span ends at). */
struct Door
{
	size_t a = 0, b = 0;  //!< vertex indices of WallGraph::vertices
	double width_m = 0;	 //!< |vertices[a] vertices[b]|
	int room_a = 0, room_b = 0;	 //!< the rooms on either side (ids; 0 = none)
};

/** A polygon with holes: rings of vertices, not closed (the last vertex is
 * not the first repeated), outer counter-clockwise, holes clockwise. */
struct Polygon
{
	std::vector<TPoint2D> outer;
	std::vector<std::vector<TPoint2D>> holes;
};

/** A room: a part of the free space bounded by walls and doors. */
struct Room
{
	int id = 0;	 //!< 1, 2, ...: Structure::rooms[id - 1]
	Polygon polygon;
	double area_m2 = 0;	 //!< of the polygon (holes excluded)
	TPoint2D centroid{0, 0};	//!< of the polygon (may lie outside an L shape)
	TPoint2D label_point{0, 0};	 //!< a point inside the polygon
	/** The rooms reached through each door: (room id, door index). */
	std::vector<std::pair<int, size_t>> neighbours;
	/** Its boundary is walls and doors only: no free cell of it borders
	 * unexplored space or the map's edge (unknown cells within 2 cells of a
	 * wall, and unknown pockets inside the room, are not unexplored space). */
	bool closed = false;
	size_t free_cells = 0;	//!< free cells of the grid in the room
};

/** What buildStructure() measured and how it ended. */
struct StructureStats
{
	size_t input_segments = 0;
	size_t junctions = 0;  //!< vertices where 3 or more walls meet, or 2 at an angle
	size_t dangling_ends = 0;  //!< vertices with one wall
	size_t snapped_ends = 0;  //!< segment ends moved onto a junction
	size_t door_candidates = 0;
	size_t closed_rooms = 0;
	double closed_room_fraction = 0;  //!< closed rooms / rooms (0 if none)
	double elapsed_s = 0;
	/** Where the time went, seconds: the wall graph, door candidates, the
	 * room partition, the room polygons, free space and frontiers. */
	struct Timing
	{
		double graph_s = 0, doors_s = 0, rooms_s = 0, polygons_s = 0, free_space_s = 0;
	} timing;
	bool cancelled = false;	 //!< stopped early: what is there is valid but partial
	std::vector<std::string> warnings;
};

/** The vector map: the wall graph, doors, rooms, free space, frontiers. */
struct Structure
{
	WallGraph graph;
	std::vector<Door> doors;
	std::vector<Room> rooms;
	/** The free cells of the grid as polygons with holes (obstacles),
	 * largest first: the space a coverage planner may use. */
	std::vector<Polygon> free_space;
	/** Where free space meets unexplored space, as polylines. */
	std::vector<std::vector<TPoint2D>> frontiers;
	StructureStats stats;
};

/** Called between steps with the fraction done; return false to cancel
 * (buildStructure() returns what it has, stats.cancelled set). */
using StructureProgress = std::function<bool(double fraction_done)>;

/** The vector map of `grid` from its wall segments (e.g. Result::segments
 * of vectorize()). Throws std::invalid_argument (naming the key) for invalid
 * options; never for an odd map (no walls, no free space, walls that never
 * close: a valid result with fewer or no rooms). Every polygon is valid
 * (closed rings, not self-intersecting, holes inside) and rooms do not
 * overlap. Deterministic; thread-safe for concurrent calls. */
Structure buildStructure(
	const mrpt::maps::COccupancyGridMap2D& grid, const std::vector<TSegment2D>& segments,
	const StructureOptions& options = {}, const StructureProgress& progress = {});

/** The rooms rasterized onto `grid`: per cell (row-major, row 0 = the
 * grid's row 0, i.e. the lowest y) the id of the room whose polygon holds
 * the cell centre, 0 for none. */
std::vector<int32_t> rasterizeRooms(const Structure& s, const mrpt::maps::COccupancyGridMap2D& grid);

}  // namespace mrpt_rpv
