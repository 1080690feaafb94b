// The [EXPORT] options: keys, strict loading, validation.
#include <mrpt_rpv/io/export_options.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include "detail/ini_util.h"
#include "text_util.h"

namespace mrpt_rpv::io
{
using namespace mrpt_rpv::detail;

namespace
{
using O = ExportOptions;

std::vector<IniKey<O>> defs()
{
	return {
		iniKey("wall_height", &O::wall_height, "SDF wall boxes: height, m"),
		iniKey("wall_thickness", &O::wall_thickness, "SDF wall boxes: thickness, m"),
		iniStringKey("wall_colour", &O::wall_colour, "SDF walls: R G B A in [0, 1]"),
		iniStringKey("wall_material", &O::wall_material, "SDF walls: Gazebo classic script (empty: none)"),
		iniKey("merge_tolerance", &O::merge_tolerance, "SDF: straight wall runs within this are one box, m"),
		iniStringKey("nav2_kinds", &O::nav2_kinds, "Nav2 shapes: rooms, walls, doors, obstacles"),
		iniKey("nav2_room_value", &O::nav2_room_value, "Nav2 value of a room (-1, 0..100)"),
		iniKey("nav2_wall_value", &O::nav2_wall_value, "Nav2 value of a wall (-1, 0..100)"),
		iniKey("nav2_door_value", &O::nav2_door_value, "Nav2 value of a door (-1, 0..100)"),
		iniKey("nav2_obstacle_value", &O::nav2_obstacle_value, "Nav2 value of an obstacle (-1, 0..100)"),
		iniStringKey("frame_id", &O::frame_id, "frame of the Nav2 shapes and route nodes"),
		iniStringKey("level_name", &O::level_name, "OpenRMF level name"),
	};
}

const std::vector<std::string> kKinds = {"rooms", "walls", "doors", "obstacles"};


/** A name other tools take as it is: letters, digits, '_', '-', '.', '/'. */
bool plainName(const std::string& s)
{
	return !s.empty() && s.size() <= 64 && std::all_of(s.begin(), s.end(), [](char c) {
		return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == '/';
	});
}

void requireValue(int v, const char* key)
{
	requireOption(v >= -1 && v <= 100, key, "must be -1 (unknown) or in [0, 100]");
}
}  // namespace

void ExportOptions::loadFromConfigFile(const mrpt::config::CConfigFileBase& source, const std::string& section)
{
	loadIni(*this, defs(), source, section);
}

void ExportOptions::saveToConfigFile(mrpt::config::CConfigFileBase& target, const std::string& section) const
{
	saveIni(*this, defs(), target, section);
}

const std::vector<std::string>& ExportOptions::keys()
{
	static const std::vector<std::string> k = iniKeyNames(defs());
	return k;
}

std::vector<std::pair<std::string, std::string>> ExportOptions::values() const
{
	return iniValues(*this, defs());
}

std::vector<double> ExportOptions::wallRgba() const
{
	std::istringstream in(wall_colour);
	std::vector<double> rgba;
	for (std::string w; in >> w;)
	{
		double v = -1;
		try
		{
			v = parseIniDouble("wall_colour", w);
		}
		catch (const std::invalid_argument&)
		{
		}
		requireOption(finiteIn(v, 0, 1), "wall_colour", "'" + wall_colour + "' is not 4 numbers R G B A in [0, 1]");
		rgba.push_back(v);
	}
	requireOption(rgba.size() == 4, "wall_colour", "'" + wall_colour + "' is not 4 numbers R G B A in [0, 1]");
	return rgba;
}

std::vector<std::string> ExportOptions::nav2KindList() const
{
	std::vector<std::string> out;
	std::stringstream ss(nav2_kinds);
	for (std::string k; std::getline(ss, k, ',');)
	{
		k = detail::trim(k);
		if (k.empty()) continue;
		requireOption(std::find(kKinds.begin(), kKinds.end(), k) != kKinds.end(), "nav2_kinds",
			"'" + k + "' is not one of rooms, walls, doors, obstacles");
		if (std::find(out.begin(), out.end(), k) == out.end()) out.push_back(k);
	}
	requireOption(!out.empty(), "nav2_kinds", "lists no shapes (rooms, walls, doors, obstacles)");
	return out;
}

void ExportOptions::validate() const
{
	requireOption(finiteIn(wall_height, 0.01, 100), "wall_height", "must be in [0.01, 100] m");
	requireOption(finiteIn(wall_thickness, 0.001, 10), "wall_thickness", "must be in [0.001, 10] m");
	requireOption(finiteIn(merge_tolerance, 0, 10), "merge_tolerance", "must be in [0, 10] m");
	wallRgba();
	requireOption(wall_material.empty() || plainName(wall_material), "wall_material",
		"'" + wall_material + "' is not a material name (letters, digits, _ - . /)");
	nav2KindList();
	requireValue(nav2_room_value, "nav2_room_value");
	requireValue(nav2_wall_value, "nav2_wall_value");
	requireValue(nav2_door_value, "nav2_door_value");
	requireValue(nav2_obstacle_value, "nav2_obstacle_value");
	requireOption(plainName(frame_id), "frame_id", "'" + frame_id + "' is not a frame name (letters, digits, _ - . /)");
	requireOption(plainName(level_name) && level_name.find('/') == std::string::npos, "level_name",
		"'" + level_name + "' is not a level name (letters, digits, _ - .)");
}

}  // namespace mrpt_rpv::io
