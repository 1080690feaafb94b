// Private to the structure stage: the free space cut into rooms by walls
// and doors, as a label image, and the doors that do separate rooms.
#pragma once

#include <opencv2/core.hpp>

#include <functional>
#include <vector>

#include "cell_map.h"
#include "doors.h"
#include "wall_graph.h"

namespace mrpt_rpv::structure
{
/** Rooms as labels on the grid (CV_32S, row = grid row): 0 none, 1..n. */
struct RoomLabels
{
	cv::Mat labels;
	int n = 0;
	/** Per room (index id - 1): its free cells, and whether it is closed
	 * (no free cell of it next to unknown space or the grid's edge). */
	std::vector<size_t> free_cells;
	std::vector<bool> closed;
};

/** The free cells cut by the barriers -- wall cells, the wall graph's
 * edges and the doors, each drawn as an 8-connected line -- into 4-connected
 * regions; doors that do not separate two regions of at least door_room_area
 * are dropped (from `doors`) and the regions made again; regions smaller
 * than min_room_area join the neighbour they touch most; regions bounded
 * less than room_wall_fraction by barriers and smaller than open_area are
 * dropped (laser fans into the unknown); then every room grows over the
 * barrier cells next to it, up to the middle of the walls (so that its
 * polygon holds all its free cells). */
RoomLabels partitionRooms(const CellMap& map, const CellGraph& g, std::vector<CellDoor>& doors,
						  const StructureOptions& o, const std::function<bool()>& cancelled = {});

/** The labels on either side of a door: the first labelled cell along its
 * normal from its middle, up to 4 cells each way (0: none). */
std::pair<int, int> doorSides(const CellGraph& g, const CellDoor& d, const cv::Mat& labels);

}  // namespace mrpt_rpv::structure
