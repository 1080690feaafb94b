// mrpt_rpv: the options of the structure stage, an MRPT CLoadableOptions
// (INI section [STRUCTURE]).
#pragma once

#include <mrpt/config/CLoadableOptions.h>

#include <string>
#include <utility>
#include <vector>

namespace mrpt_rpv
{
/** Every field is an INI key of [STRUCTURE] with the same name; the
 * defaults below are those of a default-constructed object. validate()
 * (called by buildStructure()) throws std::invalid_argument naming the key. */
struct StructureOptions : public mrpt::config::CLoadableOptions
{
	// --- reading the grid ---------------------------------------------------
	/** p_occ >= this is a wall cell (evidence for junctions). */
	double occupied_threshold = 0.65;
	/** p_occ <= this is a free cell (rooms, free space, doors). */
	double free_threshold = 0.35;

	// --- the wall graph -----------------------------------------------------
	/** A wall end moves at most this far (cells) to meet another wall at a
	 * corner or junction: walls in grids are a few cells thick and a
	 * segment may stop short of (or run past) the wall it meets. */
	double snap_cells = 5.0;
	/** Walls meeting end to end closer than this (degrees) to straight are
	 * one wall line (a vertex where the wall bends, not a junction). */
	double collinear_deg = 20.0;
	/** A piece added to close a junction must run over wall cells (within
	 * 1.5 cells) for at least this fraction of its length; unknown cells are
	 * allowed for the rest, free cells away from walls never. */
	double junction_evidence = 0.5;

	// --- doors ----------------------------------------------------------------
	/** A gap in a wall line of this width (metres) that separates two free
	 * regions is a door (the defaults span interior doors to double doors
	 * and wide openings). */
	double door_min_width = 0.6;
	double door_max_width = 2.0;
	/** A gap between two wall ends must run along both walls (degrees). */
	double door_align_deg = 30.0;
	/** A door's jambs end walls whose connected walls are at least this long
	 * in all (metres): the small outlines of furniture and clutter, apart
	 * from the building's walls, make no doors. 0: any wall end. (Larger
	 * values drop more clutter doors but also the doors of maps whose walls
	 * come in short pieces.) */
	double door_jamb_walls = 0.5;

	// --- rooms ------------------------------------------------------------------
	/** Free regions smaller than this (m^2) join the neighbouring room they
	 * touch most (or are left out without one). */
	double min_room_area = 1.0;
	/** A door stays only where it separates two free regions of at least
	 * this area each (m^2): gaps between furniture and walls, which cut
	 * off pieces of a room, make no doors (regions enclosed by walls alone
	 * are rooms down to min_room_area). */
	double door_room_area = 2.0;
	/** A region whose boundary is less than this fraction walls and doors
	 * (the rest unexplored) and that is smaller than open_area is not a
	 * room: fans of laser rays through gaps into the unknown. */
	double room_wall_fraction = 0.3;
	double open_area = 30.0;
	/** Room and free-space polygons follow the cells within this many cells
	 * (Douglas-Peucker tolerance). */
	double polygon_tolerance_cells = 1.0;

	/** Reads the keys present in [section]; unknown keys or unparsable
	 * values throw std::invalid_argument naming the key. */
	void loadFromConfigFile(const mrpt::config::CConfigFileBase& source, const std::string& section) override;
	/** Writes every key with a comment. */
	void saveToConfigFile(mrpt::config::CConfigFileBase& target, const std::string& section) const override;
	/** Throws std::invalid_argument("<key>: <problem>") for a value out of
	 * range. */
	void validate() const;
	/** The INI keys, in the order saveToConfigFile() writes them. */
	static const std::vector<std::string>& keys();
	/** (key, value as written to INI files) for every key, in keys() order. */
	std::vector<std::pair<std::string, std::string>> values() const;
};

}  // namespace mrpt_rpv
