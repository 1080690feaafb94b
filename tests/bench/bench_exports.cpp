// rpv-bench-exports: what a Gazebo world of a map holds, three ways. Per map:
// one box per occupied cell (what map2gazebo and its forks emit), one box per
// HoughLinesP segment (the Hough scripts; segments from the reference
// extractor, rpv-peers --method hough), and ours (one box per straight run
// of the structure stage's wall graph). Every world is written by the same
// SDF writer (mrpt_rpv::io::writeSdfWorld), so file sizes compare the
// contents, not the formatting.
//   rpv-bench-exports MAP... [--hough-dir DIR]   (DIR/NAME.csv per map)
// Prints a markdown table: boxes and file size of each, the ratios, and the
// time of our vectorize + structure + SDF write.
#include <mrpt/3rdparty/tclap/CmdLine.h>
#include <mrpt_rpv/io/map_loader.h>
#include <mrpt_rpv/io/outputs.h>
#include <mrpt_rpv/io/segments_io.h>
#include <mrpt_rpv/metrics.h>
#include <mrpt_rpv/structure/structure.h>
#include <mrpt_rpv/vectorize.h>

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace fs = std::filesystem;
using mrpt::math::TSegment2D;

namespace
{
struct World
{
	size_t boxes = 0;
	uintmax_t bytes = 0;
};

/** Writes an SDF world of `segments` (one box each, `thickness` wide) or of
 * the structure, and counts its boxes. */
World write(const mrpt_rpv::io::LoadedMap& m, const std::vector<TSegment2D>& segments, const mrpt_rpv::Structure* s,
			double thickness, const fs::path& path)
{
	mrpt_rpv::io::ExportOptions e;
	e.wall_thickness = thickness;
	mrpt_rpv::io::ExportData d;
	d.grid = &m.grid;
	d.map = &m.info;
	d.segments = segments;
	d.structure = s;
	d.export_options = &e;
	mrpt_rpv::io::writeSdfWorld(path.string(), d);
	World w;
	w.bytes = fs::file_size(path);
	std::ifstream in(path);
	for (std::string line; std::getline(in, line);) w.boxes += line.find("<link name=\"wall_") != std::string::npos;
	return w;
}

/** One box per occupied cell: a segment of one cell's length through its centre. */
std::vector<TSegment2D> cellBoxes(const mrpt::maps::COccupancyGridMap2D& g)
{
	std::vector<TSegment2D> out;
	const double r = g.getResolution();
	for (unsigned y = 0; y < g.getSizeY(); y++)
		for (unsigned x = 0; x < g.getSizeX(); x++)
			if (1.0 - g.getCell(x, y) >= 0.65)
				out.emplace_back(mrpt::math::TPoint2D(g.idx2x(x) - r / 2, g.idx2y(y)),
								 mrpt::math::TPoint2D(g.idx2x(x) + r / 2, g.idx2y(y)));
	return out;
}

std::string kb(uintmax_t b)
{
	char s[32];
	std::snprintf(s, sizeof(s), b >= 1 << 20 ? "%.1f MB" : "%.0f KB", b >= 1 << 20 ? b / 1048576.0 : b / 1024.0);
	return s;
}

std::string ratio(double a, double b)
{
	char s[32];
	std::snprintf(s, sizeof(s), "%.0f", b > 0 ? a / b : 0.0);
	return s;
}
}  // namespace

int main(int argc, char** argv)
{
	TCLAP::CmdLine cmd("Boxes and file sizes of Gazebo worlds of maps: per cell, per Hough segment, ours.", ' ', "1");
	TCLAP::ValueArg<std::string> hough("", "hough-dir", "NAME.csv of rpv-peers --method hough per map", false, "", "DIR", cmd);
	TCLAP::UnlabeledMultiArg<std::string> maps("maps", "maps", true, "MAP", cmd);
	cmd.parse(argc, argv);
	const fs::path tmp = fs::temp_directory_path() / ("rpv-bench-exports-" + std::to_string(::getpid()));
	fs::create_directories(tmp);
	std::cout << "| map | occupied cells | per-cell boxes | per-cell file | Hough boxes | Hough file | Hough F1 | our boxes "
				 "| our file | our F1 | cells / ours | Hough / ours | ours: vectorize + structure + SDF |\n"
			  << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
	for (const auto& path : maps.getValue())
	{
		const auto m = mrpt_rpv::io::loadMap(path);
		const std::string name = mrpt_rpv::io::mapName(path);
		const double res = m.grid.getResolution();
		const auto t0 = std::chrono::steady_clock::now();
		const auto r = mrpt_rpv::vectorize(m.grid, mrpt_rpv::Options{});
		const auto s = mrpt_rpv::buildStructure(m.grid, r.segments);
		const World ours = write(m, r.segments, &s, 0.15, tmp / "ours.sdf");
		const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
		const auto cells = cellBoxes(m.grid);
		const World per_cell = write(m, cells, nullptr, res, tmp / "cells.sdf");
		const double our_f1 = mrpt_rpv::evaluateQuality(m.grid, s.graph.segments()).f1;
		World h;
		double h_f1 = 0;
		const fs::path hcsv = fs::path(hough.getValue()) / (name + ".csv");
		const bool have_h = !hough.getValue().empty() && fs::exists(hcsv);
		if (have_h)
		{
			const auto hs = mrpt_rpv::io::readSegments(hcsv.string()).segments;
			h = write(m, hs, nullptr, 0.15, tmp / "hough.sdf");
			h_f1 = mrpt_rpv::evaluateQuality(m.grid, hs).f1;
		}
		char hf1[16], of1[16];
		std::snprintf(hf1, sizeof(hf1), "%.3f", h_f1);
		std::snprintf(of1, sizeof(of1), "%.3f", our_f1);
		std::printf("| %s | %zu | %zu | %s | %s | %s | %s | %zu | %s | %s | %s | %s | %.0f ms |\n", name.c_str(),
			cells.size(), per_cell.boxes, kb(per_cell.bytes).c_str(), have_h ? std::to_string(h.boxes).c_str() : "-",
			have_h ? kb(h.bytes).c_str() : "-", have_h ? hf1 : "-", ours.boxes, kb(ours.bytes).c_str(), of1,
			ratio(double(per_cell.boxes), double(ours.boxes)).c_str(),
			have_h ? (std::to_string(double(h.boxes) / double(std::max<size_t>(1, ours.boxes))).substr(0, 4)).c_str() : "-",
			ms);
		std::fflush(stdout);
	}
	fs::remove_all(tmp);
	return 0;
}
