// Private to the structure stage: door candidates in the wall graph.
#pragma once

#include <vector>

#include "cell_map.h"
#include "wall_graph.h"

namespace mrpt_rpv::structure
{
/** A door between two vertices of a CellGraph. */
struct CellDoor
{
	size_t a = 0, b = 0;
};

/** Candidate doors: gaps of door width (door_min_width .. door_max_width)
 * in wall lines -- between two wall ends whose walls both point across the
 * gap (within door_align_deg), from a wall end along its wall to the side
 * of another wall (which gets a vertex there), or, read off the cells,
 * where a wall line stops and starts again (the jambs of real doorways are
 * often clutter, so their vertices are no wall ends; both ends get vertices
 * on the nearest edges) -- that cross no wall and run over cells that are
 * not walls. Chosen greedily, narrowest first, each wall end in one door at
 * most, doors not crossing. Whether a candidate separates two free regions
 * is decided by the rooms (rooms.h). */
std::vector<CellDoor> doorCandidates(const CellMap& map, CellGraph& g, const StructureOptions& o);

}  // namespace mrpt_rpv::structure
