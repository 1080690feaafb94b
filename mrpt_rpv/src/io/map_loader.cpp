// Format detection, MRPT gridmaps and map names.
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/maps/registerAllClasses.h>
#include <mrpt/obs/registerAllClasses.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt_rpv/io/errors.h>
#include <mrpt_rpv/io/map_loader.h>
#include "text_util.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace mrpt_rpv::io
{
using namespace detail;

std::string toString(MapFormat f)
{
	switch (f)
	{
		case MapFormat::Gridmap: return "gridmap";
		case MapFormat::GridmapGz: return "gridmap.gz";
		case MapFormat::RosYaml: return "ros-yaml";
		case MapFormat::Image: return "image";
	}
	return "?";
}

namespace
{
using Head = std::array<unsigned char, 64>;

std::string lowerExtension(const std::string& path)
{
	return lower(fs::path(path).extension().string());
}

// The first bytes of an existing, non-empty regular file; n = bytes read.
Head readHead(const std::string& path, size_t& n)
{
	std::error_code ec;
	if (!fs::exists(path, ec)) throw InputError(path, "no such file");
	if (fs::is_directory(path, ec)) throw InputError(path, "is a folder, not a map file");
	if (fs::file_size(path, ec) == 0 || ec) throw InputError(path, "empty file");
	std::ifstream f(path, std::ios::binary);
	if (!f) throw InputError(path, "cannot be read (permission?)");
	Head h{};
	f.read(reinterpret_cast<char*>(h.data()), h.size());
	n = size_t(f.gcount());
	return h;
}

bool isGzip(const Head& h, size_t n) { return n >= 2 && h[0] == 0x1f && h[1] == 0x8b; }

// MRPT's CArchive::WriteObject starts with (0x80 | length of the class name)
// and the name, e.g. "\x9fmrpt::maps::COccupancyGridMap2D".
bool isMrptArchive(const Head& h, size_t n)
{
	if (n < 2 || !(h[0] & 0x80)) return false;
	const size_t len = h[0] & 0x7f;
	if (len == 0 || 1 + len > n) return false;
	return std::all_of(h.begin() + 1, h.begin() + 1 + long(len), [](unsigned char c) {
		return std::isalnum(c) || c == ':' || c == '_';
	});
}

bool isImageMagic(const Head& h, size_t n)
{
	auto starts = [&](std::initializer_list<unsigned char> m) {
		return n >= m.size() && std::equal(m.begin(), m.end(), h.begin());
	};
	const bool pnm = n >= 2 && h[0] == 'P' && h[1] >= '1' && h[1] <= '6';
	return starts({0x89, 'P', 'N', 'G'}) || starts({0xff, 0xd8, 0xff}) ||
		   starts({'B', 'M'}) || pnm || starts({'I', 'I', 42, 0}) ||
		   starts({'M', 'M', 0, 42});
}

bool hasImageExtension(const std::string& ext)
{
	for (const char* e : {".png", ".pgm", ".ppm", ".pnm", ".bmp", ".jpg", ".jpeg", ".tif", ".tiff"})
		if (ext == e) return true;
	return false;
}

bool looksLikeYamlText(const Head& h, size_t n)
{
	const std::string s(h.begin(), h.begin() + long(n));
	return std::all_of(s.begin(), s.end(), [](unsigned char c) {
			   return c == '\n' || c == '\r' || c == '\t' || (c >= 32 && c < 127) || c >= 128;
		   }) &&
		   (s.find("image") != std::string::npos || s.find("resolution") != std::string::npos);
}

void registerClassesOnce()
{
	// Debian links with --as-needed: without a call into them, the maps and
	// obs libraries would be dropped and their classes unknown to ReadObject.
	static const bool done = [] {
		mrpt::maps::registerAllClasses_mrpt_maps();
		mrpt::obs::registerAllClasses_mrpt_obs();
		return true;
	}();
	(void)done;
}

// The first line of an MRPT exception message (the rest is a backtrace).
std::string shortReason(const std::exception& e)
{
	std::string s = e.what();
	const auto msg = s.find("Message:");
	if (msg != std::string::npos) s = s.substr(msg + 8);
	const auto nl = s.find_first_of("\r\n", s.find_first_not_of(" \t\r\n"));
	if (nl != std::string::npos) s.erase(nl);
	const auto b = s.find_first_not_of(" \t\r\n");
	return b == std::string::npos ? std::string("unknown error") : s.substr(b);
}

void checkGrid(const std::string& path, const mrpt::maps::COccupancyGridMap2D& g)
{
	const double res = g.getResolution();
	if (g.getSizeX() == 0 || g.getSizeY() == 0)
		throw InputError(path, "the grid map has no cells");
	if (!std::isfinite(res) || res <= 0)
		throw InputError(path, "the grid map has an invalid resolution");
}
}  // namespace

MapFormat detectMapFormat(const std::string& path)
{
	size_t n = 0;
	const Head h = readHead(path, n);
	const std::string ext = lowerExtension(path);
	if (isGzip(h, n)) return MapFormat::GridmapGz;
	if (isMrptArchive(h, n)) return MapFormat::Gridmap;
	if (isImageMagic(h, n)) return MapFormat::Image;
	if (hasImageExtension(ext))
		throw InputError(path, "is not an image (no PNG/PGM/BMP/JPG header)");
	if (ext == ".gz" || ext == ".gridmap")
		throw InputError(path, "is not an MRPT gridmap (no gzip or MRPT archive header)");
	if (ext == ".yaml" || ext == ".yml" || looksLikeYamlText(h, n))
		return MapFormat::RosYaml;
	throw InputError(
		path, "unknown map format (expected .gridmap, .gridmap.gz, a ROS map_server "
			  ".yaml, or a PNG/PGM/BMP/JPG image)");
}

LoadedMap loadMap(const std::string& path, const LoadOptions& options)
{
	switch (detectMapFormat(path))
	{
		case MapFormat::Gridmap:
		case MapFormat::GridmapGz: return loadGridmap(path);
		case MapFormat::RosYaml: return loadRosYaml(path, options.image.scale);
		case MapFormat::Image: return loadImage(path, options);
	}
	throw InputError(path, "unknown map format");
}

LoadedMap loadGridmap(const std::string& path)
{
	size_t n = 0;
	const Head h = readHead(path, n);
	registerClassesOnce();
	mrpt::serialization::CSerializable::Ptr obj;
	try
	{
		mrpt::io::CFileGZInputStream f(path);
		obj = mrpt::serialization::archiveFrom(f).ReadObject();
	}
	catch (const std::exception& e)
	{
		throw InputError(
			path, "truncated or corrupt MRPT gridmap (" + shortReason(e) + ")");
	}
	auto grid = std::dynamic_pointer_cast<mrpt::maps::COccupancyGridMap2D>(obj);
	if (!grid)
		throw InputError(
			path, std::string("holds a ") + (obj ? obj->GetRuntimeClass()->className : "null object") +
					  ", not a mrpt::maps::COccupancyGridMap2D");
	checkGrid(path, *grid);
	LoadedMap m;
	m.grid = *grid;
	m.info.path = path;
	m.info.format = isGzip(h, n) ? MapFormat::GridmapGz : MapFormat::Gridmap;
	return m;
}

std::string mapName(const std::string& path)
{
	std::string name = fs::path(path).filename().string();
	for (const char* tail : {".gridmap.gz", ".gz", ".gridmap", ".yaml", ".yml"})
		if (endsWith(lower(name), tail)) return name.substr(0, name.size() - std::string(tail).size());
	if (hasImageExtension(lowerExtension(path)))
		return fs::path(name).stem().string();
	return name;
}

}  // namespace mrpt_rpv::io
