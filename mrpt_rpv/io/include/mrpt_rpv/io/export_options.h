// mrpt_rpv::io: the options of the files other tools load (Gazebo SDF
// worlds, OpenRMF buildings, Nav2 zones and route graphs), an MRPT
// CLoadableOptions (INI section [EXPORT]).
#pragma once

#include <mrpt/config/CLoadableOptions.h>

#include <string>
#include <utility>
#include <vector>

namespace mrpt_rpv::io
{
/** Every field is an INI key of [EXPORT] with the same name; the defaults
 * are those of a default-constructed object. validate() throws
 * std::invalid_argument naming the key. */
struct ExportOptions : public mrpt::config::CLoadableOptions
{
	// --- .sdf / .world: a Gazebo world ----------------------------------------
	/** Wall boxes: height and thickness (metres). */
	double wall_height = 2.5;
	double wall_thickness = 0.15;
	/** Wall colour, "R G B A" in [0, 1] (ambient and diffuse). */
	std::string wall_colour = "0.7 0.7 0.7 1";
	/** A Gazebo classic material script name (e.g. Gazebo/Grey) used beside
	 * the colour; empty: the colour only (Gazebo Sim has no scripts). */
	std::string wall_material;
	/** Walls of the graph that continue each other in a straight line (their
	 * shared vertices within this distance, metres, of the line through the
	 * run's ends) are one box. */
	double merge_tolerance = 0.05;

	// --- .nav2.yaml: Nav2 Vector Object Server parameters ---------------------
	/** Which shapes, comma separated: rooms (closed polygons), walls (open
	 * polylines along the wall chains), doors (open polylines), obstacles
	 * (the holes of the free space, closed). */
	std::string nav2_kinds = "rooms,walls";
	/** OccupancyGrid values (-1 unknown, 0..100) of the shapes. */
	int nav2_room_value = 0;
	int nav2_wall_value = 100;
	int nav2_door_value = 0;
	int nav2_obstacle_value = 100;

	// --- every format ------------------------------------------------------------
	/** The frame of the Nav2 shapes and route nodes. */
	std::string frame_id = "map";
	/** The OpenRMF level name (.building.yaml). */
	std::string level_name = "L1";

	void loadFromConfigFile(const mrpt::config::CConfigFileBase& source, const std::string& section) override;
	void saveToConfigFile(mrpt::config::CConfigFileBase& target, const std::string& section) const override;
	/** Throws std::invalid_argument("<key>: <problem>") for a value out of
	 * range or a word that is not one of the documented ones. */
	void validate() const;
	/** The INI keys, in the order saveToConfigFile() writes them. */
	static const std::vector<std::string>& keys();
	/** (key, value as written to INI files) for every key, in keys() order. */
	std::vector<std::pair<std::string, std::string>> values() const;
	/** nav2_kinds as a list, validated. */
	std::vector<std::string> nav2KindList() const;
	/** wall_colour as 4 numbers, validated. */
	std::vector<double> wallRgba() const;
};

/** The INI section of ExportOptions: "EXPORT". */
inline const char* kExportSection = "EXPORT";

/** Reads [EXPORT] of the INI file `path` into `o` with the checks of
 * loadOptionsFile() (a file without the section keeps the defaults) and
 * validates it. Throws InputError naming the file and the key. */
void loadExportOptionsFile(const std::string& path, ExportOptions& o);

/** A complete, valid INI section [EXPORT] of `o`, every key with a comment. */
std::string exportOptionsIni(const ExportOptions& o);

}  // namespace mrpt_rpv::io
