#include "harness.h"

#include <mrpt/config/CConfigFileMemory.h>
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/map_loader.h>
#include <mrpt_rpv/io/options_io.h>
#include <mrpt_rpv/io/segment_map_file.h>
#include <mrpt_rpv/io/segments_io.h>
#include <mrpt_rpv/options.h>
#include <stdlib.h>
#include <unistd.h>

#include <mrpt_rpv/io/keyframes.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace fs = std::filesystem;

namespace rpv_fuzz
{
namespace
{
/** A private folder for the files of this process, removed at exit. */
const fs::path& workDir()
{
	static const fs::path dir = [] {
		std::string t = (fs::temp_directory_path() / "rpv-fuzz-XXXXXX").string();
		if (!mkdtemp(t.data())) std::abort();
		std::atexit([] {
			std::error_code ec;
			fs::remove_all(workDir(), ec);
		});
		return fs::path(t);
	}();
	return dir;
}

std::string put(const std::string& name, const uint8_t* data, size_t size)
{
	const fs::path p = workDir() / name;
	std::ofstream f(p, std::ios::binary | std::ios::trunc);
	f.write(reinterpret_cast<const char*>(data), std::streamsize(size));
	return p.string();
}

[[noreturn]] void bug(const char* target, const std::string& what)
{
	std::cerr << "rpv_fuzz " << target << ": unexpected failure: " << what << std::endl;
	std::abort();
}

/** Runs f; InputError is the documented failure, anything else a bug. */
template <typename F>
void expectOnlyInputErrors(const char* target, F&& f)
{
	try
	{
		f();
	}
	catch (const mrpt_rpv::io::InputError&)
	{
	}
	catch (const std::exception& e)
	{
		bug(target, std::string("exception other than InputError: ") + e.what());
	}
	catch (...)
	{
		bug(target, "non-standard exception");
	}
}

void checkGrid(const char* target, const mrpt_rpv::io::LoadedMap& m)
{
	const auto& g = m.grid;
	if (g.getSizeX() == 0 || g.getSizeY() == 0) bug(target, "loaded a grid without cells");
	if (uint64_t(g.getSizeX()) * g.getSizeY() > kFuzzMaxCells) bug(target, "loaded a grid above the cell limit");
	if (!(g.getResolution() > 0)) bug(target, "loaded a grid with a resolution <= 0");
}

void checkSegments(const char* target, const mrpt_rpv::io::SegmentFile& f, bool csv)
{
	for (const auto& s : f.segments)
		for (double v : {s.point1.x, s.point1.y, s.point2.x, s.point2.y})
			if (!std::isfinite(v)) bug(target, "read a non-finite coordinate");
	// What was read can be written and read back to the same segments.
	const std::string out = (workDir() / (csv ? "back.csv" : "back.geojson")).string();
	mrpt_rpv::io::SegmentFile again;
	try
	{
		if (csv) mrpt_rpv::io::writeSegmentsCsv(out, f);
		else mrpt_rpv::io::writeSegmentsGeoJson(out, f);
		again = csv ? mrpt_rpv::io::readSegmentsCsv(out) : mrpt_rpv::io::readSegmentsGeoJson(out);
	}
	catch (const std::exception& e)
	{
		// Not the input's fault: what we write must read back.
		bug(target, std::string("round trip: the written file does not read back: ") + e.what());
	}
	if (again.segments.size() != f.segments.size()) bug(target, "round trip changed the number of segments");
	for (size_t i = 0; i < f.segments.size(); i++)
	{
		const auto &a = f.segments[i], &b = again.segments[i];
		auto same = [](double x, double y) { return std::abs(mrpt_rpv::io::roundNano(x) - y) <= 1e-9 * std::max(1.0, std::abs(x)); };
		if (!same(a.point1.x, b.point1.x) || !same(a.point1.y, b.point1.y) || !same(a.point2.x, b.point2.x) ||
			!same(a.point2.y, b.point2.y))
			bug(target, "round trip changed a segment");
	}
}

const char* kDefaultPgm = "P5\n8 8\n255\n";
}  // namespace

void rosYaml(const uint8_t* data, size_t size)
{
	const std::string in(reinterpret_cast<const char*>(data), size);
	const auto sep = in.find(kImageSeparator);
	const std::string yaml = sep == std::string::npos ? in : in.substr(0, sep);
	std::string img;
	if (sep == std::string::npos)
		img = std::string(kDefaultPgm) + std::string(64, '\x80');
	else
		img = in.substr(sep + std::strlen(kImageSeparator));
	put("map.pgm", reinterpret_cast<const uint8_t*>(img.data()), img.size());
	const std::string path = put("map.yaml", reinterpret_cast<const uint8_t*>(yaml.data()), yaml.size());
	for (auto scale : {mrpt_rpv::io::ScaleSemantics::Mrpt, mrpt_rpv::io::ScaleSemantics::Ros})
		expectOnlyInputErrors("ros_yaml", [&] { checkGrid("ros_yaml", mrpt_rpv::io::loadRosYaml(path, scale, kFuzzMaxCells)); });
}

void gridmap(const uint8_t* data, size_t size)
{
	const std::string path = put("map.gridmap", data, size);
	expectOnlyInputErrors("gridmap", [&] { checkGrid("gridmap", mrpt_rpv::io::loadGridmap(path, kFuzzMaxCells)); });
}

void simplemap(const uint8_t* data, size_t size)
{
	const std::string path = put("map.simplemap", data, size);
	expectOnlyInputErrors("simplemap", [&] { mrpt_rpv::io::loadSimpleMap(path); });
}

void rawlog(const uint8_t* data, size_t size)
{
	const std::string path = put("map.rawlog", data, size);
	for (const bool accept : {false, true})
		expectOnlyInputErrors("rawlog", [&] {
			mrpt_rpv::io::KeyframeReadOptions o;
			o.accept_truncated = accept;
			mrpt_rpv::io::ReadReport r;
			const auto rl = mrpt_rpv::io::loadRawlog(path, o, &r);
			if (rl.empty() || r.entries == 0 || r.bytes_used > r.bytes_total) bug("rawlog", "an empty or inconsistent report");
			if (!accept && !r.complete) bug("rawlog", "an incomplete rawlog without accept_truncated");
			mrpt_rpv::io::checkRawlog(path, rl);  // what was returned was checked
			mrpt_rpv::io::rawlogScans(rl);
		});
}

void image(const uint8_t* data, size_t size)
{
	const std::string path = put("map.img", data, size);
	mrpt_rpv::io::LoadOptions lo;
	lo.resolution = 0.05;
	lo.origin = {-1.0, 2.0};
	lo.max_cells = kFuzzMaxCells;
	for (auto mode : {mrpt_rpv::io::ImageMode::Trinary, mrpt_rpv::io::ImageMode::Raw})
	{
		lo.image.mode = mode;
		expectOnlyInputErrors("image", [&] { checkGrid("image", mrpt_rpv::io::loadImage(path, lo)); });
	}
}

void iniOptions(const uint8_t* data, size_t size)
{
	const std::string path = put("options.ini", data, size);
	mrpt_rpv::Options o;
	try
	{
		mrpt_rpv::io::loadOptionsFile(path, o);	 // what rpv-convert --config calls
		o.validate();
	}
	catch (const mrpt_rpv::io::InputError&)
	{
		return;	 // the documented failure of the file reader: a bad key or value, named
	}
	catch (const std::invalid_argument&)
	{
		return;	 // validate()'s documented failure: values that do not go together
	}
	catch (const std::exception& e)
	{
		bug("ini_options", std::string("exception other than InputError / invalid_argument: ") + e.what());
	}
	// Valid options survive a round trip through an INI file unchanged.
	mrpt::config::CConfigFileMemory out;
	o.saveToConfigFile(out, "RPV");
	mrpt_rpv::Options back;
	try
	{
		mrpt::config::CConfigFileMemory again(out.getContent());
		back.loadFromConfigFile(again, "RPV");
		back.validate();
	}
	catch (const std::exception& e)
	{
		bug("ini_options", std::string("saved options do not reload: ") + e.what());
	}
	if (back.values() != o.values()) bug("ini_options", "saved options reload with other values");
}

void csv(const uint8_t* data, size_t size)
{
	const std::string path = put("map.csv", data, size);
	expectOnlyInputErrors("csv", [&] { checkSegments("csv", mrpt_rpv::io::readSegmentsCsv(path, 100000), true); });
}

void geojson(const uint8_t* data, size_t size)
{
	const std::string path = put("map.geojson", data, size);
	expectOnlyInputErrors("geojson", [&] { checkSegments("geojson", mrpt_rpv::io::readSegmentsGeoJson(path, 100000), false); });
}

void segmentmap(const uint8_t* data, size_t size)
{
	const std::string path = put("map.segmentmap.gz", data, size);
	expectOnlyInputErrors("segmentmap", [&] {
		const mrpt_rpv::CSegmentMap m = mrpt_rpv::io::readSegmentMapFile(path, uint64_t(64) << 20);
		// What was read is valid: it writes and reads back the same.
		const std::string again = put("again.segmentmap", nullptr, 0);
		mrpt_rpv::CSegmentMap back;
		try
		{
			mrpt_rpv::io::writeSegmentMapFile(again, m);
			back = mrpt_rpv::io::readSegmentMapFile(again);
		}
		catch (const std::exception& e)
		{
			bug("segmentmap", std::string("round trip: the written map does not read back: ") + e.what());
		}
		if (back.segments() != m.segments() || !(back.graph() == m.graph()))
			bug("segmentmap", "round trip changed the map");
	});
}

const std::vector<Target>& targets()
{
	static const std::vector<Target> t = {{"ros_yaml", rosYaml}, {"gridmap", gridmap}, {"simplemap", simplemap},
		{"rawlog", rawlog}, {"image", image}, {"ini_options", iniOptions}, {"csv", csv}, {"geojson", geojson},
		{"segmentmap", segmentmap}};
	return t;
}

}  // namespace rpv_fuzz
