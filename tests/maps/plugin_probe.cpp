// An MRPT program that does not link mrpt_rpv (as RawLogViewer or
// SceneViewer3D): it loads libmrpt_rpv.so as a plugin, then must find
// mrpt_rpv::CSegmentMap in MRPT's class and map registries and read a
// segment map file through MRPT's own streams and CMetricMap interface.
//   plugin_probe LIBMRPT_RPV.so MAP.segmentmap.gz
// Exit 0 when all of that works, 1 (with the reason on stderr) otherwise.
#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/maps/CMetricMap.h>
#include <mrpt/maps/CMultiMetricMap.h>
#include <mrpt/maps/TMetricMapInitializer.h>
#include <mrpt/rtti/CObject.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/system/os.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

namespace
{
int fail(const std::string& why)
{
	std::cerr << "plugin_probe: " << why << "\n";
	return 1;
}
}  // namespace

int main(int argc, char** argv)
{
	if (argc != 3) return fail("usage: plugin_probe LIBMRPT_RPV.so MAP.segmentmap.gz");
	const std::string name = "mrpt_rpv::CSegmentMap";
	if (mrpt::rtti::findRegisteredClass(name))
		return fail(name + " is registered before the plugin is loaded: this program links mrpt_rpv");
	std::string errors;
	if (!mrpt::system::loadPluginModule(argv[1], errors)) return fail("loadPluginModule failed: " + errors);

	// MRPT's class registry.
	const auto obj = mrpt::rtti::classFactory(name);
	if (!obj) return fail("classFactory(\"" + name + "\") is null after loading the plugin");
	if (!std::dynamic_pointer_cast<mrpt::maps::CMetricMap>(obj)) return fail(name + " is not a CMetricMap");

	// MRPT's map registry: a CMultiMetricMap built from an INI.
	mrpt::config::CConfigFileMemory ini;
	ini.write("MetricMap", name + "_count", 1);
	ini.write("MetricMap_" + name + "_00_likelihoodOpts", "LF_stdHit", 0.2);
	mrpt::maps::TSetOfMetricMapInitializers inits;
	inits.loadFromConfigFile(ini, "MetricMap");
	mrpt::maps::CMultiMetricMap mm(inits);
	if (mm.maps.size() != 1 || std::string(mm.maps[0]->GetRuntimeClass()->className) != name)
		return fail("a CMultiMetricMap from [MetricMap] " + name + "_count=1 does not hold one");

	// A file, read with MRPT's own stream, used through the base class.
	mrpt::io::CFileGZInputStream f(argv[2]);
	const auto read = mrpt::serialization::archiveFrom(f).ReadObject();
	const auto map = std::dynamic_pointer_cast<mrpt::maps::CMetricMap>(read);
	if (!map || std::string(map->GetRuntimeClass()->className) != name) return fail(std::string(argv[2]) + " does not hold a " + name);
	if (map->isEmpty()) return fail(std::string(argv[2]) + ": the map read is empty");
	const float d2 = map->squareDistanceToClosestCorrespondence(0, 0);
	if (!std::isfinite(d2)) return fail("squareDistanceToClosestCorrespondence is not finite");
	std::cout << map->asString() << "; nearest wall to (0, 0): " << std::sqrt(d2) << " m\n";
	return 0;
}
