// The [STRUCTURE] options: keys, strict loading, validation.
#include <mrpt_rpv/structure/structure_options.h>

#include <cmath>

#include "detail/ini_util.h"

namespace mrpt_rpv
{
using namespace detail;

namespace
{
using O = StructureOptions;

std::vector<IniKey<O>> defs()
{
	return {
		iniKey("occupied_threshold", &O::occupied_threshold, "p_occ >= this is a wall cell"),
		iniKey("free_threshold", &O::free_threshold, "p_occ <= this is a free cell"),
		iniKey("snap_cells", &O::snap_cells, "a wall end moves at most this far to meet a wall, cells"),
		iniKey("collinear_deg", &O::collinear_deg, "walls meeting this close to straight are one wall line, deg"),
		iniKey("junction_evidence", &O::junction_evidence, "fraction of an added junction piece on wall cells"),
		iniKey("door_min_width", &O::door_min_width, "narrowest door or opening, m"),
		iniKey("door_max_width", &O::door_max_width, "widest door or opening, m"),
		iniKey("door_align_deg", &O::door_align_deg, "a door between two wall ends runs along both walls within this, deg"),
		iniKey("door_jamb_walls", &O::door_jamb_walls, "a jamb's connected walls are this long in all, m"),
		iniKey("min_room_area", &O::min_room_area, "smaller free regions join a neighbouring room, m^2"),
		iniKey("door_room_area", &O::door_room_area, "a door separates two free regions this large, m^2"),
		iniKey("room_wall_fraction", &O::room_wall_fraction, "regions bounded less by walls than this and ..."),
		iniKey("open_area", &O::open_area, "... smaller than this (m^2) are not rooms (ray fans)"),
		iniKey("polygon_tolerance_cells", &O::polygon_tolerance_cells, "polygons follow the cells within this, cells"),
	};
}

}  // namespace

void StructureOptions::loadFromConfigFile(const mrpt::config::CConfigFileBase& source, const std::string& section)
{
	loadIni(*this, defs(), source, section);
}

void StructureOptions::saveToConfigFile(mrpt::config::CConfigFileBase& target, const std::string& section) const
{
	saveIni(*this, defs(), target, section);
}

const std::vector<std::string>& StructureOptions::keys()
{
	static const std::vector<std::string> k = iniKeyNames(defs());
	return k;
}

std::vector<std::pair<std::string, std::string>> StructureOptions::values() const
{
	return iniValues(*this, defs());
}

void StructureOptions::validate() const
{
	requireOption(finiteIn(occupied_threshold, 0.5, 1), "occupied_threshold", "must be in [0.5, 1]");
	requireOption(finiteIn(free_threshold, 0, 0.5), "free_threshold", "must be in [0, 0.5]");
	requireOption(finiteIn(snap_cells, 0, 100), "snap_cells", "must be in [0, 100] cells");
	requireOption(finiteIn(collinear_deg, 0, 60), "collinear_deg", "must be in [0, 60] degrees");
	requireOption(finiteIn(junction_evidence, 0, 1), "junction_evidence", "must be in [0, 1]");
	requireOption(finiteIn(door_min_width, 0, 100), "door_min_width", "must be in [0, 100] m");
	requireOption(finiteIn(door_max_width, door_min_width, 100), "door_max_width", "must be in [door_min_width, 100] m");
	requireOption(finiteIn(door_align_deg, 0, 90), "door_align_deg", "must be in [0, 90] degrees");
	requireOption(finiteIn(door_jamb_walls, 0, 1e6), "door_jamb_walls", "must be in [0, 1e6] m");
	requireOption(finiteIn(min_room_area, 0, 1e6), "min_room_area", "must be in [0, 1e6] m^2");
	requireOption(finiteIn(door_room_area, 0, 1e6), "door_room_area", "must be in [0, 1e6] m^2");
	requireOption(finiteIn(room_wall_fraction, 0, 1), "room_wall_fraction", "must be in [0, 1]");
	requireOption(finiteIn(open_area, 0, 1e9), "open_area", "must be in [0, 1e9] m^2");
	requireOption(finiteIn(polygon_tolerance_cells, 0, 100), "polygon_tolerance_cells", "must be in [0, 100] cells");
}

}  // namespace mrpt_rpv
