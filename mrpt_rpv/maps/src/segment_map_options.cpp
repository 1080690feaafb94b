// CSegmentMap's options: the likelihood field (the keys of
// COccupancyGridMap2D's) and the 3D rendering; strict loading, validation.
#include <mrpt_rpv/maps/CSegmentMap.h>

#include "detail/ini_util.h"

namespace mrpt_rpv
{
using namespace detail;

namespace
{
using L = SegmentMapLikelihoodOptions;
using R = SegmentMapRenderOptions;

const std::vector<IniKey<L>>& likelihoodDefs()
{
	static const std::vector<IniKey<L>> d = {
		iniKey("LF_stdHit", &L::LF_stdHit, "sigma of the hit model, m"),
		iniKey("LF_zHit", &L::LF_zHit, "weight of the hit model [0, 1]"),
		iniKey("LF_zRandom", &L::LF_zRandom, "weight of random readings [0, 1]"),
		iniKey("LF_maxRange", &L::LF_maxRange, "range of random readings, m"),
		iniKey("LF_decimation", &L::LF_decimation, "use every n-th scan point"),
		iniKey("LF_maxCorrsDistance", &L::LF_maxCorrsDistance, "distances to the walls are capped here, m"),
		iniKey("LF_useSquareDist", &L::LF_useSquareDist, "square d^2 once more (as COccupancyGridMap2D)"),
		iniKey("LF_alternateAverageMethod", &L::LF_alternateAverageMethod, "log of the mean likelihood instead of the sum of logs"),
		iniKey("horizontalTolerance", &L::horizontalTolerance, "scans tilted more than this are not weighed, rad"),
		iniKey("min_point_spacing", &L::min_point_spacing, "scan points closer than this are merged, m"),
	};
	return d;
}

const std::vector<IniKey<R>>& renderDefs()
{
	static const std::vector<IniKey<R>> d = {
		iniKey("wall_height", &R::wall_height, "0: walls as lines; > 0: vertical faces this high, m"),
		iniKey("line_width", &R::line_width, "line width, pixels"),
		iniKey("z", &R::z, "height of the floor, m"),
		iniKey("r", &R::r, "wall colour, red 0..1"),
		iniKey("g", &R::g, "wall colour, green 0..1"),
		iniKey("b", &R::b, "wall colour, blue 0..1"),
		iniKey("door_r", &R::door_r, "door colour, red 0..1"),
		iniKey("door_g", &R::door_g, "door colour, green 0..1"),
		iniKey("door_b", &R::door_b, "door colour, blue 0..1"),
	};
	return d;
}
}  // namespace

void SegmentMapLikelihoodOptions::loadFromConfigFile(
	const mrpt::config::CConfigFileBase& source, const std::string& section)
{
	loadIni(*this, likelihoodDefs(), source, section);
	validate();
}

void SegmentMapLikelihoodOptions::saveToConfigFile(
	mrpt::config::CConfigFileBase& target, const std::string& section) const
{
	saveIni(*this, likelihoodDefs(), target, section);
}

const std::vector<std::string>& SegmentMapLikelihoodOptions::keys()
{
	static const std::vector<std::string> k = iniKeyNames(likelihoodDefs());
	return k;
}

void SegmentMapLikelihoodOptions::validate() const
{
	requireOption(finiteIn(LF_stdHit, 1e-4, 100), "LF_stdHit", "must be in [1e-4, 100] m");
	requireOption(finiteIn(LF_zHit, 0, 1), "LF_zHit", "must be in [0, 1]");
	requireOption(finiteIn(LF_zRandom, 0, 1), "LF_zRandom", "must be in [0, 1]");
	requireOption(LF_zHit + LF_zRandom > 0, "LF_zHit", "LF_zHit + LF_zRandom must be > 0");
	requireOption(finiteIn(LF_maxRange, 1e-3, 1e6), "LF_maxRange", "must be in [1e-3, 1e6] m");
	requireOption(LF_decimation >= 1 && LF_decimation <= 100000, "LF_decimation", "must be in [1, 100000]");
	requireOption(finiteIn(LF_maxCorrsDistance, 1e-4, 10), "LF_maxCorrsDistance", "must be in [1e-4, 10] m");
	requireOption(finiteIn(horizontalTolerance, 0, 3.15), "horizontalTolerance", "must be in [0, pi] rad");
	requireOption(finiteIn(min_point_spacing, 0, 10), "min_point_spacing", "must be in [0, 10] m");
}

void SegmentMapRenderOptions::loadFromConfigFile(
	const mrpt::config::CConfigFileBase& source, const std::string& section)
{
	loadIni(*this, renderDefs(), source, section);
	validate();
}

void SegmentMapRenderOptions::saveToConfigFile(
	mrpt::config::CConfigFileBase& target, const std::string& section) const
{
	saveIni(*this, renderDefs(), target, section);
}

const std::vector<std::string>& SegmentMapRenderOptions::keys()
{
	static const std::vector<std::string> k = iniKeyNames(renderDefs());
	return k;
}

void SegmentMapRenderOptions::validate() const
{
	requireOption(finiteIn(wall_height, 0, 1000), "wall_height", "must be in [0, 1000] m");
	requireOption(finiteIn(line_width, 0.1, 100), "line_width", "must be in [0.1, 100] pixels");
	requireOption(finiteIn(z, -1e6, 1e6), "z", "must be finite, |z| <= 1e6 m");
	for (auto [v, k] : {std::pair{r, "r"}, {g, "g"}, {b, "b"}, {door_r, "door_r"}, {door_g, "door_g"}, {door_b, "door_b"}})
		requireOption(finiteIn(v, 0, 1), k, "must be in [0, 1]");
}

}  // namespace mrpt_rpv
