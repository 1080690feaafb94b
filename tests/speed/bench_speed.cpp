// rpv-bench-speed: whole vectorizations timed against OpenCV HoughLinesP in
// the same run, thread speed-up, scaling with map size, peak memory.
//
//   rpv-bench-speed [--repeat N] MAP_NAME...      (names of share/maps or
//                                                  ../shared/maps, no extension)
//   rpv-bench-speed --scaling MAP_NAME            1x, 4x, 16x copies of a map
//   rpv-bench-speed --threads MAP_NAME...         1 vs 2 worker threads
#include <mrpt_rpv/metrics.h>
#include <mrpt_rpv/vectorize.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "speed_common.h"

using namespace mrpt_rpv;

namespace
{
int tableVsHough(const std::vector<std::string>& maps, int repeat)
{
	std::printf("| map | cells | O cells | HoughLinesP ms | mrpt_rpv ms | ratio | segments | F1 |\n");
	std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
	double worst = 0;
	for (const std::string& name : maps)
	{
		const auto g = rpv_speed::loadNamedMap(name);
		const double th = rpv_speed::timeMin(repeat, [&] { rpv_speed::houghSegments(g); });
		Result r;
		const double tv = rpv_speed::timeMin(repeat, [&] { r = vectorize(g, Options{}); });
		const Quality q = evaluateQuality(g, r.segments);
		worst = std::max(worst, tv / th);
		std::printf("| %s | %u x %u | %zu | %.1f | %.1f | %.1f | %zu | %.3f |\n", name.c_str(), g.getSizeX(),
					g.getSizeY(), rpv_speed::occupiedCells(g), th * 1e3, tv * 1e3, tv / th, r.segments.size(), q.f1);
	}
	std::printf("\nworst ratio mrpt_rpv / HoughLinesP: %.1f; peak RSS of this process: %.0f MB\n", worst,
				rpv_speed::peakRssMB());
	return 0;
}

int scaling(const std::string& name, int repeat)
{
	const auto base = rpv_speed::loadNamedMap(name);
	std::printf("| copies | cells | O cells | mrpt_rpv ms | segments |\n|---:|---:|---:|---:|---:|\n");
	std::vector<double> lx, ly;
	for (int k : {1, 2, 4})
	{
		const auto g = rpv_speed::tiled(base, k, k);
		Result r;
		const double t = rpv_speed::timeMin(repeat, [&] { r = vectorize(g, Options{}); });
		const size_t occ = rpv_speed::occupiedCells(g);
		std::printf("| %d | %u x %u | %zu | %.1f | %zu |\n", k * k, g.getSizeX(), g.getSizeY(), occ, t * 1e3,
					r.segments.size());
		lx.push_back(std::log(double(occ)));
		ly.push_back(std::log(t));
	}
	// least-squares slope of log(time) against log(occupied cells)
	double mx = 0, my = 0;
	for (size_t i = 0; i < lx.size(); i++) mx += lx[i] / lx.size(), my += ly[i] / ly.size();
	double sxy = 0, sxx = 0;
	for (size_t i = 0; i < lx.size(); i++) sxy += (lx[i] - mx) * (ly[i] - my), sxx += (lx[i] - mx) * (lx[i] - mx);
	std::printf("\nexponent of time ~ (occupied cells)^e: e = %.3f\n", sxy / sxx);
	return 0;
}

int threads(const std::vector<std::string>& maps, int repeat)
{
	std::printf("| map | 1 thread ms | 2 threads ms | speed-up | same result |\n|---|---:|---:|---:|---|\n");
	bool all_same = true;
	for (const auto& name : maps)
	{
		const auto g = rpv_speed::loadNamedMap(name);
		Options o1, o2;
		o1.threads = 1;
		o2.threads = 2;
		Result r1, r2;
		const double t1 = rpv_speed::timeMin(repeat, [&] { r1 = vectorize(g, o1); });
		const double t2 = rpv_speed::timeMin(repeat, [&] { r2 = vectorize(g, o2); });
		const bool same = r1.program == r2.program;
		all_same = all_same && same;
		std::printf("| %s | %.1f | %.1f | %.2f | %s |\n", name.c_str(), t1 * 1e3, t2 * 1e3, t1 / t2,
					same ? "yes" : "NO");
		std::fflush(stdout);
	}
	return all_same ? 0 : 1;
}
}  // namespace

int main(int argc, char** argv)
{
	try
	{
		int repeat = 3;
		std::string mode = "table";
		std::vector<std::string> maps;
		for (int i = 1; i < argc; i++)
		{
			if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc)
				repeat = std::max(1, std::atoi(argv[++i]));
			else if (!std::strcmp(argv[i], "--scaling"))
				mode = "scaling";
			else if (!std::strcmp(argv[i], "--threads"))
				mode = "threads";
			else if (argv[i][0] == '-')
			{
				std::cerr << "usage: rpv-bench-speed [--repeat N] [--scaling|--threads] MAP_NAME...\n";
				return 2;
			}
			else
				maps.push_back(argv[i]);
		}
		if (maps.empty())
		{
			std::cerr << "rpv-bench-speed: no map given\n";
			return 2;
		}
		if (mode == "scaling") return scaling(maps[0], repeat);
		if (mode == "threads") return threads(maps, repeat);
		return tableVsHough(maps, repeat);
	}
	catch (const std::exception& e)
	{
		std::cerr << "rpv-bench-speed: " << e.what() << "\n";
		return 1;
	}
}
