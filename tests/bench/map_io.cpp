#include "map_io.h"

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/io/CFileGZOutputStream.h>
#include <mrpt/serialization/CArchive.h>
#include <mrpt/system/filesystem.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace rpv_synth
{
using mrpt::maps::COccupancyGridMap2D;
using mrpt::math::TSegment2D;

namespace
{
bool endsWith(const std::string& s, const std::string& tail)
{
	return s.size() >= tail.size() &&
		   s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool isYaml(const std::string& path)
{
	return endsWith(path, ".yaml") || endsWith(path, ".yml");
}

void renameOver(const std::string& tmp, const std::string& path)
{
	std::error_code ec;
	std::filesystem::rename(tmp, path, ec);
	if (ec) throw std::runtime_error(path + ": cannot rename: " + ec.message());
}
}  // namespace

COccupancyGridMap2D loadGridMap(const std::string& path)
{
	if (!mrpt::system::fileExists(path))
		throw std::runtime_error(path + ": no such file");
	COccupancyGridMap2D grid;
	if (isYaml(path))
	{
		if (!grid.loadFromROSMapServerYAML(path))
			throw std::runtime_error(path + ": not a loadable ROS map_server YAML");
		return grid;
	}
	try
	{
		mrpt::io::CFileGZInputStream f(path);
		mrpt::serialization::archiveFrom(f) >> grid;
	}
	catch (const std::exception& e)
	{
		throw std::runtime_error(path + ": not a serialized COccupancyGridMap2D: " + e.what());
	}
	return grid;
}

std::string mapStem(const std::string& path)
{
	for (const char* ext : {".gridmap.gz", ".gridmap", ".yaml", ".yml", ".pgm"})
		if (endsWith(path, ext)) return path.substr(0, path.size() - std::string(ext).size());
	return path;
}

std::string mapName(const std::string& path)
{
	return std::filesystem::path(mapStem(path)).filename().string();
}

void saveGridmapGz(const COccupancyGridMap2D& grid, const std::string& path)
{
	const std::string tmp = path + ".tmp";
	{
		mrpt::io::CFileGZOutputStream f;
		if (!f.open(tmp)) throw std::runtime_error(tmp + ": cannot write");
		mrpt::serialization::archiveFrom(f) << grid;
	}
	renameOver(tmp, path);
}

void saveRosMap(const COccupancyGridMap2D& grid, const std::string& yaml_path)
{
	const int W = int(grid.getSizeX()), H = int(grid.getSizeY());
	const std::string pgm_path = mapStem(yaml_path) + ".pgm";
	std::string pgm = "P5\n" + std::to_string(W) + " " + std::to_string(H) + "\n255\n";
	const size_t header = pgm.size();
	pgm.resize(header + size_t(W) * size_t(H));
	for (int row = 0; row < H; row++)
	{
		const int cy = H - 1 - row;	 // first image row = max y
		for (int cx = 0; cx < W; cx++)
		{
			// getCell() is p_free = 1 - p_occ
			const long grey = std::lround(255.0 * double(grid.getCell(cx, cy)));
			pgm[header + size_t(row) * W + size_t(cx)] = char(uint8_t(grey));
		}
	}
	writeFileAtomically(pgm_path, pgm);

	std::ostringstream y;
	y << std::setprecision(10);
	y << "image: " << std::filesystem::path(pgm_path).filename().string() << "\n"
	  << "resolution: " << grid.getResolution() << "\n"
	  << "origin: [" << grid.getXMin() << ", " << grid.getYMin() << ", 0.0]\n"
	  << "negate: 0\n"
	  << "occupied_thresh: 0.65\n"
	  << "free_thresh: 0.196\n"
	  << "mode: scale\n";
	writeFileAtomically(yaml_path, y.str());
}

void writeSegmentsCsv(const std::vector<TSegment2D>& segments, const std::string& path)
{
	std::ostringstream o;
	o << std::setprecision(9) << "x1,y1,x2,y2\n";
	for (const auto& s : segments)
		o << s.point1.x << ',' << s.point1.y << ',' << s.point2.x << ',' << s.point2.y << '\n';
	writeFileAtomically(path, o.str());
}

std::vector<TSegment2D> readSegmentsCsv(const std::string& path)
{
	std::ifstream in(path);
	if (!in) throw std::runtime_error(path + ": cannot read");
	std::vector<TSegment2D> out;
	std::string line;
	bool first = true;
	for (int n = 1; std::getline(in, line); n++)
	{
		if (!line.empty() && line.back() == '\r') line.pop_back();
		if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
		double v[4];
		int k = 0;
		std::stringstream ss(line);
		std::string field;
		bool numeric = true;
		while (k < 4 && std::getline(ss, field, ','))
		{
			char* end = nullptr;
			v[k] = std::strtod(field.c_str(), &end);
			if (end == field.c_str()) numeric = false;
			k++;
		}
		const bool header = first && !numeric;
		first = false;
		if (header) continue;
		if (k < 4 || !numeric)
			throw std::runtime_error(path + ":" + std::to_string(n) + ": expected x1,y1,x2,y2");
		out.emplace_back(mrpt::math::TPoint2D(v[0], v[1]), mrpt::math::TPoint2D(v[2], v[3]));
	}
	return out;
}

void writeFileAtomically(const std::string& path, const std::string& content)
{
	const std::string tmp = path + ".tmp";
	{
		std::ofstream f(tmp, std::ios::binary);
		if (!f) throw std::runtime_error(tmp + ": cannot write");
		f << content;
		if (!f) throw std::runtime_error(tmp + ": write failed");
	}
	renameOver(tmp, path);
}

}  // namespace rpv_synth
